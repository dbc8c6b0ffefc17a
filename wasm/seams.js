// Attribute seams (docs/API.md, "Meshes with UV or normal seams").
//
// glTF and OBJ meshes split a vertex wherever its UV or normal jumps: two vertices at one position,
// and the surface looks cut open there. weldByPosition() joins them for the build and lists the
// seam edges, to be pinned, so that each seam stays a closed chain of edges at every level. The
// seams cut the surface into charts (the input's triangles joined across edges whose two triangles
// name the same vertices); every level triangle lies in one chart, because seam edges are never
// crossed, and unweld() names its corners by that chart's copies: index buffers into the caller's
// own vertex buffer, with every UV, normal or colour exactly as given.

function check(positions, indices, stride) {
  if (!(positions instanceof Float32Array) && !(positions instanceof Float64Array))
    throw new TypeError('weldByPosition: positions must be a Float32Array or Float64Array');
  if (!Number.isInteger(stride) || stride < 3)
    throw new RangeError(`weldByPosition: stride must be an integer >= 3, got ${stride}`);
  if (positions.length % stride)
    throw new RangeError(`weldByPosition: positions length ${positions.length} is not a multiple of stride ${stride}`);
  if (!(indices instanceof Uint32Array)) throw new TypeError('weldByPosition: indices must be a Uint32Array');
  if (indices.length % 3)
    throw new RangeError(`weldByPosition: indices length ${indices.length} is not a multiple of 3`);
  const n = positions.length / stride;
  for (let i = 0; i < indices.length; i++)
    if (indices[i] >= n)
      throw new RangeError(
        `weldByPosition: index ${indices[i]} in triangle ${Math.floor(i / 3)} is out of range (there are ${n} vertices)`,
      );
}

function find(parent, v) {
  while (parent[v] !== v) v = parent[v] = parent[parent[v]];
  return v;
}

const pairKey = (a, b) => (a < b ? a * 2 ** 26 + b : b * 2 ** 26 + a); // exact below 2^26 vertices
const directedKey = (a, b) => a * 2 ** 26 + b;

// Triangles by their directed edges (welded ids): the one holding a -> b.
function triangleByDirectedEdge(tris) {
  const byEdge = new Map();
  for (let t = 0; t < tris.length / 3; t++)
    for (let i = 0; i < 3; i++) {
      const key = directedKey(tris[3 * t + i], tris[3 * t + ((i + 1) % 3)]);
      if (!byEdge.has(key)) byEdge.set(key, t);
    }
  return byEdge;
}

// The seam edge that bounds the sector of triangle t at its corner i, walking round the corner's
// vertex w counter-clockwise (`ccw`) or clockwise across edges that are not seams: `${w},${x},ccw`
// for the seam edge (w, x) reached, or null when the walk meets the boundary or comes back round.
// Seams are never crossed, so a level triangle and the input triangles it covers at w lie in the
// same sector, between the same two seam edges: the sector names which copy of w they use even
// where one chart meets itself along a seam (a cylinder's, a sphere's meridian).
function sectorKey(tris, byEdge, seamKeys, t, i, ccw) {
  const w = tris[3 * t + i];
  for (let steps = 0, u = t, k = i; steps < 4096; steps++) {
    // Counter-clockwise the sector continues across (w, previous corner), clockwise across (w, next).
    const x = tris[3 * u + ((k + (ccw ? 2 : 1)) % 3)];
    if (seamKeys.has(pairKey(w, x))) return `${w},${x},${ccw ? 'ccw' : 'cw'}`;
    const next = byEdge.get(ccw ? directedKey(w, x) : directedKey(x, w));
    if (next === undefined || next === t) return null;
    u = next;
    k = tris[3 * u] === w ? 0 : tris[3 * u + 1] === w ? 1 : 2;
  }
  return null;
}

