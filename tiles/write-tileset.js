// writeTileset(tiles, dir, { format }): writes a tileset from lod.buildTiles's iterable (Node only:
// it writes files). '3d-tiles' writes tiles/<level>/<x>/<y>.glb and tileset.json (3D Tiles 1.1,
// REPLACE refinement); 'quantized-mesh' (<level>/<x>/<y>.terrain and layer.json) is refused until
// its writer exists. Every file goes through a temporary name and a rename, the tile's state
// (tiles/tile-state.js) after its content, and tileset.json / layer.json only once every tile of the
// tileset is there, so an interrupted run leaves no half-written file and the next run, given
// tileState(dir) as buildTiles's `resume`, goes on from the tiles already written.

import { tilesetFrame } from './frame.js';
import { tileGeometry, encodeGlb } from './glb.js';
import { tileBounds, tileCentre } from './bounds.js';
import { encodeState, decodeState, decodeHeader } from './tile-state.js';
import { TileGrid } from './tile-grid.js';

const isNode = typeof process !== 'undefined' && !!process.versions?.node;

async function fsModules() {
  if (!isNode) throw new Error('writeTileset: writing a directory needs Node (in a browser, keep the tiles in memory)');
  const fs = await import('node:fs/promises');
  const path = await import('node:path');
  return { fs, path };
}

/** The skirt depth of a level: its budget and the next coarser level's, the largest seam they leave. */
export function skirtDepth(info, level) {
  const budget = info.maxError * 2 ** (info.finestLevel - level);
  return budget + 2 * budget;
}

export function contentPath(format, level, x, y, info) {
  if (format === 'quantized-mesh') {
    const ny = 2 ** level;
    return `${level}/${x}/${ny - 1 - y}.terrain`;
  }
  return `tiles/${level}/${x}/${y}.glb`;
}

const statePath = (level, x, y) => `.state/${level}/${x}/${y}.tile`;

async function writeAtomic(fs, path, file, bytes) {
  await fs.mkdir(path.dirname(file), { recursive: true });
  const tmp = `${file}.tmp-${process.pid}`;
  await fs.writeFile(tmp, bytes);
  await fs.rename(tmp, file);
}

// Leftovers of a run killed while writing: temporary files, never renamed.
async function removeTemporaries(fs, path, dir) {
  let entries;
  try {
    entries = await fs.readdir(dir, { withFileTypes: true });
  } catch {
    return;
  }
  for (const e of entries) {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) await removeTemporaries(fs, path, p);
    else if (/\.tmp-\d+$/.test(e.name)) await fs.rm(p, { force: true });
  }
}

/**
 * The resume hooks of a tileset directory for buildTiles: { has(level, x, y), load(level, x, y) }
 * from the tiles' state files.
 */
export function tileState(dir) {
  return {
    async has(level, x, y) {
      const { fs, path } = await fsModules();
      try {
        await fs.access(path.join(dir, statePath(level, x, y)));
        return true;
      } catch {
        return false;
      }
    },
    async load(level, x, y) {
      const { fs, path } = await fsModules();
      try {
        return decodeState(new Uint8Array(await fs.readFile(path.join(dir, statePath(level, x, y))))).tile;
      } catch {
        return null;
      }
    },
  };
}

async function readHeader(fs, file) {
  const handle = await fs.open(file, 'r');
  try {
    const head = new Uint8Array(4);
    await handle.read(head, 0, 4, 0);
    const length = new DataView(head.buffer).getUint32(0, true);
    const bytes = new Uint8Array(4 + length);
    await handle.read(bytes, 0, 4 + length, 0);
    return decodeHeader(bytes);
  } finally {
    await handle.close();
  }
}

function tileContent(format, tile, info, frame) {
  if (format === 'quantized-mesh') return null; // written by tiles/quantized-mesh.js
  const depth = skirtDepth(info, tile.level);
  const geometry = tileGeometry(tile, frame, info.width, depth);
  return encodeGlb(geometry, tileCentre(tile, frame, info.width));
}

