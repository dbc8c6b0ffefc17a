// Seeded pseudo-random numbers and integer hashing that give the same values on every machine.
//
// Only 32-bit integer operations (Math.imul, shifts, xor) are used, which JavaScript specifies
// exactly, so tests, benchmarks and the demo can rely on bit-identical output for a given seed.

/** Mixes a 32-bit integer into a well-scrambled unsigned 32-bit integer (murmur3 finaliser). */
export function hash32(h) {
  h = Math.imul(h ^ (h >>> 16), 0x85ebca6b);
  h = Math.imul(h ^ (h >>> 13), 0xc2b2ae35);
  return (h ^ (h >>> 16)) >>> 0;
}

/** Hash of an integer lattice point (ix, iy) under a salt, as a float in [0, 1). */
export function hash2(ix, iy, salt) {
  const h = hash32(Math.imul(ix, 0x27d4eb2d) ^ Math.imul(iy, 0x165667b1) ^ salt);
  return h / 4294967296;
}

/**
 * Returns a function producing floats in [0, 1) from a 32-bit seed (mulberry32: tiny, fast and
 * good enough for test data; not for cryptography).
 */
export function createRng(seed) {
  let state = seed >>> 0;
  return function next() {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
