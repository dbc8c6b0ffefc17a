// The options of lod.buildTiles, checked in one place (docs/API.md). Errors name the option.

// The defaults, written once (wasm/index.d.ts repeats them as @default tags and docs/API.md in its
// buildTiles block; tests/js/defaults.test.js compares them). edgeShare and cutRatio are tuning
// measured in docs/tiles.md: the share of a level's budget its edges may use, and the first cut's
// bound of a coarse tile relative to its budget (against its children's vertices).
export const TILE_DEFAULTS = Object.freeze({ tileSize: 256, maxError: 1, noDataFill: 0, edgeShare: 0.5, cutRatio: 1 });

const KNOWN = [
  'tileSize',
  'maxError',
  'workers',
  'pinned',
  'onProgress',
  'signal',
  'noData',
  'noDataFill',
  'cellSize',
  'edgeShare',
  'cutRatio',
  'levels',
  'shard',
  'resume',
];

import { describe } from '../wasm/describe.js';
import { checkWorkerCount } from '../wasm/worker-pool.js';

function positive(value, name) {
  if (typeof value !== 'number' || !Number.isFinite(value) || value <= 0)
    throw new RangeError(`buildTiles: option '${name}' must be a positive number, got ${describe(value)}`);
  return value;
}

function fraction(value, name) {
  if (typeof value !== 'number' || !(value > 0 && value <= 1))
    throw new RangeError(`buildTiles: option '${name}' must be a number in (0, 1], got ${describe(value)}`);
  return value;
}

export function tileOptions(options) {
  if (options === null || typeof options !== 'object' || Array.isArray(options))
    throw new TypeError(`buildTiles: options must be an object, got ${describe(options)}`);
  for (const name of Object.keys(options))
    if (!KNOWN.includes(name)) throw new TypeError(`buildTiles: unknown option '${name}' (known: ${KNOWN.join(', ')})`);
  const o = {
    tileSize: options.tileSize ?? TILE_DEFAULTS.tileSize,
    maxError: positive(options.maxError ?? TILE_DEFAULTS.maxError, 'maxError'),
    workers: options.workers,
    pinned: options.pinned,
    onProgress: options.onProgress,
    signal: options.signal,
    noData: options.noData,
    noDataFill: options.noDataFill ?? TILE_DEFAULTS.noDataFill,
    cellSize: options.cellSize,
    edgeShare: fraction(options.edgeShare ?? TILE_DEFAULTS.edgeShare, 'edgeShare'),
    cutRatio: positive(options.cutRatio ?? TILE_DEFAULTS.cutRatio, 'cutRatio'),
    levels: options.levels,
    shard: options.shard,
    resume: options.resume,
  };
  if (!Number.isInteger(o.tileSize) || o.tileSize < 2 || o.tileSize > 4096)
    throw new RangeError(`buildTiles: option 'tileSize' must be an integer in 2..4096, got ${describe(o.tileSize)}`);
  if (o.workers !== undefined) checkWorkerCount(o.workers, 'buildTiles', describe);
  if (o.pinned !== undefined && !Array.isArray(o.pinned) && !ArrayBuffer.isView(o.pinned))
    throw new TypeError(`buildTiles: option 'pinned' must be a Uint32Array of sample ids, got ${describe(o.pinned)}`);
  if (o.onProgress !== undefined && typeof o.onProgress !== 'function')
    throw new TypeError(`buildTiles: option 'onProgress' must be a function, got ${describe(o.onProgress)}`);
  if (o.signal !== undefined && (typeof o.signal !== 'object' || typeof o.signal?.aborted !== 'boolean'))
    throw new TypeError(`buildTiles: option 'signal' must be an AbortSignal, got ${describe(o.signal)}`);
  if (o.noData !== undefined && o.noData !== null && typeof o.noData !== 'number')
    throw new TypeError(`buildTiles: option 'noData' must be a number, got ${describe(o.noData)}`);
  if (typeof o.noDataFill !== 'number' || !Number.isFinite(o.noDataFill))
    throw new TypeError(`buildTiles: option 'noDataFill' must be a finite number, got ${describe(o.noDataFill)}`);
  if (
    o.levels !== undefined &&
    !(
      Array.isArray(o.levels) &&
      o.levels.length === 2 &&
      o.levels.every((l) => Number.isInteger(l) && l >= 0) &&
      o.levels[0] <= o.levels[1]
    )
  )
    throw new RangeError(
      `buildTiles: option 'levels' must be [first, last] with 0 <= first <= last, got ${describe(o.levels)}`,
    );
  if (
    o.shard !== undefined &&
    !(
      Array.isArray(o.shard) &&
      o.shard.length === 2 &&
      Number.isInteger(o.shard[0]) &&
      Number.isInteger(o.shard[1]) &&
      o.shard[1] >= 1 &&
      o.shard[0] >= 0 &&
      o.shard[0] < o.shard[1]
    )
  )
    throw new RangeError(`buildTiles: option 'shard' must be [i, N] with 0 <= i < N, got ${describe(o.shard)}`);
  if (o.resume !== undefined && (typeof o.resume?.has !== 'function' || typeof o.resume?.load !== 'function'))
    throw new TypeError(
      `buildTiles: option 'resume' must be { has(level, x, y), load(level, x, y) }, got ${describe(o.resume)}`,
    );
  return o;
}
