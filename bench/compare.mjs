// Level-by-level quality: for each reference triangle count, our level, the meshoptimizer level
// with the nearest count and the Martini mesh with the nearest count, each with its true maximum
// vertical error against the input grid (lib/mesh-error.js), not each tool's own error estimate.

import { verticalErrorStats } from '../lib/mesh-error.js';
import { martiniMeshNear, martiniMeshPositions } from './martini.mjs';

function usedVertexCount(indices) {
  const seen = new Set(indices);
  return seen.size;
}

function measure(grid, positions, indices) {
  const s = verticalErrorStats(grid, positions, indices);
  // Uncovered grid points (a simplifier cut into the domain) are reported beside the error.
  return { maxError: s.max, rmsError: s.rms, uncovered: s.uncovered };
}

// Our levels must stay planar (every triangle counter-clockwise, like the input): counts the others,
// which would be a bug in the library and show up as folds or uncovered grid points.
function notCounterClockwise(positions, indices) {
  let count = 0;
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t] * 3,
      b = indices[t + 1] * 3,
      c = indices[t + 2] * 3;
    const area2 =
      (positions[b] - positions[a]) * (positions[c + 1] - positions[a + 1]) -
      (positions[b + 1] - positions[a + 1]) * (positions[c] - positions[a]);
    if (!(area2 > 0)) count++;
  }
  return count;
}

function nearest(levels, triangles) {
  let best = 0;
  for (let i = 1; i < levels.length; i++) {
    if (Math.abs(levels[i].triangleCount - triangles) < Math.abs(levels[best].triangleCount - triangles)) best = i;
  }
  return best;
}

/**
 * Rows for one dataset and one of our configurations. `ours` may be null (module not built): the
 * meshopt levels then set the triangle counts to compare at. `thresholds` from martiniThresholds.
 */
export function compareLevels(dataset, ours, meshopt, martini, thresholds) {
  const { grid, positions } = dataset;
  const reference = ours ? ours.levels : meshopt.levels;
  const meshoptMeasured = new Map(); // several of our levels may map to the same meshopt level

  return reference.map((level, i) => {
    const row = { level: i, triangles: level.triangleCount };
    if (ours) {
      row.ours = {
        triangles: level.triangleCount,
        vertices: level.vertexCount,
        notCCW: notCounterClockwise(positions, level.indices),
        ...measure(grid, positions, level.indices),
      };
    }
    const m = nearest(meshopt.levels, level.triangleCount);
    if (!meshoptMeasured.has(m)) {
      const ml = meshopt.levels[m];
      meshoptMeasured.set(m, {
        level: m,
        triangles: ml.triangleCount,
        vertices: usedVertexCount(ml.indices),
        ownError: ml.error,
        ...measure(grid, positions, ml.indices),
      });
    }
    row.meshopt = meshoptMeasured.get(m);

    const near = martiniMeshNear(martini.tile, thresholds, level.triangleCount);
    const mm = martiniMeshPositions(near.mesh, grid);
    row.martini = {
      triangles: near.mesh.triangles.length / 3,
      vertices: near.mesh.vertices.length / 2,
      threshold: near.maxError,
      extractMs: near.extractMs,
      ...measure(grid, mm.positions, mm.indices),
    };
    return row;
  });
}
