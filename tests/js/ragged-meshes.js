// Open meshes with ragged borders, as cutting a mesh along its triangles leaves them: a bumpy
// heightfield sheet cut by a circle into a disc and the sheet around it, each piece with copies of
// its own of the vertices it uses. Their borders step round the circle, turning by 90 and 135
// degrees at most vertices.
import { createRng } from '../../lib/random.js';

export function cutSheet(n, seed, roughness = 0.004) {
  const rng = createRng(seed);
  const height = (x, y) =>
    0.08 * Math.sin(7 * x) * Math.cos(5 * y) + 0.05 * Math.sin(13 * x + 3 * y) + roughness * (rng() - 0.5);
  const grid = [];
  for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) grid.push([i / n, j / n, height(i / n, j / n)]);
  const positions = [],
    indices = [],
    copies = new Map();
  const copyOf = (piece, v) => {
    const key = `${piece}:${v}`;
    if (!copies.has(key)) copies.set(key, positions.push(...grid[v]) / 3 - 1);
    return copies.get(key);
  };
  for (let j = 0; j < n; j++)
    for (let i = 0; i < n; i++) {
      const a = j * (n + 1) + i,
        b = a + 1,
        c = a + n + 1,
        d = c + 1;
      for (const t of [
        [a, b, d],
        [a, d, c],
      ]) {
        const cx = (grid[t[0]][0] + grid[t[1]][0] + grid[t[2]][0]) / 3 - 0.5,
          cy = (grid[t[0]][1] + grid[t[1]][1] + grid[t[2]][1]) / 3 - 0.5;
        const piece = cx * cx + cy * cy < 0.35 * 0.35 ? 1 : 0;
        indices.push(...t.map((v) => copyOf(piece, v)));
      }
    }
  return { positions: new Float32Array(positions), indices: new Uint32Array(indices) };
}
