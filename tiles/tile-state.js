// The per-tile state a tileset directory keeps in .state/ (docs/tiles.md "Resume"): for each tile
// written, the tile itself with what its parent needs (heights, the edge rule's kept positions and
// the edge profiles), after a small JSON header with its summary for tileset.json / layer.json.
// A tile counts as done once its state file exists: it is written last, through a temporary name,
// so that a run killed at any point leaves either a whole tile or none.
//
// Layout: u32 header bytes, header JSON (level, x, y, geometricError, error, window, bounds,
// arrays: [[name, type, length]]), then each array's bytes, each padded to 8.

const TYPES = { Uint32Array, Float64Array, Float32Array, Int32Array, Uint8Array };
const pad8 = (n) => (n + 7) & ~7;

function arraysOf(tile) {
  const { carry } = tile;
  const list = [
    ['samples', tile.samples],
    ['indices', tile.indices],
    ['heights64', carry.heights],
  ];
  for (const side of ['west', 'south', 'east', 'north']) {
    list.push(
      [`edges.${side}`, tile.edges[side]],
      [`kept.${side}`, Int32Array.from(carry.kept[side])],
      [`profile.${side}`, carry.profiles[side].z],
    );
    if (carry.profiles[side].valid) list.push([`valid.${side}`, carry.profiles[side].valid]);
  }
  return list;
}

export function encodeState(tile, summary) {
  const arrays = arraysOf(tile);
  const header = { ...summary, arrays: arrays.map(([name, a]) => [name, a.constructor.name, a.length]) };
  const json = new TextEncoder().encode(JSON.stringify(header));
  let size = pad8(4 + json.length);
  for (const [, a] of arrays) size += pad8(a.byteLength);
  const out = new Uint8Array(size);
  new DataView(out.buffer).setUint32(0, json.length, true);
  out.set(json, 4);
  let o = pad8(4 + json.length);
  for (const [, a] of arrays) {
    out.set(new Uint8Array(a.buffer, a.byteOffset, a.byteLength), o);
    o += pad8(a.byteLength);
  }
  return out;
}

export function decodeHeader(bytes) {
  const length = new DataView(bytes.buffer, bytes.byteOffset).getUint32(0, true);
  return JSON.parse(new TextDecoder().decode(bytes.subarray(4, 4 + length)));
}

/** The tile (with its carry) back from its state bytes. */
export function decodeState(bytes) {
  const header = decodeHeader(bytes);
  const length = new DataView(bytes.buffer, bytes.byteOffset).getUint32(0, true);
  let o = pad8(4 + length);
  const arrays = {};
  for (const [name, type, count] of header.arrays) {
    const T = TYPES[type];
    const copy = new Uint8Array(count * T.BYTES_PER_ELEMENT);
    copy.set(bytes.subarray(o, o + copy.length));
    arrays[name] = new T(copy.buffer);
    o += pad8(copy.length);
  }
  const sides = ['west', 'south', 'east', 'north'];
  const tile = {
    level: header.level,
    x: header.x,
    y: header.y,
    geometricError: header.geometricError,
    error: header.error,
    window: header.window,
    samples: arrays.samples,
    indices: arrays.indices,
    heights: Float32Array.from(arrays.heights64),
    edges: Object.fromEntries(sides.map((s) => [s, arrays[`edges.${s}`]])),
  };
  Object.defineProperty(tile, 'carry', {
    value: {
      heights: arrays.heights64,
      kept: Object.fromEntries(sides.map((s) => [s, arrays[`kept.${s}`]])),
      profiles: Object.fromEntries(
        sides.map((s) => [s, { z: arrays[`profile.${s}`], valid: arrays[`valid.${s}`] ?? null }]),
      ),
    },
    enumerable: false,
  });
  return { tile, header };
}
