// Unique undirected edges of a triangle list, as a line-segment index (two ids per edge).
// Interior edges appear in two triangles; keeping each once halves the wireframe size.
export function uniqueEdges(indices) {
  const out = new Uint32Array(indices.length); // upper bound: 3 edges per triangle, 2 ids each = 2x
  let count = 0;
  for (let i = 0; i < indices.length; i += 3) {
    for (let e = 0; e < 3; e++) {
      const a = indices[i + e],
        b = indices[i + ((e + 1) % 3)];
      // Keep the copy oriented a < b; for a boundary edge seen only as b > a, keep it too (see below).
      if (a < b) {
        out[count++] = a;
        out[count++] = b;
      }
    }
  }
  // Boundary edges whose only triangle lists them as (b, a) with b > a are still missing: find them.
  const seen = new Set();
  for (let i = 0; i < count; i += 2) seen.add(out[i] * 4294967296 + out[i + 1]);
  const extra = [];
  for (let i = 0; i < indices.length; i += 3) {
    for (let e = 0; e < 3; e++) {
      const a = indices[i + e],
        b = indices[i + ((e + 1) % 3)];
      if (a > b && !seen.has(b * 4294967296 + a)) extra.push(b, a);
    }
  }
  const result = new Uint32Array(count + extra.length);
  result.set(out.subarray(0, count));
  result.set(extra, count);
  return result;
}

/**
 * Every side of every triangle into `out` (six ids per triangle): interior edges come twice. This is
 * for a mesh that changes every frame (a cut), where finding each edge once would cost a hash set
 * per frame; drawn with a lower opacity, the doubled edges look like single ones.
 */
export function triangleSides(indices, out) {
  for (let i = 0, j = 0; i < indices.length; i += 3, j += 6) {
    const a = indices[i],
      b = indices[i + 1],
      c = indices[i + 2];
    out[j] = a;
    out[j + 1] = b;
    out[j + 2] = b;
    out[j + 3] = c;
    out[j + 4] = c;
    out[j + 5] = a;
  }
}
