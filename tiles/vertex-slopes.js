// The DEM's slope at each vertex of a tile (docs/tiles.md "Normals"): central differences of the
// four samples around it (one-sided where a neighbour is outside the DEM or nodata), in height
// units per column and per row. A vertex's slope depends on the DEM alone, not on the tile, so two
// tiles sharing a vertex (their common edge) give it the same normal, and long thin triangles do
// not shade it: the tile's triangles play no part.

const CHUNK_ROWS = 64; // rows of the window read at once: vertices come sorted by row

/**
 * The window's samples and those just around it (the four one-sample strips outside it, null off
 * the DEM) in one read: a finest tile reads its window so, and a stripped GeoTIFF decodes its strips
 * once instead of once more for each strip. Returns { z (the window, row-major), around }.
 */
export async function readWithMargins(dem, win) {
  const outer = {
    col0: Math.max(0, win.col0 - 1),
    col1: Math.min(dem.width - 1, win.col1 + 1),
    row0: Math.max(0, win.row0 - 1),
    row1: Math.min(dem.height - 1, win.row1 + 1),
  };
  const all = await dem.read(outer);
  const W = outer.col1 - outer.col0 + 1;
  const w = win.col1 - win.col0 + 1,
    h = win.row1 - win.row0 + 1;
  const z = new all.constructor(w * h);
  for (let r = 0; r < h; r++) {
    const start = (win.row0 - outer.row0 + r) * W + win.col0 - outer.col0;
    z.set(all.subarray(start, start + w), r * w);
  }
  const row = (r) =>
    all.slice((r - outer.row0) * W + win.col0 - outer.col0, (r - outer.row0) * W + win.col0 - outer.col0 + w);
  const column = (c) =>
    Float64Array.from({ length: h }, (_, r) => all[(win.row0 - outer.row0 + r) * W + c - outer.col0]);
  const around = {
    north: win.row0 > 0 ? row(win.row0 - 1) : null,
    south: win.row1 < dem.height - 1 ? row(win.row1 + 1) : null,
    west: win.col0 > 0 ? column(win.col0 - 1) : null,
    east: win.col1 < dem.width - 1 ? column(win.col1 + 1) : null,
  };
  return { z, around };
}

/**
 * tile: { samples (sorted ids), heights }; win: its window; dem: the worker's source ({ width,
 * height, read(window), isValid(v) }); readRows(r0, r1): rows of the window (columns col0..col1),
 * as the tile's measure reads them (unfilled); around: readWithMargins's, or null to read the strips
 * outside the window here. Returns a Float32Array of [dh/dcol, dh/drow] per vertex.
 */
export async function vertexSlopes(tile, win, dem, readRows, around = null) {
  const { width, height } = dem;
  const w = win.col1 - win.col0 + 1;
  const strip = (col0, col1, row0, row1) =>
    col0 < 0 || row0 < 0 || col1 >= width || row1 >= height ? null : dem.read({ col0, col1, row0, row1 });
  // The samples just outside the window, where neighbours of its border vertices lie.
  const { north, south, west, east } =
    around ??
    Object.fromEntries(
      await Promise.all(
        [
          ['north', strip(win.col0, win.col1, win.row0 - 1, win.row0 - 1)],
          ['south', strip(win.col0, win.col1, win.row1 + 1, win.row1 + 1)],
          ['west', strip(win.col0 - 1, win.col0 - 1, win.row0, win.row1)],
          ['east', strip(win.col1 + 1, win.col1 + 1, win.row0, win.row1)],
        ].map(async ([side, read]) => [side, await read]),
      ),
    );
  const chunks = new Map();
  const ensure = async (row) => {
    const k = Math.floor((row - win.row0) / CHUNK_ROWS);
    if (row < win.row0 || row > win.row1 || chunks.has(k)) return;
    if (chunks.size >= 3) chunks.delete(chunks.keys().next().value); // rows only go forward
    const r0 = win.row0 + k * CHUNK_ROWS;
    chunks.set(k, { r0, rows: await readRows(r0, Math.min(win.row1, r0 + CHUNK_ROWS - 1)) });
  };
  const inside = (col, row) => {
    const c = chunks.get(Math.floor((row - win.row0) / CHUNK_ROWS));
    return c.rows[(row - c.r0) * w + col - win.col0];
  };
  // The DEM's value at a neighbour, or undefined off the DEM or on nodata.
  const at = (col, row) => {
    let v;
    if (row < win.row0) v = north?.[col - win.col0];
    else if (row > win.row1) v = south?.[col - win.col0];
    else if (col < win.col0) v = west?.[row - win.row0];
    else if (col > win.col1) v = east?.[row - win.row0];
    else v = inside(col, row);
    return v !== undefined && dem.isValid(v) ? v : undefined;
  };
  const difference = (h, before, after) => {
    if (before !== undefined && after !== undefined) return (after - before) / 2;
    if (after !== undefined) return after - h;
    if (before !== undefined) return h - before;
    return 0;
  };
  const n = tile.samples.length;
  const out = new Float32Array(2 * n);
  for (let i = 0; i < n; i++) {
    const s = tile.samples[i];
    const col = s % width,
      row = (s - col) / width;
    await ensure(row - 1);
    await ensure(row);
    await ensure(row + 1);
    const h = tile.heights[i]; // the DEM's value, or the nodata fill every tile gives this sample
    out[2 * i] = difference(h, at(col - 1, row), at(col + 1, row));
    out[2 * i + 1] = difference(h, at(col, row - 1), at(col, row + 1));
  }
  return out;
}
