// Worker side of the cut modes: the hierarchy of the mesh on screen, kept after its levels are posted,
// and the one incremental cut moved through it as the camera moves. The page asks for a cut with
//   { type: 'cut', id, eye, fovY, viewportHeight, pixelError }   view-dependent (cut.update)
//   { type: 'cut', id, maxError }                               error bound (extract)
// and gets { type: 'cut', id, indices (transferred), triangleCount, vertexCount, maxError, changed, ms }
// or { type: 'cut', id, error }.

let held = null; // { h, cut }

/** Keeps `h` for cuts, freeing the hierarchy (and cut) it replaces. */
export function holdHierarchy(h) {
  releaseHierarchy();
  held = { h, cut: null };
}

export function releaseHierarchy() {
  if (!held) return;
  releaseCut();
  held.h.delete();
  held = null;
}

/** The incremental cut costs about 90 bytes per input vertex: freed when the page leaves view mode. */
export function releaseCut() {
  held?.cut?.delete();
  if (held) held.cut = null;
}

export function serveCut(request) {
  const { id } = request;
  if (!held) {
    postMessage({ type: 'cut', id, error: 'no hierarchy is held for this mesh' });
    return;
  }
  try {
    const t0 = performance.now();
    let result;
    if ('maxError' in request) {
      result = { ...held.h.extract({ maxError: request.maxError }), changed: null };
    } else {
      const { eye, fovY, viewportHeight, pixelError } = request;
      held.cut ??= held.h.cut({ fovY, viewportHeight, pixelError });
      result = held.cut.update({ eye, fovY, viewportHeight, pixelError });
    }
    const ms = performance.now() - t0;
    const { indices, triangleCount, vertexCount, maxError, changed } = result;
    // The indices are a fresh copy out of the wasm heap: hand the buffer over rather than clone it.
    postMessage({ type: 'cut', id, indices, triangleCount, vertexCount, maxError, changed, ms }, [indices.buffer]);
  } catch (err) {
    postMessage({ type: 'cut', id, error: err?.message ?? String(err) });
  }
}
