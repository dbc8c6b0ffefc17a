// Browser test of the demo's tileset mode on the Vite dev server, in Chromium: the bundled tileset
// (scripts/demo-tileset.mjs) streamed by 3d-tiles-renderer, its screen-space error slider, a
// tileset the CLI wrote from a GeoTIFF (?tileset=), and a GeoTIFF tiled in the page's workers and
// streamed from memory. The checks are in
// tests/web/demo-checks.js (the built demo runs the bundled one too: tests/web/built-demo.test.js).
import { jest } from '@jest/globals';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import * as harness from './page-harness.js';
import * as checks from './demo-checks.js';
import { terrain, geotiffBytes } from '../js/tile-dems.js';

jest.setTimeout(10 * 60_000);

const root = fileURLToPath(new URL('../..', import.meta.url));
// The CLI's tileset goes into the dev server's public folder before the server starts (this hook is
// registered before the session's), and is removed again so that no static build copies it.
const cliTileset = 'test-cli-tileset';
const cliDir = join(root, 'build', 'demo-public', cliTileset);
const scratch = mkdtempSync(join(tmpdir(), 'rlod-cli-tileset-'));
let cliTiles = 0;
beforeAll(() => {
  rmSync(cliDir, { recursive: true, force: true });
  const tif = join(scratch, 'dem.tif');
  // 300 x 260 samples, EPSG:4326 near Mount Fuji; 64-cell tiles: 5 x 5 + 3 x 3 + 2 x 2 + 1
  writeFileSync(tif, Buffer.from(geotiffBytes(terrain(300, 260, 6, 400))));
  const r = spawnSync(
    process.execPath,
    ['bin/restricted-lod.js', 'tiles', tif, cliDir, '--tile-size', '64', '--max-error', '1', '--workers', '2'],
    { cwd: root, encoding: 'utf8' },
  );
  if (r.status !== 0) throw new Error(`the CLI failed: ${r.stderr}`);
  const tileset = JSON.parse(readFileSync(join(cliDir, 'tileset.json'), 'utf8'));
  const visit = (node) => 1 + (node.children ?? []).reduce((n, c) => n + visit(c), 0);
  cliTiles = visit(tileset.root);
});
afterAll(() => {
  rmSync(cliDir, { recursive: true, force: true });
  rmSync(scratch, { recursive: true, force: true });
});

let problems = [];
let failedRequests = [];
const session = harness.pageSession('tileset', (started) => {
  ({ problems, failedRequests } = started);
});

test('the bundled tileset streams; the screen-space error changes what is drawn', () =>
  checks.streamsBundledTileset(session));

test('a tileset the CLI wrote from a GeoTIFF streams in the page (?tileset=)', async () => {
  const { page } = session;
  expect(cliTiles).toBe(25 + 9 + 4 + 1);
  const glbs = new Set();
  const onResponse = (response) => {
    const path = new URL(response.url()).pathname;
    if (path.startsWith(`/${cliTileset}/`) && path.endsWith('.glb') && response.ok()) glbs.add(path);
  };
  page.on('response', onResponse);
  try {
    await page.goto(`${session.url}?test&sample=tileset&tileset=${cliTileset}/tileset.json`);
    await page.waitForFunction(() => window.__demo.tileset, null, { timeout: 120_000, polling: 100 });
    expect(await session.text('status')).toBe('ready');
    expect(await page.evaluate(() => window.__demo.tileset.source)).toBe('url');
    await expect(page.getByTestId('tileset-info').textContent()).resolves.toContain(`${cliTileset}/tileset.json`);
    const far = await checks.waitForTilesetIdle(page);
    expect(far.loaded).toBeGreaterThan(0);
    expect(far.shown).toBeGreaterThan(0);
    expect(far.triangles).toBeGreaterThan(100);
    // Closer and at a finer error, finer tiles of the CLI's tileset come over the network.
    await page.getByTestId('tileset-error').fill('1');
    await page.evaluate(() => window.__demo.dolly(0.15));
    const near = await checks.waitForTilesetIdle(page);
    expect(near.loaded).toBeGreaterThan(far.loaded);
    expect(glbs.size).toBeGreaterThanOrEqual(near.loaded); // every loaded tile came from the CLI's files
    expect([...glbs].some((p) => p.includes(`/${cliTileset}/tiles/3/`))).toBe(true); // the finest level
    await session.shot('tileset-3-cli');
    await page.getByTestId('tileset-error').fill('8');
  } finally {
    page.off('response', onResponse);
  }
});

test('a GeoTIFF given to the page is tiled in its workers and streamed from memory', async () => {
  // 300 x 260 samples, EPSG:4326 near Mount Fuji; 128-cell tiles: 3 x 3 + 2 x 2 + 1 tiles
  const bytes = geotiffBytes(terrain(300, 260, 3, 400));
  await checks.tilesDroppedGeoTiff(session, new Uint8Array(bytes), 14);
});

test('a damaged GeoTIFF or PNG given to the page is refused with a message; the page goes on', async () => {
  const bytes = new Uint8Array(geotiffBytes(terrain(300, 260, 3, 400)));
  const png = readFileSync(new URL('../../fixtures/web-heightmap.png', import.meta.url));
  await checks.refusesDamagedDem(
    session,
    bytes.subarray(0, Math.floor(bytes.length * 0.6)),
    png.subarray(0, Math.floor(png.length * 0.6)),
  );
});

test('the tileset mode looks like the mesh mode after fuji and after Spot: framed, coloured by height, its own text', () =>
  checks.tilesetLooksLikeMeshMode(session));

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
