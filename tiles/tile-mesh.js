// One tile's mesh from a triangulated window (docs/tiles.md "Building a tile"): the border samples
// the edge rule drops are contracted along the border first, then the interior is simplified by a
// hierarchy build that keeps the whole border, and cut at an error bound.
//
// At the finest level the input is the full grid, so the build's exact error covers every sample.
// A coarse tile's input is its children's simplified meshes: the build's error then covers only
// their vertices, and the parent job (tiles/tile-jobs.js) refines its cut against the DEM.

function localPositions(cols, rows, z, win) {
  // Local integer coordinates: x east, y north (the window's first row at y = 0), so that the exact
  // predicates see small integers; z the height.
  const n = cols.length;
  const positions = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    positions[3 * i] = cols[i] - win.col0;
    positions[3 * i + 1] = win.row0 - rows[i];
    positions[3 * i + 2] = z[i];
  }
  return positions;
}

/** The index of value in the increasing array sorted, by binary search; -1 if it is not there. */
export function indexInSorted(sorted, value) {
  let lo = 0,
    hi = sorted.length - 1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (sorted[mid] === value) return mid;
    if (sorted[mid] < value) lo = mid + 1;
    else hi = mid - 1;
  }
  return -1;
}

/**
 * cols, rows, z: per local vertex; indices: a triangulation of the window over them; drop: local ids
 * of border vertices to contract away; pinned: local ids to keep; maxError: the bound the
 * simplification goes to. Returns { indices (the simplified mesh), error (its error against the
 * vertices it was given), contractFailures }. maxDegree: the build's (undefined: its default).
 */
export function buildWindow(lod, { cols, rows, z, indices, drop, pinned, win, maxError, maxDegree }) {
  const positions = localPositions(cols, rows, z, win);
  let current = indices;
  let contractFailures = 0;
  if (drop.length) {
    const t = new lod.Triangulation(positions, indices, { stride: 3, keepBoundary: false });
    try {
      // One that cannot go yet (its star not seen from either border neighbour) gets another chance
      // after the others.
      let pending = Array.from(drop);
      for (let pass = 0; pass < 4 && pending.length; pass++) {
        const failed = [];
        for (const v of pending) {
          try {
            t.contract(v);
          } catch {
            failed.push(v);
          }
        }
        const stuck = failed.length === pending.length;
        pending = failed;
        if (stuck) break;
      }
      contractFailures = pending.length;
      current = t.indices();
    } finally {
      t.delete();
    }
  }
  // Rounds cheapest first, none dearer than the bound, until none is left (Options.maxError): the
  // coarsest level is the mesh at the bound, and no rounds run past it to be cut away again.
  const hierarchy = lod.buildHierarchy(positions, current, {
    stride: 3,
    keepBoundary: true,
    pinned: Uint32Array.from(pinned),
    maxError,
    stopFraction: 0,
    maxDegree,
  });
  try {
    const last = hierarchy.levelCount - 1;
    return { indices: hierarchy.level(last).indices, error: hierarchy.stats.maxError[last], contractFailures };
  } finally {
    hierarchy.delete();
  }
}

/**
 * The tile as handed out: vertices sorted by sample id, triangles over them, and each edge's vertices
 * as positions in `samples` in order along the edge.
 */
export function compactTile({ level, x, y, win, width, localSample, localZ, indices, edgeSamples }) {
  const n = localSample.length;
  const remap = new Int32Array(n).fill(-1);
  const order = [];
  for (const v of indices)
    if (remap[v] < 0) {
      remap[v] = 0;
      order.push(v);
    }
  order.sort((a, b) => localSample[a] - localSample[b]);
  const samples = new Uint32Array(order.length);
  const heights = new Float64Array(order.length);
  order.forEach((v, i) => {
    samples[i] = localSample[v];
    heights[i] = localZ[v];
    remap[v] = i;
  });
  const out = new Uint32Array(indices.length);
  for (let i = 0; i < indices.length; i++) out[i] = remap[indices[i]];
  const positionOf = (sample) => indexInSorted(samples, sample);
  const edges = {};
  for (const side of ['west', 'south', 'east', 'north']) {
    const list = edgeSamples[side];
    const e = new Uint32Array(list.length);
    for (let i = 0; i < list.length; i++) {
      const p = positionOf(list[i]);
      if (p < 0)
        throw new Error(`tile ${level}/${x}/${y}: edge vertex ${list[i]} (${side}) is not a vertex of the tile`);
      e[i] = p;
    }
    edges[side] = e;
  }
  return { level, x, y, window: win, width, samples, heights, indices: out, edges };
}
