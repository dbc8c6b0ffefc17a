// Refinement of a coarse tile's input by DEM samples (docs/tiles.md "Coarse tiles"). A parent's
// input is its children's vertices; dropping the border samples its coarser edge rule leaves out
// can raise the error next to the border above the level's budget (the children placed their
// interior vertices around those border samples). Each pass measures every triangle against the
// DEM and inserts the worst sample of each triangle above the target, splitting that triangle (or
// the two sharing the edge it lies on). Only interior samples are inserted: a border sample's error
// is the edge rule's, within the target by construction.

import { measureError } from './measure.js';

const orient = (ax, ay, bx, by, cx, cy) => (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);

/**
 * mesh: { cols, rows, z, sample } (plain arrays, grown here) and indices (triangles, counter-
 * clockwise in (col, -row)). Returns { indices, inserted, passes, error } with the error measured in
 * the last pass.
 */
export async function refineToTarget(mesh, indices, { win, width, read, isValid, target, maxPasses = 40 }) {
  let tris = Array.from(indices);
  let inserted = 0;
  let passes = 0;
  let error = 0;
  for (;;) {
    const m = await measureError({ cols: mesh.cols, rows: mesh.rows, z: mesh.z, indices: tris, win, read, isValid, perTriangle: true });
    error = m.error;
    passes++;
    if (error <= target || passes > maxPasses) break;
    const triangleCount = tris.length / 3;
    let edgeOf = null; // directed edge -> triangle, made when a sample on an edge first needs it
    const ek = (a, b) => a * 4294967296 + b;
    const across = (a, b) => {
      if (!edgeOf) {
        edgeOf = new Map();
        for (let t = 0; t < triangleCount; t++)
          for (let e = 0; e < 3; e++) edgeOf.set(ek(tris[3 * t + e], tris[3 * t + ((e + 1) % 3)]), t);
      }
      return edgeOf.get(ek(a, b));
    };
    const touched = new Uint8Array(triangleCount);
    const order = [];
    for (let t = 0; t < triangleCount; t++) if (m.triError[t] > target) order.push(t);
    // Worst first, ties by triangle: the same inserts whatever happened before.
    order.sort((a, b) => m.triError[b] - m.triError[a] || a - b);
    const X = (v) => mesh.cols[v];
    const Y = (v) => -mesh.rows[v];
    let added = 0;
    for (const t of order) {
      if (touched[t]) continue;
      const col = m.triWorst[3 * t];
      const row = m.triWorst[3 * t + 1];
      const value = m.triWorst[3 * t + 2];
      const [a, b, c] = [tris[3 * t], tris[3 * t + 1], tris[3 * t + 2]];
      const px = col, py = -row;
      const o = [orient(X(a), Y(a), X(b), Y(b), px, py), orient(X(b), Y(b), X(c), Y(c), px, py), orient(X(c), Y(c), X(a), Y(a), px, py)];
      const zeros = o.filter((v) => v === 0).length;
      if (zeros > 1 || o.some((v) => v < 0)) continue;
      const p = mesh.cols.length;
      const addVertex = () => {
        mesh.cols.push(col);
        mesh.rows.push(row);
        mesh.z.push(value);
        mesh.sample.push(row * width + col);
      };
      if (zeros === 0) {
        addVertex();
        tris[3 * t + 2] = p; // (a, b, p)
        tris.push(b, c, p, c, a, p);
        touched[t] = 1;
        added++;
        continue;
      }
      // On an edge (u, w) of t: split t and the triangle across that edge.
      const e = o.indexOf(0);
      const tri = [a, b, c];
      const u = tri[e], w = tri[(e + 1) % 3], opp = tri[(e + 2) % 3];
      const other = across(w, u);
      if (other === undefined || touched[other]) continue; // a border edge, or already split
      const d = [tris[3 * other], tris[3 * other + 1], tris[3 * other + 2]].find((v) => v !== u && v !== w);
      addVertex();
      tris[3 * t] = u, tris[3 * t + 1] = p, tris[3 * t + 2] = opp;
      tris.push(p, w, opp);
      tris[3 * other] = w, tris[3 * other + 1] = p, tris[3 * other + 2] = d;
      tris.push(p, u, d);
      touched[t] = touched[other] = 1;
      added++;
    }
    inserted += added;
    if (!added) break;
  }
  return { indices: Uint32Array.from(tris), inserted, passes, error };
}
