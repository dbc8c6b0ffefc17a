// A GeoTIFF dropped on the page, tiled right here: lod.buildTiles reads it window by window from the
// File (a Blob, which its Web Workers share) and builds the tiles in those workers; writeTileset
// puts the 3D Tiles in memory (memoryStore()) for the tileset mode to stream. The page's own worker
// (web/worker.js) is not used: buildTiles brings its pool.
import { init, writeTileset, memoryStore } from '../wasm/browser.js';

export const TILE_OPTIONS = { tileSize: 128, maxError: 1 };

/**
 * Tiles `file`; onProgress({ done, total }) as tiles finish. Resolves with { files, info, summary,
 * ms }. signal: an AbortSignal that ends the workers.
 */
export async function tileDem(file, { onProgress, signal } = {}) {
  const started = performance.now();
  const lod = await init();
  const workers = Math.max(1, Math.min(4, navigator.hardwareConcurrency || 1));
  const tiles = lod.buildTiles(file, { ...TILE_OPTIONS, workers, onProgress, signal });
  const store = memoryStore();
  const summary = await writeTileset(tiles, store);
  // The resume state is for writers that stop and go on; a tileset in memory is done in one go.
  for (const path of store.files.keys()) if (path.startsWith('.state/')) store.files.delete(path);
  return { files: store.files, info: tiles.info, summary, workers, ms: performance.now() - started };
}
