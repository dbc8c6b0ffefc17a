// The worker jobs of a tile build (run by wasm/worker-jobs.js): 'tiles.open' opens the DEM in this
// worker, 'tiles.finest' builds a finest-level tile from its window of samples, 'tiles.parent' a
// coarser tile from its children's vertices, 'tiles.close' lets the DEM go. Each tile's content
// depends only on its inputs, never on which worker builds it or when.

import { openDescribed } from './dem-source.js';
import { simplifyEdge, joinHalves } from './edge-rule.js';
import { fillNoData } from './nodata.js';
import { measureError, roundErrorUp } from './measure.js';
import { refineToTarget } from './refine.js';
import { buildWindow, compactTile, indexInSorted } from './tile-mesh.js';
import { readWithMargins, vertexSlopes } from './vertex-slopes.js';

export const SIDES = ['west', 'south', 'east', 'north'];

// Finest tiles let vertices of degree up to 8 (not the build's 6) move: measured on generated and
// real DEMs, 2-3% fewer triangles for about 14% more build work; higher degrees gained nothing more.
// Coarse tiles keep the default: their triangle counts matter less than their time.
const FINEST_MAX_DEGREE = 8;

// Sample ids along a side of a window, in order of increasing id (north to south, west to east).
function sideSample(side, win, width) {
  if (side === 'north') return (p) => win.row0 * width + win.col0 + p;
  if (side === 'south') return (p) => win.row1 * width + win.col0 + p;
  if (side === 'west') return (p) => (win.row0 + p) * width + win.col0;
  return (p) => (win.row0 + p) * width + win.col1;
}

function sideLength(side, win) {
  return side === 'north' || side === 'south' ? win.col1 - win.col0 : win.row1 - win.row0;
}

function pinsOnSide(side, win, width, pins) {
  const keep = new Set();
  const sampleAt = sideSample(side, win, width);
  const n = sideLength(side, win);
  const first = sampleAt(0);
  const step = n > 0 ? sampleAt(1) - first : 1;
  for (const s of pins) {
    const p = (s - first) / step;
    if (Number.isInteger(p) && p >= 0 && p <= n && sampleAt(p) === s) keep.add(p);
  }
  return keep;
}

async function source(state, id) {
  const entry = state.get(`dem:${id}`);
  if (!entry) throw new Error(`tiles: DEM ${id} is not open in this worker`);
  return entry;
}

// The edge rule on one side: { kept positions, their samples, error }.
function decideSide(side, win, width, profile, candidates, pins, budget) {
  const { positions, error } = simplifyEdge(
    profile.z,
    profile.valid,
    candidates,
    pinsOnSide(side, win, width, pins),
    budget,
  );
  const sampleAt = sideSample(side, win, width);
  return { kept: positions, samples: Array.from(positions, sampleAt), error };
}

// The tile's mesh at its bound, measured exactly against the DEM; a coarse tile's (bounded against
// its children's vertices only) is refined by DEM samples until it is within the budget
// (tiles/refine.js), which measures it on the way.
async function finishTile(p, built, dem, local, measureRead, { refine, started, around = null }) {
  const { win, width } = p;
  const measuring = performance.now();
  const isValid = (v) => dem.isValid(v);
  const mesh = { cols: local.cols, rows: local.rows, z: local.z, sample: local.sample };
  const measured = refine
    ? await refineToTarget(mesh, built.indices, { win, width, read: measureRead, isValid, target: p.budget })
    : {
        indices: built.indices,
        inserted: 0,
        passes: 0,
        ...(await measureError({ ...mesh, indices: built.indices, win, read: measureRead, isValid })),
      };
  const { error, worst } = measured;
  const tile = compactTile({
    level: p.level,
    x: p.x,
    y: p.y,
    win,
    width,
    localSample: local.sample,
    localZ: local.z,
    indices: measured.indices,
    edgeSamples: local.edgeSamples,
  });
  if (built.contractFailures)
    throw new Error(
      `tile ${p.level}/${p.x}/${p.y}: ${built.contractFailures} border samples the edge rule drops could not be contracted along the border`,
    );
  tile.geometricError = roundErrorUp(error);
  tile.error = error;
  const sloping = performance.now();
  tile.slopes = await vertexSlopes(tile, win, dem, measureRead, around); // the writers' normals
  const slopesMs = performance.now() - sloping;
  tile.kept = local.kept;
  tile.profiles = local.profiles;
  const now = performance.now();
  tile.stats = {
    // Milliseconds: the tile's input and its simplification, the measure (and refinement), the slopes.
    ms: { build: measuring - started, measure: now - measuring - slopesMs, slopes: slopesMs },
    cutError: built.error,
    edgeError: Math.max(...SIDES.map((s) => local.edgeErrors[s])),
    inserted: measured.inserted,
    refinePasses: measured.passes,
    overBudget: error > p.budget,
    worst,
    triangles: tile.indices.length / 3,
  };
  return tile;
}

