// lod.buildHierarchyAsync: builds in real worker_threads workers. Every level of every hierarchy
// passes the independent validators; pins stay; cuts are valid and within their bound; the levels
// are as good as one instance's at equal triangle counts; the same input gives the same hierarchy;
// an abort rejects with its reason and a worker that dies rejects with a clear Error, and the module
// goes on working.
import { createHash } from 'node:crypto';
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import Delaunator from 'delaunator';
import { init } from '../../wasm/node.js';
import { loadFujiGrid } from '../../lib/png-node.js';
import { gridMesh } from '../../lib/terrain.js';
import { parseObj } from '../../lib/obj.js';
import { createRng } from '../../lib/random.js';
import { validateLevel } from './validator.js';
import { errorRatios, worstErrorRatio } from '../../lib/level-errors.js';
import { summarizeSurface, checkSurfaceLevel } from './surface-validator.js';

let lod, fuji;
beforeAll(async () => {
  lod = await init();
  const g = loadFujiGrid();
  fuji = gridMesh(g.size, g.heights, { cellSize: 15 });
});

function levelsHash(h) {
  const hash = createHash('sha256');
  for (let i = 0; i < h.levelCount; i++) {
    const { indices } = h.level(i);
    hash.update(new Uint8Array(indices.buffer, indices.byteOffset, indices.byteLength));
  }
  hash.update(new Uint8Array(Float64Array.from(h.stats.maxError).buffer));
  return hash.digest('hex');
}

function validatePlanar(mesh, h, pinned = []) {
  const input = { positions: mesh.positions, stride: 3, indices: mesh.indices, pinned };
  let previous = null;
  for (let i = 0; i < h.levelCount; i++) {
    const level = h.level(i).indices;
    const error = validateLevel(input, level, previous);
    if (error) throw new Error(`level ${i}: ${error}`);
    previous = level;
  }
}

function delaunayTerrain(n, seed) {
  const rng = createRng(seed);
  const positions = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    const x = rng() * 1000,
      y = rng() * 1000;
    positions.set([x, y, 40 * Math.sin(x / 70) * Math.cos(y / 90) + 10 * Math.sin(x / 13 + y / 17)], 3 * i);
  }
  const coords = new Float64Array(2 * n);
  for (let i = 0; i < n; i++) ((coords[2 * i] = positions[3 * i]), (coords[2 * i + 1] = positions[3 * i + 1]));
  // Delaunator's triangles run clockwise with y up: turned round, they are as the validator's level 0.
  const t = new Delaunator(coords).triangles;
  const indices = new Uint32Array(t.length);
  for (let i = 0; i < t.length; i += 3) indices.set([t[i], t[i + 2], t[i + 1]], i);
  return { positions, indices };
}

test('fuji in 2 workers: every level valid, pins kept, levels as good as one instance, cuts within bound', async () => {
  const pinned = [1000, 50000, 200000];
  const single = lod.buildHierarchy(fuji.positions, fuji.indices, { pinned });
  const rounds = [];
  const h = await lod.buildHierarchyAsync(fuji.positions, fuji.indices, {
    workers: 2,
    pinned,
    onProgress: (round, vertexCount, detail) => rounds.push({ round, vertexCount, detail }),
  });
  try {
    validatePlanar(fuji, h, pinned);
    expect(h.mode).toBe('planar');
    const ratio = worstErrorRatio(h.stats, single.stats);
    console.log(
      `fuji, 2 workers: ${h.levelCount} levels (one instance ${single.levelCount}), worst max error / one instance's at equal triangle counts ${ratio.toFixed(3)}`,
    );
    expect(ratio).toBeLessThan(1.035);
    // Progress: every round once, in order, the vertex count going down, some rounds in workers.
    expect(rounds.map((r) => r.round)).toEqual(rounds.map((_, i) => i + 1));
    for (let i = 1; i < rounds.length; i++) expect(rounds[i].vertexCount).toBeLessThan(rounds[i - 1].vertexCount);
    expect(rounds.some((r) => r.detail?.inWorkers && r.detail.regions.length === 2)).toBe(true);
    // Its time splits into the wait for the regions and this thread's own work.
    const { count, regionMs, serialMs } = h.stats.workers;
    expect(count).toBe(2);
    expect(regionMs).toBeGreaterThan(0);
    expect(serialMs).toBeGreaterThan(0);
    expect(regionMs + serialMs).toBeGreaterThanOrEqual(0.9 * h.stats.buildMs);
    expect(regionMs + serialMs).toBeLessThanOrEqual(1.1 * h.stats.buildMs + 50);
    expect(single.stats.workers).toBeUndefined();
    // Each worker holds a region: less than this instance, which held the whole input.
    expect(h.stats.workers.memoryBytes).toBeGreaterThan(0);
    expect(h.stats.workers.memoryBytes).toBeLessThanOrEqual(lod.memoryBytes());
    // Cuts: valid and within their bound, like a level.
    const top = h.stats.maxError[h.levelCount - 1];
    for (const bound of [2, 20, top / 3]) {
      const cut = h.extract({ maxError: bound });
      expect(cut.maxError).toBeLessThanOrEqual(bound);
      const error = validateLevel({ positions: fuji.positions, stride: 3, indices: fuji.indices, pinned }, cut.indices);
      expect(error).toBe('');
    }
    expect(h.locate(3000, 3000, h.levelCount - 1)).not.toBeNull();
  } finally {
    h.delete();
    single.delete();
  }
});

