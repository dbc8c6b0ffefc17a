// An independent validator for levels, written for the tests (it shares no code with the library):
// exact orientation (a float filter, then exact BigInt arithmetic), edge manifoldness, a disk (Euler,
// one component, one boundary loop), a simple boundary with the same corners as level 0 (the same
// vertex cycle with keepBoundary), the same area, nested vertex sets, pinned vertices and edges present.

const view = new DataView(new ArrayBuffer(8));

// A finite double as [mantissa BigInt, exponent]: value = mantissa * 2^exponent, exactly.
function decompose(x) {
  if (x === 0) return [0n, 0];
  view.setFloat64(0, x);
  const hi = view.getUint32(0);
  const lo = view.getUint32(4);
  const sign = hi >>> 31 ? -1n : 1n;
  const biased = (hi >>> 20) & 0x7ff;
  let mantissa = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  let exponent;
  if (biased === 0)
    exponent = -1074; // subnormal
  else {
    mantissa |= 1n << 52n;
    exponent = biased - 1075;
  }
  return [sign * mantissa, exponent];
}

function exactOrient(ax, ay, bx, by, cx, cy) {
  const parts = [ax, ay, bx, by, cx, cy].map(decompose);
  const minExp = Math.min(...parts.map(([, e]) => e));
  const [Ax, Ay, Bx, By, Cx, Cy] = parts.map(([m, e]) => m << BigInt(e - minExp));
  const det = (Bx - Ax) * (Cy - Ay) - (By - Ay) * (Cx - Ax);
  return det > 0n ? 1 : det < 0n ? -1 : 0;
}

/** Sign of the orientation of (a, b, c), exact. */
export function orient(ax, ay, bx, by, cx, cy) {
  const l = (bx - ax) * (cy - ay);
  const r = (by - ay) * (cx - ax);
  const det = l - r;
  // A generous static filter: beyond it the rounded sign is certainly right.
  const bound = 1e-14 * (Math.abs(l) + Math.abs(r));
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return exactOrient(ax, ay, bx, by, cx, cy);
}

function makeOrient(positions, stride) {
  return (a, b, c) =>
    orient(
      positions[a * stride],
      positions[a * stride + 1],
      positions[b * stride],
      positions[b * stride + 1],
      positions[c * stride],
      positions[c * stride + 1],
    );
}

// Edges as sorted typed arrays (a Set of 10^6 large numeric keys is far too slow in V8).
function edgeTable(indices, n) {
  const keys = new Float64Array(indices.length);
  for (let t = 0; t < indices.length; t += 3)
    for (let i = 0; i < 3; i++) keys[t + i] = indices[t + i] * n + indices[t + ((i + 1) % 3)];
  keys.sort();
  const has = (key) => {
    let lo = 0,
      hi = keys.length - 1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      if (keys[mid] === key) return true;
      if (keys[mid] < key) lo = mid + 1;
      else hi = mid - 1;
    }
    return false;
  };
  return { keys, has };
}

function boundaryLoop(indices, n) {
  const { keys, has } = edgeTable(indices, n);
  for (let i = 1; i < keys.length; i++)
    if (keys[i] === keys[i - 1]) return { error: `directed edge ${Math.floor(keys[i] / n)}->${keys[i] % n} repeated` };
  const next = new Map();
  for (const key of keys) {
    const a = Math.floor(key / n);
    const b = key - a * n;
    if (has(b * n + a)) continue;
    if (next.has(a)) return { error: `vertex ${a} is on the boundary twice` };
    next.set(a, b);
  }
  if (next.size === 0) return { error: 'no boundary' };
  const loop = [];
  const first = next.keys().next().value;
  let v = first;
  do {
    loop.push(v);
    v = next.get(v);
    if (v === undefined) return { error: 'boundary is not closed' };
  } while (v !== first && loop.length <= next.size);
  if (loop.length !== next.size) return { error: 'more than one boundary loop' };
  return { loop, keys, has };
}

function corners(loop, o) {
  const n = loop.length;
  return loop.filter((v, i) => o(loop[(i + n - 1) % n], v, loop[(i + 1) % n]) !== 0);
}

function sameCycle(a, b) {
  if (a.length !== b.length) return false;
  const start = a.indexOf(b[0]);
  if (start < 0) return false;
  return b.every((v, i) => a[(start + i) % a.length] === v);
}

function simple(loop, positions, stride, o) {
  const n = loop.length;
  const box = loop.map((v, i) => {
    const w = loop[(i + 1) % n];
    const x0 = positions[v * stride],
      y0 = positions[v * stride + 1];
    const x1 = positions[w * stride],
      y1 = positions[w * stride + 1];
    return [Math.min(x0, x1), Math.max(x0, x1), Math.min(y0, y1), Math.max(y0, y1)];
  });
  const onSegment = (a, b, p) => {
    const [x0, x1, y0, y1] = [
      Math.min(positions[a * stride], positions[b * stride]),
      Math.max(positions[a * stride], positions[b * stride]),
      Math.min(positions[a * stride + 1], positions[b * stride + 1]),
      Math.max(positions[a * stride + 1], positions[b * stride + 1]),
    ];
    const px = positions[p * stride],
      py = positions[p * stride + 1];
    return x0 <= px && px <= x1 && y0 <= py && py <= y1;
  };
  for (let i = 0; i < n; i++)
    for (let j = i + 2; j < n; j++) {
      if (i === 0 && j === n - 1) continue;
      const [ax0, ax1, ay0, ay1] = box[i];
      const [bx0, bx1, by0, by1] = box[j];
      if (ax1 < bx0 || bx1 < ax0 || ay1 < by0 || by1 < ay0) continue;
      const a = loop[i],
        b = loop[(i + 1) % n],
        c = loop[j],
        d = loop[(j + 1) % n];
      const o1 = o(a, b, c),
        o2 = o(a, b, d),
        o3 = o(c, d, a),
        o4 = o(c, d, b);
      if (o1 * o2 < 0 && o3 * o4 < 0) return false;
      if (
        (o1 === 0 && onSegment(a, b, c)) ||
        (o2 === 0 && onSegment(a, b, d)) ||
        (o3 === 0 && onSegment(c, d, a)) ||
        (o4 === 0 && onSegment(c, d, b))
      )
        return false;
    }
  return true;
}

