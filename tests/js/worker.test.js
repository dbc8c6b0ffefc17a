// The library inside a Web Worker, approximated by a worker_threads Worker (the closest Node
// analogue): the worker imports wasm/node.js, builds a grid's hierarchy and posts the level counts
// back. The main thread checks them against Euler's formula and against its own build.
import { Worker } from 'node:worker_threads';
import { init } from '../../wasm/node.js';
import { gridMesh } from '../../lib/terrain.js';

const N = 17; // 17 x 17 vertices: 512 triangles, 64 boundary vertices

// Runs in the worker (a CommonJS eval worker, so it loads the ES modules with import()).
const WORKER_SOURCE = `
const { parentPort, workerData } = require('node:worker_threads');
(async () => {
  try {
    const { init } = await import(workerData.api);
    const { gridMesh } = await import(workerData.terrain);
    const lod = await init();
    const heights = Float32Array.from({ length: workerData.n ** 2 }, (_, i) => Math.sin(i * 0.7) * 3);
    const { positions, indices } = gridMesh(workerData.n, heights);
    const h = lod.buildHierarchy(positions, indices, { keepBoundary: true });
    const levels = [];
    for (let i = 0; i < h.levelCount; i++) {
      const level = h.level(i);
      levels.push({ triangleCount: level.triangleCount, vertexCount: level.vertexCount, indexCount: level.indices.length });
    }
    const coarsest = h.level(h.levelCount - 1).indices;
    h.delete();
    // The indices travel as a transferred buffer, as a real worker would hand them to the page.
    parentPort.postMessage({ levels, coarsest }, [coarsest.buffer]);
  } catch (error) {
    parentPort.postMessage({ error: String(error && error.stack || error) });
  }
})();
`;

function runWorker() {
  return new Promise((resolve, reject) => {
    const worker = new Worker(WORKER_SOURCE, {
      eval: true,
      workerData: {
        n: N,
        api: new URL('../../wasm/node.js', import.meta.url).href,
        terrain: new URL('../../lib/terrain.js', import.meta.url).href,
      },
    });
    worker.once('message', (message) => {
      worker.terminate();
      if (message.error) reject(new Error(message.error));
      else resolve(message);
    });
    worker.once('error', reject);
  });
}

test('a hierarchy built in a worker has the right level triangle counts', async () => {
  const { levels, coarsest } = await runWorker();
  expect(levels.length).toBeGreaterThan(2);
  expect(levels[0]).toEqual({ triangleCount: 2 * (N - 1) ** 2, vertexCount: N * N, indexCount: 6 * (N - 1) ** 2 });
  const boundary = 4 * (N - 1);
  for (let i = 0; i < levels.length; i++) {
    const { triangleCount, vertexCount, indexCount } = levels[i];
    expect(indexCount).toBe(3 * triangleCount);
    // A triangulated disk with V vertices, B of them on the boundary, has 2V - B - 2 triangles; with
    // keepBoundary all B = 4(N-1) boundary vertices stay in every level.
    expect(triangleCount).toBe(2 * vertexCount - boundary - 2);
    if (i > 0) expect(vertexCount).toBeLessThan(levels[i - 1].vertexCount);
  }
  // (not toBeInstanceOf: the message arrives in Node's realm, not the Jest sandbox's)
  expect(Object.prototype.toString.call(coarsest)).toBe('[object Uint32Array]');
  expect(coarsest.length).toBe(3 * levels.at(-1).triangleCount);

  // The same build on the main thread (its own instance) gives the same levels.
  const lod = await init();
  const heights = Float32Array.from({ length: N * N }, (_, i) => Math.sin(i * 0.7) * 3);
  const { positions, indices } = gridMesh(N, heights);
  const h = lod.buildHierarchy(positions, indices, { keepBoundary: true });
  expect(h.stats.levelTriangleCounts).toEqual(levels.map((l) => l.triangleCount));
  expect(Array.from(h.level(h.levelCount - 1).indices)).toEqual(Array.from(coarsest));
  h.delete();
});

test('two workers at once each load their own instance and agree', async () => {
  const [a, b] = await Promise.all([runWorker(), runWorker()]);
  expect(a.levels).toEqual(b.levels);
  expect(Array.from(a.coarsest)).toEqual(Array.from(b.coarsest));
});
