// Cuts through the hierarchy on fuji: for error bounds and for views, every cut passes the
// independent validator, its measured error respects the bound, it is no finer than the coarsest
// whole level with that error nor than the smallest Martini mesh within the bound, and an updated
// cut equals the cut extracted from scratch for the same view.
import Martini from '@mapbox/martini';
import { init } from '../../wasm/node.js';
import { loadFujiGrid } from '../../lib/png-node.js';
import { gridMesh } from '../../lib/terrain.js';
import { verticalErrorStats, triangleVerticalErrors } from '../../lib/mesh-error.js';
import { validateLevel } from './validator.js';

let lod, fuji, grid, h, tile;
const PINS = [1234, 40000, 131584, 200000];
beforeAll(async () => {
  lod = await init();
  const g = loadFujiGrid();
  fuji = gridMesh(g.size, g.heights);
  grid = { width: g.size, height: g.size, heights: g.heights };
  h = lod.buildHierarchy(fuji.positions, fuji.indices, { pinned: PINS });
  tile = new Martini(grid.width).createTile(grid.heights);
});
afterAll(() => h.delete());

const input = () => ({ positions: fuji.positions, stride: 3, indices: fuji.indices, pinned: PINS });

// Martini's meshes by threshold, measured: the fewest triangles of one whose true error is within
// the bound (its own threshold understates: measured errors run 1.5 to 2 times it).
function martiniWithin(bound) {
  let best = Infinity;
  for (let e = bound / 4; e <= bound; e *= 1.15) {
    const mesh = tile.getMesh(e);
    const positions = new Float32Array((mesh.vertices.length / 2) * 3);
    for (let v = 0; v < mesh.vertices.length / 2; v++) {
      const x = mesh.vertices[2 * v],
        y = mesh.vertices[2 * v + 1];
      positions.set([x, y, grid.heights[y * grid.width + x]], 3 * v);
    }
    if (verticalErrorStats(grid, positions, mesh.triangles).max <= bound)
      best = Math.min(best, mesh.triangles.length / 3);
  }
  return best;
}

test.each([1, 2, 5, 10, 20, 50, 100, 200])(
  'maxError %d m: valid, within the bound, coarser than levels and Martini',
  (bound) => {
    const cut = h.extract({ maxError: bound });
    expect(validateLevel(input(), cut.indices)).toBe('');
    expect(cut.triangleCount).toBe(cut.indices.length / 3);
    expect(cut.vertexCount).toBe(new Set(cut.indices).size);
    const measured = verticalErrorStats(grid, fuji.positions, cut.indices);
    expect(measured.uncovered).toBe(0);
    expect(measured.max).toBeLessThanOrEqual(bound);
    expect(cut.maxError).toBeGreaterThanOrEqual(measured.max - 1e-3); // the cut's own error, measured
    expect(cut.maxError).toBeLessThanOrEqual(measured.max + 1e-3);
    const level = h.levelForError(bound);
    expect(cut.triangleCount).toBeLessThanOrEqual(h.level(level).triangleCount);
    const martini = martiniWithin(bound);
    console.log(
      `maxError ${bound}: ${cut.triangleCount} triangles; coarsest level within it ${h.level(level).triangleCount}; Martini ${martini} (${(cut.triangleCount / martini).toFixed(2)}x)`,
    );
    expect(cut.triangleCount).toBeLessThanOrEqual(martini);
  },
);

// Every triangle's error, seen from the eye at the distance of its box, within the pixel bound.
function expectWithinPixels(cut, view) {
  const errors = triangleVerticalErrors(grid, fuji.positions, cut.indices);
  const pixelsPerUnit = view.viewportHeight / (2 * Math.tan(view.fovY / 2));
  const p = fuji.positions;
  for (let t = 0; t < errors.length; t++) {
    let squared = 0;
    for (let i = 0; i < 3; i++) {
      const values = [0, 1, 2].map((k) => p[3 * cut.indices[3 * t + k] + i]);
      const gap = Math.max(0, Math.min(...values) - view.eye[i], view.eye[i] - Math.max(...values));
      squared += gap * gap;
    }
    if (errors[t] * pixelsPerUnit > view.pixelError * Math.sqrt(squared) * (1 + 1e-6) + 1e-9)
      throw new Error(`triangle ${t}: ${errors[t]} m at ${Math.sqrt(squared)} is more than ${view.pixelError} px`);
  }
}

// The cut's triangles as sorted numbers (each rotated to start at its smallest corner).
const triangleKeys = (indices) => {
  const keys = new BigUint64Array(indices.length / 3);
  for (let t = 0; t < indices.length; t += 3) {
    const c = [indices[t], indices[t + 1], indices[t + 2]];
    const k = c.indexOf(Math.min(...c));
    keys[t / 3] = (BigInt(c[k]) << 42n) | (BigInt(c[(k + 1) % 3]) << 21n) | BigInt(c[(k + 2) % 3]);
  }
  return Array.from(keys.sort(), String).join(' ');
};

