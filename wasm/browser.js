// Browser, worker and bundler entry: the ES module build, with the .wasm resolved relative to this
// file (Vite and webpack see the `new URL(..., import.meta.url)` and ship the file; esbuild leaves it
// to the app, which passes init({ wasmUrl }): docs/deploy.md).
import factory from '../dist/restricted-lod.web.js';
import { createApi } from './api.js';
import { setWorkerEnvironment, defaultWorkerCount } from './worker-pool.js';

export { weldByPosition } from './seams.js';
export { writeTileset } from '../tiles/write-tileset.js';
export { memoryStore } from '../tiles/tile-store.js';

let instance;
// What the first init() was told, for the library's own workers (they load the module too).
let given = {};

/**
 * Loads the module once; later calls return the same instance.
 * @param {{ wasmUrl?: string | URL, workerUrl?: string | URL }} [options] where to fetch the .wasm
 *   from (for CDNs, or a bundler that does not ship it), and where the library's own worker script
 *   is (wasm/worker-web.js, for a bundler that does not follow it)
 */
export function init(options = {}) {
  if (!instance) {
    given = { wasmUrl: options.wasmUrl && String(options.wasmUrl), workerUrl: options.workerUrl && String(options.workerUrl) };
    const wasmUrl = options.wasmUrl ?? new URL('../dist/restricted-lod.web.wasm', import.meta.url);
    // Emscripten's own message ("both async and sync fetching of the wasm failed") names no URL.
    const failed = (err) => {
      throw new Error(`init: could not load the WebAssembly module from ${wasmUrl} (${err?.message ?? err}); ` +
        'a bundler that does not ship the .wasm, such as esbuild, needs it copied from the package\'s dist/ and passed as init({ wasmUrl })', { cause: err });
    };
    instance = factory({ locateFile: () => String(wasmUrl) }).then(createApi, failed);
    instance.catch(() => {
      instance = undefined;
    });
  }
  return instance;
}

// A pool worker (wasm/worker-pool.js) as a module Web Worker. The Worker and its URL are one
// expression so that bundlers (Vite, webpack) follow it and ship wasm/worker-web.js with its imports.
// The worker loads the module with the same wasmUrl as this thread did.
function spawnWebWorker() {
  const worker = given.workerUrl
    ? new Worker(given.workerUrl, { type: 'module' })
    : new Worker(new URL('./worker-web.js', import.meta.url), { type: 'module' });
  if (given.wasmUrl) worker.postMessage({ configure: { wasmUrl: given.wasmUrl } });
  let onExit = () => {};
  worker.onerror = (event) => {
    event.preventDefault?.();
    onExit(event.message || 'the worker failed to load or threw');
  };
  return {
    worker,
    post: (message, transfer) => worker.postMessage(message, transfer),
    terminate: () => worker.terminate(),
    onMessage: (cb) => {
      worker.onmessage = (event) => cb(event.data);
    },
    onExit: (cb) => {
      onExit = cb;
    },
  };
}

setWorkerEnvironment({
  spawn: spawnWebWorker,
  workerCount: () => defaultWorkerCount(globalThis.navigator?.hardwareConcurrency ?? 1),
  init,
});
