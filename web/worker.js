// The module worker: everything slow happens here so the page stays responsive - decoding images,
// parsing mesh files, finding the up axis, building the hierarchy with the wasm library, and then
// cutting through that hierarchy (web/held-hierarchy.js) for the view-dependent and error-bound modes.
// The page runs each load or build in a fresh worker (web/build-workers.js): buildHierarchy is
// synchronous, so a cancel can only be a terminate, and a worker that built the shown mesh keeps
// its hierarchy for cuts until the next build replaces it.
//
// Protocol (main -> worker):
//   { type: 'load', id, source: { kind: 'sample', name, size } | { kind: 'file', name, buffer }, sampleUrls }
//   { type: 'build', id, pinned: number[], pinnedEdges: number[], port? }  rebuild a mesh: this
//                                       worker's own, or the one the previous worker sends on `port`
//   { type: 'send-mesh', port }         post this worker's mesh on `port` (for a rebuild elsewhere)
//   { type: 'cut', id, ... }, { type: 'release-cut' }                     see web/held-hierarchy.js
// (worker -> main):
//   { type: 'progress', id, text, fraction, regions: [{ triangles }] | null }
//   { type: 'built', id, mesh?: { positions, info, attributes?, partVertices? },
//     levels: { buffer, offsets, vertexCounts, triangleCounts, groups? }, figures, presence, pinned, pinnedEdges }
//     (surface mode, info.mode 'surface': positions and attributes are the file's own vertex buffer,
//     levels name its vertices, groups[i] are level i's draw groups by part; web/mesh/surface-mesh.js)
//   { type: 'stats', id, stats }                                          right after 'built'
//   { type: 'martini', id, points: [{ threshold, triangles, maxError }] | null, note }   after 'stats'
//   { type: 'error', id, message }
//   { type: 'cut', id, ... }                                              see web/held-hierarchy.js
import { init } from '../wasm/browser.js';
import { sampleMesh, fileMesh } from './mesh/sources.js';
import { boundaryCorners, usedVertexCount, pinPresence } from './mesh/analysis.js';
import { martiniInput, martiniThresholds, martiniCurve } from './mesh/martini-curve.js';
import { holdHierarchy, releaseCut, serveCut } from './held-hierarchy.js';
import { surfaceBuild, groupByPart } from './mesh/surface-mesh.js';

let lodPromise = null;
let current = null; // { positions, indices, info, n, corners, grid?, martini? }, or a surface mesh (web/mesh/surface-mesh.js)
let latestId = 0; // the newest request: older background work stops when it sees a newer one

function lod() {
  lodPromise ??= init();
  return lodPromise;
}

// Regions of a build, one per core the browser reports (at most 8, as the library's default).
const BUILD_WORKERS = Math.max(1, Math.min(8, navigator.hardwareConcurrency || 1));

// `regions`: while a build runs in workers, each region's triangles after the round.
function progress(id, text, fraction, regions = null) {
  postMessage({ type: 'progress', id, text, fraction, regions });
}

function plain(value) {
  // Stats may come from embind-backed getters: make sure they survive structured cloning.
  return value === undefined ? undefined : JSON.parse(JSON.stringify(value));
}

async function load(id, source, sampleUrls) {
  progress(id, 'loading library...', 0.02);
  const library = await lod();
  progress(id, source.kind === 'file' ? `parsing ${source.name}...` : `making ${source.name}...`, 0.05);
  const mesh = source.kind === 'file' ? await fileMesh(library, source) : await sampleMesh(library, source, sampleUrls);
  // A surface mesh counts its own vertices and seam corners (web/mesh/surface-mesh.js).
  const candidate =
    mesh.info.mode === 'surface'
      ? mesh
      : {
          ...mesh,
          n: usedVertexCount(mesh.indices, mesh.positions.length / 3),
          corners: boundaryCorners(mesh.positions, mesh.indices),
        };
  await build(id, [], [], candidate, true);
  // Only a mesh that built becomes current: a failed file leaves the shown one rebuildable.
  current = candidate;
}

