// Node tests of the demo's pure mesh helpers (web/mesh/*, web/edges.js), with the real library for
// the up-axis search. Run: node --experimental-vm-modules node_modules/.bin/jest tests/web
import { readFileSync } from 'node:fs';
import { decodeTerrainRGB, gridMesh, imageRowsToGrid } from '../../lib/terrain.js';
import { diamondSquare } from '../../web/mesh/fractal.js';
import { randomPointMesh } from '../../web/mesh/random-points.js';
import { boundaryCorners, usedVertexCount, pinPresence } from '../../web/mesh/analysis.js';
import { parseMeshFile } from '../../web/mesh/mesh-files.js';
import { findUpAxis, projectUp } from '../../web/mesh/up-axis.js';
import { fileMesh } from '../../web/mesh/sources.js';
import { surfaceBuild, groupByPart } from '../../web/mesh/surface-mesh.js';
import { isGreyscale } from '../../web/mesh/terrain-image.js';
import { uniqueEdges } from '../../web/edges.js';
import { init } from '../../wasm/node.js';

const fixture = (name) => new URL(`../../fixtures/${name}`, import.meta.url);
const signedArea = (p, i) =>
  (p[3 * i[1]] - p[3 * i[0]]) * (p[3 * i[2] + 1] - p[3 * i[0] + 1]) -
  (p[3 * i[1] + 1] - p[3 * i[0] + 1]) * (p[3 * i[2]] - p[3 * i[0]]);

test("the demo's grids (lib/terrain.js, alternating diagonal): counter-clockwise, 4 corners, accepted by the library", async () => {
  const image = new Float32Array(5 * 4).map((_, k) => k % 7); // top row first, as decoded from a picture
  const heights = imageRowsToGrid(image, 5, 4);
  const { positions, indices } = gridMesh({ width: 5, height: 4 }, heights, { cellSize: 2, diagonal: 'alternate' });
  expect(indices.length).toBe(4 * 3 * 6);
  for (let t = 0; t < indices.length; t += 3)
    expect(signedArea(positions, indices.subarray(t, t + 3))).toBeGreaterThan(0);
  const degree = new Array(20).fill(0);
  for (const v of uniqueEdges(indices)) degree[v]++;
  const interior = [6, 7, 8, 11, 12, 13]; // rows 1-2, columns 1-3
  expect(new Set(interior.map((v) => degree[v]))).toEqual(new Set([4, 8]));
  // The image's top row is the grid's last (largest y): north stays up.
  expect(positions[3 * (3 * 5) + 2]).toBe(image[0]);
  expect(positions[3 * (3 * 5) + 1]).toBe(3 * 2);
  expect(boundaryCorners(positions, indices)).toBe(4);
  const lod = await init();
  const t = new lod.Triangulation(positions, indices, { stride: 3 });
  expect(t.validate().ok).toBe(true);
  t.delete();
});

test('fractal terrain is deterministic and rejects sizes that are not 2^k + 1', () => {
  const a = diamondSquare(65, 3),
    b = diamondSquare(65, 3),
    c = diamondSquare(65, 4);
  expect(a).toEqual(b);
  expect(a).not.toEqual(c);
  expect(Math.min(...a)).toBe(0);
  expect(() => diamondSquare(64)).toThrow(/2\^k \+ 1/);
});

test('random points: a Delaunay triangulation of a disk that the library accepts', async () => {
  const { positions, indices } = randomPointMesh(2000, 11);
  expect(usedVertexCount(indices, 2000)).toBe(2000);
  const lod = await init();
  const h = lod.buildHierarchy(positions, indices, { stride: 3 });
  expect(h.levelCount).toBeGreaterThan(3);
  h.delete();
});

test('terrain-RGB decoding and grey-scale detection', () => {
  const rgba = Uint8Array.from([1, 134, 160, 255, 9, 9, 9, 255]); // 1*65536+134*256+160 = 100000 -> 0 m
  expect(decodeTerrainRGB(rgba, 2, 1)[0]).toBeCloseTo(0, 5);
  expect(isGreyscale(rgba)).toBe(false);
  expect(isGreyscale(rgba.subarray(4))).toBe(true);
});

