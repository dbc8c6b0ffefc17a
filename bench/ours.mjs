// Our library, as a user would call it: buildHierarchy on the full grid, then every level's indices.

import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { timeRuns, nowMs, median } from './util.mjs';

const WRAPPER = new URL('../wasm/node.js', import.meta.url);

/** Loads the module, or returns { error } saying why it cannot be benchmarked yet. */
export async function loadOurs() {
  if (!existsSync(fileURLToPath(WRAPPER))) return { error: 'module not built (no wasm/node.js)' };
  try {
    const { init } = await import(WRAPPER.href);
    const lod = await init();
    // The allocator's heap top before any build: each build's peak is measured from here (builds
    // free everything, and the datasets come smallest first, so the top after one is its own peak).
    heapBaseline = lod.heapTopBytes?.();
    return { lod };
  } catch (e) {
    return { error: `module not built (${e.message.split('\n')[0]})` };
  }
}

let heapBaseline;

// Peak / current wasm memory if the module exposes it under one of these names (optional in docs/API.md).
function memoryBytes(lod, h) {
  for (const v of [lod.memoryBytes, lod.heapBytes, h?.stats?.memoryBytes, h?.stats?.peakMemoryBytes]) {
    const n = typeof v === 'function' ? v.call(lod) : v;
    if (Number.isFinite(n)) return n;
  }
  return undefined;
}

/**
 * Times buildHierarchy(positions, indices, options) over `runs` runs (each hierarchy deleted before
 * the next), then, from one more build, reads every level. Returns { buildMs, levelsMs, levelCount,
 * stats, levels, memoryBytes }: buildMs and stats.buildMs are medians over the runs (wall time of
 * the call, and the module's own figure), levels[i] = { indices, triangleCount, vertexCount }.
 */
export function benchOurs(lod, dataset, options) {
  const { positions, indices, runs } = dataset;
  const coreMs = []; // the module's own build time of each run (without the wrapper's copying and checks)
  const timing = timeRuns(runs, () => {
    const h = lod.buildHierarchy(positions, indices, options);
    coreMs.push(h.stats.buildMs);
    h.delete();
  });

  const h = lod.buildHierarchy(positions, indices, options);
  try {
    const t0 = nowMs();
    const levels = [];
    for (let i = 0; i < h.levelCount; i++) {
      const { indices: li, triangleCount, vertexCount } = h.level(i);
      levels.push({ indices: li.slice(), triangleCount, vertexCount }); // copy: the view may not outlive h
    }
    const levelsMs = nowMs() - t0;
    const { dagNodes, dagEdges, rounds } = h.stats;
    const buildMs = median(coreMs);
    const heapPeakBytes = heapBaseline === undefined ? undefined : lod.heapTopBytes() - heapBaseline;
    const vertices = positions.length / 3;
    return {
      buildMs: timing.medianMs,
      buildTimesMs: timing.timesMs,
      levelsMs,
      levelCount: h.levelCount,
      stats: { buildMs, dagNodes, dagEdges, rounds: rounds?.length },
      levels,
      memoryBytes: memoryBytes(lod, h),
      heapPeakBytes,
      // Peak heap beyond the input arrays (positions and indices as passed), per input vertex.
      peakBytesPerVertex:
        heapPeakBytes === undefined
          ? undefined
          : (heapPeakBytes - positions.byteLength - indices.byteLength) / vertices,
    };
  } finally {
    h.delete();
  }
}
