// The public JavaScript API (shared/API.md) over an instantiated Emscripten module. Shared by the
// Node entry (node.js) and the browser/bundler entry (browser.js).
//
// Typed arrays are copied into the wasm heap for each call and freed right after; everything handed
// back is a copy, so it stays valid after later calls and memory growth.

const HIERARCHY_DEFAULTS = Object.freeze({
  stride: 3,
  pinned: undefined,
  pinnedEdges: undefined,
  maxDegree: 6,
  maxSteps: 2,
  keepBoundary: false,
  priority: 'index',
  minVertices: 0,
  stopFraction: 1 / 28,
  maxLevels: Infinity,
  onProgress: undefined,
});
const TRIANGULATION_DEFAULTS = Object.freeze({ stride: 3, keepBoundary: false });
const ROUND_DEFAULTS = Object.freeze({ maxDegree: 6, maxSteps: 2 });

// Heap need per vertex / per triangle of a build, used to fail early with a clear message instead of
// running out of memory half-way (which would abort the module). Growing the memory to it is what the
// reservation costs, so it follows the measured peak: 118 bytes per vertex for a whole hierarchy of a
// 1025 x 1025 float grid (2 triangles per vertex), input copies included; double inputs need 12 more,
// which the memory grows for if they come.
const BYTES_PER_VERTEX = 34;
const BYTES_PER_TRIANGLE = 42;
// -sMAXIMUM_MEMORY=2GB. _malloc takes a 32-bit size, so a larger request would wrap round to a small
// one and succeed: anything at or above the limit is refused before it reaches _malloc.
const MAX_WASM_BYTES = 2 ** 31;

function describe(value) {
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an Array';
  if (ArrayBuffer.isView(value)) return `a ${value.constructor.name}`;
  return typeof value === 'object' ? `a ${value.constructor?.name ?? 'object'}` : `${typeof value} ${String(value)}`;
}

function checkOptions(options, defaults, where) {
  if (options === undefined || options === null) return { ...defaults };
  if (typeof options !== 'object' || Array.isArray(options))
    throw new TypeError(`${where}: options must be an object, got ${describe(options)}`);
  for (const name of Object.keys(options))
    if (!(name in defaults))
      throw new TypeError(`${where}: unknown option '${name}' (known: ${Object.keys(defaults).join(', ')})`);
  const merged = { ...defaults };
  for (const [name, value] of Object.entries(options)) if (value !== undefined) merged[name] = value;
  return merged;
}

function checkInteger(value, name, where, min, max = Number.MAX_SAFE_INTEGER) {
  if (typeof value !== 'number' || !Number.isInteger(value))
    throw new TypeError(`${where}: option '${name}' must be an integer, got ${describe(value)}`);
  if (value < min || value > max)
    throw new RangeError(`${where}: option '${name}' must be between ${min} and ${max}, got ${value}`);
}

function checkStride(stride, where) {
  if (stride !== 2 && stride !== 3) throw new RangeError(`${where}: option 'stride' must be 2 or 3, got ${describe(stride)}`);
}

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

