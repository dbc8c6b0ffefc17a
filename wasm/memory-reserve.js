// Fails a build early, with a clear message, when its input cannot fit in wasm memory, instead of
// running out half-way (which would abort the module); and grows the memory to the build's need
// up front, so that the build itself does not grow it step by step.
import { MAX_WASM_BYTES } from './heap.js';

// Heap need per vertex / per triangle of a build. Growing the memory to it is what the reservation
// costs, so it follows the measured peak of a 1025 x 1025 float grid (2 triangles per
// vertex), input copies included. Near the limit a build is refused on a safe estimate instead: it
// also counts the input's copies (a 4097 x 4097 float grid took 144 bytes per vertex all told).
const BYTES_PER_VERTEX = 34;
const BYTES_PER_TRIANGLE = 42;

/** reserve(vertexCount, triangleCount, inputBytes, where) for one module; throws a RangeError. */
export function createReserve(Module) {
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

  return reserve;
}
