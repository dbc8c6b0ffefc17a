// Refinement of a coarse tile by DEM samples (docs/tiles.md "Coarse tiles"). A parent is simplified
// against its children's vertices only, so between them the DEM can stand further from its surface
// than the level's budget. One pass measures every triangle against the DEM; then each triangle
// above the target gets its worst sample inserted (splitting it, or the two triangles sharing the
// edge the sample lies on), and only the triangles that changed are measured again, until every
// triangle is within the target. Only interior samples are inserted: a border sample's error is the
// edge rule's, within the target by construction.

import { measureError } from './measure.js';

const orient = (ax, ay, bx, by, cx, cy) => (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);

// twin[h]: the half-edge opposite half-edge h = 3t + e (from corner e to corner e + 1 of triangle
// t), or -1 on the border. Found through each vertex's outgoing half-edges (counting sort).
function twins(tris, triangleCount, vertexCount) {
  const halfEdges = 3 * triangleCount;
  const start = new Int32Array(vertexCount + 1);
  for (let h = 0; h < halfEdges; h++) start[tris[h] + 1]++;
  for (let v = 0; v < vertexCount; v++) start[v + 1] += start[v];
  const out = new Int32Array(halfEdges);
  const fill = start.slice(0, vertexCount);
  for (let h = 0; h < halfEdges; h++) out[fill[tris[h]]++] = h;
  const next = (h) => h - (h % 3) + (((h % 3) + 1) % 3);
  const twin = new Int32Array(halfEdges).fill(-1);
  for (let h = 0; h < halfEdges; h++) {
    if (twin[h] >= 0) continue;
    const a = tris[h];
    const b = tris[next(h)];
    for (let k = start[b]; k < start[b + 1]; k++) {
      const g = out[k];
      if (tris[next(g)] === a) {
        twin[h] = g;
        twin[g] = h;
        break;
      }
    }
  }
  return twin;
}

/** Growable Int32 storage for triangles and their half-edge twins. */
export class Triangles {
  constructor(indices, vertexCount) {
    this.count = indices.length / 3;
    this.tris = new Int32Array(3 * Math.ceil(Math.max(16, indices.length * 1.25) / 3)); // room to grow, whole triangles
    this.tris.set(indices);
    this.twin = new Int32Array(this.tris.length);
    this.twin.set(twins(this.tris, this.count, vertexCount));
  }

  add(a, b, c) {
    if (3 * this.count + 3 > this.tris.length) {
      const grow = (old) => {
        const next = new Int32Array(old.length * 2);
        next.set(old);
        return next;
      };
      this.tris = grow(this.tris);
      this.twin = grow(this.twin);
    }
    const t = this.count++;
    this.set(t, a, b, c);
    return t;
  }

  set(t, a, b, c) {
    this.tris[3 * t] = a;
    this.tris[3 * t + 1] = b;
    this.tris[3 * t + 2] = c;
  }

  link(h, g) {
    this.twin[h] = g;
    if (g >= 0) this.twin[g] = h;
  }
}

/**
 * Inserts the sample (col, row) of height value, which lies in triangle t (inside it, or inside an
 * edge it shares with another triangle), splitting t (and that other triangle). Nothing happens for
 * a sample on the border, on a vertex, outside t, or next to a triangle marked in touched. Marks and
 * lists (in changed) the triangles it makes or changes; returns whether it inserted.
 */
