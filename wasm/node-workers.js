// Node-only: spawns the pool's workers as worker_threads (reached only from wasm/node.js, so that
// the browser entry never sees node: imports).
import { Worker } from 'node:worker_threads';
import { availableParallelism, cpus } from 'node:os';
import { defaultWorkerCount } from './worker-pool.js';

/**
 * An adapter for wasm/worker-pool.js over a new worker_threads Worker running `script` (the
 * library's own worker entry, wasm/worker-node.js, unless another is named).
 */
export function spawnNodeWorker(script = new URL('./worker-node.js', import.meta.url)) {
  const worker = new Worker(script);
  let why = null;
  let onExit = () => {};
  worker.on('error', (error) => {
    why =
      error?.code === 'ERR_WORKER_OUT_OF_MEMORY'
        ? `out of memory (JS heap): ${error.message}`
        : String(error?.message ?? error);
  });
  worker.on('exit', (code) => onExit(why ?? `exit code ${code}`));
  return {
    worker,
    post: (message, transfer) => worker.postMessage(message, transfer),
    terminate: () => {
      worker.terminate();
    },
    // An idle pool kept for the next build must not keep the process alive.
    hold: () => worker.ref(),
    release: () => worker.unref(),
    onMessage: (cb) => worker.on('message', cb),
    onExit: (cb) => {
      onExit = cb;
    },
  };
}

export function nodeWorkerCount() {
  return defaultWorkerCount(typeof availableParallelism === 'function' ? availableParallelism() : cpus().length);
}
