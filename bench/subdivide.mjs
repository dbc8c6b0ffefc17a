// One step of Loop subdivision: every triangle split into four at its edge midpoints, then the
// midpoints and the old vertices moved by Loop's masks (a smooth surface, not the flat 4-split,
// so a simplifier cannot get back to the input's own triangles at no error).
//
//   edge vertex, interior edge (two triangles, opposite corners c, d): 3/8 (a + b) + 1/8 (c + d)
//   edge vertex, any other edge (boundary, or in more than two triangles): (a + b) / 2
//   old vertex, interior (valence k): (1 - k beta) v + beta * sum of neighbours,
//     beta = 3/16 for k = 3, else 3 / (8k) (Warren's weights)
//   old vertex on exactly one boundary run (two boundary neighbours b1, b2): 3/4 v + 1/8 (b1 + b2)
//   any other old vertex (a corner of several runs, or on a non-manifold edge): kept in place
// Vertices no triangle uses keep their ids and positions (still unused). Orientation is kept.

/** Returns { positions: Float32Array, indices: Uint32Array } with four times the triangles. */
export function loopSubdivide(positions, indices) {
  const n = positions.length / 3;
  const key = (a, b) => (a < b ? a * n + b : b * n + a);
  // Edge -> { id (new vertex), uses, opposite corners }.
  const edges = new Map();
  const addEdge = (a, b, opposite) => {
    const k = key(a, b);
    let e = edges.get(k);
    if (!e) edges.set(k, (e = { a, b, uses: 0, opposite: [] }));
    e.uses++;
    e.opposite.push(opposite);
    return e;
  };
  const triangleEdges = [];
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t],
      b = indices[t + 1],
      c = indices[t + 2];
    triangleEdges.push(addEdge(a, b, c), addEdge(b, c, a), addEdge(c, a, b));
  }

  const out = new Float32Array((n + edges.size) * 3);
  const p = (v, i) => positions[3 * v + i];
  // Old vertices: neighbour sums, valences and boundary neighbours.
  const sum = new Float64Array(3 * n),
    valence = new Uint32Array(n),
    special = new Uint8Array(n);
  const boundaryNeighbours = Array.from({ length: n }, () => []);
  let next = n;
  for (const e of edges.values()) {
    e.id = next++;
    for (const [v, w] of [
      [e.a, e.b],
      [e.b, e.a],
    ]) {
      valence[v]++;
      for (let i = 0; i < 3; i++) sum[3 * v + i] += p(w, i);
    }
    if (e.uses === 1) {
      boundaryNeighbours[e.a].push(e.b);
      boundaryNeighbours[e.b].push(e.a);
    } else if (e.uses > 2) {
      special[e.a] = special[e.b] = 1;
    }
    for (let i = 0; i < 3; i++) {
      out[3 * e.id + i] =
        e.uses === 2
          ? 0.375 * (p(e.a, i) + p(e.b, i)) + 0.125 * (p(e.opposite[0], i) + p(e.opposite[1], i))
          : 0.5 * (p(e.a, i) + p(e.b, i));
    }
  }
  for (let v = 0; v < n; v++) {
    const k = valence[v],
      bn = boundaryNeighbours[v];
    for (let i = 0; i < 3; i++) {
      if (k === 0 || special[v] || (bn.length !== 0 && bn.length !== 2)) out[3 * v + i] = p(v, i);
      else if (bn.length === 2) out[3 * v + i] = 0.75 * p(v, i) + 0.125 * (p(bn[0], i) + p(bn[1], i));
      else {
        const beta = k === 3 ? 3 / 16 : 3 / (8 * k);
        out[3 * v + i] = (1 - k * beta) * p(v, i) + beta * sum[3 * v + i];
      }
    }
  }

  const result = new Uint32Array(indices.length * 4);
  for (let t = 0, o = 0; t < indices.length; t += 3) {
    const a = indices[t],
      b = indices[t + 1],
      c = indices[t + 2];
    const ab = triangleEdges[t].id,
      bc = triangleEdges[t + 1].id,
      ca = triangleEdges[t + 2].id;
    result.set([a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca], o);
    o += 12;
  }
  return { positions: out, indices: result };
}
