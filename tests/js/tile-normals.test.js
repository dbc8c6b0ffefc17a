// Normals along shared tile edges: every tile of both formats, written from one build of a GeoTIFF
// with nodata across tile borders, gives each DEM sample it holds exactly the same normal (the same
// float32 bits in the GLBs, the same two oct bytes in the .terrain files) as every other tile
// holding it - neighbours along their common edge, and coarser tiles above them - and a GLB's skirt
// vertices take the normal of the edge vertex they hang from. The GLBs are single-sided, so every
// triangle faces out (the surface up, the skirts away from the tile). Without this, shading shows a seam
// along every tile border.
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { init, writeTileset } from '../../wasm/node.js';
import { quantizedMeshScheme } from '../../tiles/qm-scheme.js';
import { decodeTerrain } from './qm-decoder.js';
import { terrain, withHoles, geotiffBytes } from './tile-dems.js';

const work = mkdtempSync(join(tmpdir(), 'rlod-normals-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

// Aligned on the geodetic grid (zoom 10, as in quantized-mesh.test.js) so that both formats apply.
const alignedAt = { lon: -180 + 1813 * (180 / 2 ** 10), lat: 90 - 310 * (180 / 2 ** 10), step: 180 / 2 ** 18 };

let tiles, info;
beforeAll(async () => {
  const lod = await init();
  const dem = withHoles(
    terrain(201, 171, 21, 900),
    [
      [64, 40, 5],
      [96, 130, 7],
      [128, 64, 4],
    ],
    -9999,
  );
  const iterable = lod.buildTiles(geotiffBytes(dem, { ...alignedAt, noData: -9999 }), {
    tileSize: 32,
    maxError: 1,
    workers: 2,
  });
  tiles = [];
  for await (const t of iterable) tiles.push(t);
  info = iterable.info;
});

async function* replay() {
  yield* tiles;
}

/** The GLB's { json, positions, normals, indices } (one primitive, as tiles/glb.js writes). */
function readGlb(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const jsonLength = view.getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength)));
  const bin = 20 + jsonLength + 8;
  const primitive = json.meshes[0].primitives[0];
  const read = (index, Type, size) => {
    const accessor = json.accessors[index];
    const start = bin + json.bufferViews[accessor.bufferView].byteOffset;
    return new Type(bytes.slice(start, start + Type.BYTES_PER_ELEMENT * size * accessor.count).buffer);
  };
  const wide = json.accessors[primitive.indices].componentType === 5125;
  return {
    json,
    positions: read(primitive.attributes.POSITION, Float32Array, 3),
    normals: read(primitive.attributes.NORMAL, Float32Array, 3),
    indices: read(primitive.indices, wide ? Uint32Array : Uint16Array, 1),
  };
}

/**
 * normalsOf(tile) -> per vertex a key of its normal's exact encoding. Returns { problems, shared:
 * samples met in more than one tile, neighbourPairs: samples shared by two tiles of one level }.
 */
function compareAcrossTiles(normalsOf) {
  const seen = new Map(); // sample -> { key, tile }
  const problems = [];
  let shared = 0,
    neighbourPairs = 0;
  for (const tile of tiles) {
    const keys = normalsOf(tile);
    tile.samples.forEach((s, i) => {
      const before = seen.get(s);
      if (!before) return void seen.set(s, { key: keys[i], tile });
      shared++;
      if (before.tile.level === tile.level) neighbourPairs++;
      if (before.key !== keys[i])
        problems.push(
          `sample ${s}: ${before.key} in tile ${before.tile.level}/${before.tile.x}/${before.tile.y}, ${keys[i]} in ${tile.level}/${tile.x}/${tile.y}`,
        );
    });
  }
  return { problems: problems.slice(0, 10), shared, neighbourPairs };
}

/**
 * The GLB's material is single-sided, so every triangle must face out: the surface's up (away from
 * the Earth's centre), a skirt's away from the tile's middle. Returns problems.
 */
