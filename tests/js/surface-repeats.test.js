// Triangles repeated on the same three corners (a scan's flipped duplicates, an export that wrote a
// face twice): each is kept once in the levels after level 0, so its corners move as a clean mesh's
// would -- while a sheet modelled double-sided, whose two windings agree equally with their
// neighbours, keeps both sides.
import { readFileSync } from 'node:fs';
import { init } from '../../wasm/node.js';
import { parseObj } from '../../lib/obj.js';
import { createRng } from '../../lib/random.js';
import { summarizeSurface, checkSurfaceLevel } from './surface-validator.js';

let lod, bunny;
beforeAll(async () => {
  lod = await init();
  bunny = parseObj(readFileSync(new URL('../../fixtures/stanford-bunny.obj', import.meta.url), 'utf8'));
});

// The mesh with `share` of its triangles repeated: `reversed` ones with the opposite winding, the
// others as they are; appended after the input's own triangles, or each right after its original.
function withRepeats(mesh, share, seed, { reversed = true, interleaved = false } = {}) {
  const rng = createRng(seed);
  const indices = [],
    repeats = [];
  let count = 0;
  for (let t = 0; t < mesh.indices.length; t += 3) {
    const [a, b, c] = mesh.indices.subarray(t, t + 3);
    indices.push(a, b, c);
    if (rng() >= share) continue;
    const copy = reversed ? [a, c, b] : [a, b, c];
    (interleaved ? indices : repeats).push(...copy);
    count++;
  }
  return { positions: mesh.positions, indices: new Uint32Array([...indices, ...repeats]), count };
}

function checkLevels(mesh, h) {
  const input = summarizeSurface(mesh.positions, mesh.indices);
  for (let i = 1; i < h.levelCount; i++) {
    const error = checkSurfaceLevel(mesh.positions, input, h.level(i).indices);
    if (error) throw new Error(`level ${i}: ${error}`);
  }
}

test('3% of the bunny repeated with the opposite winding: levels after 0 are the clean build', () => {
  const messy = withRepeats(bunny, 0.03, 7);
  const clean = lod.buildHierarchy(bunny.positions, bunny.indices, { mode: 'surface' });
  const h = lod.buildHierarchy(messy.positions, messy.indices, { mode: 'surface' });
  try {
    expect(messy.count).toBeGreaterThan(1000);
    expect(h.stats.repairs.repeatedTriangles).toBe(messy.count);
    expect(h.stats.repairs.cutEdges).toBe(clean.stats.repairs.cutEdges);
    expect(h.level(0).triangleCount).toBe(messy.indices.length / 3);
    // Locked at every repeat's corners, the old build ended above a quarter of the triangles.
    expect(h.levelCount).toBe(clean.levelCount);
    for (let i = 1; i < h.levelCount; i++) expect(h.level(i).indices).toEqual(clean.level(i).indices);
    expect(h.stats.maxError).toEqual(clean.stats.maxError);
    checkLevels(messy, h);
  } finally {
    h.delete();
    clean.delete();
  }
});

test.each([
  ['with the opposite winding, each after its original', { interleaved: true }],
  ['with the same winding', { reversed: false }],
])('repeats %s: every level valid against the input, the build as coarse as the clean one', (name, how) => {
  const messy = withRepeats(bunny, 0.05, 11, how);
  const h = lod.buildHierarchy(messy.positions, messy.indices, { mode: 'surface' });
  try {
    expect(h.stats.repairs.repeatedTriangles).toBe(messy.count);
    checkLevels(messy, h);
    expect(h.level(h.levelCount - 1).triangleCount).toBeLessThan(0.02 * (bunny.indices.length / 3));
  } finally {
    h.delete();
  }
});

test('a sheet modelled double-sided keeps both sides at every level', () => {
  // A bent 12 x 12 grid, and every triangle again the other way round: the two windings agree
  // equally with their neighbours, so neither is dropped (and every edge is cut: nothing moves).
  const size = 12,
    positions = [],
    indices = [];
  for (let j = 0; j < size; j++)
    for (let i = 0; i < size; i++) positions.push(i, j, 0.05 * (i - 6) ** 2 + 0.01 * Math.sin(j));
  for (let j = 0; j + 1 < size; j++)
    for (let i = 0; i + 1 < size; i++) {
      const v = j * size + i;
      indices.push(v, v + 1, v + size + 1, v, v + size + 1, v + size);
    }
  const front = indices.length;
  for (let t = 0; t < front; t += 3) indices.push(indices[t], indices[t + 2], indices[t + 1]);
  // Beside it, a single-sided copy of the grid that does coarsen, so that there are levels.
  const offset = positions.length / 3;
  for (let v = 0; v < offset; v++) positions.push(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2] + 5);
  for (let t = 0; t < front; t++) indices.push(indices[t] + offset);
  const mesh = { positions: new Float32Array(positions), indices: new Uint32Array(indices) };
  const h = lod.buildHierarchy(mesh.positions, mesh.indices, { mode: 'surface' });
  try {
    expect(h.stats.repairs.repeatedTriangles).toBe(0);
    expect(h.levelCount).toBeGreaterThan(2);
    expect(h.level(h.levelCount - 1).triangleCount).toBeLessThan((2 * front) / 3 + 0.5 * (front / 3));
    checkLevels(mesh, h);
    for (let i = 0; i < h.levelCount; i++) {
      const level = h.level(i).indices;
      const wound = new Set();
      for (let t = 0; t < level.length; t += 3) wound.add(`${level[t]},${level[t + 1]},${level[t + 2]}`);
      let sheetTriangles = 0;
      for (let t = 0; t < level.length; t += 3) {
        const [a, b, c] = level.subarray(t, t + 3);
        if (a >= offset) continue;
        sheetTriangles++;
        expect(wound.has(`${a},${c},${b}`) || wound.has(`${c},${b},${a}`) || wound.has(`${b},${a},${c}`)).toBe(true);
      }
      expect(sheetTriangles).toBe((2 * front) / 3);
    }
  } finally {
    h.delete();
  }
});
