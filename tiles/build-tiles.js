// lod.buildTiles(dem, options): a terrain tileset as an async iterable of tiles, built on a pool of
// workers (wasm/worker-pool.js) and streamed: finest tiles go out in quadtree (Morton) order and a
// parent is built as soon as its children exist, before any further finest tile, so that only a few
// tiles per level are held at once whatever the DEM's size. docs/tiles.md describes the rules.

import { WorkerPool, inThreadAdapter } from '../wasm/worker-pool.js';
import { serveJobs } from '../wasm/worker-jobs.js';
import { tileJobs } from './tile-jobs.js';
import { openDem } from './dem-source.js';
import { TileGrid } from './tile-grid.js';
import { tileOptions } from './tile-options.js';

let nextSourceId = 1;

// The public face of a tile record: what the worker built, with the heights as float32 and the data
// a parent needs (float64 heights, the edge rule's kept positions, edge profiles) kept aside.
function publicTile(record) {
  const { heights, kept, profiles, ...rest } = record;
  const tile = { ...rest, heights: Float32Array.from(heights) };
  Object.defineProperty(tile, 'carry', { value: { heights, kept, profiles }, enumerable: false });
  return tile;
}

function childInput(tile) {
  const { carry } = tile;
  return {
    window: tile.window,
    samples: tile.samples,
    indices: tile.indices,
    heights: carry.heights,
    kept: carry.kept,
    profiles: carry.profiles,
  };
}

// Tiles of the level range to build, in depth-first order: each task is { level, x, y }, with its
// children either built in the same run or (below the range, or already done) loaded.
function* rangeRoots(grid, a) {
  const { nx, ny } = grid.count(a);
  for (let y = 0; y < ny; y++) for (let x = 0; x < nx; x++) yield { level: a, x, y };
}

/**
 * lod.buildTiles (docs/tiles.md). platform: what the entry knows of its environment (how to start
 * workers, how many, how to read a path: wasm/node-platform.js); lod: this thread's library, for
 * the jobs that run here when workers is 1.
 */
export function buildTiles(dem, userOptions, { platform, lod }) {
  const options = tileOptions(userOptions === undefined ? {} : userOptions);
  let info = null;
  let resolveReady, rejectReady;
  const ready = new Promise((resolve, reject) => {
    resolveReady = resolve;
    rejectReady = reject;
  });
  ready.catch(() => {});

  async function* run() {
    const source = await openDem(dem, { noData: options.noData, cellSize: options.cellSize }, platform.fileAccess);
    const grid = new TileGrid({ width: source.width, height: source.height, tileSize: options.tileSize });
    const L = grid.finest;
    const [a, b] = options.levels ? [Math.max(0, options.levels[0]), Math.min(L, options.levels[1])] : [0, L];
    if (a > b)
      throw new RangeError(`buildTiles: option 'levels' ${options.levels.join('..')} holds no level of 0..${L}`);
    info = {
      width: source.width,
      height: source.height,
      cellSize: source.cellSize,
      tileSize: options.tileSize,
      levels: L + 1,
      finestLevel: L,
      maxError: options.maxError,
      edgeShare: options.edgeShare,
      noData: source.noData,
      dataType: source.dataType,
      georeference: source.georeference,
      levelRange: [a, b],
      shard: options.shard,
    };
    resolveReady(info);
    const pins = Array.from(options.pinned ?? []).sort((p, q) => p - q);
    for (const s of pins)
      if (!(s >= 0 && s < source.width * source.height))
        throw new RangeError(
          `buildTiles: pinned sample ${s} is out of range (the DEM has ${source.width * source.height})`,
        );
    const pinsIn = (win) =>
      pins.filter((s) => {
        const r = Math.floor(s / source.width),
          c = s % source.width;
        return r >= win.row0 && r <= win.row1 && c >= win.col0 && c <= win.col1;
      });

    const { signal } = options;
    if (signal?.aborted) throw signal.reason;
    const size = options.workers ?? platform.workerCount();
    const pool = new WorkerPool({
      size,
      spawn:
        size === 1
          ? () => inThreadAdapter((post) => serveJobs(post, { init: async () => lod, handlers: tileJobs, platform }))
          : platform.spawnWorker,
    });
    const onAbort = () => pool.close(signal.reason);
    signal?.addEventListener('abort', onAbort);
    const sourceId = nextSourceId++;
    const described = source.forWorkers();
    try {
      await Promise.all(
        Array.from({ length: size }, (_, i) => pool.call(i, 'tiles.open', { id: sourceId, described })),
      );
      yield* schedule({ pool, grid, source, sourceId, a, b, pinsIn, options });
    } catch (error) {
      if (signal?.aborted) throw signal.reason;
      throw error;
    } finally {
      signal?.removeEventListener('abort', onAbort);
      pool.close();
      source.close();
    }
  }

  const iterable = {
    get info() {
      return info;
    },
    ready,
    [Symbol.asyncIterator]() {
      const it = run();
      return {
        next: () =>
          it.next().catch((error) => {
            rejectReady(error);
            throw error;
          }),
        return: (value) => it.return(value),
        throw: (error) => it.throw(error),
      };
    },
  };
  return iterable;
}

