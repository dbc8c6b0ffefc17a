// The checks of a build's input, shared by buildHierarchy, buildHierarchyAsync and Triangulation:
// positions, indices and pins as the bindings take them, with errors that name the offending item.

/** The checks for one module's options (wasm/options.js). */
export function createInputChecks(options, describe) {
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

  // A build's input checked: the options with their defaults, the arrays as the bindings take them.
  function checkInput(positions, indices, userOptions, where) {
    const o = options.buildHierarchy(userOptions, where);
    checkPositions(positions, o.stride, where);
    const idx = checkIndices(indices, where);
    const pinned = o.pinned === undefined ? new Uint32Array(0) : toUint32(o.pinned, "option 'pinned'", where);
    const pinnedEdges =
      o.pinnedEdges === undefined ? new Uint32Array(0) : toUint32(o.pinnedEdges, "option 'pinnedEdges'", where);
    if (pinnedEdges.length % 2)
      throw new RangeError(`${where}: option 'pinnedEdges' has odd length ${pinnedEdges.length}`);
    return { o, positions, idx, pinned, pinnedEdges, vertexCount: positions.length / o.stride };
  }

  return { checkPositions, toUint32, checkIndices, checkInput };
}

/**
 * Hands a checked input (checkInput's) to a native build through the heap, in one bulk copy per
 * array (the bindings split the positions into what the core keeps): calls call(positions, stride,
 * vertexCount, isDouble, indices, triangleCount, pinned, pinnedCount, pinnedEdges, pinnedEdgeCount,
 * coreOptions) with heap pointers and returns what it returns.
 */
export function handOverInput({ copyOf, handOver }, input, call) {
  const { o, positions, idx, pinned, pinnedEdges, vertexCount } = input;
  return handOver([copyOf(positions), copyOf(idx), copyOf(pinned), copyOf(pinnedEdges)], (p, i, pin, edges) =>
    call(
      p,
      o.stride,
      vertexCount,
      positions instanceof Float64Array,
      i,
      idx.length / 3,
      pin,
      pinned.length,
      edges,
      pinnedEdges.length / 2,
      o.core,
    ),
  );
}
