// Scattered points with a smooth height function, triangulated with delaunator. Delaunator gives the
// Delaunay triangulation of the convex hull: a triangulation of a disk, which is what the library needs.
import Delaunator from 'delaunator';
import { createRng } from '../../lib/random.js';

/** Rolling hills: a few Gaussian bumps plus gentle waves, deterministic. */
function hills(x, y) {
  const bumps = [
    [0.3, 0.35, 0.16, 0.9],
    [0.7, 0.6, 0.2, 0.7],
    [0.45, 0.8, 0.1, 0.5],
    [0.8, 0.2, 0.12, 0.4],
  ];
  let z = 0.06 * Math.sin(9 * x) * Math.cos(7 * y);
  for (const [cx, cy, r, a] of bumps) z += a * Math.exp(-((x - cx) ** 2 + (y - cy) ** 2) / (2 * r * r));
  return z;
}

/**
 * @param {number} count  number of points
 * @param {number} seed
 * @returns {{positions: Float32Array, indices: Uint32Array}} on a 1000 x 1000 square, z in the same unit
 */
export function randomPointMesh(count, seed = 7) {
  const rand = createRng(seed);
  const extent = 1000;
  const xy = new Float64Array(count * 2);
  for (let i = 0; i < count; i++) {
    // Round to float32 *before* triangulating: the mesh is handed over as Float32Array, and rounding
    // after would move points and could flip a thin triangle the library would then reject.
    xy[2 * i] = Math.fround(rand() * extent);
    xy[2 * i + 1] = Math.fround(rand() * extent);
  }
  const delaunay = new Delaunator(xy);
  const positions = new Float32Array(count * 3);
  for (let i = 0; i < count; i++) {
    const x = xy[2 * i],
      y = xy[2 * i + 1];
    positions[3 * i] = x;
    positions[3 * i + 1] = y;
    positions[3 * i + 2] = hills(x / extent, y / extent) * extent * 0.25;
  }
  return { positions, indices: Uint32Array.from(delaunay.triangles) };
}
