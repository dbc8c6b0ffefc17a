// Cuts through the hierarchy against Martini and against whole levels, on the benchmark terrains.
//
// For each error bound: our extract({ maxError }) (its triangle count, its error measured at every
// grid sample, its time), the coarsest whole level within the bound, and the smallest Martini mesh
// whose *measured* max error is within it (Martini's own threshold understates the error, so its
// thresholds from bound/4 up to the bound are tried and each mesh is measured; the getMesh time is
// that of the mesh chosen). Then incremental cuts: a camera orbiting the terrain in steps of 1% of
// the view distance, cut.update per step (median and 95th percentile), against extract from scratch.

import Martini from '@mapbox/martini';
import { verticalErrorStats } from '../lib/mesh-error.js';
import { martiniMeshPositions } from './martini.mjs';
import { median, nowMs, timeRuns } from './util.mjs';

export const CUT_BOUNDS = [1, 2, 5, 10, 20, 50, 100, 200];
const ORBIT_STEPS = 200;
const PIXEL_ERROR = 1;

function measured(grid, positions, indices) {
  return verticalErrorStats(grid, positions, indices).max;
}

function martiniWithin(tile, grid, bound) {
  let best = null;
  for (let e = bound / 4; e <= bound; e *= 1.1) {
    const mesh = tile.getMesh(e);
    const triangles = mesh.triangles.length / 3;
    if (best && triangles >= best.triangles) continue;
    const { positions, indices } = martiniMeshPositions(mesh, grid);
    const max = measured(grid, positions, indices);
    if (max <= bound) best = { triangles, max, threshold: e };
  }
  if (best) best.getMeshMs = timeRuns(5, () => tile.getMesh(best.threshold)).medianMs;
  return best;
}

function percentile(values, p) {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))];
}

// A camera circling the terrain's centre at a height and distance of one domain width, each step
// moving it by 1% of its distance to the centre; the cut follows with pixelError 1 on a 1080 px view.
function orbit(h, grid) {
  const side = (grid.width - 1) * grid.cellSize;
  const centre = [side / 2, side / 2, 0];
  const radius = side,
    height = side / 2;
  const distance = Math.hypot(radius, height);
  const stepAngle = (0.01 * distance) / radius;
  const view = { fovY: Math.PI / 4, viewportHeight: 1080, pixelError: PIXEL_ERROR };
  const eyeAt = (k) => [
    centre[0] + radius * Math.cos(k * stepAngle),
    centre[1] + radius * Math.sin(k * stepAngle),
    height,
  ];
  const cut = h.cut({ ...view });
  cut.update({ eye: eyeAt(0) });
  const updateMs = [],
    changed = [],
    triangles = [];
  for (let k = 1; k <= ORBIT_STEPS; k++) {
    const t0 = nowMs();
    const r = cut.update({ eye: eyeAt(k) });
    updateMs.push(nowMs() - t0);
    changed.push(r.changed);
    triangles.push(r.triangleCount);
  }
  cut.delete();
  const scratch = timeRuns(5, () => h.extract({ eye: eyeAt(0), ...view }));
  return {
    steps: ORBIT_STEPS,
    updateMedianMs: median(updateMs),
    updateP95Ms: percentile(updateMs, 0.95),
    changedMedian: median(changed),
    trianglesMedian: median(triangles),
    extractViewMs: scratch.medianMs,
  };
}

/** The cut comparison for one dataset and its default hierarchy (built with cellSize-scaled x, y). */
export function compareCuts(dataset, lod) {
  const { grid, positions, indices } = dataset;
  const h = lod.buildHierarchy(positions, indices, { stride: 3 });
  const errors = h.stats.maxError;
  const tile = new Martini(grid.width).createTile(grid.heights);
  const rows = [];
  for (const bound of CUT_BOUNDS) {
    const timed = timeRuns(5, () => h.extract({ maxError: bound }));
    const cut = timed.last;
    let level = 0;
    for (let i = 0; i < h.levelCount; i++) if (errors[i] <= bound) level = i;
    rows.push({
      bound,
      ours: {
        triangles: cut.triangleCount,
        max: measured(grid, positions, cut.indices),
        reported: cut.maxError,
        extractMs: timed.medianMs,
      },
      level: { level, triangles: h.level(level).triangleCount, max: errors[level] },
      martini: martiniWithin(tile, grid, bound),
    });
  }
  const motion = orbit(h, grid);
  h.delete();
  return { rows, orbit: motion };
}
