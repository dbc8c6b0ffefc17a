// A deterministic fractal terrain: diamond-square midpoint displacement on a (2^k + 1)^2 grid, seeded so
// every visitor (and every test run) sees the same mountains for the same size.
import { createRng } from '../../lib/random.js';

/**
 * @param {number} size  grid side, must be 2^k + 1 (129, 257, 513, 1025, 2049)
 * @param {number} seed
 * @param {number} roughness  0..1, how fast the displacement shrinks per octave (0.5 ~ natural)
 * @returns {Float32Array} size*size heights, in cell units
 */
export function diamondSquare(size, seed = 1, roughness = 0.52) {
  const span = size - 1;
  if (span < 2 || (span & (span - 1)) !== 0) throw new Error(`fractal size must be 2^k + 1, got ${size}`);
  const rand = createRng(seed);
  const h = new Float64Array(size * size);
  const at = (x, y) => y * size + x;
  let amplitude = span * 0.35;
  for (const [x, y] of [
    [0, 0],
    [span, 0],
    [0, span],
    [span, span],
  ])
    h[at(x, y)] = (rand() - 0.5) * amplitude;

  for (let step = span; step > 1; step >>= 1) {
    const half = step >> 1;
    // Diamond step: the centre of each square is the mean of its corners plus noise.
    for (let y = half; y < size; y += step) {
      for (let x = half; x < size; x += step) {
        const mean =
          (h[at(x - half, y - half)] +
            h[at(x + half, y - half)] +
            h[at(x - half, y + half)] +
            h[at(x + half, y + half)]) /
          4;
        h[at(x, y)] = mean + (rand() - 0.5) * amplitude;
      }
    }
    // Square step: edge midpoints are the mean of their (up to four) diamond neighbours plus noise.
    for (let y = 0; y < size; y += half) {
      for (let x = (y / half) % 2 === 0 ? half : 0; x < size; x += step) {
        let sum = 0,
          count = 0;
        if (x >= half) {
          sum += h[at(x - half, y)];
          count++;
        }
        if (x + half < size) {
          sum += h[at(x + half, y)];
          count++;
        }
        if (y >= half) {
          sum += h[at(x, y - half)];
          count++;
        }
        if (y + half < size) {
          sum += h[at(x, y + half)];
          count++;
        }
        h[at(x, y)] = sum / count + (rand() - 0.5) * amplitude;
      }
    }
    amplitude *= roughness;
  }

  // Shape it: shift to start at 0 and raise to a power so valleys are broad and peaks sharp, which
  // reads as mountains rather than as noise.
  let lo = Infinity,
    hi = -Infinity;
  for (const v of h) {
    lo = Math.min(lo, v);
    hi = Math.max(hi, v);
  }
  const range = hi - lo || 1;
  const out = new Float32Array(size * size);
  const relief = span * 0.3;
  for (let i = 0; i < out.length; i++) out[i] = Math.pow((h[i] - lo) / range, 1.8) * relief;
  return out;
}
