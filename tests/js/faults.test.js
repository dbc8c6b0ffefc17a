// Faults: running out of wasm memory inside a call, and a Worker terminated mid-build.
//
// Each scenario runs in a worker_threads Worker, so it has a module instance of its own (a fault
// that breaks one cannot break the next test's), and reports back what it saw: what the call threw
// (an Error and its message, or a value of another type), the allocator's heap top before and after,
// and whether a small build still works in the same instance afterwards.
//
// Out of memory: the wrapper reserves a build's measured need before it starts (wasm/api.js), so an
// input that is simply too large is refused with an Error up front (tests/js/errors.test.js). These
// tests reach an allocation failure past that reservation: the contraction planner's tables are
// O(d^3) bytes for a vertex of degree d with no 1-step target (src/contraction/contraction_planner.cpp), and the
// step-by-step API and builds with unlimited maxDegree/maxSteps plan such vertices.
import { Worker } from 'node:worker_threads';

const api = new URL('../../wasm/node.js', import.meta.url).href;
const terrain = new URL('../../lib/terrain.js', import.meta.url).href;

// Shared by the workers: a pinwheel star of degree d (d/2 tips on the unit circle, each followed by
// a concave corner, so no neighbour sees the whole link and the planner needs its full tables), and
// a report of what a call threw.
const PRELUDE = `
const { parentPort, workerData } = require('node:worker_threads');
function pinwheel(d) {
  const xy = [0, 0];
  const tips = d / 2;
  for (let i = 0; i < d; i++) {
    const angle = (2 * Math.PI * (Math.floor(i / 2) + (i % 2 ? 0.3 : 0))) / tips;
    const r = i % 2 ? 0.5 : 1;
    xy.push(r * Math.cos(angle), r * Math.sin(angle));
  }
  const idx = [];
  for (let i = 0; i < d; i++) idx.push(0, 1 + i, 1 + ((i + 1) % d));
  return { positions: new Float64Array(xy), indices: new Uint32Array(idx) };
}
function thrown(fn) {
  try {
    fn();
    return { threw: false };
  } catch (e) {
    return e instanceof Error
      ? { threw: true, isError: true, name: e.constructor.name, message: String(e.message) }
      : { threw: true, isError: false, type: typeof e, value: String(e) };
  }
}
function smallBuildWorks(lod, gridMesh) {
  try {
    const m = gridMesh(9, Float32Array.from({ length: 81 }, (_, i) => i % 5));
    const h = lod.buildHierarchy(m.positions, m.indices);
    const ok = h.levelCount > 1 && h.level(h.levelCount - 1).triangleCount < 128;
    h.delete();
    return ok;
  } catch (e) {
    return false;
  }
}
`;

function runWorker(body, workerData = {}, { onMessage } = {}) {
  return new Promise((resolve, reject) => {
    const worker = new Worker(
      `${PRELUDE}\n(async () => {\n  try {\n${body}\n  } catch (e) { parentPort.postMessage({ error: String(e && e.stack || e) }); }\n})();`,
      {
        eval: true,
        workerData: { api, terrain, ...workerData },
      },
    );
    worker.on('message', (message) => {
      if (onMessage && onMessage(message, worker)) return;
      worker.terminate();
      if (message.error) reject(new Error(message.error));
      else resolve(message);
    });
    worker.once('error', reject);
  });
}

