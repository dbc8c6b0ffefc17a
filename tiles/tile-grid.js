// The tile numbering (docs/tiles.md "Numbering"): level 0 is one root tile over the whole DEM, level
// L the finest. A level-l tile spans s_l = tileSize * 2^(L - l) cells; tile (x, y) covers columns
// x*s_l .. min((x+1)*s_l, width-1) and the same rows (inclusive: neighbours share their edge), x
// running east, y south (row 0 is north). Only tiles with a non-empty window exist.

/** The smallest L such that one tile of tileSize * 2^L cells covers the DEM. */
export function levelCount(width, height, tileSize) {
  const cells = Math.max(width - 1, height - 1);
  let L = 0;
  while (tileSize * 2 ** L < cells) L++;
  return L;
}

export class TileGrid {
  constructor({ width, height, tileSize }) {
    if (!(Number.isInteger(width) && Number.isInteger(height) && width >= 2 && height >= 2))
      throw new RangeError(`buildTiles: the DEM must be at least 2 x 2 samples, got ${width} x ${height}`);
    if (!(Number.isInteger(tileSize) && tileSize >= 2 && tileSize <= 4096))
      throw new RangeError(`buildTiles: option 'tileSize' must be an integer in 2..4096, got ${tileSize}`);
    this.width = width;
    this.height = height;
    this.tileSize = tileSize;
    this.finest = levelCount(width, height, tileSize); // L
  }

  span(level) {
    return this.tileSize * 2 ** (this.finest - level);
  }

  /** Tiles along x and y at a level. */
  count(level) {
    const s = this.span(level);
    return { nx: Math.ceil((this.width - 1) / s), ny: Math.ceil((this.height - 1) / s) };
  }

  exists(level, x, y) {
    if (level < 0 || level > this.finest) return false;
    const { nx, ny } = this.count(level);
    return x >= 0 && y >= 0 && x < nx && y < ny;
  }

  /** { col0, col1, row0, row1 }: the tile's window, inclusive. */
  window(level, x, y) {
    const s = this.span(level);
    return {
      col0: x * s,
      col1: Math.min((x + 1) * s, this.width - 1),
      row0: y * s,
      row1: Math.min((y + 1) * s, this.height - 1),
    };
  }

  /** The existing children of a tile, in the order NW, NE, SW, SE. */
  children(level, x, y) {
    const out = [];
    if (level >= this.finest) return out;
    for (const [dx, dy] of [
      [0, 0],
      [1, 0],
      [0, 1],
      [1, 1],
    ])
      if (this.exists(level + 1, 2 * x + dx, 2 * y + dy)) out.push({ level: level + 1, x: 2 * x + dx, y: 2 * y + dy });
    return out;
  }

  /** The budget B_l = maxError * 2^(L - l). */
  budget(maxError, level) {
    return maxError * 2 ** (this.finest - level);
  }

  totalTiles(levels = [0, this.finest]) {
    let n = 0;
    for (let l = levels[0]; l <= levels[1]; l++) {
      const { nx, ny } = this.count(l);
      n += nx * ny;
    }
    return n;
  }
}