async function build(id, pinned, pinnedEdges, mesh = current, withMesh = false) {
  if (!mesh) throw new Error('nothing loaded yet');
  const library = await lod();
  const { positions, n } = mesh;
  const surface = mesh.info.mode === 'surface';
  // Planar: the mesh as it is. Surface: welded for the build, levels named in the file's own vertices.
  const input = surface
    ? surfaceBuild(library, mesh, pinned, pinnedEdges)
    : {
        positions,
        indices: mesh.indices,
        shown: (level) => level,
        options: { mode: 'planar', pinned: Uint32Array.from(pinned), pinnedEdges: Uint32Array.from(pinnedEdges) },
      };
  // m: what the theory's log(n/m) counts as fixed. Seam vertices of a surface mesh are pinned too.
  const m = Math.max(1, surface ? pinned.length + mesh.corners : pinned.length || mesh.corners);
  // Progress is a guess: the level count is about log(n/m), so measure how far the vertex count
  // has come down on a log scale towards a few times m.
  const target = Math.max(16, 2 * m);
  const span = Math.log(Math.max(n / target, 2));
  progress(id, 'building... round 0', 0.08);
  let lastPost = 0;
  const t0 = performance.now();
  // The build's regions go to workers of their own (one per core), started from this worker.
  const h = await library.buildHierarchyAsync(input.positions, input.indices, {
    stride: 3,
    ...input.options,
    workers: BUILD_WORKERS,
    onProgress: (round, vertexCount, detail) => {
      const now = performance.now();
      if (now - lastPost < 30 && round > 1) return; // don't flood the main thread
      lastPost = now;
      const done = Math.log(Math.max(n / Math.max(vertexCount, 1), 1)) / span;
      const where = detail?.inWorkers ? ` in ${detail.regions.length} workers` : '';
      progress(
        id,
        `building... round ${round}${where}`,
        0.08 + 0.84 * Math.min(done, 1),
        detail?.inWorkers ? detail.regions : null,
      );
    },
  });
  const wallMs = performance.now() - t0;
  const tExtract = performance.now();
  try {
    progress(id, 'extracting levels...', 0.94);
    const levelCount = h.levelCount;
    const parts = [];
    const vertexCounts = [],
      triangleCounts = [],
      groups = [];
    let total = 0;
    for (let i = 0; i < levelCount; i++) {
      const level = h.level(i);
      const shown = input.shown(level.indices);
      groups.push(groupByPart(mesh, shown));
      parts.push(shown);
      vertexCounts.push(level.vertexCount);
      triangleCounts.push(level.triangleCount);
      total += shown.length;
    }
    // One buffer for all levels: one transfer, and the page makes per-level views of it for free.
    const all = new Uint32Array(total);
    const offsets = [];
    let at = 0;
    for (const p of parts) {
      offsets.push(at);
      all.set(p, at);
      at += p.length;
    }
    offsets.push(at);
    const extractMs = performance.now() - tExtract;
    const tPresence = performance.now();
    const presence = pinPresence(parts, positions.length / 3, pinned, pinnedEdges);
    const presenceMs = performance.now() - tPresence;
    const mSource = surface
      ? mesh.corners
        ? pinned.length
          ? 'pins and seam vertices'
          : 'seam vertices'
        : 'pins'
      : pinned.length
        ? 'pins'
        : 'boundary corners';
    const figures = { n, m, mSource, corners: mesh.corners, levelCount, wallMs, extractMs, presenceMs };
    const message = {
      type: 'built',
      id,
      levels: { buffer: all.buffer, offsets, vertexCounts, triangleCounts, groups: groups[0] ? groups : null },
      figures,
      presence,
      pinned,
      pinnedEdges,
    };
    const transfer = [all.buffer];
    if (withMesh) {
      // The worker keeps its copy for rebuilds, the page gets its own.
      const copy = positions.slice();
      message.mesh = { positions: copy, info: mesh.info };
      transfer.push(copy.buffer);
      if (surface) {
        message.mesh.attributes = Object.fromEntries(
          Object.entries(mesh.attributes).map(([name, a]) => [name, a.slice()]),
        );
        message.mesh.partVertices = mesh.partVertices;
        transfer.push(...Object.values(message.mesh.attributes).map((a) => a.buffer));
      }
    }
    message.postedAt = performance.timeOrigin + performance.now(); // for the page's timing of the hand-over
    postMessage(message, transfer);
    // Stats come second: the library computes the per-level vertical errors on first access, which
    // takes about half a build, and the page can show the terrain meanwhile.
    postMessage({ type: 'stats', id, stats: plain(h.stats) ?? {} });
  } catch (err) {
    h.delete();
    throw err;
  }
  holdHierarchy(h); // the page's cut modes cut through it; the one it replaces is freed
}

/** The mesh another worker sends for a rebuild (a structured clone: that worker keeps its own). */
function receiveMesh(port) {
  return new Promise((resolve) => {
    port.onmessage = ({ data }) => {
      port.close();
      resolve(data.mesh);
    };
  });
}

/**
 * Martini's measured curve for the comparison chart, after the build so that it delays nothing the
 * page shows. It depends on the heights only, so it is kept with the mesh and re-sent on rebuilds.
 * Measuring takes about 1.5 s on fuji and 20 s on a 2049^2 grid: the worker yields between
 * thresholds (one step is at most about 2.5 s there), so a newer request is served soon, and this
 * one is then dropped unfinished.
 */
async function postMartini(id, mesh) {
  if (id !== latestId) return; // superseded while it was building
  if (!mesh.martini) {
    const input = mesh.grid
      ? martiniInput(mesh.grid)
      : {
          reason:
            mesh.info.mode === 'surface'
              ? 'Martini is not shown: it compares on height grids (planar mode) only.'
              : 'Martini is not shown: it needs a height grid, and this mesh is not one.',
        };
    if (input.reason) {
      mesh.martini = { points: null, note: input.reason };
    } else {
      const points = [];
      try {
        for (const point of martiniCurve(mesh.grid, input, martiniThresholds(mesh.grid.heights))) {
          points.push(point);
          await new Promise((resolve) => setTimeout(resolve, 0));
          if (id !== latestId) return;
        }
        mesh.martini = { points, note: '' };
      } catch (err) {
        // e.g. out of memory on a huge grid: the build shown is still fine
        mesh.martini = { points: null, note: `Martini failed: ${err?.message ?? err}` };
      }
    }
  }
  postMessage({ type: 'martini', id, ...mesh.martini });
}

onmessage = async ({ data }) => {
  // Cut requests and mesh hand-overs are answered at once, between Martini's steps; they are not
  // loads or builds, so they must not stop a Martini measurement as a newer request would.
  if (data.type === 'cut') {
    serveCut(data);
    return;
  }
  if (data.type === 'release-cut') {
    releaseCut();
    return;
  }
  if (data.type === 'send-mesh') {
    data.port.postMessage({ mesh: current });
    data.port.close();
    return;
  }
  const { id } = data;
  latestId = id;
  try {
    if (data.type === 'load') {
      await load(id, data.source, data.sampleUrls);
    } else if (data.type === 'build') {
      const mesh = data.port ? await receiveMesh(data.port) : current;
      await build(id, data.pinned, data.pinnedEdges, mesh ?? undefined);
      current = mesh;
    }
    await postMartini(id, current); // reached only when the build succeeded, so current is its mesh
  } catch (err) {
    postMessage({ type: 'error', id, message: err?.message ?? String(err) });
  }
};
