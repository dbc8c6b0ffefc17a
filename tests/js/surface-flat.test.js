// Flat-faced meshes in surface mode: contractions that move nothing (a flat star, a straight
// border) are free, taken also above the degree limit and past the early stop, so flat faces reach
// their fewest triangles while the error stays at float noise; no level adds a defect.
import { init } from '../../wasm/node.js';
import { fanCappedCylinder, jitteredBox } from './flat-meshes.js';
import { summarizeSurface, checkSurfaceLevel } from './surface-validator.js';

// Well above float32 rounding of these unit-sized meshes (about 1e-6 at their coordinates), far
// below any real simplification of them.
const NOISE = 1e-5;

let lod;
beforeAll(async () => {
  lod = await init();
});

function build(mesh) {
  const h = lod.buildHierarchy(mesh.positions, mesh.indices, { mode: 'surface' });
  const input = summarizeSurface(mesh.positions, mesh.indices);
  for (let i = 1; i < h.levelCount; i++) {
    const error = checkSurfaceLevel(mesh.positions, input, h.level(i).indices, {});
    if (error) throw new Error(`level ${i}: ${error}`);
  }
  return h;
}

// The fewest triangles of a level whose error bound is still float noise.
function fewestAtNoise(h) {
  const { maxError, levelTriangleCounts } = h.stats;
  return Math.min(...levelTriangleCounts.filter((_, i) => maxError[i] <= NOISE));
}

test('a box of jittered grid faces, turned off the axes, gets down to its 12 triangles at noise', () => {
  const h = build(jitteredBox(12, 7));
  expect(fewestAtNoise(h)).toBe(12);
  h.delete();
});

test('coarse jittered boxes (4 to 8 points a side) take their last free contractions before a dear one', () => {
  // Their last free contractions are few and next to each other. A round forced to its fewest took
  // a dear one beside them: of these 25 boxes, 6 reached 12 triangles at noise and the worst 24
  // (then 6% of the diagonal at 16); free ones first, 17 reach 12 and the worst 18.
  const fewest = [];
  for (let n = 4; n <= 8; n++)
    for (let seed = 1; seed <= 5; seed++) {
      const h = build(jitteredBox(n, seed));
      fewest.push(fewestAtNoise(h));
      h.delete();
    }
  expect(fewest.filter((count) => count === 12).length).toBeGreaterThanOrEqual(15);
  expect(Math.max(...fewest)).toBeLessThanOrEqual(18);
});

test("a cylinder's fan caps lose their centres (degree 48) at noise", () => {
  // 48 sides: 96 side triangles and 46 per cap once a cap's centre is gone (48 while it stays).
  const h = build(fanCappedCylinder(48, 12));
  expect(fewestAtNoise(h)).toBeLessThanOrEqual(96 + 46 + 48);
  h.delete();
});