describe('out of wasm memory inside a call', () => {
  // Degree 1700: the planner asks for 1700^3 bytes (4.9 GB), beyond the 4 GiB limit, at once.
  test('Triangulation.contractibility and contract: a result or an Error naming the vertex, no leak, the module still works', async () => {
    const r = await runWorker(`
      const { init } = await import(workerData.api);
      const { gridMesh } = await import(workerData.terrain);
      const lod = await init();
      const { positions, indices } = pinwheel(1700);
      const t = new lod.Triangulation(positions, indices, { stride: 2 });
      const before = lod.heapTopBytes();
      const first = thrown(() => t.contractibility(0));
      for (let i = 0; i < 4; i++) thrown(() => t.contractibility(0));
      const contract = thrown(() => t.contract(0));
      const after = lod.heapTopBytes();
      const valid = t.validate().ok;
      t.delete();
      parentPort.postMessage({ first, contract, before, after, valid, works: smallBuildWorks(lod, gridMesh) });
    `);
    expect(r.works).toBe(true);
    expect(r.valid).toBe(true);
    // What a caller can handle: a plan, null (no plan within what memory allows), or an Error
    // naming the vertex -- never a bare value thrown through the wrapper.
    for (const [what, outcome] of [
      ['contractibility', r.first],
      ['contract', r.contract],
    ]) {
      if (!outcome.threw) continue;
      expect(outcome).toMatchObject({ isError: true });
      expect(outcome.message).toMatch(new RegExp(`^${what}: .*vertex 0`));
    }
    expect(r.after - r.before).toBeLessThan(1 << 20);
  }, 60_000);

  test('buildHierarchy with unlimited maxDegree and maxSteps: a hierarchy or an Error, nothing leaked, the module still works', async () => {
    const r = await runWorker(`
      const { init } = await import(workerData.api);
      const { gridMesh } = await import(workerData.terrain);
      const lod = await init();
      const { positions, indices } = pinwheel(1700);
      const options = { stride: 2, maxDegree: 2 ** 30, maxSteps: 2 ** 30 };
      const first = thrown(() => lod.buildHierarchy(positions, indices, options).delete());
      const afterFirst = lod.heapTopBytes();
      for (let i = 0; i < 5; i++) thrown(() => lod.buildHierarchy(positions, indices, options).delete());
      const afterSix = lod.heapTopBytes();
      parentPort.postMessage({ first, afterFirst, afterSix, works: smallBuildWorks(lod, gridMesh) });
    `);
    expect(r.works).toBe(true);
    // Built (the star's centre left where no plan fits in memory) or an Error; not a bare value.
    if (r.first.threw) {
      expect(r.first).toMatchObject({ isError: true });
      expect(r.first.message).toMatch(/^buildHierarchy: /);
    }
    // Five more failed builds reuse what the first left free: a leak of their inputs and
    // triangulations (about 60 kB each here) would raise the heap top.
    expect(r.afterSix - r.afterFirst).toBeLessThan(64 * 1024);
  }, 60_000);

  // Degree 1626: 1626^3 is just past 2^32, so in wasm's 32-bit size_t the table's size wraps round to
  // 4 MB while its indices run to 4.3 GB.
  test('a degree past the 32-bit size of the planner tables: a result or an Error, not a memory access out of bounds', async () => {
    const r = await runWorker(`
      const { init } = await import(workerData.api);
      const { gridMesh } = await import(workerData.terrain);
      const lod = await init();
      const { positions, indices } = pinwheel(1626);
      const t = new lod.Triangulation(positions, indices, { stride: 2 });
      const first = thrown(() => t.contractibility(0));
      const valid = thrown(() => { if (!t.validate().ok) throw new Error('invalid'); });
      parentPort.postMessage({ first, valid, works: smallBuildWorks(lod, gridMesh) });
    `);
    expect(r.first.name).not.toBe('RuntimeError');
    if (r.first.threw) {
      expect(r.first.isError).toBe(true);
      expect(r.first.message).toMatch(/^contractibility: .*vertex 0/);
    }
    expect(r.valid.threw).toBe(false);
    expect(r.works).toBe(true);
  }, 120_000);

  test('many big hierarchies kept until memory is full: each further build is an Error, and the module recovers', async () => {
    // 1025 x 1025 float grids (123 MiB each at their peak, about 70 MiB kept) until the 4 GiB limit,
    // then smaller builds in double precision with priority 'error', which need a little more than
    // the reservation estimates, into what is left.
    const r = await runWorker(`
      const { init } = await import(workerData.api);
      const { gridMesh } = await import(workerData.terrain);
      const lod = await init();
      const kept = [];
      const big = gridMesh(1025, Float32Array.from({ length: 1025 * 1025 }, (_, i) => Math.sin(i * 0.001) * 100));
      let refused;
      for (let i = 0; i < 80 && !refused; i++) {
        const r = thrown(() => kept.push(lod.buildHierarchy(big.positions, big.indices, { priority: 'index' })));
        if (r.threw) refused = r;
      }
      const smaller = [];
      for (let n = 640; n >= 160; n -= 40) {
        const m = gridMesh(n, Float32Array.from({ length: n * n }, (_, i) => Math.cos(i * 0.01) * 50));
        const r = thrown(() => kept.push(lod.buildHierarchy(Float64Array.from(m.positions), m.indices, { priority: 'error' })));
        smaller.push({ n, ...r });
        if (r.threw && !r.isError) break;
      }
      const memory = lod.memoryBytes();
      const stillWorks = smallBuildWorks(lod, gridMesh);
      for (const h of kept) h.delete();
      const m = gridMesh(257, null);
      const again = thrown(() => lod.buildHierarchy(m.positions, m.indices).delete());
      parentPort.postMessage({ kept: kept.length, refused, smaller, memory, stillWorks, again });
    `);
    expect(r.kept).toBeGreaterThan(40);
    expect(r.refused).toMatchObject({ threw: true, isError: true });
    expect(r.refused.message).toMatch(/input too large for wasm memory/);
    for (const s of r.smaller)
      if (s.threw) expect(s).toMatchObject({ isError: true, message: expect.stringMatching(/^buildHierarchy: /) });
    expect(r.stillWorks).toBe(true);
    expect(r.again.threw).toBe(false);
  }, 300_000);
});