test('unique edges: each edge of a triangulation once, boundary included', () => {
  const { indices } = gridMesh(3, new Float32Array(9)); // 8 triangles, 16 edges
  const edges = uniqueEdges(indices);
  expect(edges.length).toBe(2 * 16);
  const keys = new Set();
  for (let i = 0; i < edges.length; i += 2)
    keys.add(`${Math.min(edges[i], edges[i + 1])},${Math.max(edges[i], edges[i + 1])}`);
  expect(keys.size).toBe(16);
});

test('pin presence counts pinned vertices and edges per level', () => {
  const levels = [Uint32Array.from([0, 1, 2, 0, 2, 3]), Uint32Array.from([0, 1, 3])];
  expect(pinPresence(levels, 4, [0, 2], [0, 2])).toEqual([
    { vertices: 2, edges: 1 },
    { vertices: 1, edges: 0 },
  ]);
});

test('up-axis search: a y-up OBJ terrain is found along y; a closed cow is not a height field', async () => {
  const lod = await init();
  const terrain = (await parseMeshFile('obj', readFileSync(fixture('web-terrain.obj')).buffer)).welded();
  expect(usedVertexCount(terrain.indices, terrain.positions.length / 3)).toBe(49 * 49);
  const found = findUpAxis(lod, terrain.positions, terrain.indices);
  expect(found.axis).toBe('y');
  expect(found.positions).toEqual(projectUp(terrain.positions, 'y'));

  const cow = (await parseMeshFile('obj', readFileSync(fixture('web-spot.obj')).buffer)).welded();
  let error = null;
  try {
    findUpAxis(lod, cow.positions, cow.indices);
  } catch (e) {
    error = e;
  }
  expect(error?.notHeightField).toBe(true);
  expect(error.message).toMatch(/not a height field.*along z: .*along y: .*along x: /s);
});

test('a mesh file that is no height field is a surface mesh: Spot keeps its UV vertices, welded for the build, seams pinned', async () => {
  const lod = await init();
  const buffer = readFileSync(fixture('web-spot.obj'));
  const mesh = await fileMesh(lod, {
    name: 'web-spot.obj',
    buffer: buffer.buffer.slice(buffer.byteOffset, buffer.byteOffset + buffer.byteLength),
  });
  expect(mesh.info.mode).toBe('surface');
  expect(mesh.info.up).toBe('y');
  const total = mesh.positions.length / 3;
  expect(total).toBe(3225); // one vertex per (v, vt) pair of the file's faces
  expect(Object.keys(mesh.attributes)).toEqual(['uv']); // the file has no normals: none invented
  expect(mesh.n).toBe(2930);
  expect(mesh.build.welded.length).toBe(total);
  expect(mesh.build.seamEdges.length).toBeGreaterThan(0);
  // A pin on a seam copy reaches the build as its welded vertex, and stays in every shown level.
  const seamCopy = mesh.build.welded.findIndex((w, v) => mesh.build.welded.indexOf(w) !== v);
  const input = surfaceBuild(lod, mesh, [seamCopy], []);
  expect(Array.from(input.options.pinned)).toEqual([mesh.build.welded[seamCopy]]);
  const h = lod.buildHierarchy(input.positions, input.indices, { stride: 3, ...input.options });
  try {
    expect(h.mode).toBe('surface');
    for (let i = 0; i < h.levelCount; i++) {
      const shown = input.shown(h.level(i).indices);
      expect(Math.max(...shown)).toBeLessThan(total);
      expect(shown.some((v) => mesh.build.welded[v] === mesh.build.welded[seamCopy])).toBe(true);
    }
  } finally {
    h.delete();
  }
});

test('a level of a mesh of several parts is sorted into one draw group per part', () => {
  const mesh = { partVertices: [3, 4] };
  const level = Uint32Array.from([3, 4, 5, 0, 1, 2, 4, 5, 6]);
  expect(groupByPart(mesh, level)).toEqual([
    [0, 3, 0],
    [3, 6, 1],
  ]);
  expect(Array.from(level)).toEqual([0, 1, 2, 3, 4, 5, 4, 5, 6]);
  expect(groupByPart({ partVertices: [7] }, level)).toBeNull();
});
