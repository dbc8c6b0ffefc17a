// lod.buildHierarchyAsync: a build in workers (docs/DESIGN.md, "Builds in workers"). The mesh is cut
// into regions, one per worker, whose shared vertices are locked; every worker runs its region's
// rounds in its own wasm instance, and this thread keeps them in step: each round it picks one price
// bound for all regions from their histograms (src/build/regions/async_build.h), gathers their contractions into
// one hierarchy, and after a few rounds cuts the mesh again across the old cuts. The coarse rounds at
// the end run here. The result is an ordinary Hierarchy in this module.
//
// Messages to the workers (wasm/region-jobs.js) carry a region's state as one transferred buffer;
// every decision is made in the core, here only data moves.
import { WorkerPool, checkWorkerCount } from './worker-pool.js';
import { sliceOut } from './heap.js';
import { describe } from './describe.js';
import { progressCallback } from './progress.js';

// Below this many triangles regions do not pay for their messages: the build runs in this thread.
const MIN_TRIANGLES_IN_WORKERS = 20000;

/**
 * Makes buildHierarchyAsync for one module. What wasm/api.js has: the module, the platform (how to
 * start workers and how many), its option checks and heap helpers, the Hierarchy class and the
 * synchronous buildHierarchy.
 */
export function createAsyncBuild({ Module, platform, options, checkInput, handOver, copyOf, wrapHierarchy, buildHierarchy, abortError }) {
  const where = 'buildHierarchyAsync';
  // One pool per worker count, kept between builds (a worker loads its wasm instance once).
  const pools = new Map();
  let nextBuildId = 1;

  function poolOf(size) {
    let pool = pools.get(size);
    if (!pool || pool.closed) {
      pool = new WorkerPool({ size, spawn: platform.spawnWorker });
      pools.set(size, pool);
    }
    return pool;
  }

  function dropPool(size, pool, reason) {
    pool.close(reason);
    if (pools.get(size) === pool) pools.delete(size);
  }

  function workerCount(requested) {
    if (requested === undefined) return platform.workerCount();
    checkWorkerCount(requested, where, describe);
    return requested;
  }

  return async function buildHierarchyAsync(positions, indices, userOptions = {}) {
    const { workers: requested, ...buildOptions } = userOptions ?? {};
    const workers = workerCount(requested);
    const input = checkInput(positions, indices, buildOptions, where);
    // One worker is this thread: nothing is spawned. A small mesh builds faster here too.
    if (workers === 1 || input.idx.length / 3 < MIN_TRIANGLES_IN_WORKERS) return buildHierarchy(positions, indices, buildOptions);
    const o = input.o;
    if (o.signal?.aborted) throw abortError(o.signal);

    const callback = progressCallback(o);
    const progressOf = (detail) => callback.make(detail);

    const began = performance.now();
    const main = new Module.AsyncBuildHandle();
    const pool = poolOf(workers);
    const build = nextBuildId++;
    pool.hold();
    const onAbort = () => dropPool(workers, pool, abortError(o.signal));
    o.signal?.addEventListener('abort', onAbort);
    let regionsInUse = 0;
    try {
      const { positions: p, idx, pinned, pinnedEdges, vertexCount } = input;
      const message = handOver([copyOf(p), copyOf(idx), copyOf(pinned), copyOf(pinnedEdges)], (pp, ii, pin, edges) =>
        main.start(pp, o.stride, vertexCount, p instanceof Float64Array, ii, idx.length / 3, pin, pinned.length, edges,
          pinnedEdges.length / 2, o.core),
      );
      if (message) throw new Error(`${where}: ${message}`);
      const surface = main.isSurface();
      const call = (r, kind, payload, transfer) => pool.call(r, kind, { build, region: r, ...payload }, { transfer });
      // The time this thread waits for the regions is the parallel part of the build; the rest of
      // its time (cutting, gathering, the coarse rounds) is the serial part: stats.workers.
      let waitMs = 0;
      let workerBytes = 0; // the largest wasm memory of any worker
      const everyRegion = async (R, make) => {
        const since = performance.now();
        try {
          return await Promise.all(Array.from({ length: R }, (_, r) => make(r)));
        } finally {
          waitMs += performance.now() - since;
        }
      };
      let parity = 0;
      let regionsDone = false;
      let regionTriangles = [];
      while (!regionsDone && main.regionsPay()) {
        const cut = main.partition(workers, parity);
        const regions = cut.regions.map((placed) => sliceOut(Module, placed));
        const { locked } = cut;
        parity ^= 1;
        const R = regions.length;
        regionsInUse = R;
        const built = await everyRegion(R, (r) =>
          call(r, 'region.build', { surface, options: o.core, bytes: regions[r] }, [regions[r].buffer]));
        for (const b of built) workerBytes = Math.max(workerBytes, b.memoryBytes);
        let numbers = new Array(R).fill(0);
        let roundsInPhase = 0;
        for (;;) {
          const plan = main.nextRound();
          if (!plan) {
            regionsDone = true;
            break;
          }
          if (!main.regionsPay()) break;
          const histograms = await everyRegion(R, (r) =>
            call(r, 'region.prepare', { options: plan.options, fewest: plan.fewest, levelVertices: main.vertexCount(), first: numbers[r] }));
          numbers = numbers.map(() => 0);
          main.beginChoice(histograms);
          let admitted = new Array(R).fill(0);
          for (let step = main.nextBound(admitted); step; step = main.nextBound(admitted))
            admitted = await everyRegion(R, (r) => call(r, 'region.admit', { bound: step.bound, most: step.caps[r] }));
          if (main.tooFew(admitted.reduce((a, b) => a + b, 0))) {
            // Locked vertices hold the candidates back: a new cut, unless this one was new too.
            if (roundsInPhase === 0) regionsDone = true;
            break;
          }
          const rounds = await everyRegion(R, (r) => call(r, 'region.contract', {}));
          let removed = 0, triangles = 0, maxError = 0;
          const steps = [];
          for (let r = 0; r < R; ++r) {
            const round = rounds[r];
            const first = handOver([copyOf(round.records)], (words) => main.appendRecords(words, round.records.length, round.recordCount));
            if (first === 0) throw new Error(`${where}: the hierarchy outgrew its 4 GiB log`);
            numbers[r] = first;
            removed += round.removed;
            triangles += round.triangles;
            maxError = Math.max(maxError, round.maxError);
            round.steps.forEach((n, k) => (steps[k] = (steps[k] ?? 0) + n));
            workerBytes = Math.max(workerBytes, round.memoryBytes);
          }
          regionTriangles = rounds.map((round) => round.triangles);
          const detail = () => ({ inWorkers: true, regions: regionTriangles.map((t) => ({ triangles: t })) });
          const end = main.endRound(removed, Uint32Array.from(steps, (n) => n ?? 0), triangles, maxError, progressOf(detail));
          if (end.cancelled) throw callback.thrown() ? callback.thrown().error : abortError(o.signal);
          ++roundsInPhase;
          if (!end.goOn) {
            regionsDone = true;
            break;
          }
          if (main.phaseOver(locked)) break;
        }
        const parts = await everyRegion(R, (r) => call(r, 'region.export', { first: numbers[r] }));
        regionsInUse = 0;
        for (const bytes of parts) {
          const error = handOver([copyOf(bytes)], (pointer) => main.addParts(pointer, bytes.byteLength));
          if (error) throw new Error(`${where}: ${error}`);
        }
      }
      if (o.signal?.aborted) throw abortError(o.signal);
      const handle = new Module.HierarchyHandle();
      const finished = handle.finishAsync(main, progressOf(() => ({ inWorkers: false })));
      if (finished) {
        handle.delete();
        if (callback.thrown()) throw callback.thrown().error;
        if (finished === 'cancelled') throw abortError(o.signal);
        throw new Error(`${where}: ${finished}`);
      }
      const hierarchy = wrapHierarchy(handle);
      const totalMs = performance.now() - began;
      hierarchy.stats.workers = { count: workers, regionMs: waitMs, serialMs: totalMs - waitMs, memoryBytes: workerBytes };
      return hierarchy;
    } catch (error) {
      // An abort rejects with the signal's reason. A worker that died or ran out of memory takes its
      // regions with it, and a failure half-way leaves regions behind: the pool goes, and the next
      // build starts a new one.
      if (o.signal?.aborted) throw abortError(o.signal);
      if (regionsInUse) dropPool(workers, pool, error);
      throw error;
    } finally {
      o.signal?.removeEventListener('abort', onAbort);
      main.delete();
      if (!pool.closed) pool.release();
    }
  };
}
