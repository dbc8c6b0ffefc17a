// Node entry: loads the CommonJS Emscripten build and hands it the .wasm bytes read from disk
// (Emscripten 3.1.6 would otherwise try fetch() on a file path, which Node's fetch cannot load).
// What the library needs of Node (workers, file paths, directories) goes down as one platform
// object (wasm/node-platform.js); importing this file sets nothing anywhere.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { createApi } from './api.js';
import { nodePlatform } from './node-platform.js';
import { tilesetWriter } from '../tiles/write-tileset.js';

export { weldByPosition } from './seams.js';
export { memoryStore } from '../tiles/tile-store.js';

const platform = nodePlatform();

/** writeTileset(tiles, dir | store, options) and tileState(dir | store): docs/tiles.md. */
export const { writeTileset, tileState } = tilesetWriter(platform.openDirectory);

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
      return createApi(module, platform);
    })();
    instance.catch(() => {
      instance = undefined; // let a later call try again
    });
  }
  return instance;
}
