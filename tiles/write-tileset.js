// writeTileset(tiles, dir, { format }): writes a tileset from lod.buildTiles's iterable into a
// directory (Node) or a store (tiles/tile-store.js: memoryStore() in a browser). '3d-tiles' writes
// tiles/<level>/<x>/<y>.glb and tileset.json (3D Tiles 1.1, REPLACE refinement); 'quantized-mesh'
// writes <z>/<x>/<y>.terrain (TMS, tiles/qm-scheme.js) and layer.json, plus the flat filler tiles
// a geodetic pyramid needs above its root. Every file goes through a temporary name and a rename, the tile's state
// (tiles/tile-state.js) after its content, and tileset.json / layer.json only once every tile of the
// tileset is there, so an interrupted run leaves no half-written file and the next run, given
// tileState(dir) as buildTiles's `resume`, goes on from the tiles already written.

import { tilesetFrame } from './frame.js';
import { tileGeometry, encodeGlb } from './glb.js';
import { tileBounds, tileCentre, volumeSize } from './bounds.js';
import { encodeState, decodeState, decodeHeader } from './tile-state.js';
import { TileGrid } from './tile-grid.js';
import { storeFor } from './tile-store.js';
import { quantizedMeshScheme } from './qm-scheme.js';
import { encodeTerrain } from './qm-terrain.js';
import { tileMesh, fillerMesh, fillerTiles, layerJson, pyramidAvailable } from './quantized-mesh.js';

/** The skirt depth of a level: its budget and the next coarser level's, the largest seam they leave. */
export function skirtDepth(info, level) {
  const budget = info.maxError * 2 ** (info.finestLevel - level);
  return budget + 2 * budget;
}

/** Where a tile's content goes; scheme: the quantized-mesh pyramid (tiles/qm-scheme.js). */
export function contentPath(format, level, x, y, scheme) {
  if (format === 'quantized-mesh') return scheme.path(level, x, y);
  return `tiles/${level}/${x}/${y}.glb`;
}

const statePath = (level, x, y) => `.state/${level}/${x}/${y}.tile`;

/**
 * The resume hooks of a tileset (a directory path or a store) for buildTiles:
 * { has(level, x, y), load(level, x, y) } from the tiles' state files. openDirectory: the
 * platform's way to open a directory path as a store (tiles/tile-store.js).
 */
function tileState(target, openDirectory) {
  const store = storeFor(target, 'tileState', openDirectory);
  return {
    has: (level, x, y) => store.has(statePath(level, x, y)),
    async load(level, x, y) {
      const bytes = await store.read(statePath(level, x, y));
      if (!bytes) return null;
      try {
        return decodeState(bytes).tile;
      } catch {
        return null; // a state file from another version: the tile is built again
      }
    },
  };
}

// A state file starts with its header's length and the header (tiles/tile-state.js): read alone,
// so that the tileset file is written without reading every tile's triangles back.
async function readHeader(store, path) {
  const head = await store.readRange(path, 0, 4);
  if (!head || head.length < 4) return null;
  const length = new DataView(head.buffer, head.byteOffset, 4).getUint32(0, true);
  const bytes = await store.readRange(path, 0, 4 + length);
  return bytes && bytes.length === 4 + length ? decodeHeader(bytes) : null;
}

function tileContent(format, tile, info, frame, scheme) {
  if (format === 'quantized-mesh') return encodeTerrain(tileMesh(tile, info, frame, scheme, pyramidAvailable(scheme))); // clients add the skirts
  const depth = skirtDepth(info, tile.level);
  const geometry = tileGeometry(tile, frame, info.width, depth);
  return encodeGlb(geometry, tileCentre(tile, frame, info.width));
}

/** [lowest, highest] of the terrain under a bounding volume whose bottom is `skirt` below it. */
function terrainHeights({ region, box }, skirt) {
  const [low, high] = region ? [region[4], region[5]] : [box[2] - box[11], box[2] + box[11]];
  return [low + skirt, high];
}

/** tileset.json from every tile's summary: an explicit quadtree, errors made monotone. */
function tilesetJson(info, headers) {
  const grid = new TileGrid(info);
  const node = (level, x, y) => {
    const h = headers.get(`${level}/${x}/${y}`);
    const children = grid.children(level, x, y).map((c) => node(c.level, c.x, c.y));
    // A tile's error is its own when drawn instead of its children; REPLACE needs it at least theirs.
    const geometricError = Math.max(h.geometricError, ...children.map((c) => c.geometricError));
    const out = {
      boundingVolume: h.bounds,
      geometricError,
      refine: 'REPLACE',
      content: { uri: contentPath('3d-tiles', level, x, y) },
    };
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
      // The terrain's height range (the root's bounds without its skirts), for clients that colour by height.
      heights: terrainHeights(root.boundingVolume, skirtDepth(info, 0)),
      georeference: info.georeference ?? null,
    },
    // The error of drawing nothing (3D Tiles: the top-level geometricError is what is lost when no
    // tile is drawn): the whole terrain is missing, as large as its root's bounding volume. Twice
    // the root's error made CesiumJS skip the tileset from any view that frames it.
    geometricError: Math.max(root.geometricError, volumeSize(root.boundingVolume)),
    root,
  };
}

