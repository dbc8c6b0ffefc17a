// Distances between two triangle meshes over the same vertex buffer, one metric for every tool:
// points sampled on each surface (area-weighted, seeded) plus the input's used vertices, each
// point's distance to the closest point of the other surface (closest-point.mjs).
//
//   Hausdorff = the largest distance over the points of both directions (samples, input vertices),
//               each direction's farthest samples then climbed to the local maximum within their
//               triangle (random samples alone find a surface's farthest spot slowly: Fuji's 1%
//               level, level to input, gave 0.62%, 0.86%, 0.94% of the diagonal at 50k, 100k, 200k
//               samples, and 0.92% at each count once climbed);
//   RMS       = sqrt(mean of the squared distances of the area-weighted samples of both directions,
//               pooled; as many samples on each side): vertices are left out of it, their density
//               follows the tessellation, not the area.
// `vertexMax` is the input-to-level direction over the input's used vertices only: what our
// stats.maxError bounds.

import { createRng } from '../lib/random.js';
import { closestPointTree } from './closest-point.mjs';

/** The distinct vertex ids the triangles use, ascending. */
export function usedVertices(indices) {
  const used = new Uint8Array(indices.reduce((m, v) => (v > m ? v : m), 0) + 1);
  for (const v of indices) used[v] = 1;
  const out = [];
  for (let v = 0; v < used.length; v++) if (used[v]) out.push(v);
  return Uint32Array.from(out);
}

/** The diagonal of the bounding box of the vertices the triangles use. */
export function boundingDiagonal(positions, indices) {
  const lo = [Infinity, Infinity, Infinity],
    hi = [-Infinity, -Infinity, -Infinity];
  for (const v of usedVertices(indices)) {
    for (let i = 0; i < 3; i++) {
      lo[i] = Math.min(lo[i], positions[3 * v + i]);
      hi[i] = Math.max(hi[i], positions[3 * v + i]);
    }
  }
  return Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

/**
 * `count` points uniformly distributed over the surface's area: { points (x, y, z each), triangle
 * (each point's), weights (its barycentric weights of the triangle's second and third corners) }.
 */
export function samplePoints(positions, indices, count, seed) {
  const triangles = indices.length / 3;
  const cumulative = new Float64Array(triangles);
  let total = 0;
  for (let t = 0; t < triangles; t++) {
    const a = 3 * indices[3 * t],
      b = 3 * indices[3 * t + 1],
      c = 3 * indices[3 * t + 2];
    const ux = positions[b] - positions[a],
      uy = positions[b + 1] - positions[a + 1],
      uz = positions[b + 2] - positions[a + 2];
    const vx = positions[c] - positions[a],
      vy = positions[c + 1] - positions[a + 1],
      vz = positions[c + 2] - positions[a + 2];
    total += 0.5 * Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
    cumulative[t] = total;
  }
  const rng = createRng(seed);
  // The area positions in ascending order: the points come out in triangle order, and neighbouring
  // queries then walk the same parts of the trees (several times faster than a random order).
  const targets = Float64Array.from({ length: count }, () => rng() * total).sort();
  const points = new Float64Array(3 * count),
    triangle = new Uint32Array(count),
    weights = new Float64Array(2 * count);
  for (let k = 0; k < count; k++) {
    const target = targets[k];
    let lo = 0,
      hi = triangles - 1;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (cumulative[mid] > target) hi = mid;
      else lo = mid + 1;
    }
    const s = Math.sqrt(rng()),
      r = rng();
    const wa = 1 - s,
      wb = s * (1 - r),
      wc = s * r;
    const a = 3 * indices[3 * lo],
      b = 3 * indices[3 * lo + 1],
      c = 3 * indices[3 * lo + 2];
    for (let i = 0; i < 3; i++)
      points[3 * k + i] = wa * positions[a + i] + wb * positions[b + i] + wc * positions[c + i];
    triangle[k] = lo;
    weights[2 * k] = wb;
    weights[2 * k + 1] = wc;
  }
  return { points, triangle, weights };
}

/** { max, sumSq, count, distSq (each point's) } of the distances from the points to the tree's surface. */
function distancesFromPoints({ points }, tree) {
  let maxSq = 0,
    sumSq = 0;
  const count = points.length / 3;
  const distSq = new Float64Array(count);
  for (let k = 0; k < count; k++) {
    const d = (distSq[k] = tree.distanceSq(points[3 * k], points[3 * k + 1], points[3 * k + 2]));
    if (d > maxSq) maxSq = d;
    sumSq += d;
  }
  return { max: Math.sqrt(maxSq), sumSq, count, distSq };
}

// How many of a direction's farthest samples are climbed (the farthest of each triangle only: two
// in one triangle climb to the same spot), and the climb's steps in barycentric weights: from an
// eighth of the triangle down to 2^-12 of it, six directions at each.
const CLIMBED = 64;
const FIRST_STEP = 1 / 8,
  LAST_STEP = 1 / 4096;