function twiceArea(indices, positions, stride) {
  let sum = 0;
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t] * stride,
      b = indices[t + 1] * stride,
      c = indices[t + 2] * stride;
    sum +=
      (positions[b] - positions[a]) * (positions[c + 1] - positions[a + 1]) -
      (positions[b + 1] - positions[a + 1]) * (positions[c] - positions[a]);
  }
  return sum;
}

// Level 0's boundary, corners and area, computed once per input.
const levelZeroCache = new WeakMap();
function levelZero(input, n, o) {
  let base = levelZeroCache.get(input.indices);
  if (!base) {
    const { loop } = boundaryLoop(input.indices, n);
    base = { loop, corners: corners(loop, o), area: twiceArea(input.indices, input.positions, input.stride) };
    levelZeroCache.set(input.indices, base);
  }
  return base;
}

/**
 * Validates one level. Returns '' when valid, else what is wrong.
 * @param {object} input { positions, stride, indices (level 0), pinned?, pinnedEdges?, keepBoundary? }
 * @param {Uint32Array} level the level's index buffer
 * @param {Uint32Array} [previous] the previous level's index buffer
 */
export function validateLevel(input, level, previous) {
  const { positions, stride } = input;
  const n = positions.length / stride;
  const o = makeOrient(positions, stride);
  if (level.length === 0 || level.length % 3) return 'empty or ragged index buffer';
  for (let t = 0; t < level.length; t += 3)
    if (o(level[t], level[t + 1], level[t + 2]) <= 0) return `triangle ${t / 3} is not strictly counter-clockwise`;
  const b = boundaryLoop(level, n);
  if (b.error) return b.error;
  const used = new Uint8Array(n);
  let vertexCount = 0;
  for (const v of level) if (!used[v]++) vertexCount++;
  // Each interior edge is two directed edges, each boundary edge one.
  const edges = (b.keys.length + b.loop.length) / 2;
  const euler = vertexCount - edges + level.length / 3;
  if (euler !== 1) return `not a disk: Euler characteristic ${euler}`;
  // One component: union-find over the triangles' edges.
  const parent = new Int32Array(n).map((_, i) => i);
  const find = (v) => {
    while (parent[v] !== v) {
      parent[v] = parent[parent[v]];
      v = parent[v];
    }
    return v;
  };
  for (let t = 0; t < level.length; t += 3) {
    parent[find(level[t])] = find(level[t + 1]);
    parent[find(level[t + 1])] = find(level[t + 2]);
  }
  const root = find(level[0]);
  for (const v of level) if (find(v) !== root) return 'more than one component';
  if (!simple(b.loop, positions, stride, o)) return 'boundary is not a simple polygon';
  const base = levelZero(input, n, o);
  if (input.keepBoundary) {
    if (!sameCycle(b.loop, base.loop)) return 'boundary vertex cycle differs from level 0';
  } else if (!sameCycle(corners(b.loop, o), base.corners)) {
    return 'boundary corners differ from level 0';
  }
  const area = twiceArea(level, positions, stride);
  const area0 = base.area;
  if (Math.abs(area - area0) > 1e-9 * Math.abs(area0)) return `area ${area / 2} differs from level 0's ${area0 / 2}`;
  if (previous) {
    const before = new Uint8Array(n);
    for (const v of previous) before[v] = 1;
    for (const v of level) if (!before[v]) return `vertex ${v} is not in the previous level`;
  }
  for (const p of input.pinned ?? []) if (!used[p]) return `pinned vertex ${p} is missing`;
  const pe = input.pinnedEdges ?? [];
  for (let i = 0; i + 1 < pe.length; i += 2) {
    const a = pe[i],
      c = pe[i + 1];
    if (!b.has(a * n + c) && !b.has(c * n + a)) return `pinned edge (${a}, ${c}) is missing`;
  }
  return '';
}

/** The triangle of `level` containing (x, y), by brute force (closed triangles), or null. */
export function bruteForceLocate(positions, stride, level, x, y) {
  for (let t = 0; t < level.length; t += 3) {
    const a = level[t] * stride,
      b = level[t + 1] * stride,
      c = level[t + 2] * stride;
    const ax = positions[a],
      ay = positions[a + 1],
      bx = positions[b],
      by = positions[b + 1];
    const cx = positions[c],
      cy = positions[c + 1];
    // Bounding box first: almost every triangle is rejected without a predicate.
    if (x < Math.min(ax, bx, cx) || x > Math.max(ax, bx, cx) || y < Math.min(ay, by, cy) || y > Math.max(ay, by, cy))
      continue;
    if (orient(ax, ay, bx, by, x, y) >= 0 && orient(bx, by, cx, cy, x, y) >= 0 && orient(cx, cy, ax, ay, x, y) >= 0)
      return [level[t], level[t + 1], level[t + 2]];
  }
  return null;
}
