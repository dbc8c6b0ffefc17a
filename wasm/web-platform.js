// What the browser entry knows of its environment (the counterpart of wasm/node-platform.js): how
// to start a pool worker as a module Web Worker and how many; no file paths and no directories.
import { defaultWorkerCount } from './worker-pool.js';

/**
 * given: what the page's first init() was told ({ wasmUrl, workerUrl }), for the library's own
 * workers, which load the module too.
 */
export function webPlatform(given) {
  return {
    spawnWorker: () => spawnWebWorker(given),
    workerCount: () => defaultWorkerCount(globalThis.navigator?.hardwareConcurrency ?? 1),
    fileAccess: null,
    openDirectory: null,
  };
}

// A pool worker (wasm/worker-pool.js) as a module Web Worker. The Worker and its URL are one
// expression so that bundlers (Vite, webpack) follow it and ship wasm/worker-web.js with its imports.
// The worker loads the module with the same wasmUrl as this thread did.
function spawnWebWorker(given) {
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
