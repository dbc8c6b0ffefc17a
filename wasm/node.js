// Node entry: loads the CommonJS Emscripten build and hands it the .wasm bytes read from disk
// (Emscripten 3.1.6 would otherwise try fetch() on a file path, which Node's fetch cannot load).
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { createApi } from './api.js';
import { setWorkerEnvironment } from './worker-pool.js';
import { spawnNodeWorker, nodeWorkerCount } from './node-workers.js';
import { setDirectoryStore } from '../tiles/tile-store.js';
import { directoryStore } from '../tiles/directory-store.js';
import { setFileAccess } from '../tiles/dem-source.js';
import { fileAccess } from '../tiles/node-files.js';

export { weldByPosition } from './seams.js';
export { writeTileset } from '../tiles/write-tileset.js';
export { memoryStore } from '../tiles/tile-store.js';

let instance;

/**
 * Loads the module once; later calls return the same instance.
 * @param {{ wasmPath?: string }} [options] where the .wasm file is (default: next to the module)
 */
export function init(options = {}) {
  if (!instance) {
    instance = (async () => {
      const require = createRequire(import.meta.url);
      const factory = require('../dist/restricted-lod.node.cjs');
      const wasmPath = options.wasmPath ?? fileURLToPath(new URL('../dist/restricted-lod.node.wasm', import.meta.url));
      const module = await factory({ wasmBinary: readFileSync(wasmPath) });
      return createApi(module);
    })();
    instance.catch(() => {
      instance = undefined; // let a later call try again
    });
  }
  return instance;
}

// Tiles (lod.buildTiles) and region builds run on worker_threads workers; workers: 1 runs in this thread.
setWorkerEnvironment({ spawn: spawnNodeWorker, workerCount: nodeWorkerCount, init });
// Tilesets are written to directories, and DEMs read from file paths, only in Node.
setDirectoryStore(directoryStore);
setFileAccess(fileAccess);