/**
 * Writes the tiles of `tiles` (buildTiles's iterable, or any async iterable of its tiles with
 * options.info) into dir. Returns { written, tiles, triangles, complete, levels: per level
 * { tiles, triangles, maxError } } for the tiles written now.
 */
async function writeTileset(tiles, dir, options, openDirectory) {
  const { format = '3d-tiles' } = options ?? {};
  if (format !== '3d-tiles' && format !== 'quantized-mesh')
    throw new RangeError(`writeTileset: format must be '3d-tiles' or 'quantized-mesh', got ${format}`);
  const store = storeFor(dir, 'writeTileset', openDirectory);
  await store.clean();
  let info = options.info ?? tiles.info;
  let frame = info ? tilesetFrame(info) : null;
  // The pyramid is known once the DEM is open; a DEM quantized-mesh cannot place fails here,
  // before any tile is written.
  let scheme = null;
  const schemeOf = (i) => (format === 'quantized-mesh' ? (scheme ??= quantizedMeshScheme(i)) : null);
  if (info) schemeOf(info);
  const summary = { written: 0, triangles: 0, levels: {} };
  const iterator = tiles[Symbol.asyncIterator]();
  try {
    for (;;) {
      const { value: tile, done } = await iterator.next();
      if (done) break;
      if (!info) {
        info = tiles.info ?? (await tiles.ready);
        frame = tilesetFrame(info);
      }
      schemeOf(info);
      const depth = skirtDepth(info, tile.level);
      await store.write(
        contentPath(format, tile.level, tile.x, tile.y, scheme),
        tileContent(format, tile, info, frame, scheme),
      );
      const header = {
        level: tile.level,
        x: tile.x,
        y: tile.y,
        geometricError: tile.geometricError,
        error: tile.error,
        window: tile.window,
        bounds: tileBounds(tile, frame, info.width, depth),
        triangles: tile.indices.length / 3,
      };
      await store.write(statePath(tile.level, tile.x, tile.y), encodeState(tile, header));
      summary.written++;
      summary.triangles += header.triangles;
      const l = (summary.levels[tile.level] ??= { tiles: 0, triangles: 0, maxError: 0 });
      l.tiles++;
      l.triangles += header.triangles;
      l.maxError = Math.max(l.maxError, tile.geometricError);
    }
  } catch (error) {
    // Ends the build and its workers: a DEM the format refuses, or a full disk, stops it.
    await Promise.resolve(iterator.return?.()).catch(() => {});
    throw error;
  }
  if (!info) info = tiles.info ?? (await tiles.ready);
  if (!frame) frame = tilesetFrame(info);
  schemeOf(info);
  // The tileset file once every tile is there (a sharded or level-limited run leaves it to the last).
  const grid = new TileGrid(info);
  const headers = new Map();
  let complete = true;
  for (let level = 0; level <= grid.finest && complete; level++) {
    const { nx, ny } = grid.count(level);
    for (let y = 0; y < ny && complete; y++)
      for (let x = 0; x < nx; x++) {
        const header = await readHeader(store, statePath(level, x, y));
        if (!header) {
          complete = false;
          break;
        }
        headers.set(`${level}/${x}/${y}`, header);
      }
  }
  headers.frame = frame.georeferenced ? 'ecef' : 'local';
  if (complete) {
    if (format === 'quantized-mesh') {
      const available = pyramidAvailable(scheme);
      // A filler over the DEM misses all of it: its largest height above or below the ellipsoid,
      // bounded by the root's heights plus the root's error.
      const root = headers.get('0/0/0');
      const [low, high] = terrainHeights(root.bounds, skirtDepth(info, 0));
      const missed = Math.max(Math.abs(low), Math.abs(high)) + root.geometricError;
      for (const { z, x, y, over } of fillerTiles(scheme))
        await store.write(`${z}/${x}/${y}.terrain`, encodeTerrain(fillerMesh(z, x, y, available, over ? missed : 0)));
      await store.write('layer.json', JSON.stringify(layerJson(info, frame, scheme), null, 1));
    } else await store.write('tileset.json', JSON.stringify(tilesetJson(info, headers), null, 1));
  }
  return { ...summary, complete, tiles: headers.size };
}

/**
 * writeTileset(tiles, dir, options) and tileState(dir) for a platform whose directories open with
 * openDirectory (tiles/directory-store.js in Node; null where there are none, and only stores
 * such as memoryStore() can be written). The entries wasm/node.js and wasm/browser.js export them.
 */
export function tilesetWriter(openDirectory) {
  return {
    writeTileset: (tiles, dir, options = {}) => writeTileset(tiles, dir, options, openDirectory),
    tileState: (target) => tileState(target, openDirectory),
  };
}
