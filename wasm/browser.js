// Browser, worker and bundler entry: the ES module build, with the .wasm resolved relative to this
// file (bundlers such as Vite and webpack see the `new URL(..., import.meta.url)` and ship the file).
import factory from '../dist/restricted-lod.web.js';
import { createApi } from './api.js';

export { weldByPosition } from './seams.js';

let instance;

/**
 * Loads the module once; later calls return the same instance.
 * @param {{ wasmUrl?: string | URL }} [options] where to fetch the .wasm from (for CDNs)
 */
export function init(options = {}) {
  if (!instance) {
    const wasmUrl = options.wasmUrl ?? new URL('../dist/restricted-lod.web.wasm', import.meta.url);
    instance = factory({ locateFile: () => String(wasmUrl) }).then(createApi);
    instance.catch(() => {
      instance = undefined;
    });
  }
  return instance;
}
