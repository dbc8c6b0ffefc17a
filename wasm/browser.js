// Browser, worker and bundler entry: the ES module build, with the .wasm resolved relative to this
// file (Vite and webpack see the `new URL(..., import.meta.url)` and ship the file; esbuild leaves it
// to the app, which passes init({ wasmUrl }): docs/deploy.md). How to start the library's own
// workers goes down as a platform object (wasm/web-platform.js).
import factory from '../dist/restricted-lod.web.js';
import { createApi } from './api.js';
import { webPlatform } from './web-platform.js';
import { tilesetWriter } from '../tiles/write-tileset.js';

export { weldByPosition } from './seams.js';
export { memoryStore } from '../tiles/tile-store.js';

/** writeTileset(tiles, store, options) and tileState(store): docs/tiles.md (no directories here). */
export const { writeTileset, tileState } = tilesetWriter(null);

let instance;

/**
 * Loads the module once; later calls return the same instance.
 * @param {{ wasmUrl?: string | URL, workerUrl?: string | URL }} [options] where to fetch the .wasm
 *   from (for CDNs, or a bundler that does not ship it), and where the library's own worker script
 *   is (wasm/worker-web.js, for a bundler that does not follow it)
 */
export function init(options = {}) {
  if (!instance) {
    // What the first init() was told, for the library's own workers (they load the module too).
    const given = {
      wasmUrl: options.wasmUrl && String(options.wasmUrl),
      workerUrl: options.workerUrl && String(options.workerUrl),
    };
    const wasmUrl = options.wasmUrl ?? new URL('../dist/restricted-lod.web.wasm', import.meta.url);
    // Emscripten's own message ("both async and sync fetching of the wasm failed") names no URL.
    const failed = (err) => {
      throw new Error(
        `init: could not load the WebAssembly module from ${wasmUrl} (${err?.message ?? err}); ` +
          "a bundler that does not ship the .wasm, such as esbuild, needs it copied from the package's dist/ and passed as init({ wasmUrl })",
        { cause: err },
      );
    };
    const platform = webPlatform(given);
    instance = factory({ locateFile: () => String(wasmUrl) }).then((module) => createApi(module, platform), failed);
    instance.catch(() => {
      instance = undefined;
    });
  }
  return instance;
}
