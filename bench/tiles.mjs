// Terrain tiles: build time and memory on a generated DEM, and triangles at the finest level
// against Martini (@mapbox/martini) on the same windows at equal or lower measured error, both
// measured with the same exact metric (tiles/measure.js). Not part of the test suite. `--record`
// (as `npm run bench` runs it) stores the figures as the `tiles` part of docs/benchmarks.json.
//   node bench/tiles.mjs [--size 4097] [--workers 2] [--tile-size 256] [--max-error 1]
//                        [--martini fuji|generated|both|none] [--record]
//   node bench/tiles.mjs --size 16385 --geotiff /tmp/dem-16k.tif   (written there first if missing)
import { existsSync, readFileSync } from 'node:fs';
import Martini from '@mapbox/martini';
import { decode } from 'fast-png';
import { init } from '../wasm/node.js';
import { syntheticTerrain } from '../lib/terrain.js';
import { measureError } from '../tiles/measure.js';
import { windowedTerrain, writeTiledGeoTiff } from './tiled-geotiff.mjs';
import { runInfo } from './run-info.mjs';
import { recordParts } from './results-file.mjs';

const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const size = Number(arg('size', 1025));
const workers = Number(arg('workers', 2));
const tileSize = Number(arg('tile-size', 256));
const maxError = Number(arg('max-error', 1));
const martiniOn = arg('martini', 'generated');
const record = process.argv.includes('--record');

function peakRssMiB() {
  try {
    const m = /VmHWM:\s+(\d+) kB/.exec(readFileSync('/proc/self/status', 'utf8'));
    return m ? Number(m[1]) / 1024 : NaN;
  } catch {
    return NaN;
  }
}

function fuji() {
  const png = decode(readFileSync(new URL('../fixtures/fuji.png', import.meta.url)));
  const heights = new Float32Array(png.width * png.height);
  for (let i = 0; i < heights.length; i++) {
    const k = i * png.channels;
    heights[i] = -10000 + (png.data[k] * 65536 + png.data[k + 1] * 256 + png.data[k + 2]) * 0.1;
  }
  return { width: png.width, height: png.height, heights };
}

// The coarsest Martini mesh of a (2^k+1)^2 window whose exact error is within `error`.
async function martiniWithin(grid, n, error, win) {
  const martini = new Martini(n);
  const tile = martini.createTile(grid);
  const measure = (threshold) => {
    const { vertices, triangles } = tile.getMesh(threshold);
    const count = vertices.length / 2;
    const cols = new Int32Array(count),
      rows = new Int32Array(count),
      z = new Float64Array(count);
    for (let i = 0; i < count; i++) {
      cols[i] = win.col0 + vertices[2 * i];
      rows[i] = win.row0 + vertices[2 * i + 1];
      z[i] = grid[vertices[2 * i + 1] * n + vertices[2 * i]];
    }
    return { cols, rows, z, triangles, count: triangles.length / 3 };
  };
  const read = async (r0, r1) => grid.subarray((r0 - win.row0) * n, (r1 - win.row0 + 1) * n);
  const errorOf = async (m) =>
    (await measureError({ cols: m.cols, rows: m.rows, z: m.z, indices: m.triangles, win, read, isValid: () => true }))
      .error;
  let lo = 0,
    hi = error * 4,
    best = measure(0);
  for (let i = 0; i < 14; i++) {
    const mid = (lo + hi) / 2;
    const m = measure(mid);
    if ((await errorOf(m)) <= error) ((best = m), (lo = mid));
    else hi = mid;
  }
  return best.count;
}

// What the Martini comparison needs of a tile, nothing more.
const forMartini = (t) => ({ level: t.level, window: t.window, triangles: t.indices.length / 3, error: t.error });

// The finest tiles with a full (2^k+1)^2 window (what Martini needs): window, triangles and error.
function finestWindows(tiles, info, size) {
  return tiles.filter(
    (t) =>
      t.level === info.finestLevel && t.window.col1 - t.window.col0 === size && t.window.row1 - t.window.row0 === size,
  );
}

async function compareWithMartini(dem, finest, label, size) {
  let ours = 0,
    theirs = 0;
  for (const t of finest) {
    const { col0, row0 } = t.window;
    const n = size + 1;
    const grid = new Float32Array(n * n);
    for (let r = 0; r < n; r++)
      grid.set(dem.heights.subarray((row0 + r) * dem.width + col0, (row0 + r) * dem.width + col0 + n), r * n);
    ours += t.triangles;
    theirs += await martiniWithin(grid, n, t.error, t.window);
  }
  console.log(
    `${label}: finest level, ${finest.length} tiles of ${size} cells: ours ${ours} triangles, Martini within the same measured error ${theirs}: ${(ours / theirs).toFixed(3)}x`,
  );
  return { dem: label, tileSize: size, tiles: finest.length, ours, martini: theirs, ratio: ours / theirs };
}

