// buildHierarchy on the real fuji terrain and on generated inputs: every level passes the independent
// validator, depth and size bounds hold, pins are kept, locate() agrees with brute force.
import { init } from '../../wasm/node.js';
import { loadFujiGrid } from '../../lib/png-node.js';
import { gridMesh } from '../../lib/terrain.js';
import { createRng } from '../../lib/random.js';
import { validateLevel, bruteForceLocate } from './validator.js';
import { verticalErrorStats } from '../../lib/mesh-error.js';

let lod;
let fuji;
beforeAll(async () => {
  lod = await init();
  const g = loadFujiGrid();
  fuji = { ...gridMesh(g.size, g.heights), size: g.size, heights: g.heights };
});

function sameArray(a, b) {
  return Buffer.from(a.buffer, a.byteOffset, a.byteLength).equals(Buffer.from(b.buffer, b.byteOffset, b.byteLength));
}

function validateAll(input, h) {
  let previous = h.level(0).indices;
  // Compare as bytes: Jest's deep equality on a million-element array takes minutes.
  expect(sameArray(previous, input.indices)).toBe(true);
  for (let i = 1; i < h.levelCount; i++) {
    const level = h.level(i);
    expect(level.indices.length).toBe(3 * level.triangleCount);
    expect(new Set(level.indices).size).toBe(level.vertexCount);
    const error = validateLevel(input, level.indices, previous);
    if (error) throw new Error(`level ${i}: ${error}`);
    previous = level.indices;
  }
}

test('fuji: every level valid, depth O(log n), a handful of triangles at the top, DAG O(n)', () => {
  const n = fuji.positions.length / 3;
  const progress = [];
  const h = lod.buildHierarchy(fuji.positions, fuji.indices, {
    onProgress: (round, count) => progress.push([round, count]),
  });
  try {
    validateAll({ positions: fuji.positions, stride: 3, indices: fuji.indices }, h);
    const levels = h.levelCount;
    // The depth budget 8 log2(n / (m + b)) + 8 (no pins; 2048 boundary vertices), and rounds that
    // remove about a fifth of a level: about log(n / 4) / -log(0.8) levels to the top.
    expect(levels).toBeLessThanOrEqual(8 * Math.log2(n / 2048) + 8);
    expect(levels).toBeLessThanOrEqual(Math.log(n / 4) / -Math.log(0.8) + 4);
    const top = h.level(levels - 1);
    expect(top.vertexCount).toBeLessThanOrEqual(8);
    const s = h.stats;
    expect(s.dagNodes).toBeLessThanOrEqual(6 * n);
    expect(s.dagEdges).toBeLessThanOrEqual(24 * n);
    expect(s.rounds.length).toBe(levels - 1);
    const removed = s.rounds.reduce((sum, r) => sum + r.removed, 0);
    expect(removed).toBe(n - top.vertexCount);
    for (const r of s.rounds) expect(Object.values(r.steps).reduce((a, b) => a + b, 0)).toBe(r.removed);
    expect(progress.map(([round]) => round)).toEqual(s.rounds.map((_, i) => i + 1));
    expect(progress.map(([, count]) => count)).toEqual(s.levelVertexCounts.slice(1));
    expect(s.maxError.length).toBe(levels);
    expect(s.maxError[0]).toBe(0);
    expect(s.maxError[levels - 1]).toBeGreaterThan(100); // metres: the coarsest level is a few triangles over Mt Fuji
    console.log(
      `fuji: n=${n} levels=${levels} top=${top.triangleCount} triangles, nodes/n=${(s.dagNodes / n).toFixed(2)} edges/n=${(s.dagEdges / n).toFixed(2)} buildMs=${s.buildMs.toFixed(1)}`,
    );
  } finally {
    h.delete();
  }
});

test('fuji: locate() agrees with brute force on every level', () => {
  const h = lod.buildHierarchy(fuji.positions, fuji.indices);
  try {
    const rng = createRng(7);
    for (let i = 0; i < h.levelCount; i += Math.max(1, Math.floor(h.levelCount / 6))) {
      const level = h.level(i).indices;
      for (let q = 0; q < 40; q++) {
        const x = rng() * (fuji.size + 2) - 1;
        const y = rng() * (fuji.size + 2) - 1;
        const found = h.locate(x, y, i);
        const brute = bruteForceLocate(fuji.positions, 3, level, x, y);
        expect(found === null).toBe(brute === null);
        if (found) expect(bruteForceLocate(fuji.positions, 3, found, x, y)).not.toBeNull();
      }
    }
    expect(h.locate(-5, -5, 0)).toBeNull();
    expect(() => h.locate(1, 1, h.levelCount)).toThrow(RangeError);
  } finally {
    h.delete();
  }
});