/**
 * Welds vertices at equal positions. Returns { positions, indices, seamEdges, welded, unweld }:
 * `positions` (x, y, z per welded vertex) and `indices` to build from, `seamEdges` to pin (pairs of
 * welded ids), `welded[i]` the welded id of the caller's vertex i, and unweld(levelIndices), the
 * level's triangles as ids of the caller's vertices.
 */
export function weldByPosition(positions, indices, { stride = 3 } = {}) {
  check(positions, indices, stride);
  const { welded, firstOf } = weldPositions(positions, stride);
  const outPositions = weldedPositions(positions, stride, firstOf);
  const outIndices = Uint32Array.from(indices, (v) => welded[v]);
  const { chart, seamKeys } = chartsAndSeams(indices, welded);
  const { copies, halfEdgeChart } = copiesByChart(indices, welded, chart, seamKeys);
  const sectorCopy = sectorCopies(indices, outIndices, welded, chart, seamKeys, copies);
  const unweld = unwelder({ firstOf, seamKeys, copies, halfEdgeChart, sectorCopy });
  return { positions: outPositions, indices: outIndices, seamEdges: seamEdgeList(seamKeys), welded, unweld };
}

// The welded id of each caller vertex (the first vertex at a position names it), and the caller
// vertex each welded id came from.
function weldPositions(positions, stride) {
  const n = positions.length / stride;
  if (n >= 2 ** 26) throw new RangeError('weldByPosition: at most 2^26 vertices');
  const welded = new Uint32Array(n);
  const byPosition = new Map();
  const firstOf = [];
  for (let v = 0; v < n; v++) {
    const key = `${positions[stride * v]},${positions[stride * v + 1]},${positions[stride * v + 2]}`;
    let w = byPosition.get(key);
    if (w === undefined) {
      w = firstOf.length;
      byPosition.set(key, w);
      firstOf.push(v);
    }
    welded[v] = w;
  }
  return { welded, firstOf };
}

function weldedPositions(positions, stride, firstOf) {
  const m = firstOf.length;
  const out = new positions.constructor(3 * m);
  for (let w = 0; w < m; w++) for (let k = 0; k < 3; k++) out[3 * w + k] = positions[stride * firstOf[w] + k];
  return out;
}

// Charts: triangles joined across edges that name the same caller vertices. Seams: welded edges
// over more than one caller edge.
function chartsAndSeams(indices, welded) {
  const triangles = indices.length / 3;
  const parent = Int32Array.from({ length: triangles }, (_, t) => t);
  const byCallerEdge = new Map();
  // Per welded edge, the caller edges over it: more than one makes it a seam.
  const callerEdgeOf = new Map();
  const seamKeys = new Set();
  for (let t = 0; t < triangles; t++)
    for (let i = 0; i < 3; i++) {
      const a = indices[3 * t + i],
        b = indices[3 * t + ((i + 1) % 3)];
      const key = pairKey(a, b);
      const other = byCallerEdge.get(key);
      if (other === undefined) byCallerEdge.set(key, t);
      else parent[find(parent, t)] = find(parent, other);
      const wa = welded[a],
        wb = welded[b];
      if (wa === wb) continue;
      const weldedKey = pairKey(wa, wb);
      const seen = callerEdgeOf.get(weldedKey);
      if (seen === undefined) callerEdgeOf.set(weldedKey, key);
      else if (seen !== key) seamKeys.add(weldedKey);
    }
  const chart = new Int32Array(triangles);
  for (let t = 0; t < triangles; t++) chart[t] = find(parent, t);
  return { chart, seamKeys };
}

// Each welded vertex's copies per chart it is in (more than one where a chart meets itself along
// a seam); each seam half-edge's chart.
function copiesByChart(indices, welded, chart, seamKeys) {
  const copies = new Map(); // welded id -> Map(chart -> [caller ids])
  const halfEdgeChart = new Map(); // `${wa},${wb}` of a seam half-edge -> chart
  for (let t = 0; t < indices.length / 3; t++)
    for (let i = 0; i < 3; i++) {
      const v = indices[3 * t + i],
        w = welded[v];
      let mine = copies.get(w);
      if (!mine) copies.set(w, (mine = new Map()));
      const inChart = mine.get(chart[t]);
      if (!inChart) mine.set(chart[t], [v]);
      else if (!inChart.includes(v)) inChart.push(v);
      const wb = welded[indices[3 * t + ((i + 1) % 3)]];
      if (seamKeys.has(pairKey(w, wb))) halfEdgeChart.set(`${w},${wb}`, chart[t]);
    }
  return { copies, halfEdgeChart };
}

