// Terrain height grids and their regular triangulations, shared by tests, benchmarks and the demo.
// Pure ESM without dependencies, so it runs unchanged in Node and in the browser.
//
// Conventions used everywhere in this repository (tests, benchmarks and the demo):
//   heights are row-major: heights[row * width + column];
//   vertex (row, column) has id row * width + column and sits at
//   x = column * cellSize, y = row * cellSize, z = height * heightScale;
//   so row 0 is the south edge (smallest y). Images list their top (north) row first:
//   imageRowsToGrid turns such a raster into this order.

import { hash2, createRng } from './random.js';

/**
 * Decodes a Mapbox terrain-RGB image (RGBA bytes, row-major) into heights in metres:
 * h = -10000 + (R * 65536 + G * 256 + B) * 0.1. Alpha is ignored.
 */
export function decodeTerrainRGB(rgba, width, height) {
  const count = width * height;
  if (rgba.length < count * 4) {
    throw new Error(`decodeTerrainRGB: expected ${count * 4} bytes for ${width}x${height}, got ${rgba.length}`);
  }
  const heights = new Float32Array(count);
  for (let i = 0; i < count; i++) {
    const k = i * 4;
    heights[i] = -10000 + (rgba[k] * 65536 + rgba[k + 1] * 256 + rgba[k + 2]) * 0.1;
  }
  return heights;
}

/**
 * A raster listed top row first (an image) in this file's order, bottom row first, so that its
 * north is at the largest y. Returns a new array.
 */
export function imageRowsToGrid(heights, width, height) {
  if (heights.length !== width * height)
    throw new Error(`imageRowsToGrid: expected ${width * height} heights, got ${heights.length}`);
  const out = new heights.constructor(heights.length);
  for (let row = 0; row < height; row++)
    out.set(heights.subarray(row * width, (row + 1) * width), (height - 1 - row) * width);
  return out;
}

/**
 * Turns a 2^k x 2^k tile of heights into a (2^k+1) x (2^k+1) grid, which is what Martini needs,
 * the way Martini's own example does it: the extra last column and last row repeat their
 * neighbours. Giving this same grid to every simplifier keeps the comparison fair.
 */
export function padTileToGrid(tileHeights, tileSize) {
  if (tileHeights.length !== tileSize * tileSize) {
    throw new Error(`padTileToGrid: expected ${tileSize * tileSize} heights, got ${tileHeights.length}`);
  }
  const size = tileSize + 1;
  const grid = new Float32Array(size * size);
  for (let row = 0; row < tileSize; row++) {
    grid.set(tileHeights.subarray(row * tileSize, (row + 1) * tileSize), row * size);
    grid[row * size + tileSize] = grid[row * size + tileSize - 1];
  }
  // The last row copies the (already padded) row above it, corner included.
  grid.copyWithin(tileSize * size, (tileSize - 1) * size, tileSize * size);
  return grid;
}

function gridDimensions(gridSize) {
  const dims = typeof gridSize === 'number' ? { width: gridSize, height: gridSize } : gridSize;
  const { width, height } = dims;
  if (!(Number.isInteger(width) && Number.isInteger(height) && width >= 2 && height >= 2)) {
    throw new Error(`gridMesh: grid must be at least 2x2 integers, got ${width}x${height}`);
  }
  return { width, height };
}

/**
 * Regular triangulation of a height grid: two triangles per cell, every triangle counter-clockwise
 * in (x, y) (positive signed area with y = row). diagonal: 'same' (default) cuts every cell along
 * the same diagonal, as Martini's and most terrain tools' grids; 'alternate' flips it in a
 * chequerboard, so that the grid has no preferred direction (vertex degrees 4 and 8).
 * Returns { positions: Float32Array (x, y, z per vertex), indices: Uint32Array }.
 */
export function gridMesh(gridSize, heights, { cellSize = 1, heightScale = 1, diagonal = 'same' } = {}) {
  if (diagonal !== 'same' && diagonal !== 'alternate')
    throw new Error(`gridMesh: diagonal must be 'same' or 'alternate', got ${diagonal}`);
  const { width, height } = gridDimensions(gridSize);
  if (heights && heights.length !== width * height) {
    throw new Error(`gridMesh: expected ${width * height} heights, got ${heights.length}`);
  }
  const positions = new Float32Array(width * height * 3);
  for (let row = 0, v = 0; row < height; row++) {
    for (let col = 0; col < width; col++, v++) {
      positions[v * 3] = col * cellSize;
      positions[v * 3 + 1] = row * cellSize;
      positions[v * 3 + 2] = heights ? heights[v] * heightScale : 0;
    }
  }
  const indices = new Uint32Array((width - 1) * (height - 1) * 6);
  let k = 0;
  for (let row = 0; row < height - 1; row++) {
    for (let col = 0; col < width - 1; col++) {
      const a = row * width + col; // (col, row)
      const b = a + 1; // (col + 1, row)
      const c = a + width; // (col, row + 1)
      const d = c + 1; // (col + 1, row + 1)
      if (diagonal === 'alternate' && (row + col) & 1) {
        // Diagonal b-c: (a, b, c) and (b, d, c), both counter-clockwise.
        indices[k++] = a;
        indices[k++] = b;
        indices[k++] = c;
        indices[k++] = b;
        indices[k++] = d;
        indices[k++] = c;
      } else {
        // (a, b, d): cross((1,0), (1,1)) = +1; (a, d, c): cross((1,1), (0,1)) = +1. Both CCW.
        indices[k++] = a;
        indices[k++] = b;
        indices[k++] = d;
        indices[k++] = a;
        indices[k++] = d;
        indices[k++] = c;
      }
    }
  }
  return { positions, indices };
}