/** tileset.json from every tile's summary: an explicit quadtree, errors made monotone. */
function tilesetJson(info, headers) {
  const grid = new TileGrid(info);
  const node = (level, x, y) => {
    const h = headers.get(`${level}/${x}/${y}`);
    const children = grid.children(level, x, y).map((c) => node(c.level, c.x, c.y));
    // A tile's error is its own when drawn instead of its children; REPLACE needs it at least theirs.
    const geometricError = Math.max(h.geometricError, ...children.map((c) => c.geometricError));
    const out = { boundingVolume: h.bounds, geometricError, refine: 'REPLACE', content: { uri: contentPath('3d-tiles', level, x, y) } };
    if (children.length) out.children = children;
    return out;
  };
  const root = node(0, 0, 0);
  return {
    asset: { version: '1.1', generator: 'restricted-lod tiles' },
    extras: {
      width: info.width,
      height: info.height,
      tileSize: info.tileSize,
      levels: info.levels,
      maxError: info.maxError,
      frame: headers.frame,
      georeference: info.georeference ?? null,
    },
    geometricError: 2 * root.geometricError,
    root,
  };
}

/**
 * Writes the tiles of `tiles` (buildTiles's iterable, or any async iterable of its tiles with
 * options.info) into dir. Returns { written, tiles, triangles, complete, levels: per level
 * { tiles, triangles, maxError } } for the tiles written now.
 */
export async function writeTileset(tiles, dir, options = {}) {
  const { format = '3d-tiles' } = options;
  if (format !== '3d-tiles' && format !== 'quantized-mesh') throw new RangeError(`writeTileset: format must be '3d-tiles' or 'quantized-mesh', got ${format}`);
  if (format === 'quantized-mesh') throw new Error("writeTileset: format 'quantized-mesh' is not written yet (docs/tiles.md); use '3d-tiles'");
  if (typeof dir !== 'string') throw new TypeError('writeTileset: dir must be a directory path');
  const { fs, path } = await fsModules();
  await fs.mkdir(dir, { recursive: true });
  await removeTemporaries(fs, path, dir);
  let info = options.info ?? tiles.info;
  let frame = info ? tilesetFrame(info) : null;
  const qm = null; // the quantized-mesh writer (layer.json, .terrain) is still to come
  const summary = { written: 0, triangles: 0, levels: {} };
  const iterator = tiles[Symbol.asyncIterator]();
  for (;;) {
    const { value: tile, done } = await iterator.next();
    if (done) break;
    if (!info) {
      info = tiles.info ?? (await tiles.ready);
      frame = tilesetFrame(info);
    }
    if (format === 'quantized-mesh') qm.checkScheme(info);
    const depth = skirtDepth(info, tile.level);
    const content = format === 'quantized-mesh' ? qm.encodeTerrain(tile, info, frame, depth) : tileContent(format, tile, info, frame);
    await writeAtomic(fs, path, path.join(dir, contentPath(format, tile.level, tile.x, tile.y, info)), content);
    const header = {
      level: tile.level,
      x: tile.x,
      y: tile.y,
      geometricError: format === 'quantized-mesh' ? qm.storedError(tile) : tile.geometricError,
      error: tile.error,
      window: tile.window,
      bounds: tileBounds(tile, frame, info.width, depth),
      triangles: tile.indices.length / 3,
    };
    await writeAtomic(fs, path, path.join(dir, statePath(tile.level, tile.x, tile.y)), encodeState(tile, header));
    summary.written++;
    summary.triangles += header.triangles;
    const l = (summary.levels[tile.level] ??= { tiles: 0, triangles: 0, maxError: 0 });
    l.tiles++;
    l.triangles += header.triangles;
    l.maxError = Math.max(l.maxError, tile.geometricError);
  }
  if (!info) info = tiles.info ?? (await tiles.ready);
  if (!frame) frame = tilesetFrame(info);
  // The tileset file once every tile is there (a sharded or level-limited run leaves it to the last).
  const grid = new TileGrid(info);
  const headers = new Map();
  let complete = true;
  for (let level = 0; level <= grid.finest && complete; level++) {
    const { nx, ny } = grid.count(level);
    for (let y = 0; y < ny && complete; y++)
      for (let x = 0; x < nx; x++) {
        try {
          headers.set(`${level}/${x}/${y}`, await readHeader(fs, path.join(dir, statePath(level, x, y))));
        } catch {
          complete = false;
          break;
        }
      }
  }
  headers.frame = frame.georeferenced ? 'ecef' : 'local';
  if (complete) {
    if (format === 'quantized-mesh') await writeAtomic(fs, path, path.join(dir, 'layer.json'), JSON.stringify(qm.layerJson(info, headers, grid), null, 1));
    else await writeAtomic(fs, path, path.join(dir, 'tileset.json'), JSON.stringify(tilesetJson(info, headers), null, 1));
  }
  return { ...summary, complete, tiles: headers.size };
}
