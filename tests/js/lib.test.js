// Tests of the shared pure-JS helpers in lib/ (terrain grids, PNG fixture loading, mesh error).

import { decodeTerrainRGB, gridMesh, padTileToGrid, syntheticTerrain } from '../../lib/terrain.js';
import { loadFujiGrid, loadPNG } from '../../lib/png-node.js';
import { maxVerticalError, verticalErrorStats } from '../../lib/mesh-error.js';
import { createRng } from '../../lib/random.js';

function signedArea2(positions, a, b, c) {
  const ax = positions[a * 3],
    ay = positions[a * 3 + 1];
  return (positions[b * 3] - ax) * (positions[c * 3 + 1] - ay) - (positions[b * 3 + 1] - ay) * (positions[c * 3] - ax);
}

describe('gridMesh', () => {
  test.each([
    [2, 2],
    [5, 3],
    [4, 7],
  ])('%ix%i grid: 2(w-1)(h-1) triangles, all CCW, positions on the grid', (width, height) => {
    const heights = Float32Array.from({ length: width * height }, (_, i) => i * 0.5);
    const { positions, indices } = gridMesh({ width, height }, heights, { cellSize: 2, heightScale: 3 });
    expect(indices.length / 3).toBe(2 * (width - 1) * (height - 1));
    expect(positions.length).toBe(width * height * 3);
    for (let t = 0; t < indices.length; t += 3) {
      // each cell triangle has area 1/2 cell: doubled signed area = cellSize^2 = 4
      expect(signedArea2(positions, indices[t], indices[t + 1], indices[t + 2])).toBeCloseTo(4, 6);
    }
    const v = (height - 1) * width + 1; // row h-1, column 1
    expect([positions[v * 3], positions[v * 3 + 1], positions[v * 3 + 2]]).toEqual([2, (height - 1) * 2, v * 0.5 * 3]);
  });

  test('every interior edge is shared by exactly two triangles, the grid covers its rectangle', () => {
    const { indices } = gridMesh(6, null);
    const uses = new Map();
    for (let t = 0; t < indices.length; t += 3) {
      for (let e = 0; e < 3; e++) {
        const a = indices[t + e],
          b = indices[t + ((e + 1) % 3)];
        const key = Math.min(a, b) * 1000 + Math.max(a, b);
        uses.set(key, (uses.get(key) ?? 0) + 1);
      }
    }
    const boundary = [...uses.values()].filter((n) => n === 1).length;
    expect(Math.max(...uses.values())).toBe(2);
    expect(boundary).toBe(4 * 5); // perimeter of a 6x6 vertex grid has 20 edges
  });

  test('rejects a heights array of the wrong length', () => {
    expect(() => gridMesh(4, new Float32Array(15))).toThrow(/16 heights/);
  });
});

describe('terrain-RGB', () => {
  test('decodes known pixels', () => {
    const rgba = new Uint8Array([
      0,
      0,
      0,
      255, // -10000 m
      1,
      134,
      160,
      255, // (65536 + 34304 + 160) * 0.1 - 10000 = 0 m
      1,
      226,
      16,
      255, // (65536 + 57856 + 16) * 0.1 - 10000 = 2340.8 m
      255,
      255,
      255,
      0, // alpha ignored: 16777215 * 0.1 - 10000
    ]);
    const h = decodeTerrainRGB(rgba, 2, 2);
    expect(h[0]).toBe(-10000);
    expect(h[1]).toBeCloseTo(0, 3);
    expect(h[2]).toBeCloseTo(2340.8, 2);
    expect(h[3]).toBeCloseTo(1667721.5, 0);
  });

  test('padTileToGrid repeats the last column and row like Martini', () => {
    const tile = Float32Array.from([1, 2, 3, 4]); // 2x2: rows [1 2] [3 4]
    expect(Array.from(padTileToGrid(tile, 2))).toEqual([1, 2, 2, 3, 4, 4, 3, 4, 4]);
  });

  test('the Fuji fixture is a 513x513 grid with Mt Fuji in it', () => {
    const { size, heights } = loadFujiGrid();
    expect(size).toBe(513);
    expect(heights.length).toBe(513 * 513);
    let lo = Infinity,
      hi = -Infinity;
    for (const h of heights) {
      lo = Math.min(lo, h);
      hi = Math.max(hi, h);
    }
    expect(hi).toBeGreaterThan(3600); // summit 3776 m; the tile's resolution smooths it a little
    expect(hi).toBeLessThan(3800);
    expect(lo).toBeGreaterThan(-100);
    expect(lo).toBeLessThan(2000);
    // padding: the last column equals its neighbour
    expect(heights[100 * 513 + 512]).toBe(heights[100 * 513 + 511]);
  });

  test('loadPNG returns RGBA bytes', () => {
    const { width, height, data } = loadPNG(new URL('../../fixtures/fuji.png', import.meta.url).pathname);
    expect([width, height, data.length]).toEqual([512, 512, 512 * 512 * 4]);
    expect(data).toBeInstanceOf(Uint8Array);
  });
});

