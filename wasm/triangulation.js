// lod.Triangulation: one planar triangulation edited step by step (docs/API.md), over the module's
// TriangulationHandle.
import { NativeHandle, disposable } from './handles.js';

/** The Triangulation class of one module. */
export function createTriangulationClass({ Module, options, describe, checks, heap, reserve }) {
  const { checkPositions, checkIndices, toUint32 } = checks;
  const { copyOf, handOver } = heap;

  function checkVertex(t, v, where) {
    if (typeof v !== 'number' || !Number.isInteger(v) || v < 0 || v >= t.inputVertexCount())
      throw new RangeError(
        `${where}: vertex ${describe(v)} is out of range (there are ${t.inputVertexCount()} vertices)`,
      );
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
    get #h() {
      return this.#native.get();
    }
    get vertexCount() {
      return this.#h.vertexCount();
    }
    get triangleCount() {
      return this.#h.triangleCount();
    }
    indices() {
      return this.#h.indices();
    }
    degree(v) {
      checkVertex(this.#h, v, 'degree');
      return this.#h.degree(v);
    }
    isBoundary(v) {
      checkVertex(this.#h, v, 'isBoundary');
      return this.#h.isBoundary(v);
    }
    link(v) {
      checkVertex(this.#h, v, 'link');
      return this.#h.link(v);
    }
    oneStepTargets(v) {
      checkVertex(this.#h, v, 'oneStepTargets');
      return this.#h.oneStepTargets(v);
    }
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
    validate() {
      return this.#h.validate();
    }
    delete() {
      this.#native?.delete();
    }
  }
  disposable(Triangulation);
  return Triangulation;
}
