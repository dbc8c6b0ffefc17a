// lod.buildHierarchyAsync: a build in workers (docs/DESIGN.md, "Builds in workers"). The mesh is cut
// into regions, one per worker, whose shared vertices are locked; every worker runs its region's
// rounds in its own wasm instance, kept in step by the core's coordinator in this thread
// (src/build/regions/coordinator.h), which picks each round's price bound for all regions, gathers
// their contractions into one hierarchy, and after a few rounds cuts the mesh again across the old
// cuts. The coarse rounds at the end run here. The result is an ordinary Hierarchy in this module.
//
// Messages to the workers (wasm/region-jobs.js) carry a region's state as one transferred buffer;
// every decision is made in the core, here only data moves.
import { WorkerPool, checkWorkerCount } from './worker-pool.js';
import { sliceOut } from './heap.js';
import { describe } from './describe.js';
import { progressCallback } from './progress.js';
import { handOverInput } from './input-checks.js';

// Below this many triangles regions do not pay for their messages: the build runs in this thread.
const MIN_TRIANGLES_IN_WORKERS = 20000;

/**
 * Makes buildHierarchyAsync for one module. What wasm/api.js has: the module, the platform (how to
 * start workers and how many), its input check and heap helpers, the Hierarchy class and the
 * synchronous buildHierarchy.
 */
export function createAsyncBuild({ Module, platform, checkInput, heap, wrapHierarchy, buildHierarchy, abortError }) {
  const where = 'buildHierarchyAsync';
  const { copyOf, handOver } = heap;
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
    if (workers === 1 || input.idx.length / 3 < MIN_TRIANGLES_IN_WORKERS)
      return buildHierarchy(positions, indices, buildOptions);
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
      const message = handOverInput(heap, input, (...args) => main.start(...args, workers));
      if (message) throw new Error(`${where}: ${message}`);
      const surface = main.isSurface();
      const call = (r, kind, payload, transfer) => pool.call(r, kind, { build, region: r, ...payload }, { transfer });
      // The time this thread waits for the regions is the parallel part of the build; the rest of
      // its time (cutting, gathering, the coarse rounds) is the serial part: stats.workers.
      let waitMs = 0;
      let workerBytes = 0; // the largest wasm memory of any worker
      let R = 0;
      const everyRegion = async (make) => {
        const since = performance.now();
        try {
          return await Promise.all(Array.from({ length: R }, (_, r) => make(r)));
        } finally {
          waitMs += performance.now() - since;
        }
      };
      let regionTriangles = [];
      const detail = () => ({ inWorkers: true, regions: regionTriangles.map((t) => ({ triangles: t })) });
      // The core's coordinator says what every region does next (src/build/regions/coordinator.h);
      // this loop only carries each step to the workers and their answers back.
      for (let step = main.next(); step.kind !== 'finish'; step = main.next()) {
        if (step.kind === 'build') {
          const regions = step.regions.map((placed) => sliceOut(Module, placed));
          R = regions.length;
          regionsInUse = R;
          const built = await everyRegion((r) =>
            call(r, 'region.build', { surface, options: o.core, bytes: regions[r] }, [regions[r].buffer]),
          );
          for (const b of built) workerBytes = Math.max(workerBytes, b.memoryBytes);
          main.tookBuilt();
        } else if (step.kind === 'prepare') {
          const { options: roundOptions, fewest, levelVertices, first } = step;
          main.tookHistograms(
            await everyRegion((r) =>
              call(r, 'region.prepare', { options: roundOptions, fewest, levelVertices, first: first[r] }),
            ),
          );
        } else if (step.kind === 'admit') {
          main.tookAdmitted(
            await everyRegion((r) => call(r, 'region.admit', { bound: step.bound, most: step.caps[r] })),
          );
        } else if (step.kind === 'contract') {
          const rounds = await everyRegion((r) => call(r, 'region.contract', {}));
          for (const round of rounds) {
            const error = handOver([copyOf(round.records)], (words) =>
              main.tookRound(
                words,
                round.records.length,
                round.recordCount,
                round.removed,
                round.steps,
                round.triangles,
                round.maxError,
              ),
            );
            if (error) throw new Error(`${where}: ${error}`);
            workerBytes = Math.max(workerBytes, round.memoryBytes);
          }
          regionTriangles = rounds.map((round) => round.triangles);
          const end = main.endRound(progressOf(detail));
          if (end === 'cancelled') throw callback.thrown() ? callback.thrown().error : abortError(o.signal);
          if (end) throw new Error(`${where}: ${end}`);
        } else if (step.kind === 'export') {
          const parts = await everyRegion((r) => call(r, 'region.export', { first: step.first[r] }));
          regionsInUse = 0;
          for (const bytes of parts) {
            const error = handOver([copyOf(bytes)], (pointer) => main.tookParts(pointer, bytes.byteLength));
            if (error) throw new Error(`${where}: ${error}`);
          }
        }
      }
      if (o.signal?.aborted) throw abortError(o.signal);
      const handle = new Module.HierarchyHandle();
      const finished = handle.finishAsync(
        main,
        progressOf(() => ({ inWorkers: false })),
      );
      if (finished) {
        handle.delete();
        if (callback.thrown()) throw callback.thrown().error;
        if (finished === 'cancelled') throw abortError(o.signal);
        throw new Error(`${where}: ${finished}`);
      }
      const hierarchy = wrapHierarchy(handle);
      const totalMs = performance.now() - began;
      hierarchy.stats.workers = {
        count: workers,
        regionMs: waitMs,
        serialMs: totalMs - waitMs,
        memoryBytes: workerBytes,
      };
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
