// An independent validator for surface-mode levels, written for the tests (it shares no code with
// the library). On the caller's vertex ids it counts every defect a level could add -- edges in more
// than two triangles or in two with the same direction, vertices whose triangles form more than one
// fan, duplicate triangles, zero-area triangles (exactly) -- and the invariants a level keeps:
// Euler characteristic, boundary loops, components. The invariants are those of the distinct
// triangles: a further copy of a triangle adds no surface, so a level may keep it or leave it out. A level passes when it has no more defects of
// any kind than the input, the same invariants, only input vertices, and every pin.
import { orient } from './validator.js';

function find(parent, v) {
  while (parent[v] !== v) v = parent[v] = parent[parent[v]];
  return v;
}

const edgeKey = (a, b) => (a < b ? `${a},${b}` : `${b},${a}`);

/** Exactly: the three points are collinear (the cross product's three components are 0). */
function collinear(p, a, b, c) {
  const o = (i, j) => orient(p[3 * a + i], p[3 * a + j], p[3 * b + i], p[3 * b + j], p[3 * c + i], p[3 * c + j]);
  return o(0, 1) === 0 && o(1, 2) === 0 && o(2, 0) === 0;
}

/** Defect counts and invariants of a triangle list over `positions` (x, y, z per vertex). */
export function summarizeSurface(positions, indices) {
  const n = positions.length / 3;
  const triangles = [];
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t],
      b = indices[t + 1],
      c = indices[t + 2];
    if (a !== b && b !== c && a !== c) triangles.push([a, b, c]);
  }
  const s = { nonManifoldEdges: 0, nonManifoldVertices: 0, duplicateTriangles: 0, zeroAreaTriangles: 0 };
  const seen = new Set();
  const edges = new Map(); // key -> [[triangle, forward, a further copy]]
  const used = new Uint8Array(n);
  triangles.forEach((q, t) => {
    const sorted = `${[...q].sort((x, y) => x - y)}`;
    const repeat = seen.has(sorted);
    if (repeat) s.duplicateTriangles++;
    seen.add(sorted);
    if (collinear(positions, q[0], q[1], q[2])) s.zeroAreaTriangles++;
    for (let i = 0; i < 3; i++) {
      const a = q[i],
        b = q[(i + 1) % 3];
      used[a] = 1;
      const key = edgeKey(a, b);
      if (!edges.has(key)) edges.set(key, []);
      edges.get(key).push([t, a < b, repeat]);
    }
  });
  // Corner 3t + i is triangle t at its vertex q[i]; manifold edges join the corners of a fan.
  const corners = Int32Array.from({ length: 3 * triangles.length }, (_, i) => i);
  const cornerOf = (t, v) => 3 * t + triangles[t].indexOf(v);
  const parts = Int32Array.from({ length: n }, (_, i) => i);
  const boundary = Int32Array.from({ length: n }, (_, i) => i);
  const onBoundary = new Uint8Array(n);
  for (const [key, uses] of edges) {
    const [a, b] = key.split(',').map(Number);
    parts[find(parts, a)] = find(parts, b);
    if (uses.filter((use) => !use[2]).length === 1) {
      boundary[find(boundary, a)] = find(boundary, b);
      onBoundary[a] = onBoundary[b] = 1;
    }
    if (uses.length === 2 && uses[0][1] !== uses[1][1]) {
      for (const v of [a, b]) corners[find(corners, cornerOf(uses[0][0], v))] = find(corners, cornerOf(uses[1][0], v));
    } else if (uses.length > 1) {
      s.nonManifoldEdges++;
    }
  }
  const fanOf = new Map();
  const counted = new Set();
  triangles.forEach((q, t) =>
    q.forEach((v, i) => {
      const fan = find(corners, 3 * t + i);
      if (!fanOf.has(v)) fanOf.set(v, fan);
      else if (fanOf.get(v) !== fan && !counted.has(v)) {
        counted.add(v);
        s.nonManifoldVertices++;
      }
    }),
  );
  let vertices = 0;
  const loops = new Set(),
    components = new Set();
  for (let v = 0; v < n; v++) {
    if (!used[v]) continue;
    vertices++;
    components.add(find(parts, v));
    if (onBoundary[v]) loops.add(find(boundary, v));
  }
  s.euler = vertices - edges.size + seen.size;
  s.boundaryLoops = loops.size;
  s.components = components.size;
  return s;
}

/**
 * '' when `level` is valid against the input summarised in `input` (summarizeSurface), else what
 * is wrong. `pins`: { pinned, pinnedEdges } as given to buildHierarchy.
 */
export function checkSurfaceLevel(positions, input, level, { pinned = [], pinnedEdges = [] } = {}) {
  const n = positions.length / 3;
  for (const v of level) if (v >= n) return `vertex ${v} is not an input vertex`;
  const s = summarizeSurface(positions, level);
  for (const kind of ['nonManifoldEdges', 'nonManifoldVertices', 'duplicateTriangles', 'zeroAreaTriangles'])
    if (s[kind] > input[kind]) return `${kind}: ${s[kind]} (the input has ${input[kind]})`;
  for (const kind of ['euler', 'boundaryLoops', 'components'])
    if (s[kind] !== input[kind]) return `${kind}: ${s[kind]} (the input's is ${input[kind]})`;
  const present = new Set(level);
  for (const v of pinned) if (!present.has(v)) return `pinned vertex ${v} is missing`;
  const edges = new Set();
  for (let t = 0; t < level.length; t += 3)
    for (let i = 0; i < 3; i++) edges.add(edgeKey(level[t + i], level[t + ((i + 1) % 3)]));
  for (let i = 0; i + 1 < pinnedEdges.length; i += 2)
    if (!edges.has(edgeKey(pinnedEdges[i], pinnedEdges[i + 1])))
      return `pinned edge (${pinnedEdges[i]}, ${pinnedEdges[i + 1]}) is missing`;
  return '';
}
