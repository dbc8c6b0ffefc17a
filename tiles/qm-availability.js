// Which tiles of a quantized-mesh pyramid exist, told the way CesiumJS and 3d-tiles-renderer read it
// with their defaults (docs/tiles.md "Availability"). layer.json declares `metadataAvailability: N`;
// then every tile at a zoom that is a multiple of N carries, in its metadata extension, `available`:
// the ranges of the N zooms below it within its own subtree (the CesiumGS/quantized-mesh README's
// metadata extension, as large hosted layers do it). CesiumJS reads availability only from those
// tiles once `metadataAvailability` is there, and throws on a tile with metadata when it is not;
// layer.json's top-level `available` (every zoom) stays for clients that read only that.

/** Zooms apart of the tiles that carry availability: CesiumJS's World Terrain uses 10. */
export const METADATA_AVAILABILITY = 10;

const range = (x0, y0, x1, y1) => ({ startX: x0, startY: y0, endX: x1, endY: y1 });

/**
 * Every zoom's ranges of existing tiles (TMS: y from the south): the fillers (tiles/quantized-mesh.js)
 * and one rectangle per level of ours. fillers: [{ z, x, y }].
 */
export function availableRanges(scheme, fillers) {
  const available = Array.from({ length: scheme.maxZoom + 1 }, () => []);
  for (const f of fillers) available[f.z].push(range(f.x, f.y, f.x, f.y));
  const { grid } = scheme;
  for (let level = 0; level <= grid.finest; level++) {
    const { nx, ny } = grid.count(level);
    const first = scheme.address(level, 0, ny - 1),
      last = scheme.address(level, nx - 1, 0); // TMS y grows north
    available[first.z].push(range(first.x, first.y, last.x, last.y));
  }
  return available;
}

/**
 * A tile's `available` for its metadata: for the zooms z + 1 .. z + N (up to the deepest), the
 * ranges of `available` inside tile z/x/y's subtree; null when the tile carries none (z not a
 * multiple of N, or nothing below it).
 */
export function subtreeAvailable(available, z, x, y) {
  if (z % METADATA_AVAILABILITY !== 0 || z + 1 >= available.length) return null;
  const out = [];
  for (let k = 1; k <= METADATA_AVAILABILITY && z + k < available.length; k++) {
    const s = 2 ** k;
    const x0 = x * s,
      y0 = y * s,
      x1 = x0 + s - 1,
      y1 = y0 + s - 1;
    const inside = [];
    for (const r of available[z + k]) {
      const a = range(Math.max(x0, r.startX), Math.max(y0, r.startY), Math.min(x1, r.endX), Math.min(y1, r.endY));
      if (a.startX <= a.endX && a.startY <= a.endY) inside.push(a);
    }
    out.push(inside);
  }
  return out;
}
