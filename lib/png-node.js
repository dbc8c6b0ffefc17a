// Node-only PNG loading (pngjs) and the bundled Mount Fuji terrain-RGB fixture.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';
import pngjs from 'pngjs';
import { decodeTerrainRGB, padTileToGrid } from './terrain.js';

// Resolved from this module, not the working directory, so tests and benches run from anywhere.
const DEFAULT_FIXTURES = fileURLToPath(new URL('../fixtures/', import.meta.url));

/** Reads a PNG file into { width, height, data: Uint8Array RGBA, row-major }. */
export function loadPNG(path) {
  const png = pngjs.PNG.sync.read(readFileSync(path));
  const data = new Uint8Array(png.data.buffer, png.data.byteOffset, png.data.byteLength);
  return { width: png.width, height: png.height, data };
}

/**
 * The 512x512 terrain-RGB tile of Mount Fuji as the 513x513 height grid every simplifier in the
 * benchmark uses: { size: 513, width, height, tileSize: 512, heights: Float32Array (metres) }.
 */
export function loadFujiGrid(fixturesDir = DEFAULT_FIXTURES) {
  const { width, height, data } = loadPNG(join(fixturesDir, 'fuji.png'));
  if (width !== height || (width & (width - 1)) !== 0) {
    throw new Error(`fuji.png: expected a square power-of-two tile, got ${width}x${height}`);
  }
  const heights = padTileToGrid(decodeTerrainRGB(data, width, height), width);
  const size = width + 1;
  return { size, width: size, height: size, tileSize: width, heights };
}
