// The public JavaScript API (docs/API.md, typed in wasm/index.d.ts) over an instantiated Emscripten
// module. Shared by the Node entry (node.js) and the browser/bundler entry (browser.js), each of
// which passes its platform (wasm/node-platform.js, wasm/web-platform.js) for the builds in workers
// and the tiles.
//
// Typed arrays go through the wasm heap as wasm/heap.js moves them. Options are checked in
// wasm/options.js; native handles are owned as in wasm/handles.js.

import { createOptionChecks } from './options.js';
import { NativeHandle, disposable } from './handles.js';
import { createCutApi } from './cuts.js';
import { weldByPosition } from './seams.js';
import { createHeap, MAX_WASM_BYTES } from './heap.js';
import { createAsyncBuild } from './async-build.js';
import { registerModule } from './module-of.js';
import { progressCallback } from './progress.js';
import { buildTiles } from '../tiles/build-tiles.js';

// Heap need per vertex / per triangle of a build, used to fail early with a clear message instead of
// running out of memory half-way (which would abort the module). Growing the memory to it is what the
// reservation costs, so it follows the measured peak of a 1025 x 1025 float grid (2 triangles per
// vertex), input copies included. Near the limit a build is refused on a safe estimate instead: it
// also counts the input's copies (a 4097 x 4097 float grid took 144 bytes per vertex all told).
const BYTES_PER_VERTEX = 34;
const BYTES_PER_TRIANGLE = 42;

