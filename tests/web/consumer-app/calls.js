// The library calls the app makes in each place it runs (the main thread, a module worker), by
// name, each reduced to a summary of the hierarchy it built. tests/web/consumer-bundle.test.js
// expects, for every name here and in every place, the summary that Node's buildHierarchy gives
// for the same grid.
const OPTIONS = { mode: 'planar', stride: 3 };

/** Level count, and per level the vertex and triangle counts and a hash of the index buffer. */
function summary(hierarchy) {
  const levels = [];
  for (let i = 0; i < hierarchy.levelCount; i++) {
    const { indices, vertexCount, triangleCount } = hierarchy.level(i);
    let hash = 2166136261; // FNV-1a over the ids
    for (const v of indices) hash = Math.imul(hash ^ v, 16777619) >>> 0;
    levels.push({ vertexCount, triangleCount, hash });
  }
  hierarchy.delete();
  return { levelCount: levels.length, levels };
}

export const CALLS = {
  buildHierarchy: (lod, { positions, indices }) => summary(lod.buildHierarchy(positions, indices, OPTIONS)),
  // buildHierarchyAsync starts the library's own module workers from inside the package: add it
  // here, and the test requires it to give the same summary on the main thread and in a worker:
  // buildHierarchyAsync: async (lod, { positions, indices }) => summary(await lod.buildHierarchyAsync(positions, indices, OPTIONS)),
};
