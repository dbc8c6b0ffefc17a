// The tileset the demo's tileset mode streams (web/tileset-mode.js): a generated 2049 x 2049 terrain
// (lib/terrain.js, 10 m cells: 20 km across) tiled by lod.buildTiles and written as 3D Tiles into
// build/demo-public/tileset/, which Vite serves and copies into the static build (web/vite.config.js
// runs this before it starts). Generated rather than committed: a few MB of GLBs would sit in git
// history for every change of the tiler. Built once; a stamp of the parameters tells when to build
// again. `node scripts/demo-tileset.mjs` prints what it did.
import { existsSync, readFileSync, rmSync, renameSync, writeFileSync, mkdirSync, readdirSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { init, writeTileset } from '../wasm/node.js';
import { syntheticTerrain } from '../lib/terrain.js';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
export const DEMO_TILESET = { size: 2049, seed: 4, maxHeight: 1200, cellSize: 10, tileSize: 128, maxError: 16 };
const out = join(root, 'build', 'demo-public', 'tileset');
const stampFile = join(out, 'stamp.json');
// The tiler's own files: a change to any of them may change the tiles.
const sources = ['tiles', 'lib/terrain.js', 'dist/restricted-lod.node.wasm'].map((p) => join(root, p));

function newest(path) {
  const s = statSync(path);
  if (!s.isDirectory()) return s.mtimeMs;
  return Math.max(0, ...readdirSync(path).map((name) => newest(join(path, name))));
}

function stamp() {
  return JSON.stringify({ ...DEMO_TILESET, sources: Math.max(...sources.map(newest)) });
}

function bytesUnder(dir) {
  return readdirSync(dir, { withFileTypes: true }).reduce(
    (n, e) => n + (e.isDirectory() ? bytesUnder(join(dir, e.name)) : statSync(join(dir, e.name)).size),
    0,
  );
}

export async function ensureDemoTileset() {
  const want = stamp();
  if (existsSync(stampFile) && readFileSync(stampFile, 'utf8') === want) return { built: false, dir: out };
  const started = Date.now();
  const { size, seed, maxHeight, cellSize, tileSize, maxError } = DEMO_TILESET;
  const heights = syntheticTerrain(size, seed, { maxHeight, featureCells: size / 4 });
  const lod = await init();
  // Written next to the old one and swapped in whole: a server never sees half a tileset.
  const temporary = `${out}.tmp-${process.pid}`;
  rmSync(temporary, { recursive: true, force: true });
  const summary = await writeTileset(
    lod.buildTiles({ width: size, height: size, heights, cellSize }, { tileSize, maxError, workers: 2 }),
    temporary,
  );
  rmSync(join(temporary, '.state'), { recursive: true, force: true }); // for resuming only: not served
  writeFileSync(join(temporary, 'stamp.json'), want);
  mkdirSync(dirname(out), { recursive: true });
  rmSync(out, { recursive: true, force: true });
  renameSync(temporary, out);
  return {
    built: true,
    dir: out,
    tiles: summary.tiles,
    triangles: summary.triangles,
    bytes: bytesUnder(out),
    seconds: (Date.now() - started) / 1000,
  };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const r = await ensureDemoTileset();
  console.log(
    r.built
      ? `demo tileset: ${r.tiles} tiles, ${r.triangles} triangles, ${(r.bytes / 2 ** 20).toFixed(1)} MiB in ${r.dir} (${r.seconds.toFixed(1)} s)`
      : `demo tileset: up to date in ${r.dir}`,
  );
}
