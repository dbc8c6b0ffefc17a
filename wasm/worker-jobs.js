// The worker side of wasm/worker-pool.js: serveJobs answers the pool's messages with the handlers
// it is given, one per job kind. It knows no kind itself: the worker entries (wasm/worker-node.js,
// wasm/worker-web.js) pass the library's jobs (wasm/library-jobs.js), how to post and how to load
// the library, and the in-thread adapter (workers: 1) runs the same handlers without a worker.
//
// A handler is async (payload, { lod, platform, progress, state }) => ({ result, transfer }): lod
// is this thread's library, platform what the entry knows of its environment (wasm/node-platform.js),
// progress(value) reports to the caller's onProgress, and state is a Map kept for the life of the
// worker (what one call leaves for the next, e.g. an opened DEM).

// An Emscripten abort (out of memory in wasm, among others) leaves the module unusable: the worker
// reports it and ends, so that the pool stops sending it work.
function isFatal(error) {
  return /Aborted|out of memory|OOM|memory access out of bounds/i.test(String(error?.message ?? error));
}

/**
 * Returns the handler of messages from the pool. post(message, transfer) answers; handlers maps
 * each job kind to its handler; init() loads the library (once); platform is passed to handlers;
 * exit() ends this worker after a fatal error (omit it in the calling thread).
 */
export function serveJobs(post, { init, handlers, platform = null, exit }) {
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
      const { result, transfer = [] } = (await handler(payload, { lod: library, platform, progress, state })) ?? {};
      post({ id, result }, transfer);
    } catch (error) {
      const fatal = isFatal(error);
      const text = fatal
        ? `out of memory (wasm memory limit 4 GiB): ${error?.message ?? error}`
        : String(error?.message ?? error);
      post({ id, error: { message: text, name: error?.name, stack: error?.stack } });
      if (fatal && exit) exit(1);
    }
  };
}