function facingProblems(tile, { json, positions, indices }) {
  const out = [];
  const name = `tile ${tile.level}/${tile.x}/${tile.y}`;
  if (json.materials[0].doubleSided) out.push(`${name}: double-sided`);
  const p = (v) => [positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]];
  const n = tile.samples.length,
    surface = tile.indices.length;
  const translation = json.nodes[0].translation;
  // the middle of the tile's top, in the GLB's own coordinates
  const middle = [0, 1, 2].map((k) => {
    let sum = 0;
    for (let v = 0; v < n; v++) sum += positions[3 * v + k];
    return sum / n;
  });
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [p(indices[t]), p(indices[t + 1]), p(indices[t + 2])];
    const u = a.map((x, k) => b[k] - x),
      w = a.map((x, k) => c[k] - x);
    const g = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    // up: away from the Earth's centre (the node's translation is the tile's centre in ECEF, y-up)
    const toward =
      t < surface ? a.map((x, k) => x + translation[k]) : a.map((x, k) => (x + b[k] + c[k]) / 3 - middle[k]);
    if (g[0] * toward[0] + g[1] * toward[1] + g[2] * toward[2] <= 0)
      out.push(`${name}: ${t < surface ? 'surface' : 'skirt'} triangle ${t / 3} faces in`);
  }
  return out.slice(0, 5);
}

test('3D Tiles: every sample has one normal in every GLB that holds it, skirts included', async () => {
  const dir = join(work, '3d-tiles');
  await writeTileset(replay(), dir, { format: '3d-tiles', info });
  const skirtProblems = [];
  const facing = [];
  const result = compareAcrossTiles((tile) => {
    const glb = readGlb(new Uint8Array(readFileSync(join(dir, `tiles/${tile.level}/${tile.x}/${tile.y}.glb`))));
    const { normals } = glb;
    facing.push(...facingProblems(tile, glb));
    const key = (v) => Array.from(normals.subarray(3 * v, 3 * v + 3)).join(',');
    let k = tile.samples.length; // skirt vertices follow, side by side (tiles/glb.js)
    for (const side of ['west', 'south', 'east', 'north'])
      for (const v of tile.edges[side])
        if (key(k++) !== key(v)) skirtProblems.push(`tile ${tile.level}/${tile.x}/${tile.y}: skirt under vertex ${v}`);
    if (k !== normals.length / 3)
      skirtProblems.push(`tile ${tile.level}/${tile.x}/${tile.y}: ${normals.length / 3} normals for ${k} vertices`);
    return Array.from(tile.samples, (_, v) => key(v));
  });
  expect(result.problems).toEqual([]);
  expect(skirtProblems).toEqual([]);
  expect(facing).toEqual([]);
  expect(result.neighbourPairs).toBeGreaterThan(500); // the check saw many shared edge vertices
  expect(result.shared).toBeGreaterThan(result.neighbourPairs);
});

test('quantized-mesh: every sample has one oct-encoded normal in every .terrain file that holds it', async () => {
  const dir = join(work, 'quantized-mesh');
  await writeTileset(replay(), dir, { format: 'quantized-mesh', info });
  const scheme = quantizedMeshScheme(info);
  const result = compareAcrossTiles((tile) => {
    const d = decodeTerrain(new Uint8Array(readFileSync(join(dir, scheme.path(tile.level, tile.x, tile.y)))));
    // decoded vertices back to their samples by (u, v): the tile's nominal square
    const span = scheme.span(tile.level),
      col0 = tile.x * span,
      row0 = tile.y * span;
    const bySample = new Map();
    for (let i = 0; i < d.vertexCount; i++) {
      const col = Math.round(col0 + (d.u[i] * span) / 32767),
        row = Math.round(row0 + span - (d.v[i] * span) / 32767);
      bySample.set(row * info.width + col, d.extensions.normals[i].join(',')); // decoded from its two bytes
    }
    return Array.from(tile.samples, (s) => bySample.get(s));
  });
  expect(result.problems).toEqual([]);
  expect(result.neighbourPairs).toBeGreaterThan(500);
});