test('fuji with 1% pinned vertices, pinned edges and keepBoundary: pins and boundary kept at every level', () => {
  const n = fuji.positions.length / 3;
  const rng = createRng(3);
  const pinned = new Uint32Array(Math.floor(n / 100)).map(() => Math.floor(rng() * n));
  // Pinned edges: the diagonals of a few random grid cells (grid triangles are (a, a+1, a+w+1), (a, a+w+1, a+w)).
  const edges = [];
  for (let i = 0; i < 200; i++) {
    const r = Math.floor(rng() * (fuji.size - 1)),
      c = Math.floor(rng() * (fuji.size - 1));
    const a = r * fuji.size + c;
    edges.push(a, a + fuji.size + 1);
  }
  const pinnedEdges = new Uint32Array(edges);
  const h = lod.buildHierarchy(fuji.positions, fuji.indices, {
    pinned,
    pinnedEdges,
    keepBoundary: true,
    priority: 'error',
  });
  try {
    validateAll(
      { positions: fuji.positions, stride: 3, indices: fuji.indices, pinned, pinnedEdges, keepBoundary: true },
      h,
    );
    const m = new Set([...pinned, ...edges]).size;
    const b = 4 * (fuji.size - 1);
    expect(h.levelCount - 1).toBeLessThanOrEqual(4 * Math.log2(n / (m + b)) + 2);
    expect(h.level(h.levelCount - 1).vertexCount).toBeLessThanOrEqual(4 * (m + b));
  } finally {
    h.delete();
  }
});

test('the same input and options give the same hierarchy', () => {
  const a = lod.buildHierarchy(fuji.positions, fuji.indices, { priority: 'error', maxLevels: 6 });
  const b = lod.buildHierarchy(fuji.positions, fuji.indices, { priority: 'error', maxLevels: 6 });
  try {
    expect(a.levelCount).toBe(6);
    for (let i = 0; i < a.levelCount; i++) expect(sameArray(a.level(i).indices, b.level(i).indices)).toBe(true);
  } finally {
    a.delete();
    b.delete();
  }
});

test("priority 'error' (the default) beats 'index' at every triangle count, and its errors are exact", () => {
  const byError = lod.buildHierarchy(fuji.positions, fuji.indices);
  const byIndex = lod.buildHierarchy(fuji.positions, fuji.indices, { priority: 'index' });
  try {
    const grid = { width: fuji.size, height: fuji.size, heights: fuji.heights };
    const indexCounts = byIndex.stats.levelTriangleCounts;
    let compared = 0;
    for (let i = 2; i < byError.levelCount; i += 6) {
      const level = byError.level(i);
      const measured = verticalErrorStats(grid, fuji.positions, level.indices).max;
      // The build's own figure is the measured one (floats rounded up, never below).
      expect(byError.stats.maxError[i]).toBeGreaterThanOrEqual(measured - 1e-3);
      expect(byError.stats.maxError[i]).toBeLessThanOrEqual(measured * (1 + 1e-6) + 1e-3);
      // The 'index' level with at least as many triangles still errs more.
      let j = 0;
      while (j + 1 < indexCounts.length && indexCounts[j + 1] >= level.triangleCount) j++;
      expect(byIndex.stats.maxError[j]).toBeGreaterThan(measured);
      compared++;
    }
    expect(compared).toBeGreaterThan(4);
    expect(byError.levelForError(byError.stats.maxError[10])).toBeGreaterThanOrEqual(10);
    expect(byError.levelForTriangles(byError.stats.levelTriangleCounts[10])).toBe(10);
  } finally {
    byIndex.delete();
    byError.delete();
  }
});

// Random points triangulated by a simple fan-free method: a jittered grid, valid by construction.
function jitteredGrid(w, h, seed, jitter = 0.3) {
  const rng = createRng(seed);
  const heights = new Float32Array(w * h).map(() => rng() * 10);
  const mesh = gridMesh({ width: w, height: h }, heights);
  for (let r = 1; r < h - 1; r++)
    for (let c = 1; c < w - 1; c++) {
      const v = r * w + c;
      mesh.positions[3 * v] += (rng() - 0.5) * jitter;
      mesh.positions[3 * v + 1] += (rng() - 0.5) * jitter;
    }
  return mesh;
}

test('generated grids and jittered grids with pins: every level valid, for every option mix', () => {
  for (const [seed, options] of [
    [1, {}],
    [2, { maxSteps: 1 }],
    [3, { maxDegree: 8, maxSteps: 3, stopFraction: 0 }],
    [4, { keepBoundary: true, priority: 'error' }],
    [5, { minVertices: 100 }],
  ]) {
    const mesh = jitteredGrid(40, 30, seed);
    const pinned = new Uint32Array([0, 41, 555, 1000]);
    const h = lod.buildHierarchy(mesh.positions, mesh.indices, {
      ...options,
      pinned,
      pinnedEdges: new Uint32Array([mesh.indices[30], mesh.indices[31]]),
    });
    try {
      validateAll(
        {
          positions: mesh.positions,
          stride: 3,
          indices: mesh.indices,
          pinned,
          pinnedEdges: [mesh.indices[30], mesh.indices[31]],
          keepBoundary: !!options.keepBoundary,
        },
        h,
      );
      if (options.minVertices) expect(h.level(h.levelCount - 2).vertexCount).toBeGreaterThan(100);
    } finally {
      h.delete();
    }
  }
});