export function insertSample(T, mesh, t, col, row, value, width, touched, changed) {
  const X = (v) => mesh.cols[v];
  const Y = (v) => -mesh.rows[v];
  const tri = [T.tris[3 * t], T.tris[3 * t + 1], T.tris[3 * t + 2]];
  const px = col,
    py = -row;
  const o = [0, 1, 2].map((e) => orient(X(tri[e]), Y(tri[e]), X(tri[(e + 1) % 3]), Y(tri[(e + 1) % 3]), px, py));
  const zeros = o.filter((v) => v === 0).length;
  if (zeros > 1 || o.some((v) => v < 0)) return false;
  const h0 = 3 * t;
  let other = -1;
  let e = -1;
  if (zeros === 1) {
    e = o.indexOf(0);
    const g = T.twin[h0 + e];
    if (g < 0) return false; // a border edge: its samples are the edge rule's
    other = (g / 3) | 0;
    if (touched[other]) return false;
  }
  const p = mesh.cols.length;
  mesh.cols.push(col);
  mesh.rows.push(row);
  mesh.z.push(value);
  mesh.sample.push(row * width + col);
  if (other < 0) {
    // Inside t = (a, b, c): t = (a, b, p), then (b, c, p) and (c, a, p).
    const [a, b, c] = tri;
    const outBC = T.twin[h0 + 1],
      outCA = T.twin[h0 + 2];
    T.set(t, a, b, p);
    const t1 = T.add(b, c, p);
    const t2 = T.add(c, a, p);
    T.link(3 * t1, outBC);
    T.link(3 * t2, outCA);
    T.link(h0 + 1, 3 * t1 + 2);
    T.link(3 * t1 + 1, 3 * t2 + 2);
    T.link(3 * t2 + 1, h0 + 2);
    changed.push(t, t1, t2);
    touched[t] = touched[t1] = touched[t2] = 1;
    return true;
  }
  // On the edge u -> w of t (opposite corner q); s the other triangle's corner across it.
  const u = tri[e],
    w = tri[(e + 1) % 3],
    q = tri[(e + 2) % 3];
  const g = T.twin[h0 + e];
  const g0 = 3 * other;
  const ge = g - g0; // the other triangle's half-edge w -> u
  const s = T.tris[g0 + ((ge + 2) % 3)];
  const outWQ = T.twin[h0 + ((e + 1) % 3)],
    outQU = T.twin[h0 + ((e + 2) % 3)];
  const outUS = T.twin[g0 + ((ge + 1) % 3)],
    outSW = T.twin[g0 + ((ge + 2) % 3)];
  T.set(t, u, p, q);
  const tA = T.add(p, w, q);
  T.set(other, w, p, s);
  const tB = T.add(p, u, s);
  T.link(h0 + 2, outQU);
  T.link(3 * tA + 1, outWQ);
  T.link(g0 + 2, outSW);
  T.link(3 * tB + 1, outUS);
  T.link(h0, 3 * tB);
  T.link(h0 + 1, 3 * tA + 2);
  T.link(3 * tA, g0);
  T.link(g0 + 1, 3 * tB + 2);
  changed.push(t, tA, other, tB);
  touched[t] = touched[tA] = touched[other] = touched[tB] = 1;
  return true;
}

/**
 * mesh: { cols, rows, z, sample } (plain arrays, grown here) and indices (triangles, counter-
 * clockwise in (col, -row)). Returns { indices, inserted, passes, error, worst } with the error
 * the exact max over the window's valid samples, and where it is ([col, row]).
 */
export async function refineToTarget(mesh, indices, { win, width, read, isValid, target, maxPasses = 64 }) {
  const T = new Triangles(indices, mesh.cols.length);
  let triError = new Float64Array(0);
  let triWorst = new Float64Array(0);
  // Measures the listed triangles (all of them at first) and keeps their max and where it is.
  const measure = async (list) => {
    if (triError.length < T.count) {
      const e = new Float64Array(T.tris.length / 3);
      e.set(triError);
      const w = new Float64Array(T.tris.length);
      w.set(triWorst);
      triError = e;
      triWorst = w;
    }
    const sub = new Int32Array(3 * list.length);
    list.forEach((t, i) => sub.set(T.tris.subarray(3 * t, 3 * t + 3), 3 * i));
    const m = await measureError({
      cols: mesh.cols,
      rows: mesh.rows,
      z: mesh.z,
      indices: sub,
      win,
      read,
      isValid,
      perTriangle: true,
    });
    list.forEach((t, i) => {
      triError[t] = m.triError[i];
      triWorst.set(m.triWorst.subarray(3 * i, 3 * i + 3), 3 * t);
    });
  };
  await measure(Array.from({ length: T.count }, (_, t) => t));

  let inserted = 0;
  let passes = 1;
  while (passes <= maxPasses) {
    const order = [];
    for (let t = 0; t < T.count; t++) if (triError[t] > target) order.push(t);
    if (!order.length) break;
    // Worst first, ties by triangle: the same inserts whatever happened before.
    order.sort((a, b) => triError[b] - triError[a] || a - b);
    const touched = new Uint8Array(T.count + 4 * order.length);
    const changed = [];
    for (const t of order) {
      if (touched[t]) continue;
      if (insertSample(T, mesh, t, triWorst[3 * t], triWorst[3 * t + 1], triWorst[3 * t + 2], width, touched, changed))
        inserted++;
    }
    if (!changed.length) break;
    await measure(changed);
    passes++;
  }
  let error = 0;
  let worst = null;
  for (let t = 0; t < T.count; t++)
    if (triError[t] > error) {
      error = triError[t];
      worst = [triWorst[3 * t], triWorst[3 * t + 1]];
    }
  return {
    indices: Uint32Array.from(T.tris.subarray(0, 3 * T.count)),
    inserted,
    passes,
    error,
    worst,
    triError: triError.slice(0, T.count),
    triWorst: triWorst.slice(0, 3 * T.count),
  };
}
