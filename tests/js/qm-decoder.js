// A minimal quantized-mesh 1.0 decoder for the tests, written from the format's README
// (github.com/CesiumGS/quantized-mesh), independent of the writer (tiles/qm-terrain.js): header,
// zig-zag delta vertices, high-water-mark indices (32-bit when there are more than 65536
// vertices), the four edge lists and the extensions. It also checks the layout as it goes: a
// length that does not add up throws.

const zigZagDecode = (value) => (value >> 1) ^ -(value & 1);

export function decodeTerrain(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let o = 0;
  const need = (n, what) => {
    if (o + n > bytes.byteLength) throw new Error(`${what}: ${n} bytes at ${o}, the tile has ${bytes.byteLength}`);
  };
  const f64 = () => (need(8, 'double'), (o += 8), view.getFloat64(o - 8, true));
  const f32 = () => (need(4, 'float'), (o += 4), view.getFloat32(o - 4, true));
  const u32 = () => (need(4, 'uint32'), (o += 4), view.getUint32(o - 4, true));
  const header = {
    center: [f64(), f64(), f64()],
    minimumHeight: f32(),
    maximumHeight: f32(),
    sphereCenter: [f64(), f64(), f64()],
    sphereRadius: f64(),
    horizonOcclusionPoint: [f64(), f64(), f64()],
  };
  if (o !== 88) throw new Error(`header is ${o} bytes`);
  const vertexCount = u32();
  const arrays = [];
  for (let a = 0; a < 3; a++) {
    need(2 * vertexCount, 'vertex array');
    const out = new Int32Array(vertexCount);
    let value = 0;
    for (let i = 0; i < vertexCount; i++) {
      value += zigZagDecode(view.getUint16(o, true));
      o += 2;
      if (value < 0 || value > 32767) throw new Error(`vertex ${i}: value ${value} outside 0..32767`);
      out[i] = value;
    }
    arrays.push(out);
  }
  const [u, v, h] = arrays;
  const wide = vertexCount > 65536;
  const size = wide ? 4 : 2;
  o = Math.ceil(o / size) * size;
  const readIndex = () => (
    need(size, 'index'),
    (o += size),
    wide ? view.getUint32(o - 4, true) : view.getUint16(o - 2, true)
  );
  const triangleCount = u32();
  const indices = new Uint32Array(3 * triangleCount);
  let highest = 0;
  for (let i = 0; i < indices.length; i++) {
    const code = readIndex();
    indices[i] = highest - code;
    if (code > highest) throw new Error(`index code ${code} above the high-water mark ${highest}`);
    if (code === 0) highest++;
  }
  const edges = {};
  for (const side of ['west', 'south', 'east', 'north']) {
    const count = u32();
    edges[side] = Array.from({ length: count }, readIndex);
  }
  const extensions = {};
  while (o < bytes.byteLength) {
    need(5, 'extension header');
    const id = view.getUint8(o);
    o += 1;
    const length = u32();
    need(length, `extension ${id}`);
    const body = new DataView(bytes.buffer, bytes.byteOffset + o, length);
    if (id === 1) {
      if (length !== 2 * vertexCount)
        throw new Error(`normals extension of ${length} bytes for ${vertexCount} vertices`);
      extensions.normals = Array.from({ length: vertexCount }, (_, i) =>
        octDecode(body.getUint8(2 * i), body.getUint8(2 * i + 1)),
      );
    } else if (id === 4) {
      const jsonLength = body.getUint32(0, true);
      if (jsonLength + 4 !== length) throw new Error(`metadata of ${jsonLength} bytes in an extension of ${length}`);
      extensions.metadata = JSON.parse(
        new TextDecoder().decode(new Uint8Array(bytes.buffer, bytes.byteOffset + o + 4, jsonLength)),
      );
    }
    o += length;
  }
  const heights = Array.from(
    h,
    (q) => header.minimumHeight + (q / 32767) * (header.maximumHeight - header.minimumHeight),
  );
  return { header, vertexCount, u, v, h, heights, indices, edges, extensions, wide };
}

/** Oct-encoded unit vector from two bytes (the README's reference, Cigolle et al. 2014). */
function octDecode(a, b) {
  let x = (a / 255) * 2 - 1,
    y = (b / 255) * 2 - 1;
  const z = 1 - Math.abs(x) - Math.abs(y);
  if (z < 0) [x, y] = [(1 - Math.abs(y)) * (x < 0 ? -1 : 1), (1 - Math.abs(x)) * (y < 0 ? -1 : 1)];
  const l = Math.hypot(x, y, z);
  return [x / l, y / l, z / l];
}
