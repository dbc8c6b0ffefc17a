// Figures the page shows next to the theory, computed in the worker from the built levels.

/** Vertices where the outer boundary of the triangulation turns (straight-run vertices excluded). */
export function boundaryCorners(positions, indices) {
  // A boundary edge is a directed edge a->b whose reverse b->a is in no triangle. Outgoing edges are
  // kept per vertex in compressed rows (no hash map: this runs on meshes of millions of triangles).
  const n = positions.length / 3;
  const start = new Uint32Array(n + 1);
  for (let i = 0; i < indices.length; i++) start[indices[i] + 1]++;
  for (let v = 0; v < n; v++) start[v + 1] += start[v];
  const fill = start.slice(0, n);
  const target = new Uint32Array(indices.length);
  for (let i = 0; i < indices.length; i += 3) {
    for (let e = 0; e < 3; e++) target[fill[indices[i + e]]++] = indices[i + ((e + 1) % 3)];
  }
  const hasEdge = (a, b) => {
    for (let k = start[a]; k < start[a + 1]; k++) if (target[k] === b) return true;
    return false;
  };
  // On a disk every boundary vertex has one boundary edge out and one in.
  const next = new Int32Array(n).fill(-1),
    prev = new Int32Array(n).fill(-1);
  for (let a = 0; a < n; a++) {
    for (let k = start[a]; k < start[a + 1]; k++) {
      const b = target[k];
      if (!hasEdge(b, a)) {
        next[a] = b;
        prev[b] = a;
      }
    }
  }
  let corners = 0;
  for (let v = 0; v < n; v++) {
    const p = prev[v],
      q = next[v];
    if (p < 0 || q < 0) continue;
    const ux = positions[3 * p] - positions[3 * v],
      uy = positions[3 * p + 1] - positions[3 * v + 1];
    const wx = positions[3 * q] - positions[3 * v],
      wy = positions[3 * q + 1] - positions[3 * v + 1];
    if (ux * wy - uy * wx !== 0) corners++;
  }
  return corners;
}

/** Number of distinct vertices the triangles use. */
export function usedVertexCount(indices, vertexTotal) {
  const seen = new Uint8Array(vertexTotal);
  let count = 0;
  for (const v of indices)
    if (!seen[v]) {
      seen[v] = 1;
      count++;
    }
  return count;
}

/**
 * For each level: how many pinned vertices and pinned edges it contains. The library promises all of
 * them at every level; the page checks rather than trusts.
 */
export function pinPresence(levels, vertexTotal, pinned, pinnedEdges) {
  const pinnedMark = new Uint8Array(vertexTotal);
  for (const v of pinned) pinnedMark[v] = 1;
  const wanted = new Set();
  for (let i = 0; i < pinnedEdges.length; i += 2) {
    const a = pinnedEdges[i],
      b = pinnedEdges[i + 1];
    wanted.add(Math.min(a, b) * 4294967296 + Math.max(a, b));
  }
  const perLevel = [];
  const present = new Uint8Array(vertexTotal);
  for (const indices of levels) {
    present.fill(0);
    const edgesFound = new Set();
    for (let i = 0; i < indices.length; i += 3) {
      for (let e = 0; e < 3; e++) {
        const a = indices[i + e],
          b = indices[i + ((e + 1) % 3)];
        present[a] = 1;
        if (wanted.size && pinnedMark[a] && pinnedMark[b]) {
          const k = Math.min(a, b) * 4294967296 + Math.max(a, b);
          if (wanted.has(k)) edgesFound.add(k);
        }
      }
    }
    let vertices = 0;
    for (const v of pinned) vertices += present[v];
    perLevel.push({ vertices, edges: edgesFound.size });
  }
  return perLevel;
}
