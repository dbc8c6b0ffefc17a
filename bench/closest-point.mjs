// Distance from a point to a triangle mesh: a bounding-volume hierarchy over the triangles, in flat
// typed arrays. Written for the surface benchmark, which asks some 10^7 of these queries per run:
// three-mesh-bvh's closestPointToPoint (general, through its shapecast callbacks) takes about 10 us
// a query on this machine, this about a tenth of that.
//
// Build: split the triangles at the middle of their centroids' extent along its longest axis (at
// the median when that leaves a side empty), down to LEAF triangles; every triangle's corners are
// copied into leaf order as doubles, so a leaf reads one contiguous run. Query: depth first, nearer
// child first, a subtree skipped when its box is no closer than the best distance so far.

const LEAF = 4;
// Below this depth the split is the median: bounds the depth (and the query stack) for any input.
const MEDIAN_DEPTH = 64;

/** The squared distance from p to the segment from (ax, ay, az) along (ux, uy, uz). */
function segmentDistanceSq(ax, ay, az, ux, uy, uz, px, py, pz) {
  const len = ux * ux + uy * uy + uz * uz;
  const s = len > 0 ? Math.min(1, Math.max(0, ((px - ax) * ux + (py - ay) * uy + (pz - az) * uz) / len)) : 0;
  const dx = px - ax - s * ux,
    dy = py - ay - s * uy,
    dz = pz - az - s * uz;
  return dx * dx + dy * dy + dz * dz;
}

/** The squared distance from p to triangle (a, b, c), all given as coordinates in `t` at `o`. */
function triangleDistanceSq(t, o, px, py, pz) {
  const ax = t[o],
    ay = t[o + 1],
    az = t[o + 2];
  const abx = t[o + 3] - ax,
    aby = t[o + 4] - ay,
    abz = t[o + 5] - az;
  const acx = t[o + 6] - ax,
    acy = t[o + 7] - ay,
    acz = t[o + 8] - az;
  const apx = px - ax,
    apy = py - ay,
    apz = pz - az;
  // Which of the seven regions (three corners, three edges, the face) holds the closest point, from
  // the dot products of p's offsets with the edges (Voronoi regions of the triangle's features).
  const d1 = abx * apx + aby * apy + abz * apz,
    d2 = acx * apx + acy * apy + acz * apz;
  let qx, qy, qz;
  if (d1 <= 0 && d2 <= 0) {
    qx = ax;
    qy = ay;
    qz = az; // corner a
  } else {
    const bpx = apx - abx,
      bpy = apy - aby,
      bpz = apz - abz;
    const d3 = abx * bpx + aby * bpy + abz * bpz,
      d4 = acx * bpx + acy * bpy + acz * bpz;
    const cpx = apx - acx,
      cpy = apy - acy,
      cpz = apz - acz;
    const d5 = abx * cpx + aby * cpy + abz * cpz,
      d6 = acx * cpx + acy * cpy + acz * cpz;
    const vc = d1 * d4 - d3 * d2,
      vb = d5 * d2 - d1 * d6,
      va = d3 * d6 - d5 * d4;
    if (d3 >= 0 && d4 <= d3) {
      qx = ax + abx;
      qy = ay + aby;
      qz = az + abz; // corner b
    } else if (d6 >= 0 && d5 <= d6) {
      qx = ax + acx;
      qy = ay + acy;
      qz = az + acz; // corner c
    } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {
      const s = d1 / (d1 - d3); // edge ab
      qx = ax + s * abx;
      qy = ay + s * aby;
      qz = az + s * abz;
    } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
      const s = d2 / (d2 - d6); // edge ac
      qx = ax + s * acx;
      qy = ay + s * acy;
      qz = az + s * acz;
    } else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
      const s = (d4 - d3) / (d4 - d3 + (d5 - d6)); // edge bc
      qx = ax + abx + s * (acx - abx);
      qy = ay + aby + s * (acy - aby);
      qz = az + abz + s * (acz - abz);
    } else {
      const sum = va + vb + vc; // the face
      if (!(sum > 0)) {
        // A zero-area triangle that rounding let through: it is its three edges.
        return Math.min(
          segmentDistanceSq(ax, ay, az, abx, aby, abz, px, py, pz),
          segmentDistanceSq(ax, ay, az, acx, acy, acz, px, py, pz),
          segmentDistanceSq(ax + abx, ay + aby, az + abz, acx - abx, acy - aby, acz - abz, px, py, pz),
        );
      }
      const v = vb / sum,
        w = vc / sum;
      qx = ax + v * abx + w * acx;
      qy = ay + v * aby + w * acy;
      qz = az + v * abz + w * acz;
    }
  }
  const dx = px - qx,
    dy = py - qy,
    dz = pz - qz;
  return dx * dx + dy * dy + dz * dz;
}

/** The squared distance from p to the box at `o` in `b` (min x, y, z, max x, y, z); 0 inside. */
function boxDistanceSq(b, o, px, py, pz) {
  const dx = Math.max(b[o] - px, 0, px - b[o + 3]);
  const dy = Math.max(b[o + 1] - py, 0, py - b[o + 4]);
  const dz = Math.max(b[o + 2] - pz, 0, pz - b[o + 5]);
  return dx * dx + dy * dy + dz * dz;
}

