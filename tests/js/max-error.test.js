// Builds to an error bound (option maxError): no level is above it, with stopFraction 0 the coarsest
// level reaches it with no more triangles than a cut of a full build at the same bound, in one
// thread and in workers, and the option is checked like the others.
import { init } from '../../wasm/node.js';
import { gridMesh, syntheticTerrain } from '../../lib/terrain.js';
import { verticalErrorStats } from '../../lib/mesh-error.js';
import { validateLevel } from './validator.js';

let lod, mesh, heights;
const N = 161;
beforeAll(async () => {
  lod = await init();
  heights = syntheticTerrain(N, 5, { maxHeight: 200 });
  mesh = gridMesh(N, heights);
});

test('every level is within maxError and the coarsest beats a cut of a full build', () => {
  const bound = 1.5;
  const full = lod.buildHierarchy(mesh.positions, mesh.indices, { keepBoundary: true });
  const capped = lod.buildHierarchy(mesh.positions, mesh.indices, {
    keepBoundary: true,
    maxError: bound,
    stopFraction: 0,
  });
  try {
    for (const e of capped.stats.maxError) expect(e).toBeLessThanOrEqual(bound);
    const last = capped.level(capped.levelCount - 1);
    expect(
      validateLevel({ positions: mesh.positions, stride: 3, indices: mesh.indices, keepBoundary: true }, last.indices),
    ).toBe('');
    // The reported error is the true one: measured here against every grid sample.
    const measured = verticalErrorStats({ width: N, height: N, heights }, mesh.positions, last.indices).max;
    expect(measured).toBeLessThanOrEqual(bound);
    expect(measured).toBeCloseTo(capped.stats.maxError[capped.levelCount - 1], 6);
    expect(last.triangleCount).toBeLessThan(full.extract({ maxError: bound }).triangleCount);
  } finally {
    full.delete();
    capped.delete();
  }
});

test('a build in workers keeps the bound too', async () => {
  const big = gridMesh(301, syntheticTerrain(301, 9, { maxHeight: 300 }));
  const h = await lod.buildHierarchyAsync(big.positions, big.indices, { workers: 2, maxError: 2, stopFraction: 0 });
  try {
    expect(h.stats.workers).toBeDefined();
    for (const e of h.stats.maxError) expect(e).toBeLessThanOrEqual(2);
  } finally {
    h.delete();
  }
});

test('maxError must be a positive number', () => {
  expect(() => lod.buildHierarchy(mesh.positions, mesh.indices, { maxError: 0 })).toThrow(RangeError);
  expect(() => lod.buildHierarchy(mesh.positions, mesh.indices, { maxError: 'big' })).toThrow(TypeError);
  expect(() => lod.buildHierarchy(mesh.positions, mesh.indices, { maxError: NaN })).toThrow(/maxError/);
});
