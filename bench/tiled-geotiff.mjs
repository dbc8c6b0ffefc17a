// A large generated DEM written straight to disk as a tiled float32 GeoTIFF, a block row at a time,
// so that neither the generator nor the file ever holds the whole raster (bench/tiles.mjs --geotiff:
// a 16k^2 DEM is 1 GiB of float32). The `geotiff` package's writer makes one strip of the whole
// image, which a windowed reader must decode whole for every window; tiled files read only the
// blocks a window touches, as COGs do.
import { openSync, writeSync, closeSync } from 'node:fs';
import { hash2 } from '../lib/random.js';
import { LONG, SHORT, geodeticTags, ifdBytes, tiffHeader } from '../lib/geotiff-layout.js';

const R = Math.SQRT1_2;
const GRAD_X = [1, R, 0, -R, -1, -R, 0, R];
const GRAD_Y = [0, R, 1, R, 0, -R, -1, -R];

// Ridged gradient noise, evaluated per sample (not per raster like lib/terrain.js), so any window
// can be made alone. Octaves from `featureCells` down to 2 cells, each lattice rotated.
export function windowedTerrain({ seed = 1, maxHeight = 1500, featureCells = 1024 } = {}) {
  const octaves = [];
  let c = 1,
    s = 0;
  for (let period = featureCells, amp = 1, k = 0; period >= 2; period /= 2, amp *= 0.5, k++) {
    octaves.push({
      a: c / period,
      b: -s / period,
      d: s / period,
      e: c / period,
      dx: 1000 * hash2(k, seed, 1),
      dy: 1000 * hash2(seed, k, 2),
      salt: (hash2(k, k, seed) * 2 ** 31) | 0,
      amp,
    });
    [c, s] = [c * 0.8 - s * 0.6, s * 0.8 + c * 0.6];
  }
  const noise = (x, y, salt) => {
    const ix = Math.floor(x),
      iy = Math.floor(y),
      fx = x - ix,
      fy = y - iy;
    const g = (cx, cy, dx, dy) => {
      const k = (hash2(cx, cy, salt) * 8) | 0;
      return GRAD_X[k] * dx + GRAD_Y[k] * dy;
    };
    const sx = fx * fx * fx * (fx * (fx * 6 - 15) + 10),
      sy = fy * fy * fy * (fy * (fy * 6 - 15) + 10);
    const top = g(ix, iy, fx, fy) + (g(ix + 1, iy, fx - 1, fy) - g(ix, iy, fx, fy)) * sx;
    const bottom = g(ix, iy + 1, fx, fy - 1) + (g(ix + 1, iy + 1, fx - 1, fy - 1) - g(ix, iy + 1, fx, fy - 1)) * sx;
    return (top + (bottom - top) * sy) * 1.4;
  };
  return (row, col) => {
    let ridged = 0,
      weight = 1;
    for (const o of octaves) {
      let r = 1 - Math.abs(noise(o.a * col + o.b * row + o.dx, o.d * col + o.e * row + o.dy, o.salt));
      r = r * r * weight;
      ridged += r * o.amp;
      weight = Math.min(1, Math.max(0, 2 * r));
    }
    return maxHeight * 0.5 * ridged;
  };
}

/**
 * Writes a width x height float32 GeoTIFF (EPSG:4326, `step` degrees per sample, north-west sample
 * centre at lon, lat) in tiles of `block` samples, taking heightAt(row, col) row of blocks by row.
 */
export function writeTiledGeoTiff(
  path,
  { width, height, heightAt, block = 256, lon = 138, lat = 36, step = 1 / 3600, noData },
) {
  const across = Math.ceil(width / block),
    down = Math.ceil(height / block);
  const tileBytes = block * block * 4;
  const fd = openSync(path, 'w');
  try {
    writeSync(fd, Buffer.alloc(8)); // the header, written last (it names the IFD's offset)
    let offset = 8;
    const offsets = [],
      counts = [];
    const tiles = Array.from({ length: across }, () => new Float32Array(block * block));
    for (let by = 0; by < down; by++) {
      for (let r = 0; r < block; r++) {
        const row = by * block + r;
        if (row >= height) break;
        for (let col = 0; col < width; col++) tiles[(col / block) | 0][r * block + (col % block)] = heightAt(row, col);
      }
      for (const t of tiles) {
        writeSync(fd, new Uint8Array(t.buffer));
        offsets.push(offset);
        counts.push(tileBytes);
        offset += tileBytes;
        t.fill(0);
      }
    }
    const entries = [
      [256, LONG, [width]],
      [257, LONG, [height]],
      [258, SHORT, [32]],
      [259, SHORT, [1]],
      [262, SHORT, [1]],
      [277, SHORT, [1]],
      [284, SHORT, [1]],
      [322, LONG, [block]],
      [323, LONG, [block]],
      [324, LONG, offsets],
      [325, LONG, counts],
      [339, SHORT, [3]],
      ...geodeticTags({ lon, lat, step, noData }),
    ];
    writeSync(fd, ifdBytes(entries, offset)); // after the blocks: only then are their offsets known
    writeSync(fd, tiffHeader(offset), 0, 8, 0);
  } finally {
    closeSync(fd);
  }
}