test('views: valid cuts, every triangle within the pixel bound, denser near the eye', () => {
  for (const [i, eye] of [
    [0, [100, 100, 2500]],
    [1, [256, 256, 4000]],
    [2, [-200, 600, 1500]],
    [3, [400, 50, 3000]],
  ].entries()) {
    const view = { eye: eye[1], fovY: 0.8, viewportHeight: 900, pixelError: [0.5, 1, 2, 4][i] };
    const cut = h.extract(view);
    expect(validateLevel(input(), cut.indices)).toBe('');
    expectWithinPixels(cut, view);
    expect(cut.triangleCount).toBeLessThan(fuji.indices.length / 3);
  }
});

test('an incremental cut along a camera path equals the cut from scratch at every step', () => {
  const view = { fovY: 0.9, viewportHeight: 800, pixelError: 1 };
  const cut = h.cut(view);
  try {
    let total = 0;
    for (let step = 0; step < 30; step++) {
      const a = 0.05 * step,
        r = 400 - 8 * step;
      const eye = [256 + r * Math.cos(a), 256 + r * Math.sin(a), 1500 + 40 * step];
      const updated = cut.update({ eye });
      total += updated.changed;
      const scratch = h.extract({ eye, ...view });
      expect(updated.triangleCount).toBe(scratch.triangleCount);
      expect(triangleKeys(updated.indices)).toEqual(triangleKeys(scratch.indices));
      expect(updated.maxError).toBe(scratch.maxError);
      if (step % 10 === 0) expect(validateLevel(input(), updated.indices)).toBe('');
    }
    expect(total).toBeGreaterThan(0);
    // The same view again changes nothing; an error bound works on the same cut.
    const eye = [256 + 168 * Math.cos(1.45), 256 + 168 * Math.sin(1.45), 2660];
    expect(cut.update({ eye }).changed).toBe(0);
    const byError = cut.update({ maxError: 10 });
    expect(triangleKeys(byError.indices)).toEqual(triangleKeys(h.extract({ maxError: 10 }).indices));
  } finally {
    cut.delete();
  }
});

test('bad cut options and hierarchies without errors are refused with the reason', () => {
  expect(() => h.extract()).toThrow(/extract: options must be an object/);
  expect(() => h.extract({})).toThrow(/give either \{ maxError \}/);
  expect(() => h.extract({ maxError: -1 })).toThrow(/'maxError' must be at least 0/);
  expect(() => h.extract({ maxError: 'a' })).toThrow(/'maxError' must be a number/);
  expect(() => h.extract({ maxError: 1, eye: [0, 0, 0] })).toThrow(/unknown option 'eye'/);
  expect(() => h.extract({ eye: [0, 0], fovY: 1, viewportHeight: 10, pixelError: 1 })).toThrow(/three finite numbers/);
  expect(() => h.extract({ eye: [0, 0, 0], fovY: 4, viewportHeight: 10, pixelError: 1 })).toThrow(
    /'fovY' must be positive and below/,
  );
  expect(() => h.cut({ pixelError: 0, fovY: 1, viewportHeight: 0 })).toThrow(/'viewportHeight' must be positive/);
  expect(() => h.cut({ colour: 1 })).toThrow(/unknown option 'colour'/);
  const byIndex = lod.buildHierarchy(fuji.positions, fuji.indices, { priority: 'index', maxLevels: 3 });
  expect(() => byIndex.extract({ maxError: 1 })).toThrow(/extract: needs a hierarchy built with priority 'error'/);
  expect(() => byIndex.cut()).toThrow(/cut: needs a hierarchy built with priority 'error'/);
  byIndex.delete();
});

test('a cut is unusable once its hierarchy is deleted, and disposable', () => {
  const small = gridMesh(65, grid.heights.subarray(0, 65 * 65));
  const hh = lod.buildHierarchy(small.positions, small.indices);
  const cut = hh.cut();
  expect(cut.update({ eye: [30, 30, 100] }).triangleCount).toBeGreaterThan(0);
  hh.delete();
  expect(() => cut.update({ eye: [30, 30, 100] })).toThrow(/Cut: used after delete/);
  const hh2 = lod.buildHierarchy(small.positions, small.indices);
  const cut2 = hh2.cut();
  cut2[Symbol.dispose]();
  expect(() => cut2.update({ eye: [1, 1, 1] })).toThrow(/used after delete/);
  hh2.delete();
});