describe('syntheticTerrain', () => {
  test('is deterministic for a seed and differs across seeds', () => {
    const a = syntheticTerrain(65, 42);
    const b = syntheticTerrain(65, 42);
    const c = syntheticTerrain(65, 43);
    expect(a).toEqual(b);
    let differing = 0;
    for (let i = 0; i < a.length; i++) if (a[i] !== c[i]) differing++;
    expect(differing).toBeGreaterThan(a.length * 0.9);
  });

  test('spans 0..maxHeight and is not flat or pure noise', () => {
    const size = 129;
    const h = syntheticTerrain(size, 5, { maxHeight: 2000 });
    let lo = Infinity,
      hi = -Infinity,
      step = 0;
    for (const v of h) {
      lo = Math.min(lo, v);
      hi = Math.max(hi, v);
    }
    for (let i = 0; i + 1 < h.length; i++) if ((i + 1) % size) step += Math.abs(h[i + 1] - h[i]);
    step /= size * (size - 1);
    expect(lo).toBe(0);
    expect(hi).toBeCloseTo(2000, 1);
    // neighbouring cells differ, but by far less than the relief: slopes, not white noise
    expect(step).toBeGreaterThan(1);
    expect(step).toBeLessThan(100);
  });

  test('pins exact values so a change in the generator is noticed', () => {
    const h = syntheticTerrain(17, 1);
    // Recorded from this implementation; integer-only hashing keeps them machine independent.
    expect(Array.from(h.subarray(140, 143)).map((v) => Math.round(v * 1000))).toEqual(PINNED_FIRST_VALUES);
  });
});

describe('maxVerticalError', () => {
  const width = 9,
    height = 7,
    cellSize = 3;
  const rng = createRng(9);
  const heights = Float32Array.from({ length: width * height }, () => rng() * 100);
  const grid = { width, height, heights, cellSize };
  const full = gridMesh({ width, height }, heights, { cellSize });

  test('is 0 for the full grid', () => {
    expect(maxVerticalError(grid, full.positions, full.indices)).toBe(0);
  });

  // A coarse mesh of the same domain: the four corners and the centre vertex, in the full vertex buffer.
  const corner = [0, width - 1, (height - 1) * width, height * width - 1];
  const centre = 3 * width + 4;
  const coarse = Uint32Array.from([
    corner[0],
    corner[1],
    centre,
    corner[1],
    corner[3],
    centre,
    corner[3],
    corner[2],
    centre,
    corner[2],
    corner[0],
    centre,
  ]);

  // Brute force: for each grid point try every triangle, barycentric with a tolerance.
  function bruteForce(indices) {
    let worst = 0;
    const P = full.positions;
    for (let row = 0; row < height; row++) {
      for (let col = 0; col < width; col++) {
        const x = col * cellSize,
          y = row * cellSize;
        for (let t = 0; t < indices.length; t += 3) {
          const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]];
          const area = signedArea2(P, a, b, c);
          const wa = ((P[b * 3] - x) * (P[c * 3 + 1] - y) - (P[b * 3 + 1] - y) * (P[c * 3] - x)) / area;
          const wb = ((P[c * 3] - x) * (P[a * 3 + 1] - y) - (P[c * 3 + 1] - y) * (P[a * 3] - x)) / area;
          const wc = 1 - wa - wb;
          if (Math.min(wa, wb, wc) < -1e-9) continue;
          const z = wa * P[a * 3 + 2] + wb * P[b * 3 + 2] + wc * P[c * 3 + 2];
          worst = Math.max(worst, Math.abs(heights[row * width + col] - z));
        }
      }
    }
    return worst;
  }

  test('is positive for a coarse mesh and matches brute force', () => {
    const e = maxVerticalError(grid, full.positions, coarse);
    expect(e).toBeGreaterThan(1);
    expect(e).toBeCloseTo(bruteForce(coarse), 4);
  });

  test('does not depend on vertex ids or triangle orientation', () => {
    // Same coarse mesh with its own compact, clockwise vertex buffer.
    const ids = [...corner, centre];
    const positions = new Float32Array(ids.flatMap((v) => [...full.positions.subarray(v * 3, v * 3 + 3)]));
    const local = Uint32Array.from([0, 4, 1, 1, 4, 3, 3, 4, 2, 2, 4, 0]); // reversed orientation
    expect(maxVerticalError(grid, positions, local)).toBeCloseTo(bruteForce(coarse), 4);
  });

  test('reports uncovered grid points as Infinity, with a count in the stats', () => {
    const half = coarse.subarray(0, 6); // two of the four triangles
    expect(maxVerticalError(grid, full.positions, half)).toBe(Infinity);
    const stats = verticalErrorStats(grid, full.positions, half);
    expect(stats.uncovered).toBeGreaterThan(0);
    expect(stats.uncovered).toBeLessThan(width * height);
  });
});

// Heights (mm) at row 8, columns 4..6 of syntheticTerrain(17, 1), recorded from this implementation.
const PINNED_FIRST_VALUES = [321910, 981823, 2028652];
