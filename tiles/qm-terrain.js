// One quantized-mesh 1.0 tile (.terrain), written from the format's README (CesiumGS/quantized-mesh):
// the 88-byte header (centre, min/max height, bounding sphere, horizon occlusion point), u, v and
// height zig-zag delta encoded in 0..32767, high-water-mark indices (32-bit above 65536 vertices,
// as the README says), the west/south/east/north edge lists, then the extensions: oct-encoded
// vertex normals (id 1) and metadata (id 4) carrying `geometricerror`, which 3d-tiles-renderer reads
// as the tile's error. Little-endian throughout; tiles are written uncompressed (a server may gzip).

const MAX = 32767;
// WGS84 radii: the horizon occlusion point lives in the ellipsoid-scaled frame (position / radii).
const RADII = [6378137, 6378137, 6356752.314245179];

const zigZag = (d) => ((d << 1) ^ (d >> 31)) >>> 0;

/**
 * The point along the direction of `centre` (ellipsoid-scaled) such that, when it is below the
 * horizon, every position is (Cesium's horizon culling, derived on the unit sphere): for a point
 * P at distance m from the origin and angle a from the direction, the tangent from P to the
 * sphere, in their plane, meets the axis at 1 / cos(a + b) with cos b = 1 / m. Points under the
 * ellipsoid count as on it. Null when the positions span too much of the globe for one point.
 */
export function horizonOcclusionPoint(positions, centre) {
  const d = [centre[0] / RADII[0], centre[1] / RADII[1], centre[2] / RADII[2]];
  const dl = Math.hypot(...d);
  if (!(dl > 0)) return null;
  for (let k = 0; k < 3; k++) d[k] /= dl;
  let most = 0;
  for (let i = 0; i < positions.length; i += 3) {
    const s = [positions[i] / RADII[0], positions[i + 1] / RADII[1], positions[i + 2] / RADII[2]];
    const m = Math.max(1, Math.hypot(...s));
    const cosA = Math.min(1, Math.max(-1, (s[0] * d[0] + s[1] * d[1] + s[2] * d[2]) / Math.hypot(...s)));
    const sinA = Math.sqrt(1 - cosA * cosA);
    const cosB = 1 / m;
    const sinB = Math.sqrt(m * m - 1) * cosB;
    const denominator = cosA * cosB - sinA * sinB;
    if (!(denominator > 0)) return null;
    most = Math.max(most, 1 / denominator);
  }
  return d.map((c) => c * most * (1 + 1e-12));
}

/** Oct encoding of a unit vector into two bytes (Cigolle et al. 2014, "A Survey of Efficient Representations of Independent Unit Vectors"). */
export function octEncode(x, y, z) {
  const sign = (v) => (v < 0 ? -1 : 1);
  const l1 = Math.abs(x) + Math.abs(y) + Math.abs(z) || 1;
  let px = x / l1,
    py = y / l1;
  if (z < 0) [px, py] = [(1 - Math.abs(py)) * sign(px), (1 - Math.abs(px)) * sign(py)];
  return [Math.round((px * 0.5 + 0.5) * 255), Math.round((py * 0.5 + 0.5) * 255)];
}

/**
 * The bytes of a tile. mesh: { u, v (integers 0..32767, v from the south), heights, indices
 * (counter-clockwise in u, v), edges { west, south, east, north } (vertex ids), position(u, v, h)
 * -> ECEF of a decoded vertex, normals (unit ECEF, 3 per vertex) or null, metadata (object) or null }.
 */