test('the same input and options give the same hierarchy; workers: 1 is buildHierarchy itself', async () => {
  const a = await lod.buildHierarchyAsync(fuji.positions, fuji.indices, { workers: 2 });
  const b = await lod.buildHierarchyAsync(fuji.positions, fuji.indices, { workers: 2 });
  const one = await lod.buildHierarchyAsync(fuji.positions, fuji.indices, { workers: 1 });
  const single = lod.buildHierarchy(fuji.positions, fuji.indices);
  try {
    expect(levelsHash(a)).toBe(levelsHash(b));
    expect(levelsHash(one)).toBe(levelsHash(single));
  } finally {
    for (const h of [a, b, one, single]) h.delete();
  }
});

test('a Delaunay terrain (not a grid) in 3 workers: every level valid', async () => {
  const mesh = delaunayTerrain(60000, 5);
  const h = await lod.buildHierarchyAsync(mesh.positions, mesh.indices, { workers: 3 });
  const single = lod.buildHierarchy(mesh.positions, mesh.indices);
  try {
    validatePlanar(mesh, h);
    // Its coarsest levels (below 1/16 of the input, built here either way, from a different mesh)
    // differ from one instance's by several percent either way; the mean shows what regions cost.
    const { worst, geoMean } = errorRatios(h.stats, single.stats);
    console.log(
      `Delaunay terrain, 3 workers: max error / one instance's worst ${worst.toFixed(3)}, geometric mean ${geoMean.toFixed(3)}`,
    );
    expect(worst).toBeLessThan(1.1);
    expect(geoMean).toBeLessThan(1.03);
  } finally {
    h.delete();
    single.delete();
  }
});

test('a surface mesh in 2 workers: every level a valid surface with no added defect', async () => {
  const bunny = parseObj(readFileSync(new URL('../../fixtures/stanford-bunny.obj', import.meta.url), 'utf8'));
  const h = await lod.buildHierarchyAsync(bunny.positions, bunny.indices, { workers: 2 });
  try {
    expect(h.mode).toBe('surface');
    const input = summarizeSurface(bunny.positions, bunny.indices);
    for (let i = 1; i < h.levelCount; i++) {
      const error = checkSurfaceLevel(bunny.positions, input, h.level(i).indices);
      if (error) throw new Error(`level ${i}: ${error}`);
    }
    expect(h.levelCount).toBeGreaterThan(20);
  } finally {
    h.delete();
  }
});

test("an abort rejects with the signal's reason, and the next build works", async () => {
  const controller = new AbortController();
  const reason = new Error('stop now');
  const building = lod.buildHierarchyAsync(fuji.positions, fuji.indices, {
    workers: 2,
    signal: controller.signal,
    onProgress: (round) => round === 3 && controller.abort(reason),
  });
  await expect(building).rejects.toBe(reason);
  const h = await lod.buildHierarchyAsync(fuji.positions, fuji.indices, { workers: 2 });
  expect(h.levelCount).toBeGreaterThan(10);
  h.delete();
});

test('bad input rejects with the message buildHierarchy gives, naming the item', async () => {
  const indices = Uint32Array.from(fuji.indices);
  indices[300] = 10 ** 7;
  await expect(lod.buildHierarchyAsync(fuji.positions, indices, { workers: 2 })).rejects.toThrow(
    /buildHierarchyAsync: index 10000000 in triangle 100 is out of range/,
  );
  await expect(lod.buildHierarchyAsync(fuji.positions, fuji.indices, { workers: 0 })).rejects.toThrow(
    /option 'workers'/,
  );
});

test('a worker that dies mid-build rejects with an Error naming it; the next build starts new workers', async () => {
  // Every worker_threads Worker the library posts to from here on is recorded, so the test can stop
  // one the way a crash would (its thread exits with no reply).
  const { Worker } = createRequire(import.meta.url)('node:worker_threads');
  const post = Worker.prototype.postMessage;
  const spawned = [];
  Worker.prototype.postMessage = function (...args) {
    if (!spawned.includes(this)) spawned.push(this);
    return post.apply(this, args);
  };
  try {
    let killed = false;
    const building = lod.buildHierarchyAsync(fuji.positions, fuji.indices, {
      workers: 3, // a pool of its own: the earlier tests' pools were spawned before the recording
      onProgress: (round, count, detail) => {
        if (detail.inWorkers && !killed) {
          killed = true;
          spawned[1].terminate();
        }
      },
    });
    await expect(building).rejects.toThrow(/worker 1 stopped/);
    expect(spawned.length).toBe(3);
    const h = await lod.buildHierarchyAsync(fuji.positions, fuji.indices, { workers: 3 });
    expect(spawned.length).toBe(6);
    validatePlanar(fuji, h);
    h.delete();
  } finally {
    Worker.prototype.postMessage = post;
  }
});