export function createApi(Module) {
  const heap = () => Module.HEAPU8; // re-read after every allocation: growth replaces the buffer

  function allocate(bytes) {
    const pointer = bytes < MAX_WASM_BYTES ? Module._malloc(Math.max(8, bytes)) >>> 0 : 0;
    if (pointer === 0) throw new RangeError(`out of wasm memory: could not allocate ${bytes} bytes (the limit is ${Module.maxMemoryBytes ?? 'about 2 GiB'})`);
    return pointer;
  }

  // Copies typed arrays into the heap, runs fn(pointers), frees them whatever happens.
  function withHeap(arrays, fn) {
    const pointers = [];
    try {
      for (const a of arrays) {
        const bytes = a ? a.byteLength : 0;
        const pointer = allocate(bytes);
        pointers.push(pointer);
        if (bytes) heap().set(new Uint8Array(a.buffer, a.byteOffset, bytes), pointer);
      }
      return fn(...pointers);
    } finally {
      for (const p of pointers) Module._free(p);
    }
  }

  // Grows memory up front so that the build itself cannot run out half-way.
  function reserve(vertexCount, triangleCount, where) {
    const bytes = vertexCount * BYTES_PER_VERTEX + triangleCount * BYTES_PER_TRIANGLE;
    const pointer = bytes < MAX_WASM_BYTES ? Module._malloc(bytes) >>> 0 : 0;
    if (pointer === 0) {
      throw new RangeError(
        `${where}: input too large for wasm memory: ${vertexCount} vertices and ${triangleCount} triangles need about ${Math.ceil(bytes / 2 ** 20)} MiB beyond the input`,
      );
    }
    Module._free(pointer);
  }

  function checkVertex(t, v, where) {
    if (typeof v !== 'number' || !Number.isInteger(v) || v < 0 || v >= t.inputVertexCount())
      throw new RangeError(`${where}: vertex ${describe(v)} is out of range (there are ${t.inputVertexCount()} vertices)`);
  }

  class Triangulation {
    #handle;
    constructor(positions, indices, options) {
      const where = 'Triangulation';
      const o = checkOptions(options, TRIANGULATION_DEFAULTS, where);
      checkStride(o.stride, where);
      if (typeof o.keepBoundary !== 'boolean') throw new TypeError(`${where}: option 'keepBoundary' must be a boolean`);
      checkPositions(positions, o.stride, where);
      const idx = checkIndices(indices, where);
      const vertexCount = positions.length / o.stride;
      reserve(vertexCount, idx.length / 3, where);
      const handle = new Module.TriangulationHandle();
      const message = withHeap([positions, idx], (p, i) =>
        handle.build(p, vertexCount, o.stride, positions instanceof Float64Array, i, idx.length / 3, o.keepBoundary),
      );
      if (message) {
        handle.delete();
        throw new Error(`${where}: ${message}`);
      }
      this.#handle = handle;
    }
    get #h() {
      if (!this.#handle) throw new Error('Triangulation: used after delete()');
      return this.#handle;
    }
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
      const message = withHeap([values], (p) => this.#h.pin(p, values.length));
      if (message) throw new Error(`pin: ${message}`);
    }
    pinEdges(pairs) {
      const values = toUint32(pairs, 'pairs', 'pinEdges');
      if (values.length % 2) throw new RangeError(`pinEdges: pairs length ${values.length} is odd`);
      const message = withHeap([values], (p) => this.#h.pinEdges(p, values.length / 2));
      if (message) throw new Error(`pinEdges: ${message}`);
    }
    round(options) {
      const o = checkOptions(options, ROUND_DEFAULTS, 'round');
      checkInteger(o.maxDegree, 'maxDegree', 'round', 3);
      checkInteger(o.maxSteps, 'maxSteps', 'round', 1);
      const r = this.#h.round(o.maxDegree, o.maxSteps);
      return { contracted: r.contracted, targets: r.targets, steps: r.steps };
    }
    validate() { return this.#h.validate(); }
    delete() {
      if (this.#handle) this.#handle.delete();
      this.#handle = undefined;
    }
  }

  class Hierarchy {
    #handle;
    #stats;
    constructor(handle) { this.#handle = handle; }
    get #h() {
      if (!this.#handle) throw new Error('Hierarchy: used after delete()');
      return this.#handle;
    }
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
    locate(x, y, level) {
      this.#checkLevel(level, 'locate');
      if (typeof x !== 'number' || typeof y !== 'number' || !Number.isFinite(x) || !Number.isFinite(y)) return null;
      return this.#h.locate(x, y, level);
    }
    // Computed on first access (the per-level vertical errors walk the DAG), then cached.
    get stats() {
      if (!this.#stats) {
        const s = this.#h.stats();
        const levels = this.#h.levelCount();
        s.levelVertexCounts = Array.from({ length: levels }, (_, i) => this.#h.levelVertexCount(i));
        s.levelTriangleCounts = Array.from({ length: levels }, (_, i) => this.#h.levelTriangleCount(i));
        // maxError walks every removed vertex through the DAG: computed when first read.
        let maxError;
        Object.defineProperty(s, 'maxError', {
          enumerable: true,
          get: () => (maxError ??= Array.from(this.#h.maxErrors())),
        });
        this.#stats = s;
      }
      return this.#stats;
    }
    delete() {
      if (this.#handle) this.#handle.delete();
      this.#handle = undefined;
    }
  }

  function buildHierarchy(positions, indices, options) {
    const where = 'buildHierarchy';
    const o = checkOptions(options, HIERARCHY_DEFAULTS, where);
    checkStride(o.stride, where);
    checkPositions(positions, o.stride, where);
    const idx = checkIndices(indices, where);
    checkInteger(o.maxDegree, 'maxDegree', where, 3);
    checkInteger(o.maxSteps, 'maxSteps', where, 1);
    if (typeof o.keepBoundary !== 'boolean') throw new TypeError(`${where}: option 'keepBoundary' must be a boolean, got ${describe(o.keepBoundary)}`);
    if (o.priority !== 'index' && o.priority !== 'error')
      throw new RangeError(`${where}: option 'priority' must be 'index' or 'error', got ${describe(o.priority)}`);
    checkInteger(o.minVertices, 'minVertices', where, 0);
    if (typeof o.stopFraction !== 'number' || !(o.stopFraction >= 0 && o.stopFraction <= 1))
      throw new RangeError(`${where}: option 'stopFraction' must be a number in [0, 1], got ${describe(o.stopFraction)}`);
    if (o.maxLevels !== Infinity) checkInteger(o.maxLevels, 'maxLevels', where, 1);
    if (o.onProgress !== undefined && typeof o.onProgress !== 'function')
      throw new TypeError(`${where}: option 'onProgress' must be a function, got ${describe(o.onProgress)}`);
    const pinned = o.pinned === undefined ? new Uint32Array(0) : toUint32(o.pinned, "option 'pinned'", where);
    const pinnedEdges = o.pinnedEdges === undefined ? new Uint32Array(0) : toUint32(o.pinnedEdges, "option 'pinnedEdges'", where);
    if (pinnedEdges.length % 2) throw new RangeError(`${where}: option 'pinnedEdges' has odd length ${pinnedEdges.length}`);

    const vertexCount = positions.length / o.stride;
    reserve(vertexCount, idx.length / 3, where);
    const handle = new Module.HierarchyHandle();
    const native = {
      maxDegree: o.maxDegree,
      maxSteps: o.maxSteps,
      keepBoundary: o.keepBoundary,
      priority: o.priority,
      minVertices: o.minVertices,
      stopFraction: o.stopFraction,
      maxLevels: o.maxLevels === Infinity ? 0xffffffff : o.maxLevels,
    };
    let message;
    try {
      // Positions are read into the handle and their copy freed first, so it never overlaps the build.
      withHeap([positions], (p) => handle.setPositions(p, vertexCount, o.stride, positions instanceof Float64Array));
      const indexPointer = allocate(idx.byteLength);
      handle.adoptIndices(indexPointer); // the handle frees it: level 0 reads it for the hierarchy's life
      heap().set(new Uint8Array(idx.buffer, idx.byteOffset, idx.byteLength), indexPointer);
      message = withHeap([pinned, pinnedEdges], (pin, edges) =>
        handle.build(idx.length / 3, pin, pinned.length, edges, pinnedEdges.length / 2, native, o.onProgress ?? null),
      );
    } catch (error) {
      handle.delete();
      throw error;
    }
    if (message) {
      handle.delete();
      throw new Error(`${where}: ${message}`);
    }
    return new Hierarchy(handle);
  }

  return {
    Triangulation,
    buildHierarchy,
    // Current size of the wasm memory in bytes (it only grows, so this is also the peak).
    memoryBytes: () => Module.HEAPU8.length,
    // Top of the allocator's heap in bytes: how much of the wasm memory malloc has ever used.
    heapTopBytes: () => Module.heapTop(),
  };
}