export function encodeTerrain(mesh) {
  const n = mesh.u.length;
  // High-water-mark indices need each vertex first used in order: renumber by first use.
  const order = new Int32Array(n).fill(-1);
  const oldOf = [];
  for (const v of mesh.indices) if (order[v] < 0) ((order[v] = oldOf.length), oldOf.push(v));
  for (let v = 0; v < n; v++) if (order[v] < 0) ((order[v] = oldOf.length), oldOf.push(v)); // unused: last

  // Heights between float32 bounds that hold them (the decoder interpolates between the stored floats).
  let lo = Infinity,
    hi = -Infinity;
  for (const h of mesh.heights) ((lo = Math.min(lo, h)), (hi = Math.max(hi, h)));
  let minHeight = Math.fround(lo),
    maxHeight = Math.fround(hi);
  if (minHeight > lo) minHeight = Math.fround(minHeight - Math.abs(minHeight) * 2 ** -23 - 2 ** -126);
  if (maxHeight < hi) maxHeight = Math.fround(maxHeight + Math.abs(maxHeight) * 2 ** -23 + 2 ** -126);
  const range = maxHeight - minHeight;
  const q = (h) => (range > 0 ? Math.min(MAX, Math.max(0, Math.round(((h - minHeight) / range) * MAX))) : 0);

  const u = new Uint16Array(n),
    v = new Uint16Array(n),
    hq = new Uint16Array(n);
  for (let i = 0; i < n; i++) {
    const old = oldOf[i];
    u[i] = mesh.u[old];
    v[i] = mesh.v[old];
    hq[i] = q(mesh.heights[old]);
  }

  // Bounds from the positions a client decodes, so that they hold what it draws.
  const positions = new Float64Array(3 * n);
  const min = [Infinity, Infinity, Infinity],
    max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < n; i++) {
    const p = mesh.position(u[i], v[i], minHeight + (hq[i] / MAX) * range);
    for (let k = 0; k < 3; k++) {
      positions[3 * i + k] = p[k];
      min[k] = Math.min(min[k], p[k]);
      max[k] = Math.max(max[k], p[k]);
    }
  }
  const centre = [0, 1, 2].map((k) => (min[k] + max[k]) / 2);
  let radius = 0;
  for (let i = 0; i < n; i++)
    radius = Math.max(
      radius,
      Math.hypot(positions[3 * i] - centre[0], positions[3 * i + 1] - centre[1], positions[3 * i + 2] - centre[2]),
    );
  radius = radius * (1 + 1e-9) + 1e-3; // rounding of the doubles
  // A tile too large for one horizon point (a filler over half the globe) is never culled by it:
  // the point is the sphere's centre pushed far out along its direction.
  const horizon = horizonOcclusionPoint(positions, centre) ?? centre.map((c, k) => (c / RADII[k]) * 1e3);

  const is32 = n > 65536;
  const indexBytes = is32 ? 4 : 2;
  const edgeLists = ['west', 'south', 'east', 'north'].map((side) => Array.from(mesh.edges[side], (old) => order[old]));
  const normalBytes = mesh.normals ? 2 * n : 0;
  const json = mesh.metadata ? new TextEncoder().encode(JSON.stringify(mesh.metadata)) : null;
  const vertexEnd = 88 + 4 + 6 * n;
  const indexStart = Math.ceil(vertexEnd / indexBytes) * indexBytes;
  let total = indexStart + 4 + indexBytes * mesh.indices.length;
  for (const e of edgeLists) total += 4 + indexBytes * e.length;
  if (mesh.normals) total += 5 + normalBytes;
  if (json) total += 5 + 4 + json.length;

  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  let o = 0;
  const f64 = (x) => (view.setFloat64(o, x, true), (o += 8));
  const f32 = (x) => (view.setFloat32(o, x, true), (o += 4));
  const u32 = (x) => (view.setUint32(o, x, true), (o += 4));
  const index = is32 ? (x) => u32(x) : (x) => (view.setUint16(o, x, true), (o += 2));
  centre.forEach(f64);
  f32(minHeight);
  f32(maxHeight);
  centre.forEach(f64);
  f64(radius);
  horizon.forEach(f64);
  u32(n);
  for (const values of [u, v, hq]) {
    let previous = 0;
    for (let i = 0; i < n; i++) {
      view.setUint16(o, zigZag(values[i] - previous), true);
      o += 2;
      previous = values[i];
    }
  }
  o = indexStart;
  u32(mesh.indices.length / 3);
  let highest = 0;
  for (const old of mesh.indices) {
    const i = order[old];
    index(highest - i);
    if (i === highest) highest++;
  }
  for (const e of edgeLists) {
    u32(e.length);
    e.forEach(index);
  }
  if (mesh.normals) {
    out[o++] = 1;
    u32(normalBytes);
    for (let i = 0; i < n; i++) {
      const old = oldOf[i];
      const [a, b] = octEncode(mesh.normals[3 * old], mesh.normals[3 * old + 1], mesh.normals[3 * old + 2]);
      out[o++] = a;
      out[o++] = b;
    }
  }
  if (json) {
    out[o++] = 4;
    u32(4 + json.length);
    u32(json.length);
    out.set(json, o);
    o += json.length;
  }
  return out;
}
