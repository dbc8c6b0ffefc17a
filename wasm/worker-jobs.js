// The worker side of wasm/worker-pool.js: the map from job kind to handler, and serveJobs, which
// answers the pool's messages with them. Environment-neutral: the entries wasm/worker-node.js and
// wasm/worker-web.js pass in how to post and how to load the library, and the in-thread adapter
// (workers: 1) runs the same handlers without a worker.
//
// A handler is async (payload, { lod, progress, state }) => ({ result, transfer }): lod is this
// thread's library, progress(value) reports to the caller's onProgress, and state is a Map kept for
// the life of the worker (what one call leaves for the next, e.g. an opened DEM).
import { tileJobs } from '../tiles/tile-jobs.js';
import { regionJobs } from './region-jobs.js';

// Small jobs that exercise the pool itself (tests/js/worker-pool.test.js): an echo, state between
// calls, a wait that can be interrupted, and a worker that dies.
const poolJobs = {
  'pool.echo': async (payload) => ({ result: payload }),
  'pool.count': async (payload, { state }) => {
    const n = (state.get('pool.count') ?? 0) + (payload?.add ?? 1);
    state.set('pool.count', n);
    return { result: n };
  },
  'pool.wait': async ({ ms }, { progress }) => {
    progress('waiting');
    await new Promise((resolve) => setTimeout(resolve, ms));
    return { result: ms };
  },
  'pool.fail': async ({ message }) => {
    throw new Error(message);
  },
  'pool.wasmBytes': async (payload, { lod }) => ({ result: lod.memoryBytes() }),
};

export const jobs = { ...poolJobs, ...tileJobs, ...regionJobs };

// An Emscripten abort (out of memory in wasm, among others) leaves the module unusable: the worker
// reports it and ends, so that the pool stops sending it work.
function isFatal(error) {
  return /Aborted|out of memory|OOM|memory access out of bounds/i.test(String(error?.message ?? error));
}

/**
 * Returns the handler of messages from the pool. post(message, transfer) answers; init() loads the
 * library (once); exit() ends this worker after a fatal error (omit it in the calling thread).
 */
export function serveJobs(post, { init, exit, handlers = jobs } = {}) {
  const state = new Map();
  let lodPromise;
  const lod = () => (lodPromise ??= init());
  return async function onMessage(message) {
    const { id, kind, payload } = message ?? {};
    const handler = handlers[kind];
    try {
      if (!handler) throw new Error(`no job '${kind}' (known: ${Object.keys(handlers).join(', ')})`);
      const library = await lod();
      const progress = (value) => post({ id, progress: value });
      const { result, transfer = [] } = (await handler(payload, { lod: library, progress, state })) ?? {};
      post({ id, result }, transfer);
    } catch (error) {
      const fatal = isFatal(error);
      const text = fatal ? `out of memory (wasm memory limit 4 GiB): ${error?.message ?? error}` : String(error?.message ?? error);
      post({ id, error: { message: text, name: error?.name, stack: error?.stack } });
      if (fatal && exit) exit(1);
    }
  };
}
