// wasm/worker-pool.js on its own, with real worker_threads workers that speak the library's worker
// protocol (wasm/worker-jobs.js) with the test jobs of tests/js/workers/pool-jobs.js: a job, state
// kept between calls on one worker, a worker killed mid-call, a job that fails, close() with calls
// pending, and the in-thread adapter.
import { WorkerPool, inThreadAdapter } from '../../wasm/worker-pool.js';
import { spawnNodeWorker as spawnLibraryWorker } from '../../wasm/node-workers.js';
import { serveJobs } from '../../wasm/worker-jobs.js';
import { init } from '../../wasm/node.js';
import { poolJobs } from './workers/pool-jobs.js';

const spawnNodeWorker = () => spawnLibraryWorker(new URL('./workers/pool-worker.js', import.meta.url));

test('a job runs on a worker and its result comes back', async () => {
  const pool = new WorkerPool({ size: 2, spawn: spawnNodeWorker });
  try {
    expect(pool.size).toBe(2);
    const data = new Float64Array([1.5, 2.5]);
    const results = await Promise.all([
      pool.run('pool.echo', { a: 1, data }),
      pool.run('pool.echo', 'two'),
      pool.run('pool.wasmBytes'),
    ]);
    expect(results[0].a).toBe(1);
    expect(Array.from(results[0].data)).toEqual([1.5, 2.5]);
    expect(results[1]).toBe('two');
    expect(results[2]).toBeGreaterThan(0);
  } finally {
    pool.close();
  }
});

test('a worker keeps its state between calls, and workers do not share it', async () => {
  const pool = new WorkerPool({ size: 2, spawn: spawnNodeWorker });
  try {
    expect(await pool.call(0, 'pool.count', { add: 2 })).toBe(2);
    expect(await pool.call(0, 'pool.count', { add: 3 })).toBe(5);
    expect(await pool.call(1, 'pool.count', { add: 1 })).toBe(1);
  } finally {
    pool.close();
  }
});

test('progress reaches the caller; a failing job rejects with its message and the worker goes on', async () => {
  const pool = new WorkerPool({ size: 1, spawn: spawnNodeWorker });
  try {
    const seen = [];
    expect(await pool.run('pool.wait', { ms: 10 }, { onProgress: (p) => seen.push(p) })).toBe(10);
    expect(seen).toEqual(['waiting']);
    await expect(pool.run('pool.fail', { message: 'bad tile 3/1/2' })).rejects.toThrow('bad tile 3/1/2');
    await expect(pool.run('no.such.job')).rejects.toThrow(/no job 'no.such.job'/);
    expect(await pool.run('pool.echo', 7)).toBe(7);
  } finally {
    pool.close();
  }
});

test('a worker killed mid-call rejects its calls with a clear error; the other worker goes on', async () => {
  const adapters = [];
  const pool = new WorkerPool({ size: 2, spawn: (i) => (adapters[i] = spawnNodeWorker()) });
  try {
    await pool.call(0, 'pool.echo', 0); // both loaded
    await pool.call(1, 'pool.echo', 0);
    const pending = pool.call(0, 'pool.wait', { ms: 5000 });
    setTimeout(() => adapters[0].worker.terminate(), 50);
    await expect(pending).rejects.toThrow(/worker 0 stopped/);
    expect(await pool.run('pool.echo', 'still here')).toBe('still here');
    await expect(pool.call(0, 'pool.echo', 1)).rejects.toThrow(/no worker 0/);
  } finally {
    pool.close();
  }
});

test('close() terminates the workers and rejects pending and queued calls with its reason', async () => {
  const pool = new WorkerPool({ size: 1, spawn: spawnNodeWorker });
  const reason = new Error('aborted by the test');
  const running = pool.run('pool.wait', { ms: 5000 });
  const queued = pool.run('pool.echo', 1);
  setTimeout(() => pool.close(reason), 50);
  await expect(running).rejects.toBe(reason);
  await expect(queued).rejects.toBe(reason);
  await expect(pool.run('pool.echo', 2)).rejects.toBe(reason);
});

test('the in-thread adapter runs the same handlers without a worker', async () => {
  const pool = new WorkerPool({
    size: 1,
    spawn: () => inThreadAdapter((post) => serveJobs(post, { init, handlers: poolJobs })),
  });
  try {
    expect(await pool.run('pool.count', { add: 4 })).toBe(4);
    expect(await pool.run('pool.count', { add: 1 })).toBe(5);
    await expect(pool.run('pool.fail', { message: 'here too' })).rejects.toThrow('here too');
  } finally {
    pool.close();
  }
});
