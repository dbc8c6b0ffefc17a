// The surface-mode benchmark (issue 11): on each 3D mesh of surface-meshes.mjs, our hierarchy
// (default options, mode 'surface') against meshoptimizer.
//
//   time     buildHierarchy against meshopt's halving LOD chain (buildChain of meshopt.mjs, down to
//            our coarsest level), runs interleaved in this process (the order swapped every run, one
//            untimed warm-up pair first), medians;
//   quality  each of our levels holding 1%..50% of the input's triangles against meshopt simplify
//            of the full input to the same count (target error 1: unconstrained), both measured by
//            surface-distance.mjs (Hausdorff and RMS, normalised by the bounding-box diagonal);
//   defects  what each level adds to the input (surface-defects.mjs), also for the chain's levels;
//   bound    our stats.maxError next to the measured largest input-vertex-to-level distance;
//   memory   the build's heap peak beyond the input in a fresh instance (surface-memory.mjs).

import { MeshoptSimplifier } from 'meshoptimizer';
import { buildChain } from './meshopt.mjs';
import { surfaceMeshes } from './surface-meshes.mjs';
import { prepareInput, surfaceDistance } from './surface-distance.mjs';
import { surfaceSummary, levelDefects } from './surface-defects.mjs';
import { measureSurfaceMemory } from './surface-memory.mjs';
import { median, nowMs } from './util.mjs';
import { buildInfo } from './run-info.mjs';

// The defaults of docs/API.md, with the mode named so that 'auto' cannot take a mesh for planar.
export const SURFACE_OPTIONS = { mode: 'surface', stride: 3 };
// Levels compared with meshopt: those holding this share of the input's triangles.
export const SURFACE_BAND = { min: 0.01, max: 0.5 };
const MESHOPT_TARGET_ERROR = 1; // relative to the mesh extent: only the count stops it
// The bound holds when the measured distance is not above it by more than the float noise of
// evaluating distances on float32 positions.
const BOUND_SLACK = 1e-5;

function gc() {
  if (globalThis.gc) globalThis.gc(); // with --expose-gc, keep one run's garbage out of the next
}

/**
 * Interleaved timing: each run times one build and one chain, alternating which goes first, after
 * an untimed warm-up pair (wasm tier-up, the first touch of the heap). Returns the medians, every
 * run's times, our last hierarchy (not deleted) and meshopt's last chain.
 */
function timeBoth(lod, { positions, indices, runs }) {
  const warm = lod.buildHierarchy(positions, indices, SURFACE_OPTIONS);
  const coarsest = warm.stats.levelTriangleCounts.at(-1);
  warm.delete();
  buildChain(positions, indices, coarsest);

  const oursMs = [],
    coreMs = [],
    chainMs = [];
  let hierarchy, chain;
  const ours = (keep) => {
    gc();
    const t0 = nowMs();
    const h = lod.buildHierarchy(positions, indices, SURFACE_OPTIONS);
    oursMs.push(nowMs() - t0);
    coreMs.push(h.stats.buildMs);
    if (keep) hierarchy = h;
    else h.delete();
  };
  const meshopt = () => {
    gc();
    const t0 = nowMs();
    chain = buildChain(positions, indices, coarsest);
    chainMs.push(nowMs() - t0);
  };
  for (let r = 0; r < runs; r++) {
    const last = r === runs - 1;
    if (r % 2) {
      meshopt();
      ours(last);
    } else {
      ours(last);
      meshopt();
    }
  }
  return {
    time: {
      oursMs: median(oursMs),
      oursCoreMs: median(coreMs),
      meshoptChainMs: median(chainMs),
      oursTimesMs: oursMs,
      meshoptTimesMs: chainMs,
      chainCalls: chain.length - 1,
      chainCoarsest: chain.at(-1).triangleCount,
    },
    hierarchy,
    chain,
  };
}

/** A tool's distances, normalised: H and RMS, and H's two sides (input to level, level to input). */
const normalised = (d, diagonal) => ({
  hausdorff: d.hausdorff / diagonal,
  rms: d.rms / diagonal,
  toLevelMax: d.toLevel.max / diagonal,
  toInputMax: d.toInput.max / diagonal,
});

// Distances within float32 rounding of the positions (a few steps at the largest coordinate) are
// noise: a flat part's levels measure 1e-13 of the diagonal or 1e-15, by chance. Ratios count
// anything below FLOAT_NOISE_STEPS of them as that much, so two noise levels compare as 1.
const FLOAT_NOISE_STEPS = 4;

/** The float32 noise of a mesh's positions, in its units. */
export function floatNoise(positions) {
  let largest = 0;
  for (const x of positions) largest = Math.max(largest, Math.abs(x));
  return FLOAT_NOISE_STEPS * 2 ** -23 * largest;
}