const tileKey = (l, x, y) => `${l}/${x}/${y}`;

// The tiles of a run as a tree of tasks: tasks() walks it depth first and yields its leaves (level b,
// or a tile already done, to load), registering each parent with the children it waits for;
// deliver() hands a finished child to its parent and returns the parent once it has them all.
class TaskTree {
  #waiting = new Map(); // key -> { level, x, y, parentKey, children, slots, missing }

  constructor({ grid, a, b, shard, resume }) {
    Object.assign(this, { grid, a, b, shard, resume });
  }

  async *tasks() {
    const { grid, a, shard } = this;
    for (const root of rangeRoots(grid, a)) {
      if (shard && (root.y * grid.count(a).nx + root.x) % shard[1] !== shard[0]) continue;
      yield* this.#walk(root.level, root.x, root.y, null);
    }
  }

  async *#walk(l, x, y, parentKey) {
    if (this.resume && (await this.resume.has(l, x, y))) {
      if (parentKey) yield { kind: 'load', level: l, x, y, parentKey };
      return;
    }
    if (l === this.b) {
      yield { kind: l === this.grid.finest ? 'finest' : 'from-loaded', level: l, x, y, parentKey };
      return;
    }
    const children = this.grid.children(l, x, y);
    const k = tileKey(l, x, y);
    this.#waiting.set(k, {
      level: l,
      x,
      y,
      parentKey,
      children: new Array(children.length),
      slots: children.map((c) => tileKey(c.level, c.x, c.y)),
      missing: children.length,
    });
    for (const c of children) yield* this.#walk(c.level, c.x, c.y, k);
  }

  deliver(parentKey, tile) {
    if (!parentKey) return null;
    const entry = this.#waiting.get(parentKey);
    entry.children[entry.slots.indexOf(tileKey(tile.level, tile.x, tile.y))] = tile;
    if (--entry.missing > 0) return null;
    this.#waiting.delete(parentKey);
    return entry;
  }
}

// Builds one task's tile on worker i: a finest tile from the DEM, a parent from its children
// (given, or loaded from `resume` when an earlier run built them).
async function buildTask(pool, i, task, { grid, base, pinsIn, options }) {
  const { level, x, y } = task;
  const win = grid.window(level, x, y);
  const job = { ...base, level, x, y, win, pins: pinsIn(win), budget: grid.budget(options.maxError, level) };
  if (task.kind === 'finest') return publicTile(await pool.call(i, 'tiles.finest', job));
  const children = task.children ?? (await loadChildren(grid, options.resume, level, x, y));
  return publicTile(
    await pool.call(i, 'tiles.parent', { ...job, cutRatio: options.cutRatio, children: children.map(childInput) }),
  );
}

