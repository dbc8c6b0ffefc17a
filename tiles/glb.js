// A tile as a GLB (glTF 2.0 binary): one mesh of the tile's triangles plus skirts, positions relative
// to the tile's centre in the tileset's frame (tiles/frame.js), written y-up, with vertex normals
// from the DEM's slopes (tiles/normals.js).
// Skirts hang from every edge vertex by `skirtDepth` (docs/tiles.md "Skirts") and close the seams
// between tiles of different levels, facing out of the tile. The material is single-sided: drawn
// double-sided, the back faces beyond every ridge won depth ties along the ridge's edges and showed
// as dotted dark lines in CesiumJS and three.js.

import { tileNormals } from './normals.js';

const SIDES = ['west', 'south', 'east', 'north'];

/** Positions (frame, float64), normals and indices of the tile with its skirts. */
export function tileGeometry(tile, frame, width, skirtDepth) {
  const n = tile.samples.length;
  const edgeVertices = [];
  for (const side of SIDES) for (const v of tile.edges[side]) edgeVertices.push(v);
  const total = n + edgeVertices.length;
  const pos = new Float64Array(3 * total);
  const put = (i, col, row, h) => {
    const p = frame.position(col, row, h);
    pos[3 * i] = p[0];
    pos[3 * i + 1] = p[1];
    pos[3 * i + 2] = p[2];
  };
  for (let i = 0; i < n; i++) {
    const s = tile.samples[i];
    put(i, s % width, Math.floor(s / width), tile.heights[i]);
  }
  edgeVertices.forEach((v, k) => {
    const s = tile.samples[v];
    put(n + k, s % width, Math.floor(s / width), tile.heights[v] - skirtDepth);
  });
  const indices = [];
  for (const v of tile.indices) indices.push(v);
  let k = n;
  for (const side of SIDES) {
    const e = tile.edges[side];
    // West and south lists run with the outside on their right (north to south, west to east):
    // (a, a2, b) then faces out; east and north lists run the other way round.
    const outward = side === 'west' || side === 'south';
    for (let i = 0; i + 1 < e.length; i++) {
      const a = e[i],
        b = e[i + 1],
        a2 = k + i,
        b2 = k + i + 1;
      if (outward) indices.push(a, a2, b, b, a2, b2);
      else indices.push(b, a2, a, b2, a2, b);
    }
    k += e.length;
  }
  // Normals from the DEM's slopes (tiles/normals.js), the same in every tile that holds a vertex;
  // a skirt vertex takes its edge vertex's, so that a skirt shades like the surface above it.
  const normals = new Float64Array(3 * total);
  normals.set(tileNormals(tile, frame, width));
  edgeVertices.forEach((v, j) => normals.copyWithin(3 * (n + j), 3 * v, 3 * v + 3));
  return { positions: pos, normals, indices: Uint32Array.from(indices) };
}

const pad4 = (n) => (n + 3) & ~3;

/** The GLB bytes of a geometry; centre: the tile's centre in the frame (the node's translation). */
export function encodeGlb({ positions, normals, indices }, centre) {
  const count = positions.length / 3;
  const local = new Float32Array(positions.length);
  const norm = new Float32Array(normals.length);
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < count; i++) {
    // frame (x, y, z) -> glTF y-up (x, z, -y)
    const x = positions[3 * i] - centre[0],
      y = positions[3 * i + 1] - centre[1],
      z = positions[3 * i + 2] - centre[2];
    local[3 * i] = x;
    local[3 * i + 1] = z;
    local[3 * i + 2] = -y;
    norm[3 * i] = normals[3 * i];
    norm[3 * i + 1] = normals[3 * i + 2];
    norm[3 * i + 2] = -normals[3 * i + 1];
    for (let k = 0; k < 3; k++) {
      min[k] = Math.min(min[k], local[3 * i + k]);
      max[k] = Math.max(max[k], local[3 * i + k]);
    }
  }
  const small = count <= 65535;
  const idx = small ? Uint16Array.from(indices) : indices;
  const posBytes = local.byteLength,
    normBytes = norm.byteLength,
    idxBytes = idx.byteLength;
  const binLength = pad4(posBytes) + pad4(normBytes) + pad4(idxBytes);
  const json = {
    asset: { version: '2.0', generator: 'restricted-lod tiles' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0, translation: [centre[0], centre[2], -centre[1]] }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0, NORMAL: 1 }, indices: 2, material: 0, mode: 4 }] }],
    materials: [
      { pbrMetallicRoughness: { baseColorFactor: [0.8, 0.78, 0.72, 1], metallicFactor: 0, roughnessFactor: 1 } },
    ],
    buffers: [{ byteLength: binLength }],
    bufferViews: [
      { buffer: 0, byteOffset: 0, byteLength: posBytes, target: 34962 },
      { buffer: 0, byteOffset: pad4(posBytes), byteLength: normBytes, target: 34962 },
      { buffer: 0, byteOffset: pad4(posBytes) + pad4(normBytes), byteLength: idxBytes, target: 34963 },
    ],
    accessors: [
      { bufferView: 0, componentType: 5126, count, type: 'VEC3', min: min.map(Math.fround), max: max.map(Math.fround) },
      { bufferView: 1, componentType: 5126, count, type: 'VEC3' },
      { bufferView: 2, componentType: small ? 5123 : 5125, count: idx.length, type: 'SCALAR' },
    ],
  };
  let text = JSON.stringify(json);
  while (text.length % 4) text += ' ';
  const jsonBytes = new TextEncoder().encode(text);
  const total = 12 + 8 + jsonBytes.length + 8 + binLength;
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true); // 'glTF'
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonBytes.length, true);
  view.setUint32(16, 0x4e4f534a, true); // 'JSON'
  out.set(jsonBytes, 20);
  let o = 20 + jsonBytes.length;
  view.setUint32(o, binLength, true);
  view.setUint32(o + 4, 0x004e4942, true); // 'BIN\0'
  o += 8;
  out.set(new Uint8Array(local.buffer), o);
  out.set(new Uint8Array(norm.buffer), o + pad4(posBytes));
  out.set(new Uint8Array(idx.buffer, idx.byteOffset, idxBytes), o + pad4(posBytes) + pad4(normBytes));
  return out;
}