// Eight unit gradient directions as literals (no trigonometry, whose last bits may vary by engine).
const R = Math.SQRT1_2;
const GRAD_X = [1, R, 0, -R, -1, -R, 0, R];
const GRAD_Y = [0, R, 1, R, 0, -R, -1, -R];

// Gradient (Perlin-style) noise in about [-1, 1], zero at lattice points, quintic blending. Its
// zero set forms winding lines, which is what makes the ridged octaves below look like crests.
function gradientNoise(x, y, salt) {
  const ix = Math.floor(x);
  const iy = Math.floor(y);
  const fx = x - ix;
  const fy = y - iy;
  const corner = (cx, cy, dx, dy) => {
    const g = (hash2(cx, cy, salt) * 8) | 0;
    return GRAD_X[g] * dx + GRAD_Y[g] * dy;
  };
  const n00 = corner(ix, iy, fx, fy);
  const n10 = corner(ix + 1, iy, fx - 1, fy);
  const n01 = corner(ix, iy + 1, fx, fy - 1);
  const n11 = corner(ix + 1, iy + 1, fx - 1, fy - 1);
  const sx = fx * fx * fx * (fx * (fx * 6 - 15) + 10);
  const sy = fy * fy * fy * (fy * (fy * 6 - 15) + 10);
  const top = n00 + (n10 - n00) * sx;
  const bottom = n01 + (n11 - n01) * sx;
  return (top + (bottom - top) * sy) * 1.4;
}

// Each octave's lattice is rotated by about 37 degrees more than the last so the lattice axes do not
// line up into visible grid artefacts (cos and sin written as literals, see above).
const ROT_C = 0.8;
const ROT_S = 0.6;

/**
 * Deterministic fractal terrain of size x size heights in metres (row-major Float32Array), from 0
 * up to maxHeight. A ridged multifractal of gradient noise gives sharp crests and rough slopes, a
 * few smooth octaves give the large shapes, and a final squaring flattens the valleys. Only
 * +, -, *, / and Math.floor/abs touch the doubles, all exactly specified by IEEE 754 and
 * ECMAScript, so a seed gives identical heights on every machine.
 * Options: maxHeight (metres, default 2500), featureCells (cells per largest feature, default size/2).
 */
export function syntheticTerrain(size, seed = 1, { maxHeight = 2500, featureCells = (size - 1) / 2 } = {}) {
  if (!(Number.isInteger(size) && size >= 2)) throw new Error(`syntheticTerrain: bad size ${size}`);
  const rng = createRng(seed);
  // Octaves run from the feature size down to two cells per period.
  const octaves = [];
  let c = 1,
    s = 0;
  for (let period = Math.max(featureCells, 2), amp = 1; period >= 2; period /= 2, amp *= 0.5) {
    const freq = 1 / period;
    octaves.push({
      // rotation and scale of this octave's lattice, plus a seeded offset and salt
      a: c * freq,
      b: -s * freq,
      d: s * freq,
      e: c * freq,
      dx: rng() * 1000,
      dy: rng() * 1000,
      salt: Math.floor(rng() * 4294967296) | 0,
      amp,
    });
    [c, s] = [c * ROT_C - s * ROT_S, s * ROT_C + c * ROT_S];
  }
  const smoothOctaves = Math.min(3, octaves.length);

  const heights = new Float32Array(size * size);
  for (let row = 0; row < size; row++) {
    for (let col = 0; col < size; col++) {
      let ridged = 0;
      let smooth = 0;
      let weight = 1; // ridged multifractal: detail is strongest high up on the crests
      for (let i = 0; i < octaves.length; i++) {
        const o = octaves[i];
        const n = gradientNoise(o.a * col + o.b * row + o.dx, o.d * col + o.e * row + o.dy, o.salt);
        let r = 1 - Math.abs(n); // 1 on a crest
        r = r * r * weight;
        ridged += r * o.amp;
        weight = Math.min(1, Math.max(0, r * 2));
        if (i < smoothOctaves) smooth += n * o.amp;
      }
      heights[row * size + col] = 0.7 * ridged + 0.3 * smooth;
    }
  }
  // Stretch to [0, 1], then square: flat valley floors, sharp peaks, the top at maxHeight.
  let lo = Infinity,
    hi = -Infinity;
  for (let i = 0; i < heights.length; i++) {
    if (heights[i] < lo) lo = heights[i];
    if (heights[i] > hi) hi = heights[i];
  }
  const scale = hi > lo ? 1 / (hi - lo) : 0;
  for (let i = 0; i < heights.length; i++) {
    const t = (heights[i] - lo) * scale;
    heights[i] = maxHeight * t * t;
  }
  return heights;
}
