// The tilesets of `npx restricted-lod tiles` in the clients people draw terrain with, each with its
// default options, in Chromium: CesiumJS (npm `cesium`, its built Cesium.js) and
// 3d-tiles-renderer, on a quantized-mesh layer and a 3D Tiles tileset the CLI writes from a
// GeoTIFF generated here (aligned on the geodetic grid, as docs/tiles.md asks). CesiumJS's sampled
// heights are judged against the DEM itself: within maxError (plus the format's quantization) at the
// finest zoom, within each zoom's error above it. The page side is tests/web/clients-page.js; all
// files come from the tests' static server, and nothing else is asked of the network.
import { spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, beforeEach, expect, test } from '@jest/globals';
import { build } from 'esbuild';
import { serveFolder } from './static-server.js';
import { repo, shots, launchChromium } from './page-harness.js';
import { terrain, geotiffBytes } from '../js/tile-dems.js';
import { decodeTerrain } from '../js/qm-decoder.js';
import { files } from '../js/dir-files.js';

// A 257 x 257 DEM whose root tile (4 tiles of 64 cells across) is the zoom-10 geodetic tile x 1813,
// 310 rows from the north (near Mount Fuji): 180 / 2^18 degrees (about 76 m) per cell, about 2.3 km
// of relief. RLOD_CLIENTS_SEED picks another terrain.
const Z0 = 10,
  X0 = 1813,
  ROW0 = 310,
  SIZE = 257,
  TILE = 64,
  MAX_ERROR = 2;
const STEP = 180 / 2 ** 18;
const WEST = -180 + X0 * (180 / 2 ** Z0),
  NORTH = 90 - ROW0 * (180 / 2 ** Z0);
const SEED = Number(process.env.RLOD_CLIENTS_SEED ?? 31);
const LEVELS = 3; // 256 cells = 64 * 2^2: levels 0..2, zooms 10..12
const MAX_ZOOM = Z0 + LEVELS - 1;

const root = `${repo}test-results/clients/`; // under the served folder (the repository), gitignored
const dem = terrain(SIZE, SIZE, SEED, 2300);
let server, browser, page;
const failedRequests = [],
  problems = [];
let qm; // per zoom { error, quantization } from the written .terrain files

function cli(out, ...more) {
  const r = spawnSync(
    process.execPath,
    [
      `${repo}bin/restricted-lod.js`,
      'tiles',
      join(root, 'dem.tif'),
      out,
      '--tile-size',
      String(TILE),
      '--max-error',
      String(MAX_ERROR),
      '--workers',
      '2',
      ...more,
    ],
    { encoding: 'utf8' },
  );
  if (r.status !== 0) throw new Error(`CLI failed (${r.status}): ${r.stderr.slice(-2000)}`);
}

/** Per zoom of ours: the largest geometricerror and the largest half height step of its tiles. */
function layerFigures(dir) {
  const out = {};
  for (const path of Object.keys(files(dir)).filter((f) => f.endsWith('.terrain'))) {
    const z = Number(path.split('/')[0]);
    if (z < Z0) continue;
    const d = decodeTerrain(new Uint8Array(readFileSync(join(dir, path))));
    const o = (out[z] ??= { error: 0, quantization: 0, tiles: 0 });
    o.error = Math.max(o.error, d.extensions.metadata.geometricerror);
    o.quantization = Math.max(o.quantization, (d.header.maximumHeight - d.header.minimumHeight) / 32767 / 2);
    o.tiles++;
  }
  return out;
}

// The most a height read at a sample can move because (u, v) are rounded to 1/32767 of the tile:
// the steepest step between neighbouring samples times the shift, in cells.
let steepest = 0;
for (let r = 0; r < SIZE; r++)
  for (let c = 0; c < SIZE; c++) {
    const h = dem.heights[r * SIZE + c];
    if (c + 1 < SIZE) steepest = Math.max(steepest, Math.abs(dem.heights[r * SIZE + c + 1] - h));
    if (r + 1 < SIZE) steepest = Math.max(steepest, Math.abs(dem.heights[(r + 1) * SIZE + c] - h));
  }
const uvSlack = (z) => steepest * 2 * ((TILE * 2 ** (MAX_ZOOM - z)) / 32767);

