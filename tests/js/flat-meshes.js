// Flat-faced, low-poly meshes for the tests, as CAD exports make them: a cylinder whose caps are
// fans round a centre (one vertex of high degree per cap) and a box whose faces are grids of
// jittered points (irregular degrees), both turned off the axes and rounded to float32, so that
// their faces are flat only up to float noise (turned() does that to any points).
import { createRng } from '../../lib/random.js';

export function turned(points) {
  const [a, b, c] = [0.3, 0.7, 1.1];
  const out = new Float32Array(points.length * 3);
  points.forEach(([x, y, z], i) => {
    [x, y] = [x * Math.cos(a) - y * Math.sin(a), x * Math.sin(a) + y * Math.cos(a)];
    [y, z] = [y * Math.cos(b) - z * Math.sin(b), y * Math.sin(b) + z * Math.cos(b)];
    [x, z] = [x * Math.cos(c) - z * Math.sin(c), x * Math.sin(c) + z * Math.cos(c)];
    out.set([x + 3.3, y - 1.7, z + 0.4], 3 * i);
  });
  return out;
}

/** A closed cylinder of `segments` sides and `rings` rows of quads; its fewest flat triangles: 4 segments - 4. */
export function fanCappedCylinder(segments, rings) {
  const points = [],
    indices = [];
  for (let k = 0; k <= rings; k++)
    for (let i = 0; i < segments; i++) {
      const angle = (2 * Math.PI * i) / segments;
      points.push([Math.cos(angle), Math.sin(angle), (2 * k) / rings]);
    }
  const id = (k, i) => k * segments + (i % segments);
  for (let k = 0; k < rings; k++)
    for (let i = 0; i < segments; i++)
      indices.push(id(k, i), id(k, i + 1), id(k + 1, i + 1), id(k, i), id(k + 1, i + 1), id(k + 1, i));
  const bottom = points.push([0, 0, 0]) - 1,
    top = points.push([0, 0, 2]) - 1;
  for (let i = 0; i < segments; i++) indices.push(bottom, id(0, i + 1), id(0, i), top, id(rings, i), id(rings, i + 1));
  return { positions: turned(points), indices: new Uint32Array(indices) };
}

/** A closed unit box, each face an n x n grid with its inner points jittered; its fewest: 12 triangles. */
export function jitteredBox(n, seed) {
  const random = createRng(seed);
  const points = [],
    indices = [],
    ids = new Map();
  const vertex = (p) => {
    const key = p.map((x) => x.toFixed(9)).join();
    if (!ids.has(key)) ids.set(key, points.push(p) - 1);
    return ids.get(key);
  };
  // Each face: an origin and two edge directions whose cross product points outward.
  const faces = [
    [
      [0, 0, 0],
      [0, 1, 0],
      [1, 0, 0],
    ],
    [
      [0, 0, 1],
      [1, 0, 0],
      [0, 1, 0],
    ],
    [
      [0, 0, 0],
      [1, 0, 0],
      [0, 0, 1],
    ],
    [
      [0, 1, 0],
      [0, 0, 1],
      [1, 0, 0],
    ],
    [
      [0, 0, 0],
      [0, 0, 1],
      [0, 1, 0],
    ],
    [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ],
  ];
  for (const [o, u, w] of faces) {
    const grid = [];
    for (let i = 0; i <= n; i++) {
      grid.push([]);
      for (let j = 0; j <= n; j++) {
        let [a, b] = [i / n, j / n];
        if (i > 0 && i < n && j > 0 && j < n)
          ((a += (random() - 0.5) * (0.6 / n)), (b += (random() - 0.5) * (0.6 / n)));
        grid[i].push(vertex([0, 1, 2].map((d) => o[d] + a * u[d] + b * w[d])));
      }
    }
    for (let i = 0; i < n; i++)
      for (let j = 0; j < n; j++) {
        const [p, q, r, s] = [grid[i][j], grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]];
        if ((i + j) % 2) indices.push(p, q, r, p, r, s);
        else indices.push(p, q, s, q, r, s);
      }
  }
  return { positions: turned(points), indices: new Uint32Array(indices) };
}
