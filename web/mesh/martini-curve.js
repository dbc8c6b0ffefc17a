// Martini's error-against-triangles curve, for the demo's comparison chart. Runs in the worker.
//
// Martini cuts a mesh for an error threshold, but its threshold is its own estimate (errors at the
// hypotenuse midpoints of its right triangles), not the true error of the mesh it returns: on fuji
// the measured error is 1.5-1.7 times the threshold at the coarse end. Our levels' errors are exact maxima over every
// input sample, so Martini's points are measured the same way here, with lib/mesh-error.js, over
// the same height samples the library got; the threshold only decides where the points fall.
import Martini from '@mapbox/martini';
import { padTileToGrid } from '../../lib/terrain.js';
import { maxVerticalError } from '../../lib/mesh-error.js';

const isPowerOfTwo = (n) => n >= 2 && (n & (n - 1)) === 0;

/**
 * Martini's input for a height grid ({ width, height, heights }, lib/terrain.js order): a
 * (2^k+1)^2 grid as it is, or a 2^k tile padded by repeating its last row and column (as
 * lib/terrain.js padTileToGrid does). Returns { size, heights } or { reason } saying why not.
 */
export function martiniInput({ width, height, heights }) {
  if (width !== height)
    return { reason: `Martini is not shown: it needs a square grid, and this one is ${width}\u00d7${height}.` };
  if (isPowerOfTwo(width - 1)) return { size: width, heights };
  if (isPowerOfTwo(width)) return { size: width + 1, heights: padTileToGrid(heights, width) };
  return {
    reason: `Martini is not shown: it needs a 2^k or 2^k+1 square grid, and this one is ${width}\u00d7${height}.`,
  };
}

/**
 * Thresholds from half the height range down over `decades` decades, `perDecade` per decade:
 * from a couple of triangles to nearly the full grid on terrains. They depend on the heights only,
 * so the curve of a mesh can be kept across rebuilds with other pins.
 */
export function martiniThresholds(heights, { decades = 4.5, perDecade = 4 } = {}) {
  let lo = Infinity,
    hi = -Infinity;
  for (const h of heights) {
    if (h < lo) lo = h;
    if (h > hi) hi = h;
  }
  const top = (hi - lo) / 2;
  if (!(top > 0)) return [0]; // flat: one mesh, error 0
  const out = [];
  for (let k = 0; k <= decades * perDecade; k++) out.push(top * 10 ** (-k / perDecade));
  return out;
}

/**
 * Yields one point per threshold, { threshold, triangles, maxError }, with maxError the true
 * maximum |interpolated - input| over the grid's samples (Infinity if a sample were uncovered).
 * A generator, so that the caller can yield to its event loop between the (costly) measurements.
 * grid: the input as the library got it; input: martiniInput(grid).
 */
export function* martiniCurve(grid, input, thresholds) {
  const tile = new Martini(input.size).createTile(input.heights);
  let lastCount = -1;
  for (const threshold of thresholds) {
    const { vertices, triangles } = tile.getMesh(threshold);
    const count = triangles.length / 3;
    if (count === lastCount) continue; // the same mesh again: nothing new to plot
    lastCount = count;
    // Martini's vertices are (x, y) = (column, row) of its grid; the padded row and column lie
    // beyond the input, so measuring over the input's width x height samples ignores them.
    const positions = new Float32Array((vertices.length / 2) * 3);
    for (let v = 0; v < vertices.length / 2; v++) {
      const x = vertices[2 * v],
        y = vertices[2 * v + 1];
      positions[3 * v] = x;
      positions[3 * v + 1] = y;
      positions[3 * v + 2] = input.heights[y * input.size + x];
    }
    yield { threshold, triangles: count, maxError: maxVerticalError(grid, positions, triangles) };
  }
}