describe('a Worker terminated mid-build', () => {
  // The worker builds a 1025 x 1025 grid and reports each round; the main thread terminates it at
  // the first report, in the middle of the native build.
  const BUILD = `
    const { init } = await import(workerData.api);
    const { gridMesh, syntheticTerrain } = await import(workerData.terrain);
    const lod = await init();
    const n = workerData.n;
    const { positions, indices } = gridMesh(n, syntheticTerrain(n, 3));
    parentPort.postMessage({ ready: true });
    const h = lod.buildHierarchy(positions, indices, {
      priority: workerData.priority,
      onProgress: (round) => parentPort.postMessage({ round }),
    });
    const levels = [];
    for (let i = 0; i < h.levelCount; i++) levels.push(h.level(i).triangleCount);
    h.delete();
    parentPort.postMessage({ done: true, levels });
  `;

  function buildAndTerminate(priority, atRound) {
    return new Promise((resolve, reject) => {
      const worker = new Worker(`${PRELUDE}\n(async () => {\n${BUILD}\n})();`, {
        eval: true,
        workerData: { api, terrain, n: 1025, priority },
      });
      let rounds = 0;
      worker.on('message', (m) => {
        if (m.round !== undefined && ++rounds === atRound) worker.terminate();
        if (m.done) reject(new Error('the build finished before it was terminated'));
      });
      worker.once('error', reject);
      worker.once('exit', (code) => resolve({ code, rounds }));
    });
  }

  function buildToTheEnd(n, priority) {
    return runWorker(BUILD, { n, priority }, { onMessage: (m) => !m.done });
  }

  test('the next instance builds the same hierarchy as one that was never interrupted', async () => {
    const reference = await buildToTheEnd(129, 'error');
    const killed = [];
    for (const [priority, round] of [
      ['index', 1],
      ['error', 1],
      ['error', 3],
    ])
      killed.push(await buildAndTerminate(priority, round));
    // Terminated while the native build ran (more rounds were to come).
    for (const k of killed) expect(k.rounds).toBeGreaterThanOrEqual(1);
    const after = await buildToTheEnd(129, 'error');
    expect(after.levels).toEqual(reference.levels);
    // Two at once after that, and the main thread's own instance, all fine.
    const [a, b] = await Promise.all([buildToTheEnd(129, 'error'), buildToTheEnd(129, 'error')]);
    expect(a.levels).toEqual(reference.levels);
    expect(b.levels).toEqual(reference.levels);
    const { init } = await import('../../wasm/node.js');
    const { gridMesh, syntheticTerrain } = await import('../../lib/terrain.js');
    const lod = await init();
    const m = gridMesh(129, syntheticTerrain(129, 3));
    const h = lod.buildHierarchy(m.positions, m.indices, { priority: 'error' });
    expect(h.stats.levelTriangleCounts).toEqual(reference.levels);
    h.delete();
  }, 300_000);

  test('terminated while loading the module: the next worker loads and builds', async () => {
    const worker = new Worker(
      `${PRELUDE}\n(async () => { const { init } = await import(workerData.api); await init(); })();`,
      {
        eval: true,
        workerData: { api },
      },
    );
    await new Promise((resolve) => setTimeout(resolve, 5));
    await worker.terminate();
    const after = await buildToTheEnd(33, 'index');
    expect(after.levels[0]).toBe(2 * 32 * 32);
  }, 60_000);
});