function noiseRatio(ours, theirs, noise) {
  return Math.max(ours, noise) / Math.max(theirs, noise);
}

/** Our level against meshopt simplify at its count: distances (normalised), defects, bound. */
function compareLevel(input, inputSummary, level, triangles, indices, maxError) {
  const { positions, diagonal } = input;
  const [simplified, meshoptError] = MeshoptSimplifier.simplify(
    input.indices,
    positions,
    3,
    3 * triangles,
    MESHOPT_TARGET_ERROR,
    [],
  );
  const ours = surfaceDistance(input, indices);
  const theirs = surfaceDistance(input, simplified);
  return {
    level,
    triangles,
    share: triangles / (input.indices.length / 3),
    ours: { ...normalised(ours, diagonal), defects: levelDefects(positions, inputSummary, indices) },
    meshopt: {
      triangles: simplified.length / 3,
      reachedCount: simplified.length <= 3 * triangles,
      ...normalised(theirs, diagonal),
      error: meshoptError, // meshopt's own relative error estimate
      defects: levelDefects(positions, inputSummary, simplified),
    },
    ratio: {
      hausdorff: noiseRatio(ours.hausdorff, theirs.hausdorff, input.noise),
      rms: noiseRatio(ours.rms, theirs.rms, input.noise),
    },
    bound: {
      maxError: maxError / diagonal,
      measured: ours.vertexMax / diagonal,
      holds: ours.vertexMax <= maxError + BOUND_SLACK * Math.max(maxError, 1e-9 * diagonal),
    },
  };
}

/** One mesh: timing, then every level in the band, then memory. */
async function benchMesh(lod, mesh, log) {
  const { positions, indices } = mesh;
  const t0 = nowMs();
  const { time, hierarchy: h, chain } = timeBoth(lod, mesh);
  time.ratio = time.oursMs / time.meshoptChainMs;
  log(
    `${mesh.name}: ours ${time.oursMs.toFixed(0)} ms, meshopt chain ${time.meshoptChainMs.toFixed(0)} ms ` +
      `(medians of ${mesh.runs}; timing took ${((nowMs() - t0) / 1000).toFixed(1)} s)`,
  );

  const input = { ...prepareInput(positions, indices, mesh.samples), noise: floatNoise(positions) };
  const inputSummary = surfaceSummary(positions, indices);
  const triangles = indices.length / 3;
  const levels = [];
  let stats;
  try {
    const { levelTriangleCounts: counts, maxError, repairs, mode } = h.stats;
    for (let i = 1; i < h.levelCount; i++) {
      const share = counts[i] / triangles;
      if (share > SURFACE_BAND.max || share < SURFACE_BAND.min) continue;
      const level = h.level(i);
      levels.push(compareLevel(input, inputSummary, i, level.triangleCount, level.indices, maxError[i]));
    }
    stats = { mode, repairs, levelCount: h.levelCount, levelTriangleCounts: counts };
  } finally {
    h.delete();
  }
  // The chain's own levels (its first is the input): what a user of the chain would render.
  const chainLevels = chain
    .slice(1)
    .map((l) => ({ triangles: l.triangleCount, defects: levelDefects(positions, inputSummary, l.indices) }));
  const t1 = nowMs();
  const memory = await measureSurfaceMemory(positions, indices, SURFACE_OPTIONS);
  log(
    `${mesh.name}: ${levels.length} levels compared; memory took ${((nowMs() - t1) / 1000).toFixed(1)} s, ` +
      `the mesh ${((nowMs() - t0) / 1000).toFixed(1)} s in all`,
  );

  return {
    name: mesh.name,
    note: mesh.note,
    triangles,
    vertices: positions.length / 3,
    usedVertices: input.vertices.length,
    diagonal: input.diagonal,
    runs: mesh.runs,
    samples: mesh.samples,
    input: inputSummary,
    stats,
    time,
    memory,
    levels,
    chain: chainLevels,
  };
}

/**
 * Runs the benchmark on the meshes named in `only` (all when empty); `runs` and `samples`
 * override each mesh's own. Returns { meta, options, band, meshes }.
 */
export async function benchSurface(lod, { only = [], runs, samples, dir, log = console.log } = {}) {
  await MeshoptSimplifier.ready;
  const build = buildInfo(); // before the runs: the module in memory is the one built by then
  const meshes = [];
  for (const mesh of surfaceMeshes({ only, runs, samples, dir })) meshes.push(await benchMesh(lod, mesh, log));
  return {
    meta: {
      date: new Date().toISOString(),
      node: process.version,
      platform: `${process.platform} ${process.arch}`,
      build,
    },
    options: SURFACE_OPTIONS,
    band: SURFACE_BAND,
    meshes,
  };
}
