// Martini (RTIN): a hierarchy over a (2^k+1)^2 grid, from which a mesh for any error bound is cut.

import Martini from '@mapbox/martini';
import { timeRuns, nowMs } from './util.mjs';

/** Times new Martini(size) + createTile(heights) (and createTile alone, the per-tile cost). */
export function benchMartini(dataset) {
  const { size, grid, runs } = dataset;
  const full = timeRuns(runs, () => new Martini(size).createTile(grid.heights));
  const martini = new Martini(size);
  const tileOnly = timeRuns(runs, () => martini.createTile(grid.heights));
  return { buildMs: full.medianMs, timesMs: full.timesMs, createTileMs: tileOnly.medianMs, tile: full.last };
}

/** Grid-unit (x = column, y = row) vertex pairs as positions in the layout of lib/terrain.js. */
export function gridCoordsToPositions(coords, grid) {
  const { width, heights, cellSize } = grid;
  const positions = new Float32Array((coords.length / 2) * 3);
  for (let v = 0; v < coords.length / 2; v++) {
    const x = coords[2 * v],
      y = coords[2 * v + 1];
    positions[3 * v] = x * cellSize;
    positions[3 * v + 1] = y * cellSize;
    positions[3 * v + 2] = heights[y * width + x];
  }
  return positions;
}

/** A Martini mesh as positions (x, y, z per vertex, same layout as lib/terrain.js) and indices. */
export function martiniMeshPositions(mesh, grid) {
  return { positions: gridCoordsToPositions(mesh.vertices, grid), indices: mesh.triangles };
}

/**
 * The sorted distinct error thresholds at which the tile's mesh changes, with -1 first (below every
 * error: the full grid). getMesh(e) splits exactly the triangles whose error exceeds e.
 */
export function martiniThresholds(tile) {
  const sorted = Float32Array.from(tile.errors).sort();
  const out = [-1];
  for (const e of sorted) if (e !== out[out.length - 1]) out.push(e);
  return out;
}

/**
 * The Martini mesh whose triangle count is nearest `targetTriangles`, by binary search over the
 * thresholds (the count never grows as the error bound grows). Returns { mesh, maxError, extractMs }.
 */
export function martiniMeshNear(tile, thresholds, targetTriangles) {
  const count = (k) => tile.getMesh(thresholds[k]).triangles.length / 3;
  let lo = 0,
    hi = thresholds.length - 1; // find the first k with count(k) <= target
  if (count(hi) > targetTriangles) lo = hi;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (count(mid) <= targetTriangles) hi = mid;
    else lo = mid + 1;
  }
  let best = lo;
  if (lo > 0 && Math.abs(count(lo - 1) - targetTriangles) < Math.abs(count(lo) - targetTriangles)) best = lo - 1;
  const t0 = nowMs();
  const mesh = tile.getMesh(thresholds[best]);
  return { mesh, maxError: thresholds[best], extractMs: nowMs() - t0 };
}