// What this worker holds after a tile, for the benchmarks: its wasm memory (which never shrinks, so
// its peak), its JavaScript heap and its array buffers (Node only).
function memoryStats(lod) {
  const m = globalThis.process?.memoryUsage?.();
  return { wasmBytes: lod.memoryBytes(), heapBytes: m?.heapUsed, arrayBufferBytes: m?.arrayBuffers };
}

function transferOf(tile) {
  const list = [tile.samples.buffer, tile.heights.buffer, tile.indices.buffer, tile.slopes.buffer];
  for (const s of SIDES) {
    list.push(tile.edges[s].buffer, tile.kept[s].buffer, tile.profiles[s].z.buffer);
    if (tile.profiles[s].valid) list.push(tile.profiles[s].valid.buffer);
  }
  return list;
}

async function finest(p, { lod, state }) {
  const started = performance.now();
  const dem = await source(state, p.source);
  const { win, width } = p;
  const w = win.col1 - win.col0 + 1;
  const h = win.row1 - win.row0 + 1;
  const { z, around } = await readWithMargins(dem, win); // the samples around it: the slopes'
  const valid = new Uint8Array(z.length);
  let invalid = 0;
  for (let i = 0; i < z.length; i++) if (!(valid[i] = dem.isValid(z[i]) ? 1 : 0)) invalid++;
  // The measure reads the window as the DEM has it (nodata left out), not as filled.
  const raw = invalid ? z.slice() : z;
  if (invalid) await fillNoData(z, valid, win, dem, p.tileSize, p.fill);

  const cols = new Int32Array(w * h);
  const rows = new Int32Array(w * h);
  const local = {
    sample: new Float64Array(w * h),
    z,
    cols,
    rows,
    kept: {},
    profiles: {},
    edgeSamples: {},
    edgeErrors: {},
  };
  for (let r = 0, k = 0; r < h; r++)
    for (let c = 0; c < w; c++, k++) {
      cols[k] = win.col0 + c;
      rows[k] = win.row0 + r;
      local.sample[k] = rows[k] * width + cols[k];
    }
  const localOfSide = {
    north: (q) => q,
    south: (q) => (h - 1) * w + q,
    west: (q) => q * w,
    east: (q) => q * w + w - 1,
  };
  const onBorder = new Uint8Array(w * h);
  const keep = new Uint8Array(w * h);
  for (const side of SIDES) {
    const n = sideLength(side, win);
    const at = localOfSide[side];
    const profile = { z: new Float64Array(n + 1), valid: invalid ? new Uint8Array(n + 1) : null };
    for (let q = 0; q <= n; q++) {
      profile.z[q] = z[at(q)];
      if (profile.valid) profile.valid[q] = valid[at(q)];
      onBorder[at(q)] = 1;
    }
    const all = Array.from({ length: n + 1 }, (_, q) => q);
    const d = decideSide(side, win, width, profile, all, p.pins, p.budget * p.edgeShare);
    for (const q of d.kept) keep[at(q)] = 1;
    local.kept[side] = d.kept;
    local.profiles[side] = profile;
    local.edgeSamples[side] = d.samples;
    local.edgeErrors[side] = d.error;
  }
  const drop = [];
  for (let k = 0; k < w * h; k++) if (onBorder[k] && !keep[k]) drop.push(k);
  const pinned = p.pins.map((s) => (Math.floor(s / width) - win.row0) * w + (s % width) - win.col0);
  // The window's regular grid, each cell cut along the same diagonal, counter-clockwise with y north.
  const indices = new Uint32Array((w - 1) * (h - 1) * 6);
  for (let r = 0, k = 0; r < h - 1; r++)
    for (let c = 0; c < w - 1; c++) {
      const a = r * w + c,
        b = a + 1,
        cc = a + w,
        d = cc + 1;
      indices[k++] = a;
      indices[k++] = cc;
      indices[k++] = d;
      indices[k++] = a;
      indices[k++] = d;
      indices[k++] = b;
    }
  const built = buildWindow(lod, {
    cols,
    rows,
    z,
    indices,
    drop,
    pinned,
    win,
    maxError: p.budget,
    maxDegree: FINEST_MAX_DEGREE,
  });
  const read = async (r0, r1) => raw.subarray((r0 - win.row0) * w, (r1 - win.row0 + 1) * w);
  const tile = await finishTile(p, built, dem, local, read, { refine: false, started, around });
  Object.assign(tile.stats, memoryStats(lod));
  return { result: tile, transfer: transferOf(tile) };
}

