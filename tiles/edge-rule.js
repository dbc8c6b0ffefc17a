// The edge rule (docs/tiles.md "Edges"): which samples of a tile edge are vertices at a level. Both
// tiles that meet along an edge compute it from that edge's samples alone, by the same deterministic
// steps, so they agree on its vertices without waiting for each other.
//
// A level's edge starts from the union of the finer level's half-edge vertices (all the samples at
// the finest level), and removes vertices cheapest first while the 1D vertical error of the polyline
// stays within the budget, measured against every valid sample of the edge (not only the finer
// level's vertices). Ends (tile corners) and pinned samples are kept. Ties in cost go to the smaller
// position along the edge, which is the smaller sample id on both kinds of edge.

import { MinHeap } from './min-heap.js';

/** Largest |z - line| over the valid samples strictly between positions a < b. */
export function segmentError(z, valid, a, b) {
  const za = z[a];
  const slope = (z[b] - za) / (b - a);
  let worst = 0;
  for (let i = a + 1; i < b; i++) {
    if (valid && !valid[i]) continue;
    const d = Math.abs(z[i] - (za + slope * (i - a)));
    if (d > worst) worst = d;
  }
  return worst;
}

/**
 * z: heights along the edge (positions 0..n), valid: per-sample 1/0 (null: all valid),
 * candidates: sorted positions to start from (must hold 0 and n), keep: positions never removed,
 * budget: the 1D error allowed. Returns { positions: Int32Array (sorted), error }.
 */
export function simplifyEdge(z, valid, candidates, keep, budget) {
  const n = candidates.length;
  const pos = Int32Array.from(candidates);
  if (pos[0] !== 0 || pos[n - 1] !== z.length - 1)
    throw new Error('simplifyEdge: the candidates must include both ends');
  const prev = new Int32Array(n);
  const next = new Int32Array(n);
  for (let i = 0; i < n; i++) {
    prev[i] = i - 1;
    next[i] = i + 1;
  }
  const kept = new Uint8Array(n);
  kept[0] = kept[n - 1] = 1;
  if (keep && keep.size) for (let i = 0; i < n; i++) if (keep.has(pos[i])) kept[i] = 1;
  const removed = new Uint8Array(n);
  const version = new Int32Array(n);
  const heap = new MinHeap();
  const push = (i) => {
    if (kept[i]) return;
    version[i]++;
    heap.push(segmentError(z, valid, pos[prev[i]], pos[next[i]]), pos[i], i, version[i]);
  };
  for (let i = 1; i < n - 1; i++) push(i);
  while (heap.size) {
    const { cost, index, stamp } = heap.pop();
    if (removed[index] || stamp !== version[index]) continue;
    if (cost > budget) break;
    removed[index] = 1;
    const p = prev[index];
    const q = next[index];
    next[p] = q;
    prev[q] = p;
    push(p);
    push(q);
  }
  const out = [];
  for (let i = 0; i !== n; i = next[i]) out.push(pos[i]);
  const positions = Int32Array.from(out);
  let error = 0;
  for (let k = 1; k < positions.length; k++)
    error = Math.max(error, segmentError(z, valid, positions[k - 1], positions[k]));
  return { positions, error };
}

/** Sorted union of two kept-position lists, the second offset by `offset` (the second half-edge). */
export function joinHalves(first, second, offset) {
  const out = Array.from(first);
  for (const p of second) {
    const q = p + offset;
    if (q !== out[out.length - 1]) out.push(q);
  }
  return out;
}
