// Peak memory of one surface-mode build, in a worker of its own: a worker_threads Worker loads a
// fresh module instance, whose heap top starts at the module's baseline, and the heap top only grows
// (sbrk), so the top after the build is the build's peak. In the benchmark's own instance the top
// would carry the peaks of earlier, larger builds.

import { Worker } from 'node:worker_threads';

const WORKER_SOURCE = `
const { parentPort, workerData } = require('node:worker_threads');
(async () => {
  try {
    const { init } = await import(workerData.api);
    const lod = await init();
    const { positions, indices, options } = workerData;
    const baseline = lod.heapTopBytes();
    const h = lod.buildHierarchy(positions, indices, options);
    const afterBuild = lod.heapTopBytes();
    h.delete();
    parentPort.postMessage({ baseline, afterBuild });
  } catch (e) {
    parentPort.postMessage({ error: String((e && e.stack) || e) });
  }
})();
`;

/**
 * Builds the hierarchy once in a fresh instance; returns { peakBytes, bytesPerVertex }: the heap
 * top's growth, and that growth beyond the input arrays (positions and indices as passed, which the
 * wrapper copies in) per input vertex (unused vertices included, as the caller passes them).
 */
export function measureSurfaceMemory(positions, indices, options) {
  return new Promise((resolve, reject) => {
    const worker = new Worker(WORKER_SOURCE, {
      eval: true,
      workerData: { api: new URL('../wasm/node.js', import.meta.url).href, positions, indices, options },
    });
    worker.once('message', (m) => {
      worker.terminate();
      if (m.error) return reject(new Error(m.error));
      const peakBytes = m.afterBuild - m.baseline;
      const beyond = peakBytes - positions.byteLength - indices.byteLength;
      resolve({ peakBytes, bytesPerVertex: beyond / (positions.length / 3) });
    });
    worker.once('error', reject);
  });
}
