// The Hierarchy a build gives (docs/API.md): levels, stats, locate, cuts, over the module's
// HierarchyHandle.
import { NativeHandle, disposable } from './handles.js';

/** The Hierarchy class of one module; cuts: wasm/cuts.js's API for it. */
export function createHierarchyClass({ cuts, describe }) {
  class Hierarchy {
    #native;
    #stats;
    constructor(handle) {
      this.#native = new NativeHandle(this, handle, 'Hierarchy');
    }
    get #h() {
      return this.#native.get();
    }
    get levelCount() {
      return this.#h.levelCount();
    }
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
      return cuts.takeCut(
        this.#h.extractByView(x, y, z, cutOptions.fovY, cutOptions.viewportHeight, cutOptions.pixelError),
      );
    }
    /** An incremental cut for a camera: cut.update({ eye }) moves it. */
    cut(view) {
      const checked = cuts.checkCut(view);
      this.#requireCuts('cut');
      return new cuts.Cut(this.#h, () => this.#native.deleted, checked);
    }
    #requireCuts(where) {
      if (this.#h.isSurface())
        throw new Error(`${where}: cuts are planar only (this hierarchy was built in surface mode)`);
      if (!this.#h.supportsCuts())
        throw new Error(
          `${where}: needs a hierarchy built with priority 'error' (the default) from positions with heights (stride 3)`,
        );
    }
    /** 'planar' or 'surface': what the build took the input for (option 'mode'). */
    get mode() {
      return this.#h.isSurface() ? 'surface' : 'planar';
    }
    levelForError(e) {
      if (typeof e !== 'number' || Number.isNaN(e))
        throw new TypeError(`levelForError: error bound must be a number, got ${describe(e)}`);
      return this.#h.levelForError(e);
    }
    levelForTriangles(n) {
      if (typeof n !== 'number' || Number.isNaN(n))
        throw new TypeError(`levelForTriangles: triangle count must be a number, got ${describe(n)}`);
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
    delete() {
      this.#native.delete();
    }
  }
  disposable(Hierarchy);
  return Hierarchy;
}
