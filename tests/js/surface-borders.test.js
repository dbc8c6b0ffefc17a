// Open borders in surface mode: a border vertex slides along the border wherever it turns by less
// than nearly a full reversal (a ragged border, as cutting a mesh along its triangles leaves it,
// is corners nearly everywhere), and a slid border is priced by how far it may lie from the input
// (its reach), so the level stays near the input along its borders, in one instance and in workers.
import { readFileSync } from 'node:fs';
import * as THREE from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import { init } from '../../wasm/node.js';
import { parseObj } from '../../lib/obj.js';
import { cutSheet } from './ragged-meshes.js';
import { summarizeSurface, checkSurfaceLevel } from './surface-validator.js';

// What these checks allow the level's distance to the input to exceed stats.maxError by, which
// bounds the other way (each input vertex's distance to the level): measured 1.12x on the ragged
// sheet and 1.07x on the bunny's coarse levels in workers; without the reach 1.55x and 1.76x.
const SLACK = 1.25;
// Barycentric weights of the points each level triangle is sampled at.
const WEIGHTS = [
  [1 / 3, 1 / 3],
  [0.5, 0],
  [0, 0.5],
  [0.5, 0.5],
  [0.25, 0.25],
  [0.5, 0.25],
  [0.25, 0.5],
  [0.1, 0.1],
  [0.8, 0.1],
  [0.1, 0.8],
];

let lod, sheet, bunny;
beforeAll(async () => {
  lod = await init();
  sheet = cutSheet(48, 5, 0.02);
  bunny = parseObj(readFileSync(new URL('../../fixtures/stanford-bunny.obj', import.meta.url), 'utf8'));
});

// The largest distance from a sampled point of the level's triangles to the input's surface.
function levelToInputDistance(mesh, levelIndices) {
  if (!mesh.bvh) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(mesh.positions, 3));
    geometry.setIndex(new THREE.BufferAttribute(mesh.indices, 1));
    mesh.bvh = new MeshBVH(geometry);
  }
  const P = mesh.positions,
    p = new THREE.Vector3(),
    target = {};
  let worst = 0;
  for (let t = 0; t < levelIndices.length; t += 3) {
    const [a, b, c] = [levelIndices[t], levelIndices[t + 1], levelIndices[t + 2]];
    for (const [u, v] of WEIGHTS) {
      for (let k = 0; k < 3; k++) p.setComponent(k, (1 - u - v) * P[3 * a + k] + u * P[3 * b + k] + v * P[3 * c + k]);
      mesh.bvh.closestPointToPoint(p, target);
      worst = Math.max(worst, target.distance);
    }
  }
  return worst;
}

function checkLevels(mesh, h, levels) {
  const input = summarizeSurface(mesh.positions, mesh.indices);
  for (const i of levels) {
    const { indices } = h.level(i);
    const error = checkSurfaceLevel(mesh.positions, input, indices, {});
    if (error) throw new Error(`level ${i}: ${error}`);
    const distance = levelToInputDistance(mesh, indices);
    if (distance > SLACK * h.stats.maxError[i])
      throw new Error(`level ${i}: ${distance} from the input, maxError ${h.stats.maxError[i]}`);
  }
}

const allLevels = (h) => Array.from({ length: h.levelCount - 1 }, (_, i) => i + 1);

test('a sheet cut into ragged pieces coarsens to a handful of triangles, near the input at every level', () => {
  const h = lod.buildHierarchy(sheet.positions, sheet.indices, { mode: 'surface' });
  try {
    // 4,608 triangles in two pieces; held at their ragged corners the build ended at 165.
    expect(h.stats.levelTriangleCounts.at(-1)).toBeLessThanOrEqual(40);
    checkLevels(sheet, h, allLevels(h));
  } finally {
    h.delete();
  }
});

test("built in 2 workers, the bunny's coarse levels stay near the input along its holes' borders", async () => {
  const h = await lod.buildHierarchyAsync(bunny.positions, bunny.indices, { mode: 'surface', workers: 2 });
  try {
    const few = bunny.indices.length / 3 / 20;
    checkLevels(
      bunny,
      h,
      allLevels(h).filter((i) => h.stats.levelTriangleCounts[i] <= few),
    );
  } finally {
    h.delete();
  }
}, 120000);
