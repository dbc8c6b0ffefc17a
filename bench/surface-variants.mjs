// Meshes made for testing surface mode on what it was not tuned on: CAD-like parts with sharp
// creases, and messy variants of any mesh (the defects real files carry). Deterministic (seeded).
//
//   cadParts()                boxes and cylinders, each its own closed component, sharp creases
//   withOppositeDuplicates    a share of the triangles repeated with the opposite winding
//   withNonManifoldVertex     a copy of a few triangles glued to the mesh at one vertex
//   withZeroArea              triangles of zero area (repeated positions, collinear corners)
//   manyComponents            a mesh cut into many separate pieces (its vertices split apart)
//   withNoise                 uniform noise on every coordinate, relative to the diagonal

import { createRng } from '../lib/random.js';

function extent(positions) {
  const lo = [Infinity, Infinity, Infinity],
    hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3)
    for (let k = 0; k < 3; k++) {
      lo[k] = Math.min(lo[k], positions[i + k]);
      hi[k] = Math.max(hi[k], positions[i + k]);
    }
  return { lo, hi, diagonal: Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) };
}

/** A box as a closed grid of n x n cells per face, centred at c, half-sizes h. */
function box(out, c, h, n) {
  const base = out.positions.length / 3;
  const ids = new Map();
  const vertex = (x, y, z) => {
    const key = `${x},${y},${z}`;
    if (!ids.has(key)) {
      ids.set(key, base + ids.size);
      out.positions.push(
        c[0] + h[0] * ((2 * x) / n - 1),
        c[1] + h[1] * ((2 * y) / n - 1),
        c[2] + h[2] * ((2 * z) / n - 1),
      );
    }
    return ids.get(key);
  };
  // Each face: axis a fixed at 0 or n, the other two (u, v) running, wound outwards.
  for (let a = 0; a < 3; a++)
    for (const side of [0, n]) {
      const u = (a + 1) % 3,
        v = (a + 2) % 3;
      const at = (i, j) => {
        const p = [0, 0, 0];
        ((p[a] = side), (p[u] = i), (p[v] = j));
        return vertex(p[0], p[1], p[2]);
      };
      for (let i = 0; i < n; i++)
        for (let j = 0; j < n; j++) {
          const q = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
          if (side === n) out.indices.push(q[0], q[1], q[2], q[0], q[2], q[3]);
          else out.indices.push(q[0], q[2], q[1], q[0], q[3], q[2]);
        }
    }
}

/** A closed cylinder along z: `around` segments, `rings` rings, capped with a fan of rings. */
function cylinder(out, c, r, halfHeight, around, rings) {
  const base = out.positions.length / 3;
  const ring = (k) => base + k * around;
  for (let k = 0; k <= rings; k++)
    for (let i = 0; i < around; i++) {
      const t = (2 * Math.PI * i) / around;
      out.positions.push(
        c[0] + r * Math.cos(t),
        c[1] + r * Math.sin(t),
        c[2] - halfHeight + (2 * halfHeight * k) / rings,
      );
    }
  for (let k = 0; k < rings; k++)
    for (let i = 0; i < around; i++) {
      const a = ring(k) + i,
        b = ring(k) + ((i + 1) % around),
        c2 = ring(k + 1) + ((i + 1) % around),
        d = ring(k + 1) + i;
      out.indices.push(a, b, c2, a, c2, d);
    }
  // Caps: concentric rings down to a centre, so the flat caps have interior vertices.
  for (const [k, sign] of [
    [0, -1],
    [rings, 1],
  ]) {
    const z = c[2] + sign * halfHeight;
    let outer = Array.from({ length: around }, (_, i) => ring(k) + i);
    for (const f of [0.66, 0.33]) {
      const inner = [];
      for (let i = 0; i < around; i++) {
        const t = (2 * Math.PI * i) / around;
        inner.push(out.positions.length / 3);
        out.positions.push(c[0] + f * r * Math.cos(t), c[1] + f * r * Math.sin(t), z);
      }
      for (let i = 0; i < around; i++) {
        const a = outer[i],
          b = outer[(i + 1) % around],
          c2 = inner[(i + 1) % around],
          d = inner[i];
        if (sign > 0) out.indices.push(a, b, c2, a, c2, d);
        else out.indices.push(a, c2, b, a, d, c2);
      }
      outer = inner;
    }
    const centre = out.positions.length / 3;
    out.positions.push(c[0], c[1], z);
    for (let i = 0; i < around; i++) {
      const a = outer[i],
        b = outer[(i + 1) % around];
      if (sign > 0) out.indices.push(a, b, centre);
      else out.indices.push(b, a, centre);
    }
  }
}

