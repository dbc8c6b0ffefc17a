// Moving arrays into and out of the wasm heap (wasm/api.js, wasm/async-build.js, the region jobs).
//
// Typed arrays are copied into malloc'd wasm memory and handed over to the bindings, which free
// them (wasm/bindings.cpp); everything handed back is a copy, valid after later calls and memory
// growth.

// -sMAXIMUM_MEMORY=4GB. _malloc takes a 32-bit size, so a larger request would wrap round to a small one
// and succeed: anything at or above the limit is refused before it reaches _malloc.
export const MAX_WASM_BYTES = 2 ** 32;

/**
 * A copy of what the bindings left in the heap as { pointer, length } (length in elements of
 * `Type`): a slice of the heap is a plain memory copy, where embind's typed-array constructor is
 * slow for megabytes.
 */
export function sliceOut(Module, placed, Type = Uint8Array) {
  return new Type(Module.HEAPU8.buffer, placed.pointer, placed.length).slice();
}

export function createHeap(Module) {
  function allocate(bytes) {
    const pointer = bytes < MAX_WASM_BYTES ? Module._malloc(Math.max(8, bytes)) >>> 0 : 0;
    if (pointer === 0)
      throw new RangeError(`out of wasm memory: could not allocate ${bytes} bytes (the limit is 4 GiB)`);
    return pointer;
  }

  // A block for handOver: `bytes` long, filled by write(heapBuffer, pointer).
  const copyOf = (array) => ({
    bytes: array.byteLength,
    write: (buffer, pointer) =>
      new Uint8Array(buffer, pointer, array.byteLength).set(
        new Uint8Array(array.buffer, array.byteOffset, array.byteLength),
      ),
  });

  // Allocates and fills each block (null passes a null pointer) and calls fn(...pointers). The
  // bindings free every block they are given; only a failure before the call leaves them to free here.
  function handOver(blocks, fn) {
    const pointers = [];
    try {
      for (const block of blocks) {
        if (!block) {
          pointers.push(0);
          continue;
        }
        const pointer = allocate(block.bytes);
        pointers.push(pointer);
        block.write(Module.HEAPU8.buffer, pointer); // the buffer is read after allocating: growth replaces it
      }
    } catch (error) {
      for (const p of pointers) if (p) Module._free(p);
      throw error;
    }
    return fn(...pointers);
  }

  return { allocate, copyOf, handOver };
}