// One build, timed: the DEM is an array in memory, or (--geotiff) a file path read window by window.
async function timedBuild(lod, dem, samples, label) {
  const started = performance.now();
  let tiles = 0,
    triangles = 0,
    wasmBytes = 0,
    heapBytes = 0,
    bufferBytes = 0;
  const perLevel = {};
  const kept = [];
  let reported = 0,
    info = null;
  const onProgress = ({ done, total }) => {
    if (done < total && done < reported + total / 20) return;
    reported = done;
    process.stderr.write(`${done}/${total} tiles, ${((performance.now() - started) / 1000).toFixed(0)} s\n`);
  };
  const iterable = lod.buildTiles(dem, { tileSize, maxError, workers, onProgress });
  for await (const t of iterable) {
    info ??= iterable.info;
    kept.push(forMartini(t));
    tiles++;
    triangles += t.indices.length / 3;
    const l = (perLevel[t.level] ??= { tiles: 0, triangles: 0, maxError: 0, inserted: 0, buildMs: 0, measureMs: 0 });
    l.tiles++;
    l.triangles += t.indices.length / 3;
    l.maxError = Math.max(l.maxError, t.geometricError);
    l.inserted += t.stats.inserted;
    l.buildMs += Math.round(t.stats.ms.build);
    l.measureMs += Math.round(t.stats.ms.measure);
    wasmBytes = Math.max(wasmBytes, t.stats.wasmBytes);
    heapBytes = Math.max(heapBytes, t.stats.heapBytes ?? 0);
    bufferBytes = Math.max(bufferBytes, t.stats.arrayBufferBytes ?? 0);
  }
  const seconds = (performance.now() - started) / 1000;
  const MiB = (b) => (b / 2 ** 20).toFixed(0);
  console.log(
    `${label}, ${workers} workers, tile size ${tileSize}, max error ${maxError}: ${tiles} tiles, ${triangles} triangles in ${seconds.toFixed(1)} s (${(seconds / (samples / 1e6)).toFixed(2)} s per million samples); per worker at most ${MiB(wasmBytes)} MiB of wasm memory and ${MiB(heapBytes)} MiB of JavaScript heap and ${MiB(bufferBytes)} MiB of array buffers (after each tile); peak RSS of the process (main thread and all workers) ${peakRssMiB().toFixed(0)} MiB`,
  );
  console.log(JSON.stringify(perLevel));
  return {
    result: {
      dem: label,
      size: typeof dem === 'string' ? size : dem.width,
      samples,
      workers,
      tileSize,
      maxError,
      seconds,
      secondsPerMillion: seconds / (samples / 1e6),
      tiles,
      triangles,
      perWorker: { wasmBytes, heapBytes, arrayBufferBytes: bufferBytes },
      peakRssBytes: peakRssMiB() * 2 ** 20,
      perLevel,
    },
    finest: finestWindows(kept, info, tileSize),
  };
}

// fuji at a tile size its 1025^2 grid holds 64 of.
async function fujiAgainstMartini(lod) {
  const dem = fuji();
  const size = 128;
  const kept = [];
  const iterable = lod.buildTiles(dem, { tileSize: size, maxError, workers });
  for await (const t of iterable) kept.push(forMartini(t));
  return compareWithMartini(dem, finestWindows(kept, iterable.info, size), 'fixtures/fuji.png', size);
}

const lod = await init();
const meta = runInfo();
const geotiff = arg('geotiff', null);
let build,
  martini = [];
if (geotiff) {
  // A generated DEM on disk (written first if the file is not there), never held whole here.
  if (!existsSync(geotiff)) {
    const t = performance.now();
    writeTiledGeoTiff(geotiff, {
      width: size,
      height: size,
      heightAt: windowedTerrain({ seed: 7, featureCells: size / 4 }),
    });
    console.log(`wrote ${geotiff} (${size}^2, tiled float32) in ${((performance.now() - t) / 1000).toFixed(0)} s`);
  }
  build = (await timedBuild(lod, geotiff, size * size, `GeoTIFF ${geotiff} (${size}^2)`)).result;
} else {
  const heights = syntheticTerrain(size, 7, { maxHeight: 1500, featureCells: size / 4 });
  const dem = { width: size, height: size, heights, cellSize: 10 };
  const label = `generated ${size}^2`;
  const timed = await timedBuild(lod, dem, size * size, `${label} DEM`);
  build = timed.result;
  if (martiniOn === 'generated' || martiniOn === 'both')
    martini.push(await compareWithMartini(dem, timed.finest, label, tileSize));
  if (martiniOn === 'fuji' || martiniOn === 'both') martini.push(await fujiAgainstMartini(lod));
}
if (record) recordParts({ tiles: { build, martini } }, meta);
