// meshoptimizer's LOD chain as a user would build it: each level simplifies the previous one to
// half its index count, with an error bound so large that only the count limits it, no flags.

import { MeshoptSimplifier } from 'meshoptimizer';
import { timeRuns } from './util.mjs';

const NO_ERROR_LIMIT = 1e9; // relative to the mesh extent: effectively unlimited

export async function readyMeshopt() {
  await MeshoptSimplifier.ready;
  return MeshoptSimplifier;
}

/** One chain from the full mesh down to `minTriangles` (or until a level stops shrinking). */
export function buildChain(positions, indices, minTriangles) {
  const levels = [{ indices, triangleCount: indices.length / 3, error: 0 }];
  let current = indices;
  while (current.length / 3 > minTriangles) {
    const target = Math.floor(current.length / 6) * 3; // half the triangles
    const [next, error] = MeshoptSimplifier.simplify(current, positions, 3, target, NO_ERROR_LIMIT, []);
    if (next.length >= current.length) break; // stuck
    levels.push({ indices: next, triangleCount: next.length / 3, error });
    current = next;
  }
  return levels;
}

/** Returns { chainMs (median), timesMs, levels: [{ indices, triangleCount, error (meshopt's own) }] }. */
export function benchMeshopt(dataset, minTriangles) {
  const { positions, indices, runs } = dataset;
  const timing = timeRuns(runs, () => buildChain(positions, indices, minTriangles));
  return { chainMs: timing.medianMs, timesMs: timing.timesMs, levels: timing.last };
}