/** Boxes and cylinders of several sizes and tessellations: a CAD-like assembly, many creases. */
export function cadParts() {
  const out = { positions: [], indices: [] };
  box(out, [0, 0, 0], [2, 1, 0.5], 24);
  box(out, [0, 0, 1.2], [0.6, 0.6, 0.7], 16);
  box(out, [3.5, 0, 0], [0.8, 0.8, 0.8], 20);
  cylinder(out, [-3, 0, 0], 0.8, 1, 64, 24);
  cylinder(out, [0, 2.5, 0], 0.4, 1.5, 40, 40);
  cylinder(out, [3.5, 2.5, 0], 1.2, 0.3, 96, 6);
  return { positions: Float32Array.from(out.positions), indices: Uint32Array.from(out.indices) };
}

/** Every `every`-th triangle repeated with the opposite winding. */
export function withOppositeDuplicates({ positions, indices }, every = 50) {
  const out = Array.from(indices);
  for (let t = 0; t < indices.length; t += 3 * every) out.push(indices[t], indices[t + 2], indices[t + 1]);
  return { positions, indices: Uint32Array.from(out) };
}

/** A copy of `count` triangles round one vertex, moved off the surface and glued at that vertex. */
export function withNonManifoldVertex({ positions, indices }, count = 40) {
  const p = Array.from(positions),
    out = Array.from(indices);
  const anchor = indices[0];
  const { diagonal } = extent(positions);
  const copies = new Map();
  const copy = (v) => {
    if (v === anchor) return anchor;
    if (!copies.has(v)) {
      copies.set(v, p.length / 3);
      p.push(
        positions[3 * v] + 0.02 * diagonal,
        positions[3 * v + 1] + 0.03 * diagonal,
        positions[3 * v + 2] + 0.05 * diagonal,
      );
    }
    return copies.get(v);
  };
  // Triangles near the anchor (by index order, which follows the scan in most files) moved off.
  for (let t = 0, n = 0; t < indices.length && n < count; t += 3, n++)
    out.push(copy(indices[t]), copy(indices[t + 1]), copy(indices[t + 2]));
  return { positions: Float32Array.from(p), indices: Uint32Array.from(out) };
}

/** One triangle in `every` gets a zero-area twin: a triangle on one of its edges, corners repeated in position. */
export function withZeroArea({ positions, indices }, every = 100) {
  const p = Array.from(positions),
    out = Array.from(indices);
  for (let t = 0; t < indices.length; t += 3 * every) {
    const a = indices[t],
      b = indices[t + 1];
    // A new vertex at a's position: the triangle (a, b, a') has no area, and a' is an isolated sliver.
    const copy = p.length / 3;
    p.push(positions[3 * a], positions[3 * a + 1], positions[3 * a + 2]);
    out.push(b, a, copy);
  }
  return { positions: Float32Array.from(p), indices: Uint32Array.from(out) };
}

/** The mesh cut into pieces: each triangle's vertices are duplicated per piece, pieces by position cells. */
export function manyComponents({ positions, indices }, cells = 4) {
  const { lo, hi } = extent(positions);
  const cellOf = (v) => {
    let key = 0;
    for (let k = 0; k < 3; k++)
      key =
        key * cells + Math.min(cells - 1, Math.floor((cells * (positions[3 * v + k] - lo[k])) / (hi[k] - lo[k] || 1)));
    return key;
  };
  const p = [],
    out = [];
  const ids = new Map();
  for (let t = 0; t < indices.length; t += 3) {
    const piece = cellOf(indices[t]);
    for (let k = 0; k < 3; k++) {
      const v = indices[t + k],
        key = piece * (positions.length / 3) + v;
      if (!ids.has(key)) {
        ids.set(key, p.length / 3);
        p.push(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
      }
      out.push(ids.get(key));
    }
  }
  return { positions: Float32Array.from(p), indices: Uint32Array.from(out) };
}

/** Uniform noise of up to ±amplitude × the diagonal on every coordinate. */
export function withNoise({ positions, indices }, amplitude, seed = 7) {
  const random = createRng(seed);
  const { diagonal } = extent(positions);
  return { positions: Float32Array.from(positions, (x) => x + amplitude * diagonal * (2 * random() - 1)), indices };
}
