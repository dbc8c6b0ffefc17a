// Browser test of the demo's tileset mode on the Vite dev server, in Chromium: the bundled tileset
// (scripts/demo-tileset.mjs) streamed by 3d-tiles-renderer, its screen-space error slider, and a
// GeoTIFF tiled in the page's workers and streamed from memory. The checks are in
// tests/web/demo-checks.js (the built demo runs the bundled one too: tests/web/built-demo.test.js).
import { jest } from '@jest/globals';
import * as harness from './page-harness.js';
import * as checks from './demo-checks.js';
import { terrain, geotiffBytes } from '../js/tile-dems.js';

jest.setTimeout(10 * 60_000);

let problems = [];
let failedRequests = [];
const session = harness.pageSession('tileset', (started) => {
  ({ problems, failedRequests } = started);
});

test('the bundled tileset streams; the screen-space error changes what is drawn', () => checks.streamsBundledTileset(session));

test('a GeoTIFF given to the page is tiled in its workers and streamed from memory', async () => {
  // 300 x 260 samples, EPSG:4326 near Mount Fuji; 128-cell tiles: 3 x 3 + 2 x 2 + 1 tiles
  const bytes = geotiffBytes(terrain(300, 260, 3, 400));
  await checks.tilesDroppedGeoTiff(session, new Uint8Array(bytes), 14);
});

test('another sample leaves the tileset mode and builds as before', async () => {
  const { page } = session;
  const before = await session.builds();
  await page.getByTestId('sample-select').selectOption('fractal');
  await session.waitForBuild(before);
  expect(await page.getByTestId('tileset-triangles').isVisible()).toBe(false);
  expect(await page.getByTestId('level-slider').isVisible()).toBe(true);
  expect(await session.count('triangle-count')).toBeGreaterThan(0);
});

test('no console error, no page error, no failed request (memory tiles never reach the network)', () => {
  expect(problems).toEqual([]);
  expect(failedRequests).toEqual([]);
});
