// The public JavaScript API (docs/API.md, typed in wasm/index.d.ts) over an instantiated Emscripten
// module. Shared by the Node entry (node.js) and the browser/bundler entry (browser.js), each of
// which passes its platform (wasm/node-platform.js, wasm/web-platform.js) for the builds in workers
// and the tiles.
//
// Typed arrays go through the wasm heap as wasm/heap.js moves them. Options are checked in
// wasm/options.js and inputs in wasm/input-checks.js; the classes are wasm/triangulation.js and
// wasm/hierarchy.js; native handles are owned as in wasm/handles.js.

import { createOptionChecks } from './options.js';
import { createInputChecks, handOverInput } from './input-checks.js';
import { createReserve } from './memory-reserve.js';
import { createTriangulationClass } from './triangulation.js';
import { createHierarchyClass } from './hierarchy.js';
import { createCutApi } from './cuts.js';
import { weldByPosition } from './seams.js';
import { createHeap } from './heap.js';
import { createAsyncBuild } from './async-build.js';
import { registerModule } from './module-of.js';
import { progressCallback } from './progress.js';
import { buildTiles } from '../tiles/build-tiles.js';

export function createApi(Module, platform) {
  const options = createOptionChecks(Module);
  const { describe } = options;
  const cuts = createCutApi(Module, describe);
  const checks = createInputChecks(options, describe);
  const { checkInput } = checks;
  const heap = createHeap(Module);
  const reserve = createReserve(Module);
  const Triangulation = createTriangulationClass({ Module, options, describe, checks, heap, reserve });
  const Hierarchy = createHierarchyClass({ cuts, describe });

  function abortError(signal) {
    return signal.reason ?? new DOMException('buildHierarchy: the build was aborted', 'AbortError');
  }

  function buildHierarchy(positions, indices, userOptions) {
    const where = 'buildHierarchy';
    const input = checkInput(positions, indices, userOptions, where);
    const { o, idx } = input;
    if (o.signal?.aborted) throw abortError(o.signal);

    const vertexCount = positions.length / o.stride;
    reserve(vertexCount, idx.length / 3, positions.byteLength + idx.byteLength, where);
    const callback = progressCallback(o);
    const progress = callback.make();
    const handle = new Module.HierarchyHandle();
    let message;
    try {
      message = handOverInput(heap, input, (...args) => handle.build(...args, progress));
    } catch (error) {
      handle.delete();
      throw error;
    }
    if (message) {
      handle.delete();
      if (callback.thrown()) throw callback.thrown().error;
      if (message === 'cancelled') throw abortError(o.signal);
      throw new Error(`${where}: ${message}`);
    }
    return new Hierarchy(handle);
  }

  const buildHierarchyAsync = createAsyncBuild({
    Module,
    platform,
    checkInput,
    heap,
    buildHierarchy,
    abortError,
    wrapHierarchy: (handle) => new Hierarchy(handle),
  });

  const api = {
    Triangulation,
    buildHierarchy,
    buildHierarchyAsync,
    weldByPosition,
    // The defaults of buildHierarchy's options, as the core states them (src/base/options.h).
    defaultOptions: () => ({ ...options.defaults, stride: 3 }),
    buildTiles: (dem, tileOptions) => buildTiles(dem, tileOptions, { platform, lod: api }), // terrain tilesets: docs/tiles.md
    // Current size of the wasm memory in bytes (it only grows, so this is also the peak).
    memoryBytes: () => Module.HEAPU8.length,
    // Top of the allocator's heap in bytes: how much of the wasm memory malloc has ever used.
    heapTopBytes: () => Module.heapTop(),
  };
  registerModule(api, Module);
  return api;
}
