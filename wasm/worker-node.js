// Entry of a Node worker_threads worker of the pool (wasm/node-workers.js spawns it): the library's
// jobs (wasm/library-jobs.js) over parentPort, with the library loaded through wasm/node.js.
import { parentPort } from 'node:worker_threads';

// geotiff's decoder pool imports the `web-worker` package, which takes any worker thread without a
// global Worker for one of its own children and fails on load. This thread never starts Web Workers,
// so a Worker that refuses is enough; the imports come after it.
globalThis.Worker ??= class {
  constructor() {
    throw new Error('restricted-lod: no Web Workers inside a pool worker');
  }
};
const { init } = await import('./node.js');
const { nodePlatform } = await import('./node-platform.js');
const { serveJobs } = await import('./worker-jobs.js');
const { libraryJobs } = await import('./library-jobs.js');

const onMessage = serveJobs((message, transfer) => parentPort.postMessage(message, transfer), {
  init,
  handlers: libraryJobs,
  platform: nodePlatform(),
  // Let the error message reach the main thread before the thread ends.
  exit: (code) => setTimeout(() => process.exit(code), 10),
});
parentPort.on('message', onMessage);
