// Browser test of the demo as it is deployed: `vite build web` (the last step of `npm run build:web`)
// into web/dist, served by a plain static server (tests/web/static-server.js) that serves web/dist
// alone, under a folder of its own - what a static host does. The dev server serves the repository's
// files as they are, so only this test sees what the build leaves out: a worker shipped as a raw
// copy with its imports unresolved, a missing .wasm, a sample not emitted, a root-relative URL.
// The page checks are the dev-server tests' own (tests/web/demo-checks.js).
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { jest } from '@jest/globals';
import * as harness from './page-harness.js';
import * as checks from './demo-checks.js';
import { serveFolder } from './static-server.js';
import { terrain, geotiffBytes } from '../js/tile-dems.js';

const { repo } = harness;
const built = `${repo}web/dist`;
const FOLDER = '/some/folder/'; // not the server's root: the build must use relative URLs only

jest.setTimeout(10 * 60_000);

function buildDemo() {
  const vite = spawnSync(
    process.execPath,
    [`${repo}node_modules/vite/bin/vite.js`, 'build', 'web', '--logLevel', 'warn'],
    { cwd: repo, encoding: 'utf8', env: { ...process.env, NO_COLOR: '1' } },
  );
  if (vite.status !== 0) throw new Error(`vite build web failed (${vite.status}):\n${vite.stdout}${vite.stderr}`);
}

let server = null;
let problems = [];
let failedRequests = [];
const session = harness.pageSession(
  'built',
  (started) => {
    ({ problems, failedRequests } = started);
  },
  {
    serve: async () => {
      buildDemo();
      server = await serveFolder(built, { at: FOLDER });
      return server;
    },
  },
);

/** The relative URLs a built JavaScript file asks for: static and dynamic imports, new URL(..., import.meta.url). */
function relativeUrls(source) {
  const found = [];
  const patterns = [
    /\b(?:from|import)\s*\(?\s*["'`](\.{1,2}\/[^"'`]+)["'`]/g,
    /new URL\(\s*["'`]([^"'`:]+)["'`]\s*,\s*(?:""\s*\+\s*)?import\.meta\.url/g,
  ];
  for (const pattern of patterns) for (const [, url] of source.matchAll(pattern)) found.push(url);
  return found;
}

test('web/dist has the worker bundled with its imports, the .wasm and the samples', () => {
  const emitted = readdirSync(built, { recursive: true }); // paths relative to web/dist, folders too
  const js = emitted.filter((f) => f.endsWith('.js'));
  // Every relative URL of every chunk names a file of the build (a raw copy of web/worker.js asks
  // for ../wasm/browser.js, ./mesh/sources.js, ...).
  for (const file of js) {
    const missing = relativeUrls(readFileSync(join(built, file), 'utf8')).filter(
      (url) => !existsSync(join(built, dirname(file), url)),
    );
    if (missing.length) throw new Error(`${file} asks for ${missing.join(', ')}, which the build does not have`);
  }
  // The page's worker is bundled: the Emscripten glue, three's loaders and the mesh code are
  // inside. So is the library's own worker (wasm/worker-web.js), which its builds in workers start
  // from inside the page's worker and lod.buildTiles starts in tileset mode.
  const workers = js.filter((f) => /(^|\/)worker-(?!web-)[\w-]+\.js$/.test(f));
  expect(workers).toHaveLength(1);
  expect(readFileSync(join(built, workers[0]), 'utf8').length).toBeGreaterThan(100_000);
  const libraryWorkers = js.filter((f) => /(^|\/)worker-web-[\w-]+\.js$/.test(f));
  expect(libraryWorkers).toHaveLength(1);
  expect(readFileSync(join(built, libraryWorkers[0]), 'utf8')).toContain('region.build');
  // The bundled tileset (scripts/demo-tileset.mjs): tileset.json and its GLBs, a few MB.
  const tileset = JSON.parse(readFileSync(join(built, 'tileset/tileset.json'), 'utf8'));
  expect(tileset.asset.version).toBe('1.1');
  const glbs = emitted.filter((f) => f.startsWith('tileset/') && f.endsWith('.glb'));
  expect(glbs).toHaveLength(341);
  const bytes = glbs.reduce((n, f) => n + statSync(join(built, f)).size, 0);
  expect(bytes).toBeLessThan(8 * 2 ** 20);
  // The library's .wasm, byte for byte, and the samples the page offers.
  const wasm = emitted.filter((f) => f.endsWith('.wasm'));
  expect(wasm).toHaveLength(1);
  expect(readFileSync(join(built, wasm[0])).equals(readFileSync(`${repo}dist/restricted-lod.web.wasm`))).toBe(true);
  for (const sample of ['fuji', 'stanford-bunny', 'web-spot', 'fandisk']) {
    expect(emitted.filter((f) => new RegExp(`(^|/)${sample}-[\\w-]+\\.(png|obj)$`).test(f))).toHaveLength(1);
  }
});

test('built: opens on fuji with the hierarchy built', () => checks.opensOnFuji(session));
test('built: scrubbing to the coarsest level drops the triangle count', () => checks.scrubsToCoarsest(session));
test('built: view-dependent mode, a valid cut that follows the camera', () => checks.viewDependentCut(session));
test('built: error-bound mode, the coarsest cut within the bound', () => checks.errorBoundCut(session));
test('built: the bunny builds in surface mode', () => checks.bunnyInSurfaceMode(session));
test('built: the bundled tileset streams; the screen-space error changes what is drawn', () =>
  checks.streamsBundledTileset(session));
// The library's pool worker (wasm/worker-web.js) as the bundle ships it, building tiles in the page.
test("built: a GeoTIFF is tiled in the page's workers and streamed from memory", () =>
  checks.tilesDroppedGeoTiff(session, new Uint8Array(geotiffBytes(terrain(300, 260, 3, 400))), 14));

test('built: no failed request, no console error, no page error', () => {
  expect(server.requests.filter((r) => !r.startsWith('200 '))).toEqual([]); // the server's side, workers' requests included
  expect(server.requests.some((r) => r.endsWith('.wasm'))).toBe(true);
  expect(failedRequests).toEqual([]);
  expect(problems).toEqual([]);
});