// Refinement measures the window again in every pass. A window read from a file or blob of up to
// CACHE_BYTES (80 MiB: a 4097^2 window of float32 or 16-bit samples, level L-4 at the default tile
// size, or a 2049^2 one of float64) is read once and kept for the tile's passes, as float32 when
// that holds the DEM's values exactly; this spares a GeoTIFF source decoding the same blocks pass
// after pass. A DEM in memory is read in strips each time (a copy, cheaper than holding the window),
// as are larger windows, so that memory stays bounded whatever the DEM's size.
const CACHE_BYTES = 80 * 2 ** 20;
const FLOAT32_EXACT = /^(float32|u?int(8|16)|(Float32|Int8|Uint8|Uint8Clamped|Int16|Uint16)Array)$/;
function windowReader(dem, win) {
  const read = (r0, r1) => dem.read({ col0: win.col0, col1: win.col1, row0: r0, row1: r1 });
  const w = win.col1 - win.col0 + 1;
  const samples = w * (win.row1 - win.row0 + 1);
  const narrow = FLOAT32_EXACT.test(String(dem.dataType));
  if (dem.heights || samples * (narrow ? 4 : 8) > CACHE_BYTES) return read;
  let whole = null;
  return async (r0, r1) => {
    if (!whole) {
      // Filled strip by strip: reading the window at once would hold it as float64 besides.
      whole = narrow ? new Float32Array(samples) : new Float64Array(samples);
      const stripRows = Math.max(1, Math.floor(2 ** 20 / w));
      for (let a = win.row0; a <= win.row1; a += stripRows) {
        const b = Math.min(win.row1, a + stripRows - 1);
        whole.set(await read(a, b), (a - win.row0) * w);
      }
    }
    return whole.subarray((r0 - win.row0) * w, (r1 - win.row0 + 1) * w);
  };
}

// The children on one side of the parent, in order along it.
function childrenOnSide(side, win, children) {
  const on = children.filter((c) =>
    side === 'west'
      ? c.window.col0 === win.col0
      : side === 'east'
        ? c.window.col1 === win.col1
        : side === 'north'
          ? c.window.row0 === win.row0
          : c.window.row1 === win.row1,
  );
  const along = side === 'west' || side === 'east' ? (c) => c.window.row0 : (c) => c.window.col0;
  return on.sort((a, b) => along(a) - along(b));
}