// Where a chart holds several copies of a vertex, which copy each sector round it uses.
function sectorCopies(indices, outIndices, welded, chart, seamKeys, copies) {
  const sectorCopy = new Map(); // sectorKey -> caller id
  let inputEdges;
  for (let t = 0; t < indices.length / 3; t++)
    for (let i = 0; i < 3; i++) {
      const v = indices[3 * t + i];
      if (copies.get(welded[v]).get(chart[t]).length < 2) continue;
      inputEdges ??= triangleByDirectedEdge(outIndices);
      for (const ccw of [true, false]) {
        const key = sectorKey(outIndices, inputEdges, seamKeys, t, i, ccw);
        if (key !== null) sectorCopy.set(key, v);
      }
    }
  return sectorCopy;
}

function seamEdgeList(seamKeys) {
  const seamEdges = new Uint32Array(2 * seamKeys.size);
  let s = 0;
  for (const key of seamKeys) {
    seamEdges[s++] = Math.floor(key / 2 ** 26);
    seamEdges[s++] = key % 2 ** 26;
  }
  return seamEdges;
}

/** unweld(levelIndices): a level's index buffer (welded ids) as ids of the caller's vertices. */
function unwelder({ firstOf, seamKeys, copies, halfEdgeChart, sectorCopy }) {
  return function unweld(levelIndices) {
    const count = levelIndices.length / 3;
    // Level triangles joined across edges that are not seams lie in one chart.
    const group = Int32Array.from({ length: count }, (_, t) => t);
    const byEdge = new Map();
    for (let t = 0; t < count; t++)
      for (let i = 0; i < 3; i++) {
        const key = pairKey(levelIndices[3 * t + i], levelIndices[3 * t + ((i + 1) % 3)]);
        if (seamKeys.has(key)) continue;
        const other = byEdge.get(key);
        if (other === undefined) byEdge.set(key, t);
        else group[find(group, t)] = find(group, other);
      }
    // A group's chart: from a corner in one chart only, or a seam half-edge, which keeps its side.
    const groupChart = new Map();
    for (let t = 0; t < count; t++) {
      const g = find(group, t);
      if (groupChart.has(g)) continue;
      for (let i = 0; i < 3 && !groupChart.has(g); i++) {
        const w = levelIndices[3 * t + i],
          wb = levelIndices[3 * t + ((i + 1) % 3)];
        const mine = copies.get(w);
        if (mine && mine.size === 1) groupChart.set(g, mine.keys().next().value);
        else if (halfEdgeChart.has(`${w},${wb}`)) groupChart.set(g, halfEdgeChart.get(`${w},${wb}`));
      }
    }
    const out = new Uint32Array(levelIndices.length);
    let levelEdges;
    for (let t = 0; t < count; t++) {
      const c = groupChart.get(find(group, t));
      for (let i = 0; i < 3; i++) {
        const w = levelIndices[3 * t + i];
        const inChart = copies.get(w)?.get(c);
        let v = inChart ? inChart[0] : firstOf[w];
        if (inChart && inChart.length > 1) {
          levelEdges ??= triangleByDirectedEdge(levelIndices);
          for (const ccw of [true, false]) {
            const key = sectorKey(levelIndices, levelEdges, seamKeys, t, i, ccw);
            if (key !== null && sectorCopy.has(key)) {
              v = sectorCopy.get(key);
              break;
            }
          }
        }
        out[3 * t + i] = v;
      }
    }
    return out;
  };
}