beforeAll(async () => {
  rmSync(root, { recursive: true, force: true });
  mkdirSync(root, { recursive: true });
  mkdirSync(shots, { recursive: true });
  writeFileSync(join(root, 'dem.tif'), Buffer.from(geotiffBytes(dem, { lon: WEST, lat: NORTH, step: STEP })));
  cli(join(root, 'qm'), '--format', 'quantized-mesh');
  cli(join(root, '3dt'));
  qm = layerFigures(join(root, 'qm'));
  await build({
    entryPoints: [`${repo}tests/web/clients-page.js`],
    bundle: true,
    format: 'esm',
    outfile: join(root, 'clients-page.js'),
    logLevel: 'error',
  });
  writeFileSync(
    join(root, 'index.html'),
    `<!doctype html><html><head><meta charset="utf-8">
<script>window.CESIUM_BASE_URL = '/node_modules/cesium/Build/Cesium/';</script>
<script src="/node_modules/cesium/Build/Cesium/Cesium.js"></script>
<link rel="stylesheet" href="/node_modules/cesium/Build/Cesium/Widgets/widgets.css">
<style>html, body, #view { margin: 0; width: 100%; height: 100%; overflow: hidden }</style></head>
<body><div id="view"></div><script type="module" src="clients-page.js"></script></body></html>`,
  );
  server = await serveFolder(repo);
  browser = await launchChromium(['--use-angle=swiftshader', '--enable-unsafe-swiftshader']);
  page = await browser.newPage({ viewport: { width: 800, height: 560 } });
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.context().on('requestfailed', (r) => failedRequests.push(`${r.failure()?.errorText} ${r.url()}`));
  page.context().on('response', (r) => {
    if (r.status() >= 400) failedRequests.push(`${r.status()} ${r.url()}`);
  });
  // Anything not from our server would be the network: refused, and reported as a failed request.
  await page.route(
    (url) => !url.href.startsWith(server.url),
    (route) => route.abort(),
  );
  await page.goto(`${server.url}test-results/clients/index.html`);
  await page.waitForFunction(() => window.Cesium && window.threeStream, null, { timeout: 60_000 });
}, 240_000);

// Each test answers for its own requests and messages.
beforeEach(() => {
  failedRequests.length = 0;
  problems.length = 0;
});

afterAll(async () => {
  await browser?.close();
  await server?.close();
});

const base = () => `${server.url}test-results/clients/`;
const lonLatOf = (col, row) => [WEST + col * STEP, NORTH - row * STEP];
const centre = lonLatOf((SIZE - 1) / 2, (SIZE - 1) / 2);

function seeded(seed) {
  let s = seed >>> 0;
  return () => (s = (s * 1664525 + 1013904223) >>> 0) / 2 ** 32;
}

test("CesiumJS (defaults) samples the quantized-mesh layer within maxError at the finest zoom and each zoom's error above", async () => {
  const random = seeded(SEED * 7 + 1);
  // Not on the DEM's east column or south row: CesiumJS puts a point on a tile's east or south
  // border into the next tile, which does not exist there, and sampleTerrain asks for it anyway.
  const picked = Array.from({ length: 300 }, () => [
    Math.floor(random() * (SIZE - 1)),
    Math.floor(random() * (SIZE - 1)),
  ]);
  const zooms = Array.from({ length: LEVELS }, (_, l) => Z0 + l);
  const started = Date.now();
  const r = await page.evaluate(
    ([url, points, zs]) => window.cesiumSample(url, points, zs),
    [`${base()}qm/`, picked.map(([c, rr]) => lonLatOf(c, rr)), zooms],
  );
  const seconds = (Date.now() - started) / 1000;
  expect(r.requestMetadata).toBe(true); // CesiumJS's default, which broke on our old layers
  expect(r.errors).toEqual([]);
  const worst = (heights) =>
    Math.max(
      ...picked.map(([c, rr], i) =>
        heights[i] === null ? Infinity : Math.abs(heights[i] - dem.heights[rr * SIZE + c]),
      ),
    );
  const figures = { seconds, mostDetailed: worst(r.mostDetailed), byZoom: {} };
  const finest = MAX_ERROR + qm[MAX_ZOOM].quantization + uvSlack(MAX_ZOOM) + 1e-3;
  expect(figures.mostDetailed).toBeLessThanOrEqual(finest);
  for (const z of zooms) {
    figures.byZoom[z] = { worst: worst(r.byZoom[z]), error: qm[z].error };
    expect(figures.byZoom[z].worst).toBeLessThanOrEqual(qm[z].error + qm[z].quantization + uvSlack(z) + 1e-3);
  }
  // The finest zoom's tiles are what "most detailed" read: not a coarser tile that happens to be close.
  expect(figures.mostDetailed).toBeLessThanOrEqual(
    qm[MAX_ZOOM].error + qm[MAX_ZOOM].quantization + uvSlack(MAX_ZOOM) + 1e-3,
  );
  console.log(`CesiumJS sampled heights, worst |h - DEM| at 300 samples: ${JSON.stringify(figures)}`);
  expect(failedRequests).toEqual([]);
  expect(problems).toEqual([]);
}, 180_000);

