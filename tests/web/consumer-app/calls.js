// The library calls the app makes in each place it runs (the main thread, a module worker), by
// name, each reduced to a summary of the hierarchy it built. tests/web/consumer-bundle.test.js
// expects, for every name here and in every place, the summary that the same call gives in Node.
import { heightGrid } from './grid.js';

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

// Each call builds its own grid: buildHierarchyAsync one large enough to run in the library's own
// module workers (2, started from inside the package; in the app's worker, nested).
export const CALLS = {
  buildHierarchy: (lod) => {
    const { positions, indices } = heightGrid(33);
    return summary(lod.buildHierarchy(positions, indices, OPTIONS));
  },
  buildHierarchyAsync: async (lod) => {
    const { positions, indices } = heightGrid(129);
    let regions = 0;
    const onProgress = (round, count, detail) => {
      if (detail?.inWorkers) regions = Math.max(regions, detail.regions.length);
    };
    const result = summary(await lod.buildHierarchyAsync(positions, indices, { ...OPTIONS, workers: 2, onProgress }));
    return { regions, ...result };
  },
};
