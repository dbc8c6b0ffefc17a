// Cuts through a hierarchy (docs/API.md "Cuts"): the option checks of extract() and cut(), and the
// incremental Cut object. The native side is src/hierarchy/cuts.h through wasm/bindings.cpp.

import { NativeHandle, disposable } from './handles.js';

const VIEW_FIELDS = ['eye', 'fovY', 'viewportHeight', 'pixelError'];

export function createCutApi(Module, describe) {
  // The native side leaves a cut's indices in the heap: copied out here, valid whatever comes next.
  function takeCut(result) {
    const { pointer, length, ...rest } = result;
    return { indices: new Uint32Array(Module.HEAPU8.buffer, pointer, length).slice(), ...rest };
  }

  function checkObject(options, where) {
    if (typeof options !== 'object' || options === null || Array.isArray(options))
      throw new TypeError(`${where}: options must be an object, got ${describe(options)}`);
  }

  function positive(value, name, where, { max = Infinity, zero = false } = {}) {
    if (typeof value !== 'number' || Number.isNaN(value))
      throw new TypeError(`${where}: option '${name}' must be a number, got ${describe(value)}`);
    if (!(zero ? value >= 0 : value > 0) || !(value < max || (max === Infinity && value === Infinity)))
      throw new RangeError(
        `${where}: option '${name}' must be ${zero ? 'at least 0' : 'positive'}${max < Infinity ? ` and below ${max}` : ''}, got ${value}`,
      );
  }

  function checkEye(eye, where) {
    if (!Array.isArray(eye) && !ArrayBuffer.isView(eye))
      throw new TypeError(`${where}: option 'eye' must be [x, y, z], got ${describe(eye)}`);
    if (eye.length !== 3 || ![...eye].every((v) => typeof v === 'number' && Number.isFinite(v)))
      throw new RangeError(`${where}: option 'eye' must be three finite numbers [x, y, z]`);
  }

  // The view of a camera: fovY in radians, the viewport's height in pixels, the allowed pixels.
  function checkView(view, where) {
    positive(view.fovY, 'fovY', where, { max: Math.PI });
    positive(view.viewportHeight, 'viewportHeight', where);
    positive(view.pixelError, 'pixelError', where, { zero: true });
  }

  function checkKnown(options, known, where) {
    for (const name of Object.keys(options))
      if (!known.includes(name)) throw new TypeError(`${where}: unknown option '${name}' (known: ${known.join(', ')})`);
  }

  /** extract(): { maxError } or { eye, fovY, viewportHeight, pixelError }, checked; which one it is. */
  function checkExtract(options, where = 'extract') {
    checkObject(options, where);
    if ('maxError' in options) {
      checkKnown(options, ['maxError'], where);
      positive(options.maxError, 'maxError', where, { zero: true });
      return 'error';
    }
    if (!('eye' in options))
      throw new TypeError(`${where}: give either { maxError } or { eye, fovY, viewportHeight, pixelError }`);
    checkKnown(options, VIEW_FIELDS, where);
    checkEye(options.eye, where);
    checkView(options, where);
    return 'view';
  }

  /**
   * A cut kept between views: update() moves it from the previous cut (refining and coarsening
   * where the view needs), instead of starting over.
   */
  class Cut {
    #native;
    #ownerDeleted;
    #view;
    // `ownerDeleted` tells whether the hierarchy is gone; holding it keeps the hierarchy alive.
    constructor(hierarchyHandle, ownerDeleted, view) {
      this.#ownerDeleted = ownerDeleted;
      this.#view = { ...view };
      this.#native = new NativeHandle(this, new Module.CutHandle(hierarchyHandle), 'Cut');
    }
    get #h() {
      if (this.#ownerDeleted()) this.delete(); // the hierarchy it cuts through is gone
      return this.#native.get();
    }
    /**
     * { eye } (and optionally new fovY, viewportHeight, pixelError), or { maxError }:
     * returns { indices, triangleCount, vertexCount, maxError, changed }.
     */
    update(options) {
      const where = 'cut.update';
      checkObject(options, where);
      if ('maxError' in options) {
        checkExtract(options, where);
        return takeCut(this.#h.updateByError(options.maxError));
      }
      checkKnown(options, VIEW_FIELDS, where);
      const view = { ...this.#view, ...options };
      checkEye(view.eye, where);
      checkView(view, where);
      this.#view = { fovY: view.fovY, viewportHeight: view.viewportHeight, pixelError: view.pixelError };
      const [x, y, z] = view.eye;
      return takeCut(this.#h.updateByView(x, y, z, view.fovY, view.viewportHeight, view.pixelError));
    }
    delete() {
      this.#native.delete();
    }
  }
  disposable(Cut);

  /** cut(): { pixelError, fovY, viewportHeight } (defaults 1 px, 1 rad, 1080 px), checked. */
  function checkCut(options, where = 'cut') {
    const view = { pixelError: 1, fovY: 1, viewportHeight: 1080 };
    if (options !== undefined) {
      checkObject(options, where);
      checkKnown(options, ['pixelError', 'fovY', 'viewportHeight'], where);
      Object.assign(view, Object.fromEntries(Object.entries(options).filter(([, v]) => v !== undefined)));
    }
    checkView(view, where);
    return view;
  }

  return { checkExtract, checkCut, takeCut, Cut };
}