test('a CesiumJS Viewer draws the quantized-mesh terrain', async () => {
  // The probe is a sample off every tile border: CesiumJS's getHeight can miss a point on a corner
  // that several drawn tiles share.
  const probe = [100, 150];
  const r = await page.evaluate(
    ([url, c, p]) => window.cesiumTerrainView(url, c, 22_000, p),
    [`${base()}qm/`, centre, lonLatOf(...probe)],
  );
  await page.screenshot({ path: `${shots}cesium-quantized-mesh.png` });
  expect(r.errors).toEqual([]);
  const truth = dem.heights[probe[1] * SIZE + probe[0]];
  // The globe's height there comes from a drawn tile of ours, within the coarsest zoom's error.
  console.log(
    `CesiumJS Viewer: drew ${r.drawnLevels.length} tiles, zooms ${[...new Set(r.drawnLevels)].sort((a, b) => a - b).join(', ')}; height at the probe ${r.heightAtProbe}, the DEM's ${truth}`,
  );
  expect(r.drawnLevels.filter((z) => z >= Z0).length).toBeGreaterThan(0);
  expect(r.heightAtProbe).not.toBeNull();
  expect(Math.abs(r.heightAtProbe - truth)).toBeLessThanOrEqual(
    qm[Z0].error + qm[Z0].quantization + uvSlack(Z0) + 1e-3,
  );
  expect(failedRequests).toEqual([]);
  expect(problems).toEqual([]);
}, 180_000);

test('CesiumJS (defaults) loads the 3D Tiles tileset from the zoomTo view and from farther, no tile failing', async () => {
  const r = await page.evaluate((url) => window.cesiumTilesetView(url, 4), `${base()}3dt/tileset.json`);
  await page.screenshot({ path: `${shots}cesium-3d-tiles.png` });
  console.log(`CesiumJS 3D Tiles: ${JSON.stringify(r)}`);
  expect(r.failed).toEqual([]);
  expect(r.framed.loaded).toBeGreaterThan(0);
  expect(r.framed.selected).toBeGreaterThan(0);
  expect(r.far.selected).toBeGreaterThan(0);
  expect(failedRequests).toEqual([]);
  expect(problems).toEqual([]);
}, 180_000);

test('3d-tiles-renderer streams the quantized-mesh layer (QuantizedMeshPlugin) and the 3D Tiles tileset', async () => {
  const ours = (uris) => uris.filter((u) => Number(u.split('/').at(-3)) >= Z0);
  const started = Date.now();
  const terrainRun = await page.evaluate(
    ([url, c]) => window.threeStream(url, { quantizedMesh: true, lonLat: c, range: 15_000, fineTarget: 0.01 }),
    [`${base()}qm/layer.json`, centre],
  );
  const terrainSeconds = (Date.now() - started) / 1000;
  expect(terrainRun.errors).toEqual([]);
  expect(ours(terrainRun.byDefault).length).toBeGreaterThan(0); // through the fillers down to our root
  // With a small target, every tile of ours streams, each with the geometricerror its metadata carries.
  const written = Object.keys(files(join(root, 'qm'))).filter(
    (f) => f.endsWith('.terrain') && Number(f.split('/')[0]) >= Z0,
  );
  expect(
    ours(terrainRun.fine)
      .map((u) => u.split('/').slice(-3).join('/'))
      .sort(),
  ).toEqual(written.sort());
  for (const [uri, error] of Object.entries(terrainRun.geometricErrors).filter(
    ([u]) => Number(u.split('/').at(-3)) >= Z0,
  )) {
    const d = decodeTerrain(new Uint8Array(readFileSync(join(root, 'qm', uri.split('/').slice(-3).join('/')))));
    expect(error).toBe(d.extensions.metadata.geometricerror);
  }
  const tilesRun = await page.evaluate(
    ([url, c]) => window.threeStream(url, { quantizedMesh: false, lonLat: c, range: 15_000, fineTarget: 0.01 }),
    [`${base()}3dt/tileset.json`, centre],
  );
  const tilesSeconds = (Date.now() - started) / 1000 - terrainSeconds;
  expect(tilesRun.errors).toEqual([]);
  expect(tilesRun.byDefault.length).toBeGreaterThan(0);
  const glbs = Object.keys(files(join(root, '3dt'))).filter((f) => f.endsWith('.glb'));
  expect(tilesRun.fine.map((u) => u.replace(/^.*\/3dt\//, '')).sort()).toEqual(glbs.sort());
  console.log(
    `3d-tiles-renderer: quantized-mesh ${terrainRun.byDefault.length} tiles at errorTarget ${terrainRun.defaultTarget}, ${terrainRun.fine.length} at 0.01 (${terrainSeconds.toFixed(1)} s); ` +
      `3D Tiles ${tilesRun.byDefault.length} and ${tilesRun.fine.length} (${tilesSeconds.toFixed(1)} s)`,
  );
  expect(failedRequests).toEqual([]);
  expect(problems).toEqual([]);
}, 180_000);