const DIRECTIONS = [
  [1, 0],
  [-1, 0],
  [0, 1],
  [0, -1],
  [1, -1],
  [-1, 1],
];

/**
 * The farthest samples of the CLIMBED triangles whose farthest samples are farthest, looked for
 * among the 16 * CLIMBED farthest samples (a numeric sort finds their cut-off; sorting every
 * sample by a comparator would cost more than the queries).
 */
function farthestPerTriangle(sample, distSq) {
  const cutoff = Float64Array.from(distSq).sort()[Math.max(0, distSq.length - 16 * CLIMBED)];
  const byDistance = [];
  for (let k = 0; k < distSq.length; k++) if (distSq[k] >= cutoff) byDistance.push(k);
  byDistance.sort((p, q) => distSq[q] - distSq[p]);
  const chosen = [],
    seen = new Set();
  for (const k of byDistance) {
    if (chosen.length === CLIMBED) break;
    if (seen.has(sample.triangle[k])) continue;
    seen.add(sample.triangle[k]);
    chosen.push(k);
  }
  return chosen;
}

/**
 * The largest distance to the tree's surface found by climbing from the farthest samples
 * (`distances` from distancesFromPoints): each moves within its own triangle while a step away
 * gets farther (a pattern search; it finds the local maximum near the sample, at no less than the
 * sample's own distance).
 */
function climbedMax(positions, indices, sample, distances, tree) {
  let maxSq = distances.max * distances.max;
  for (const k of farthestPerTriangle(sample, distances.distSq)) {
    const t = sample.triangle[k];
    const a = 3 * indices[3 * t],
      b = 3 * indices[3 * t + 1],
      c = 3 * indices[3 * t + 2];
    const at = (u, v, i) =>
      positions[a + i] + u * (positions[b + i] - positions[a + i]) + v * (positions[c + i] - positions[a + i]);
    let u = sample.weights[2 * k],
      v = sample.weights[2 * k + 1],
      best = distances.distSq[k];
    for (let step = FIRST_STEP; step >= LAST_STEP; step /= 2) {
      for (let moved = true; moved;) {
        moved = false;
        for (const [du, dv] of DIRECTIONS) {
          const nu = u + step * du,
            nv = v + step * dv;
          if (nu < 0 || nv < 0 || nu + nv > 1) continue;
          const d = tree.distanceSq(at(nu, nv, 0), at(nu, nv, 1), at(nu, nv, 2));
          if (d > best) {
            best = d;
            u = nu;
            v = nv;
            moved = true;
          }
        }
      }
    }
    if (best > maxSq) maxSq = best;
  }
  return Math.sqrt(maxSq);
}

/**
 * The largest distance from the listed vertices to the tree's surface. Only the maximum is wanted,
 * so a query stops as soon as it finds the vertex closer than the maximum so far (most do at their
 * first leaf).
 */
function distanceFromVertices(positions, vertices, tree) {
  let maxSq = 0;
  for (const v of vertices) {
    const d = tree.distanceSq(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2], maxSq);
    if (d > maxSq) maxSq = d;
  }
  return Math.sqrt(maxSq);
}

/**
 * The input side, computed once per mesh and shared by every level of every tool: its tree, its
 * samples (the same points for every comparison), its used vertices and its diagonal.
 */
export function prepareInput(positions, indices, samples, seed = 1) {
  return {
    positions,
    indices,
    tree: closestPointTree(positions, indices),
    sample: samplePoints(positions, indices, samples, seed),
    vertices: usedVertices(indices),
    diagonal: boundingDiagonal(positions, indices),
    samples,
  };
}

/**
 * Distances between the input and one simplified mesh (an index buffer into the input's
 * positions), in the input's units: { hausdorff, rms, vertexMax, toLevel: { max, rms },
 * toInput: { max, rms } } (toLevel: input points -> level, toInput: level points -> input).
 */
export function surfaceDistance(input, levelIndices, seed = 2) {
  const { positions } = input;
  const tree = closestPointTree(positions, levelIndices);
  const forward = distancesFromPoints(input.sample, tree);
  const vertexMax = distanceFromVertices(positions, input.vertices, tree);
  // The level's own vertices are not queried: every tool here (ours, meshopt simplify) returns
  // index buffers into the input's vertices, which lie on the input at distance 0.
  const levelSample = samplePoints(positions, levelIndices, input.samples, seed);
  const backward = distancesFromPoints(levelSample, input.tree);
  const toLevel = {
    max: Math.max(climbedMax(positions, input.indices, input.sample, forward, tree), vertexMax),
    rms: Math.sqrt(forward.sumSq / forward.count),
  };
  const toInput = {
    max: climbedMax(positions, levelIndices, levelSample, backward, input.tree),
    rms: Math.sqrt(backward.sumSq / backward.count),
  };
  return {
    hausdorff: Math.max(toLevel.max, toInput.max),
    rms: Math.sqrt((forward.sumSq + backward.sumSq) / (forward.count + backward.count)),
    vertexMax,
    toLevel,
    toInput,
  };
}