async function parent(p, { lod, state }) {
  const started = performance.now();
  const dem = await source(state, p.source);
  const { win, width, children } = p;
  // The union of the children's vertices and triangles: they share their inner edges' vertices
  // exactly (the edge rule), so this is a triangulation of the parent's window. Each child's samples
  // increase, so each maps onto the sorted union in one walk.
  let total = 0;
  for (const c of children) total += c.samples.length;
  const all = new Uint32Array(total);
  total = 0;
  for (const c of children) all.set(c.samples, (total += c.samples.length) - c.samples.length);
  all.sort();
  const sample = [];
  for (let i = 0; i < all.length; i++) if (i === 0 || all[i] !== all[i - 1]) sample.push(all[i]);
  const n = sample.length;
  const zs = new Array(n);
  const localOfChild = children.map((c) => {
    const map = new Int32Array(c.samples.length);
    for (let i = 0, j = 0; i < c.samples.length; i++) {
      while (sample[j] !== c.samples[i]) j++;
      map[i] = j;
      zs[j] = c.heights[i];
    }
    return map;
  });
  const localOf = (s) => indexInSorted(sample, s);
  const cols = sample.map((s) => s % width);
  const rows = sample.map((s, i) => (s - cols[i]) / width);
  let count = 0;
  for (const c of children) count += c.indices.length;
  const indices = new Uint32Array(count);
  let k = 0;
  children.forEach((c, ci) => {
    const map = localOfChild[ci];
    for (let i = 0; i < c.indices.length; i++) indices[k++] = map[c.indices[i]];
  });

  const local = { sample, z: zs, cols, rows, kept: {}, profiles: {}, edgeSamples: {}, edgeErrors: {} };
  const dropped = new Uint8Array(n);
  const kept = [];
  for (const side of SIDES) {
    const parts = childrenOnSide(side, win, children);
    let z = [];
    let valid = parts.some((c) => c.profiles[side].valid) ? [] : null;
    let candidates = [];
    for (const c of parts) {
      const pz = c.profiles[side].z;
      const pv = c.profiles[side].valid;
      const offset = z.length ? z.length - 1 : 0;
      candidates = offset ? joinHalves(candidates, c.kept[side], offset) : Array.from(c.kept[side]);
      const start = offset ? 1 : 0;
      for (let q = start; q < pz.length; q++) {
        z.push(pz[q]);
        if (valid) valid.push(pv ? pv[q] : 1);
      }
    }
    const profile = { z: Float64Array.from(z), valid: valid ? Uint8Array.from(valid) : null };
    const d = decideSide(side, win, width, profile, candidates, p.pins, p.budget * p.edgeShare);
    const keptSet = new Set(d.kept);
    const sampleAt = sideSample(side, win, width);
    for (const q of candidates) if (!keptSet.has(q)) dropped[localOf(sampleAt(q))] = 1;
    for (const q of d.kept) kept.push(localOf(sampleAt(q)));
    local.kept[side] = d.kept;
    local.profiles[side] = profile;
    local.edgeSamples[side] = d.samples;
    local.edgeErrors[side] = d.error;
  }
  const pinned = p.pins.map(localOf).filter((v) => v >= 0);
  for (const v of kept) dropped[v] = 0; // a parent's corner is on two sides, kept by both
  const drop = [];
  for (let v = 0; v < n; v++) if (dropped[v]) drop.push(v);
  const built = buildWindow(lod, {
    cols,
    rows,
    z: zs,
    indices,
    drop,
    pinned,
    win,
    maxError: p.budget * (p.cutRatio ?? 1),
  });
  const tile = await finishTile(p, built, dem, local, windowReader(dem, win), { refine: true, started });
  Object.assign(tile.stats, memoryStats(lod));
  return { result: tile, transfer: transferOf(tile) };
}

export const tileJobs = {
  'tiles.open': async ({ id, described }, { state, platform }) => {
    if (!state.has(`dem:${id}`)) state.set(`dem:${id}`, await openDescribed(described, platform?.fileAccess));
    return { result: true };
  },
  'tiles.close': async ({ id }, { state }) => {
    state.get(`dem:${id}`)?.close();
    state.delete(`dem:${id}`);
    return { result: true };
  },
  'tiles.finest': finest,
  'tiles.parent': parent,
};
