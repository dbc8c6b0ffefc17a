// Surface mode in the worker: a 3D mesh that is not a height field, built as it is in space.
//
// The page draws the file's own vertex buffer (the *display* buffer: vertices split at UV and
// normal seams, every attribute exact). The library builds from that buffer welded by position
// (lod.weldByPosition), with the seam edges pinned so that each seam stays closed at every level,
// and each level's triangles are named back in display ids (weld.unweld): one vertex buffer for all
// levels, as in planar mode, and a texture stays where it was. Pins from the page are display ids;
// they map to welded ids for the build. A mesh without split vertices is built from its display
// buffer directly (the weld would be the identity).
//
// A surface mesh (kept as the worker's current mesh and cloned to the next worker for rebuilds):
//   { positions, indices: the display buffer; attributes: { normal?, uv?, uv1?, color? };
//     partVertices: display vertices per part (a file's meshes, one material each, in order);
//     build: { positions, indices, seamEdges, welded } | null; n; corners: seam vertices; info }
// The weld's unweld() is a function, which cannot be cloned: it is kept per mesh here, and made
// again from the display buffer when a rebuild runs in another worker.

const unwelders = new WeakMap(); // mesh -> unweld(levelIndices)

function distinct(ids) {
  return new Set(ids).size;
}

/** The surface mesh for `display` (web/mesh/mesh-files.js indexedParts) and the file's `info`. */
export function surfaceMesh(lod, display, info) {
  const { positions, indices } = display;
  const weld = lod.weldByPosition(positions, indices);
  const split = weld.positions.length < positions.length;
  const mesh = {
    ...display,
    build: split
      ? { positions: weld.positions, indices: weld.indices, seamEdges: weld.seamEdges, welded: weld.welded }
      : null,
    n: distinct(split ? weld.indices : indices),
    corners: split ? distinct(weld.seamEdges) : 0,
    info: { ...info, mode: 'surface', seamEdges: weld.seamEdges.length / 2 },
  };
  if (split) unwelders.set(mesh, weld.unweld);
  return mesh;
}

function unwelder(lod, mesh) {
  let unweld = unwelders.get(mesh);
  if (!unweld) {
    unweld = lod.weldByPosition(mesh.positions, mesh.indices).unweld;
    unwelders.set(mesh, unweld);
  }
  return unweld;
}

/**
 * What buildHierarchy gets for `mesh` with the page's pins (display ids): { positions, indices,
 * options }, and shown(levelIndices), the level as display ids.
 */
export function surfaceBuild(lod, mesh, pinned, pinnedEdges) {
  const { build } = mesh;
  if (!build) {
    return {
      positions: mesh.positions,
      indices: mesh.indices,
      shown: (level) => level,
      options: { mode: 'surface', pinned: Uint32Array.from(pinned), pinnedEdges: Uint32Array.from(pinnedEdges) },
    };
  }
  const { welded, seamEdges } = build;
  const edges = new Uint32Array(seamEdges.length + pinnedEdges.length);
  edges.set(seamEdges);
  for (let i = 0; i < pinnedEdges.length; i++) edges[seamEdges.length + i] = welded[pinnedEdges[i]];
  const unweld = unwelder(lod, mesh);
  return {
    positions: build.positions,
    indices: build.indices,
    shown: (level) => unweld(level),
    options: {
      mode: 'surface',
      pinned: Uint32Array.from(new Set(Array.from(pinned, (v) => welded[v]))),
      pinnedEdges: edges,
    },
  };
}

/**
 * A mesh of several parts draws each with its own material: a level's triangles are sorted by part
 * (a stable counting sort on the part of the first corner; every level triangle lies in one chart,
 * so in one part) and its draw groups returned as [start, count, part] in index units. Null for one
 * part.
 */
export function groupByPart(mesh, level) {
  const parts = mesh.partVertices;
  if (!parts || parts.length < 2) return null;
  // Parts own consecutive ranges of display vertices, in order.
  const firstVertex = [0];
  for (let p = 1; p < parts.length; p++) firstVertex.push(firstVertex[p - 1] + parts[p - 1]);
  const partOf = (v) => {
    let lo = 0,
      hi = parts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (firstVertex[mid] <= v) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  };
  const seen = new Uint8Array(parts.length);
  const count = new Uint32Array(parts.length + 1);
  const triangles = level.length / 3;
  const part = new Uint32Array(triangles);
  for (let t = 0; t < triangles; t++) {
    part[t] = partOf(level[3 * t]);
    count[part[t] + 1]++;
    seen[part[t]] = 1;
  }
  for (let p = 0; p < parts.length; p++) count[p + 1] += count[p];
  const groups = [];
  for (let p = 0; p < parts.length; p++) if (seen[p]) groups.push([3 * count[p], 3 * (count[p + 1] - count[p]), p]);
  const out = new Uint32Array(level.length);
  const fill = count.slice(0, parts.length);
  for (let t = 0; t < triangles; t++) {
    const at = 3 * fill[part[t]]++;
    out[at] = level[3 * t];
    out[at + 1] = level[3 * t + 1];
    out[at + 2] = level[3 * t + 2];
  }
  level.set(out);
  return groups;
}