async function loadChildren(grid, resume, level, x, y) {
  return Promise.all(
    grid.children(level, x, y).map(async (c) => {
      const t = resume ? await resume.load(c.level, c.x, c.y) : null;
      if (!t)
        throw new Error(
          `buildTiles: tile ${c.level}/${c.x}/${c.y} is needed for level ${level} but was not built (build levels ${c.level}..${grid.finest} first)`,
        );
      return t;
    }),
  );
}

// Runs the tasks on the pool: a ready parent goes first, then the next finest (or lowest-in-range)
// tile in depth-first order; tiles are handed out as they complete, and no more are started while
// the consumer has a few waiting.
async function* schedule({ pool, grid, source, sourceId, a, b, pinsIn, options }) {
  const { resume, shard, onProgress } = options;
  const base = {
    source: sourceId,
    width: source.width,
    tileSize: grid.tileSize,
    edgeShare: options.edgeShare,
    fill: options.noDataFill,
  };
  const context = { grid, base, pinsIn, options };
  const total = countTasks(grid, a, b, shard);
  const tree = new TaskTree({ grid, a, b, shard, resume });
  const tasks = tree.tasks();
  const readyParents = [];
  const output = [];
  const idle = Array.from({ length: pool.size }, (_, i) => i);
  let done = 0,
    running = 0,
    exhausted = false,
    failure = null,
    wake = null;
  const notify = () => {
    const w = wake;
    wake = null;
    w?.();
  };
  const deliver = (parentKey, tile) => {
    const parent = tree.deliver(parentKey, tile);
    if (parent) readyParents.push(parent);
  };
  const finished = (i, task, tile) => {
    running--;
    idle.push(i);
    output.push(tile);
    deliver(task.parentKey, tile);
    done++;
    try {
      onProgress?.({ done, total, level: tile.level, x: tile.x, y: tile.y });
    } catch {
      // the caller's callback failing does not stop the build
    }
    notify();
  };
  const start = (i, task) => {
    running++;
    buildTask(pool, i, task, context).then(
      (tile) => finished(i, task, tile),
      (error) => {
        running--;
        failure ??= error;
        notify();
      },
    );
  };

  for (;;) {
    if (failure) throw failure;
    // Hand out work while a worker is idle and the consumer keeps up.
    while (idle.length && output.length < 2 * pool.size + 2 && !failure) {
      if (readyParents.length) {
        const p = readyParents.shift();
        start(idle.shift(), {
          kind: 'parent',
          level: p.level,
          x: p.x,
          y: p.y,
          parentKey: p.parentKey,
          children: p.children,
        });
        continue;
      }
      if (exhausted) break;
      const next = await tasks.next();
      if (next.done) {
        exhausted = true;
        break;
      }
      const task = next.value;
      if (task.kind === 'load') {
        const t = await resume.load(task.level, task.x, task.y);
        if (!t)
          throw new Error(`buildTiles: tile ${task.level}/${task.x}/${task.y} is marked done but cannot be loaded`);
        deliver(task.parentKey, t);
        continue;
      }
      start(idle.shift(), task);
    }
    if (output.length) {
      yield output.shift();
      continue;
    }
    if (failure) throw failure;
    if (exhausted && running === 0 && readyParents.length === 0) return;
    await new Promise((resolve) => (wake = resolve));
  }
}

function countTasks(grid, a, b, shard) {
  if (!shard) return grid.totalTiles([a, b]);
  let n = 0;
  const { nx } = grid.count(a);
  const walk = (l, x, y) => {
    n++;
    if (l < b) for (const c of grid.children(l, x, y)) walk(c.level, c.x, c.y);
  };
  for (const r of rangeRoots(grid, a)) if ((r.y * nx + r.x) % shard[1] === shard[0]) walk(r.level, r.x, r.y);
  return n;
}
