// The nodata rule (docs/tiles.md "Nodata"): every nodata sample gets a height from data that every
// tile holding it as a vertex reads the same way, so that shared vertices agree; nodata samples are
// then left out of every error measure. At the finest level:
//   - a tile corner: the mean of the valid samples nearest to it along the (up to four) finest-level
//     edges that meet there, at the smallest distance where there is one; `fill` if none;
//   - any other sample of a finest-level edge: linear along that edge between its nearest valid (or
//     corner) samples;
//   - an interior sample: linear along its row, within the tile, between its nearest valid samples
//     (or the filled west and east edges).
// Coarser tiles take their vertices' heights from their children, so the fill happens once. Fills
// are rounded to float32, the precision of tile.heights, so that the heights handed out are the
// ones the errors were measured with.

/** The finest-level edge segments' ends along one axis: [start, end] containing position p toward dir. */
function segmentEnd(p, dir, last, tileSize) {
  if (dir > 0) return p >= last ? null : Math.min(p + tileSize, last);
  if (p <= 0) return null;
  return p % tileSize === 0 ? p - tileSize : p - (p % tileSize);
}

/**
 * Fills the window's nodata samples in place. z: window heights (Float64Array, row-major), valid:
 * Uint8Array per sample (1 = data). source: the DEM (for the corners' neighbours outside the window).
 */
export async function fillNoData(z, valid, win, source, tileSize, fill) {
  const w = win.col1 - win.col0 + 1;
  const h = win.row1 - win.row0 + 1;
  const at = (c, r) => (r - win.row0) * w + (c - win.col0);
  // Corners first: the edges rely on them.
  for (const [c, r] of [
    [win.col0, win.row0],
    [win.col1, win.row0],
    [win.col0, win.row1],
    [win.col1, win.row1],
  ]) {
    const k = at(c, r);
    if (valid[k]) continue;
    z[k] = Math.fround(await cornerFill(c, r, source, tileSize, fill));
  }
  const fillLine = (first, step, count) => {
    // positions first + i*step, i in 0..count-1; ends are valid or already filled
    let lastGood = 0;
    for (let i = 1; i < count; i++) {
      const k = first + i * step;
      if (!valid[k] && i !== count - 1) continue;
      if (i - lastGood > 1) {
        const za = z[first + lastGood * step];
        const zb = z[k];
        for (let j = lastGood + 1; j < i; j++)
          z[first + j * step] = Math.fround(za + ((zb - za) * (j - lastGood)) / (i - lastGood));
      }
      lastGood = i;
    }
  };
  fillLine(at(win.col0, win.row0), 1, w); // north
  fillLine(at(win.col0, win.row1), 1, w); // south
  fillLine(at(win.col0, win.row0), w, h); // west
  fillLine(at(win.col1, win.row0), w, h); // east
  for (let r = 1; r < h - 1; r++) fillLine(r * w, 1, w);
}

async function cornerFill(c, r, source, tileSize, fill) {
  const lastCol = source.width - 1;
  const lastRow = source.height - 1;
  // The four edges from the corner: along the row west and east, along the column north and south.
  const arms = [];
  for (const dir of [-1, 1]) {
    const end = segmentEnd(c, dir, lastCol, tileSize);
    if (end !== null)
      arms.push(
        await source
          .read(dir < 0 ? { col0: end, col1: c, row0: r, row1: r } : { col0: c, col1: end, row0: r, row1: r })
          .then((z) => (dir < 0 ? z.reverse() : z)),
      );
    const endRow = segmentEnd(r, dir, lastRow, tileSize);
    if (endRow !== null)
      arms.push(
        await source
          .read(dir < 0 ? { col0: c, col1: c, row0: endRow, row1: r } : { col0: c, col1: c, row0: r, row1: endRow })
          .then((z) => (dir < 0 ? z.reverse() : z)),
      );
  }
  const longest = Math.max(0, ...arms.map((a) => a.length));
  for (let d = 1; d < longest; d++) {
    let sum = 0;
    let n = 0;
    for (const arm of arms)
      if (d < arm.length && source.isValid(arm[d])) {
        sum += arm[d];
        n++;
      }
    if (n) return sum / n;
  }
  return fill;
}