/**
 * The tree of a triangle list over `positions` (x, y, z per vertex). Returns { distanceSq(x, y, z,
 * stopBelowSq = 0) }: the squared distance to the nearest triangle; with stopBelowSq > 0 the search
 * may stop at any triangle closer than that and return its distance (enough to know that p does
 * not raise a maximum already at sqrt(stopBelowSq)).
 */
export function closestPointTree(positions, indices) {
  const count = indices.length / 3;
  if (!count) throw new Error('closestPointTree: no triangles');
  // Each triangle's box (min x, y, z, max x, y, z) and centroid, read by every level of the build.
  const triBox = new Float64Array(6 * count),
    centroid = new Float64Array(3 * count);
  for (let t = 0; t < count; t++) {
    const a = 3 * indices[3 * t],
      b = 3 * indices[3 * t + 1],
      c = 3 * indices[3 * t + 2];
    for (let i = 0; i < 3; i++) {
      const pa = positions[a + i],
        pb = positions[b + i],
        pc = positions[c + i];
      triBox[6 * t + i] = Math.min(pa, pb, pc);
      triBox[6 * t + 3 + i] = Math.max(pa, pb, pc);
      centroid[3 * t + i] = (pa + pb + pc) / 3;
    }
  }
  const order = Uint32Array.from({ length: count }, (_, t) => t);
  // Nodes: box (6 doubles), and either two children (internal) or a range of `order` (leaf).
  const maxNodes = 2 * count; // a binary tree over `count` nonempty leaves has fewer
  const boxes = new Float64Array(6 * maxNodes);
  const first = new Int32Array(maxNodes); // leaf: first triangle (in order); internal: -1
  const size = new Int32Array(maxNodes); // leaf: triangle count; internal: right child (left = node + 1)
  let nodes = 0;
  const lo = new Float64Array(3),
    hi = new Float64Array(3); // the current run's centroid extent

  const build = (start, end, depth) => {
    const node = nodes++;
    const o = 6 * node;
    boxes.fill(Infinity, o, o + 3);
    boxes.fill(-Infinity, o + 3, o + 6);
    lo.fill(Infinity);
    hi.fill(-Infinity);
    for (let k = start; k < end; k++) {
      const t = order[k];
      for (let i = 0; i < 3; i++) {
        if (triBox[6 * t + i] < boxes[o + i]) boxes[o + i] = triBox[6 * t + i];
        if (triBox[6 * t + 3 + i] > boxes[o + 3 + i]) boxes[o + 3 + i] = triBox[6 * t + 3 + i];
        const m = centroid[3 * t + i];
        if (m < lo[i]) lo[i] = m;
        if (m > hi[i]) hi[i] = m;
      }
    }
    if (end - start <= LEAF) {
      first[node] = start;
      size[node] = end - start;
      return node;
    }
    let axis = 0;
    for (let i = 1; i < 3; i++) if (hi[i] - lo[i] > hi[axis] - lo[axis]) axis = i;
    const middle = (lo[axis] + hi[axis]) / 2;
    let split = start;
    for (let k = start; k < end; k++) {
      if (centroid[3 * order[k] + axis] < middle) {
        const swap = order[k];
        order[k] = order[split];
        order[split] = swap;
        split++;
      }
    }
    if (split === start || split === end || depth >= MEDIAN_DEPTH) {
      // A side empty (centroids equal along the axis), or deep: halve by sorting this run.
      const run = Array.from(order.subarray(start, end)).sort(
        (a, b) => centroid[3 * a + axis] - centroid[3 * b + axis],
      );
      order.set(run, start);
      split = (start + end) >> 1;
    }
    first[node] = -1;
    build(start, split, depth + 1);
    size[node] = build(split, end, depth + 1);
    return node;
  };
  build(0, count, 0);

  // Corners in leaf order: a leaf's triangles are one contiguous run of 9 doubles each.
  const corners = new Float64Array(9 * count);
  for (let k = 0; k < count; k++) {
    for (let c = 0; c < 3; c++) {
      const v = 3 * indices[3 * order[k] + c];
      corners[9 * k + 3 * c] = positions[v];
      corners[9 * k + 3 * c + 1] = positions[v + 1];
      corners[9 * k + 3 * c + 2] = positions[v + 2];
    }
  }

  const stack = new Int32Array(256); // holds at most depth + 1 nodes
  return {
    distanceSq(px, py, pz, stopBelowSq = 0) {
      let best = Infinity,
        top = 0;
      stack[top++] = 0;
      while (top) {
        const node = stack[--top];
        if (boxDistanceSq(boxes, 6 * node, px, py, pz) >= best) continue;
        if (first[node] >= 0) {
          for (let k = first[node], end = k + size[node]; k < end; k++) {
            const d = triangleDistanceSq(corners, 9 * k, px, py, pz);
            if (d < best) best = d;
          }
          if (best < stopBelowSq) return best;
          continue;
        }
        // Nearer child on top of the stack: it is searched first and shrinks `best` for the other.
        const left = node + 1,
          right = size[node];
        const dl = boxDistanceSq(boxes, 6 * left, px, py, pz),
          dr = boxDistanceSq(boxes, 6 * right, px, py, pz);
        if (dl <= dr) {
          stack[top++] = right;
          stack[top++] = left;
        } else {
          stack[top++] = left;
          stack[top++] = right;
        }
      }
      return best;
    },
  };
}