export function createApi(Module, platform) {
  const options = createOptionChecks(Module);
  const { describe } = options;
  const cuts = createCutApi(Module, describe);

  function checkPositions(positions, stride, where) {
    if (!(positions instanceof Float32Array) && !(positions instanceof Float64Array))
      throw new TypeError(`${where}: positions must be a Float32Array or Float64Array, got ${describe(positions)}`);
    if (positions.length % stride !== 0)
      throw new RangeError(`${where}: positions length ${positions.length} is not a multiple of stride ${stride}`);
  }

  // Uint32Array as is; other integer arrays are converted after checking every value.
  function toUint32(values, what, where) {
    if (values instanceof Uint32Array) return values;
    if (!Array.isArray(values) && !ArrayBuffer.isView(values))
      throw new TypeError(`${where}: ${what} must be a Uint32Array, got ${describe(values)}`);
    const out = new Uint32Array(values.length);
    for (let i = 0; i < values.length; i++) {
      const v = values[i];
      if (typeof v !== 'number' || !Number.isInteger(v) || v < 0 || v > 0xffffffff)
        throw new TypeError(`${where}: ${what}[${i}] is not a vertex index (${describe(v)})`);
      out[i] = v;
    }
    return out;
  }

  function checkIndices(indices, where) {
    const out = toUint32(indices, 'indices', where);
    if (out.length % 3 !== 0) throw new RangeError(`${where}: indices length ${out.length} is not a multiple of 3`);
    return out;
  }

  const { copyOf, handOver } = createHeap(Module);

  // Grows memory up front so that the build itself cannot run out half-way.
  // `inputBytes`: the copies of the caller's arrays the build is handed.
  function reserve(vertexCount, triangleCount, inputBytes, where) {
    const bytes = vertexCount * BYTES_PER_VERTEX + triangleCount * BYTES_PER_TRIANGLE;
    const needed = bytes + inputBytes;
    // Where the top of the heap leaves room, the reservation alone; nearer the limit, the whole need
    // must fit (in what earlier builds freed below the top, too).
    const roomy = needed <= MAX_WASM_BYTES - Module.heapTop();
    const size = roomy ? bytes : needed;
    const pointer = size < MAX_WASM_BYTES ? Module._malloc(size) >>> 0 : 0;
    if (pointer === 0) {
      const mib = (b) => Math.ceil(b / 2 ** 20);
      throw new RangeError(
        `${where}: input too large for wasm memory: ${vertexCount} vertices and ${triangleCount} triangles need about ` +
          `${mib(needed)} MiB, and the wasm memory limit is ${mib(MAX_WASM_BYTES)} MiB (${mib(Module.heapTop())} MiB in use)`,
      );
    }
    Module._free(pointer);
  }

  function checkVertex(t, v, where) {
    if (typeof v !== 'number' || !Number.isInteger(v) || v < 0 || v >= t.inputVertexCount())
      throw new RangeError(`${where}: vertex ${describe(v)} is out of range (there are ${t.inputVertexCount()} vertices)`);
  }

  class Triangulation {
    #native;
    constructor(positions, indices, userOptions) {
      const where = 'Triangulation';
      const o = options.triangulation(userOptions);
      checkPositions(positions, o.stride, where);
      const idx = checkIndices(indices, where);
      const vertexCount = positions.length / o.stride;
      reserve(vertexCount, idx.length / 3, positions.byteLength + idx.byteLength, where);
      const handle = new Module.TriangulationHandle();
      let message;
      try {
        message = handOver([copyOf(positions), copyOf(idx)], (p, i) =>
          handle.build(p, o.stride, vertexCount, positions instanceof Float64Array, i, idx.length / 3, o.keepBoundary),
        );
      } catch (error) {
        handle.delete();
        throw error;
      }
      if (message) {
        handle.delete();
        throw new Error(`${where}: ${message}`);
      }
      this.#native = new NativeHandle(this, handle, 'Triangulation');
    }
    get #h() { return this.#native.get(); }
    get vertexCount() { return this.#h.vertexCount(); }
    get triangleCount() { return this.#h.triangleCount(); }
    indices() { return this.#h.indices(); }
    degree(v) { checkVertex(this.#h, v, 'degree'); return this.#h.degree(v); }
    isBoundary(v) { checkVertex(this.#h, v, 'isBoundary'); return this.#h.isBoundary(v); }
    link(v) { checkVertex(this.#h, v, 'link'); return this.#h.link(v); }
    oneStepTargets(v) { checkVertex(this.#h, v, 'oneStepTargets'); return this.#h.oneStepTargets(v); }
    contractibility(v) {
      checkVertex(this.#h, v, 'contractibility');
      return this.#h.contractibility(v);
    }
    contract(v) {
      checkVertex(this.#h, v, 'contract');
      const result = this.#h.contract(v);
      if (typeof result === 'string') throw new Error(`contract: ${result}`);
      return result;
    }
    flip(a, b) {
      checkVertex(this.#h, a, 'flip');
      checkVertex(this.#h, b, 'flip');
      return this.#h.flip(a, b);
    }
    pin(ids) {
      const values = toUint32(ids, 'ids', 'pin');
      const message = handOver([copyOf(values)], (p) => this.#h.pin(p, values.length));
      if (message) throw new Error(`pin: ${message}`);
    }
    pinEdges(pairs) {
      const values = toUint32(pairs, 'pairs', 'pinEdges');
      if (values.length % 2) throw new RangeError(`pinEdges: pairs length ${values.length} is odd`);
      const message = handOver([copyOf(values)], (p) => this.#h.pinEdges(p, values.length / 2));
      if (message) throw new Error(`pinEdges: ${message}`);
    }
    round(roundOptions) {
      const r = this.#h.round(options.round(roundOptions));
      return { contracted: r.contracted, targets: r.targets, steps: r.steps };
    }
    validate() { return this.#h.validate(); }
    delete() { this.#native?.delete(); }
  }
  disposable(Triangulation);

  class Hierarchy {
    #native;
    #stats;
    constructor(handle) { this.#native = new NativeHandle(this, handle, 'Hierarchy'); }
    get #h() { return this.#native.get(); }
    get levelCount() { return this.#h.levelCount(); }
    #checkLevel(i, where) {
      const n = this.#h.levelCount();
      if (typeof i !== 'number' || !Number.isInteger(i) || i < 0 || i >= n)
        throw new RangeError(`${where}: level ${describe(i)} is out of range 0..${n - 1}`);
    }
    level(i) {
      this.#checkLevel(i, 'level');
      return {
        indices: this.#h.levelIndices(i),
        vertexCount: this.#h.levelVertexCount(i),
        triangleCount: this.#h.levelTriangleCount(i),
      };
    }
    /** A cut for { maxError } or for a view { eye, fovY, viewportHeight, pixelError }: docs/API.md. */
    extract(cutOptions) {
      const kind = cuts.checkExtract(cutOptions);
      this.#requireCuts('extract');
      if (kind === 'error') return cuts.takeCut(this.#h.extractByError(cutOptions.maxError));
      const [x, y, z] = cutOptions.eye;
      return cuts.takeCut(this.#h.extractByView(x, y, z, cutOptions.fovY, cutOptions.viewportHeight, cutOptions.pixelError));
    }
    /** An incremental cut for a camera: cut.update({ eye }) moves it. */
    cut(view) {
      const checked = cuts.checkCut(view);
      this.#requireCuts('cut');
      return new cuts.Cut(this.#h, () => this.#native.deleted, checked);
    }
    #requireCuts(where) {
      if (this.#h.isSurface()) throw new Error(`${where}: cuts are planar only (this hierarchy was built in surface mode)`);
      if (!this.#h.supportsCuts())
        throw new Error(`${where}: needs a hierarchy built with priority 'error' (the default) from positions with heights (stride 3)`);
    }
    /** 'planar' or 'surface': what the build took the input for (option 'mode'). */
    get mode() { return this.#h.isSurface() ? 'surface' : 'planar'; }
    levelForError(e) {
      if (typeof e !== 'number' || Number.isNaN(e)) throw new TypeError(`levelForError: error bound must be a number, got ${describe(e)}`);
      return this.#h.levelForError(e);
    }
    levelForTriangles(n) {
      if (typeof n !== 'number' || Number.isNaN(n)) throw new TypeError(`levelForTriangles: triangle count must be a number, got ${describe(n)}`);
      return this.#h.levelForTriangles(Math.min(n, Number.MAX_SAFE_INTEGER));
    }
    locate(x, y, level) {
      if (this.#h.isSurface()) throw new Error('locate: planar only (this hierarchy was built in surface mode)');
      this.#checkLevel(level, 'locate');
      if (typeof x !== 'number' || typeof y !== 'number' || !Number.isFinite(x) || !Number.isFinite(y)) return null;
      return this.#h.locate(x, y, level);
    }
    // Computed on first access, then cached.
    get stats() {
      if (!this.#stats) {
        const s = this.#h.stats();
        const levels = this.#h.levelCount();
        s.levelVertexCounts = Array.from({ length: levels }, (_, i) => this.#h.levelVertexCount(i));
        s.levelTriangleCounts = Array.from({ length: levels }, (_, i) => this.#h.levelTriangleCount(i));
        // Measured by the build under priority 'error'; otherwise a walk of every removed vertex
        // through the DAG, done when first read. The DAG's parent links are counted from the log
        // when first read, too.
        let maxError, dagEdges;
        Object.defineProperty(s, 'maxError', {
          enumerable: true,
          get: () => (maxError ??= Array.from(this.#h.maxErrors())),
        });
        Object.defineProperty(s, 'dagEdges', {
          enumerable: true,
          get: () => (dagEdges ??= this.#h.dagEdges()),
        });
        this.#stats = s;
      }
      return this.#stats;
    }
    delete() { this.#native.delete(); }
  }
  disposable(Hierarchy);

  function abortError(signal) {
    return signal.reason ?? new DOMException('buildHierarchy: the build was aborted', 'AbortError');
  }

  // A build's input checked: the options with their defaults, the arrays as the bindings take them.
  function checkInput(positions, indices, userOptions, where) {
    const o = options.buildHierarchy(userOptions, where);
    checkPositions(positions, o.stride, where);
    const idx = checkIndices(indices, where);
    const pinned = o.pinned === undefined ? new Uint32Array(0) : toUint32(o.pinned, "option 'pinned'", where);
    const pinnedEdges = o.pinnedEdges === undefined ? new Uint32Array(0) : toUint32(o.pinnedEdges, "option 'pinnedEdges'", where);
    if (pinnedEdges.length % 2) throw new RangeError(`${where}: option 'pinnedEdges' has odd length ${pinnedEdges.length}`);
    return { o, positions, idx, pinned, pinnedEdges, vertexCount: positions.length / o.stride };
  }

  function buildHierarchy(positions, indices, userOptions) {
    const where = 'buildHierarchy';
    const { o, idx, pinned, pinnedEdges } = checkInput(positions, indices, userOptions, where);
    if (o.signal?.aborted) throw abortError(o.signal);

    const vertexCount = positions.length / o.stride;
    reserve(vertexCount, idx.length / 3, positions.byteLength + idx.byteLength, where);
    const callback = progressCallback(o);
    const progress = callback.make();
    const handle = new Module.HierarchyHandle();
    let message;
    try {
      // Positions go over as given, in one bulk copy; the bindings split them into what the core keeps.
      const blocks = [copyOf(positions), copyOf(idx), copyOf(pinned), copyOf(pinnedEdges)];
      message = handOver(blocks, (p, i, pin, edges) =>
        handle.build(p, o.stride, vertexCount, positions instanceof Float64Array, i, idx.length / 3, pin, pinned.length,
          edges, pinnedEdges.length / 2, o.core, progress),
      );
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
    Module, platform, options, checkInput, handOver, copyOf, buildHierarchy, abortError, wrapHierarchy: (handle) => new Hierarchy(handle),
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
