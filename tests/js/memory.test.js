// Peak memory of a whole build, in a module of its own (a worker_threads Worker loads a fresh
// instance, whose heap top starts at the module's baseline): the allocator's peak beyond the input
// arrays must stay within 100 bytes per input vertex (issue 3's bound; measured about 82 for a
// float grid), also after every level and the per-level errors have been read.
import { Worker } from 'node:worker_threads';

const WORKER_SOURCE = `
const { parentPort, workerData } = require('node:worker_threads');
(async () => {
  try {
    const { init } = await import(workerData.api);
    const { gridMesh, syntheticTerrain } = await import(workerData.terrain);
    const lod = await init();
    const { positions, indices } = gridMesh(workerData.size, syntheticTerrain(workerData.size, 2), { cellSize: 20 });
    const baseline = lod.heapTopBytes();
    const h = lod.buildHierarchy(positions, indices, { priority: workerData.priority });
    const afterBuild = lod.heapTopBytes();
    let triangles = 0;
    for (let i = 0; i < h.levelCount; i++) triangles += h.level(i).triangleCount;
    const errors = h.stats.maxError;
    const afterReading = lod.heapTopBytes();
    parentPort.postMessage({
      vertices: positions.length / 3, input: positions.byteLength + indices.byteLength, baseline, afterBuild,
      afterReading, memory: lod.memoryBytes(), levels: h.levelCount, triangles, lastError: errors[errors.length - 1],
    });
    h.delete();
  } catch (e) {
    parentPort.postMessage({ error: String(e && e.stack || e) });
  }
})();
`;

function measure(priority) {
  return new Promise((resolve, reject) => {
    const worker = new Worker(WORKER_SOURCE, {
      eval: true,
      workerData: {
        api: new URL('../../wasm/node.js', import.meta.url).href,
        terrain: new URL('../../lib/terrain.js', import.meta.url).href,
        size: 513,
        priority,
      },
    });
    worker.once('message', (m) => {
      worker.terminate();
      if (m.error) reject(new Error(m.error));
      else resolve(m);
    });
    worker.once('error', reject);
  });
}

describe.each(['index', 'error'])("a 513 x 513 float grid, priority '%s'", (priority) => {
  let m;
  beforeAll(async () => {
    m = await measure(priority);
  }, 120_000);

  // 'error' carries the removed vertices (their lists and errors) and each candidate's cost on top.
  const limit = priority === 'error' ? 120 : 100;
  test(`peaks within ${limit} bytes per vertex beyond the input arrays`, () => {
    const beyond = (m.afterBuild - m.baseline - m.input) / m.vertices;
    expect(m.levels).toBeGreaterThan(20); // a real hierarchy was built
    expect(beyond).toBeGreaterThan(20); // the measure sees the build at all
    expect(beyond).toBeLessThan(limit);
  });

  test('reading every level and the errors does not raise the peak', () => {
    expect(m.triangles).toBeGreaterThan(2 * 512 * 512);
    expect(m.lastError).toBeGreaterThan(0);
    expect(m.afterReading).toBe(m.afterBuild);
  });

  test('the wasm memory holds the peak with little to spare', () => {
    expect(m.memory).toBeGreaterThanOrEqual(m.afterBuild);
    // The reservation is the measured need; growth past it is in 10% steps.
    expect((m.memory - m.baseline - m.input) / m.vertices).toBeLessThan(limit + 15);
  });
});
