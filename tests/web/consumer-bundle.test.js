// The package as an app's bundler ships it: `npm pack`, the tarball installed into a fresh app
// outside the repository, the app of tests/web/consumer-app (a page and a module worker that load
// the library and make the calls of consumer-app/calls.js) bundled for production by Vite, webpack 5
// and esbuild, each bundle served alone by a plain static server under a folder of its own and run
// in Chromium. Every call must give, on the main thread and in the worker, the same hierarchy as
// the same call in Node, with no failed request; buildHierarchyAsync starts the library's own
// module workers from inside the bundle (nested in the app's worker). The bundlers are the repository's
// own copies, run by path, so that the test needs no network.
import { execFileSync, spawnSync } from 'node:child_process';
import { cpSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, sep } from 'node:path';
import { afterAll, beforeAll, expect, jest, test } from '@jest/globals';
import { init } from '../../wasm/node.js';
import { CALLS } from './consumer-app/calls.js';
import { repo, launchChromium } from './page-harness.js';
import { serveFolder } from './static-server.js';

jest.setTimeout(5 * 60_000);

const bin = (path) => `${repo}node_modules/${path}`;
const PAGE = (script) => `<!doctype html>
<html lang="en">
<head><meta charset="utf-8"><link rel="icon" href="data:,"><title>restricted-lod in a bundle</title></head>
<body>${script}</body>
</html>
`;

function run(file, args, cwd) {
  const r = spawnSync(file, args, { cwd, encoding: 'utf8', env: { ...process.env, NO_COLOR: '1' } });
  if (r.status !== 0) throw new Error(`${[file, ...args].join(' ')} failed (${r.status}):\n${r.stdout}${r.stderr}`);
}

/**
 * Per bundler: build(src, out) bundles the app sources in src into out for production, as a user's
 * config would; the comments say what each one needs.
 */
const BUNDLERS = {
  // Nothing for the library: Vite ships the .wasm (new URL(..., import.meta.url)) and bundles the
  // worker. base './' only lets the output work from any folder of a server.
  vite(src, out) {
    writeFileSync(
      join(src, 'vite.config.js'),
      `export default ${JSON.stringify({ base: './', build: { outDir: out, emptyOutDir: true } })};\n`,
    );
    run(process.execPath, [bin('vite/bin/vite.js'), 'build', '--logLevel', 'warn'], src);
  },
  // webpack 5 ships the .wasm and bundles the worker (as a classic worker with its own chunks). Its
  // built-in minifier (5.114) turns Emscripten's `var p = d.pop(); var f = d.pop(); f(p)` into
  // `d.pop()(d.pop())`, which calls the two the other way round and breaks every call into the wasm
  // ("e.pop(...) is not a function"): compress.unused false keeps the two statements.
  webpack(src, out) {
    writeFileSync(
      join(src, 'webpack.config.cjs'),
      `module.exports = ${JSON.stringify(
        {
          mode: 'production',
          entry: './main.js',
          output: { path: out, filename: 'main.js', clean: true },
          optimization: { minimizeOptions: { javascript: { compress: { passes: 2, unused: false } } } },
          performance: { hints: false }, // the .wasm is larger than webpack's advice for assets
        },
        null,
        2,
      )};\n`,
    );
    run(process.execPath, [bin('webpack-cli/bin/cli.js'), '--config', 'webpack.config.cjs'], src);
    // webpack's default publicPath ('auto') reads document.currentScript: a classic script.
    writeFileSync(join(out, 'index.html'), PAGE('<script defer src="./main.js"></script>'));
  },
  // esbuild leaves new URL(..., import.meta.url) as it is: the app's worker and the library's
  // (wasm/worker-web.js) are entry points of their own, and the app copies the .wasm and passes
  // init({ wasmUrl, workerUrl }).
  esbuild(src, out) {
    writeFileSync(
      join(src, 'init-options.js'),
      "export default { wasmUrl: new URL('./restricted-lod.web.wasm', import.meta.url), " +
        "workerUrl: new URL('./worker-web.js', import.meta.url) };\n",
    );
    esbuild(src, out);
    cpSync(
      join(src, '..', 'node_modules', 'restricted-lod', 'dist', 'restricted-lod.web.wasm'),
      join(out, 'restricted-lod.web.wasm'),
    );
  },
};

function esbuild(src, out) {
  const libraryWorker = join(src, '..', 'node_modules', 'restricted-lod', 'wasm', 'worker-web.js');
  run(
    bin('esbuild/bin/esbuild'),
    [
      'main.js',
      'worker.js',
      libraryWorker,
      '--bundle',
      '--format=esm',
      '--minify',
      '--entry-names=[name]',
      `--outdir=${out}`,
      '--log-level=warning',
    ],
    src,
  );
  writeFileSync(join(out, 'index.html'), PAGE('<script type="module" src="./main.js"></script>'));
}

let work; // temp folder outside the repository: the tarball and the app
let app;
let browser;
let expected; // per call: what it gives in Node

beforeAll(async () => {
  work = mkdtempSync(join(tmpdir(), 'restricted-lod-bundle-'));
  const [packed] = JSON.parse(
    execFileSync('npm', ['pack', '--json', '--pack-destination', work], {
      cwd: repo,
      encoding: 'utf8',
      stdio: ['ignore', 'pipe', 'pipe'],
    }),
  );
  app = join(work, 'app');
  mkdirSync(app);
  writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'consumer-app', private: true, type: 'module' }));
  // The package's dependencies come from npm's cache when it has them, from the registry otherwise.
  execFileSync('npm', ['install', '--prefer-offline', '--no-audit', '--no-fund', join(work, packed.filename)], {
    cwd: app,
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  const lod = await init();
  expected = {};
  for (const [name, call] of Object.entries(CALLS)) expected[name] = await call(lod);
  browser = await launchChromium();
});

afterAll(async () => {
  await browser?.close();
  if (work) rmSync(work, { recursive: true, force: true });
});

/** Opens the bundle in out, served alone under /app/; resolves with what the page and its worker found. */
async function runBundle(out) {
  const server = await serveFolder(out, { at: '/app/' });
  const page = await browser.newPage();
  const problems = [];
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.context().on('requestfailed', (r) => problems.push(`failed: ${r.url()}`));
  page.context().on('response', (r) => {
    if (r.status() >= 400) problems.push(`${r.status()}: ${r.url()}`);
  });
  try {
    await page.goto(server.url);
    await page.waitForFunction(() => window.__results, null, { timeout: 120_000, polling: 100 });
    return { results: await page.evaluate(() => window.__results), problems, requests: server.requests };
  } finally {
    await page.close();
    await server.close();
  }
}

test('the tarball installs into a fresh app outside the repository', () => {
  expect(`${app}${sep}`.startsWith(repo)).toBe(false); // repo ends with a separator
  const installed = join(app, 'node_modules', 'restricted-lod');
  expect(JSON.parse(readFileSync(join(installed, 'package.json'), 'utf8')).version).toBe(
    JSON.parse(readFileSync(`${repo}package.json`, 'utf8')).version,
  );
  expect(
    readFileSync(join(installed, 'dist', 'restricted-lod.web.wasm')).equals(
      readFileSync(`${repo}dist/restricted-lod.web.wasm`),
    ),
  ).toBe(true);
  expect(expected.buildHierarchy.levelCount).toBeGreaterThan(5); // the grid makes a real hierarchy to compare
  expect(expected.buildHierarchyAsync.regions).toBe(2); // and the async one runs in 2 workers
});

for (const [name, build] of Object.entries(BUNDLERS)) {
  test(`${name}: the production bundle runs the library on the main thread and in a module worker`, async () => {
    const src = join(app, name);
    cpSync(join(repo, 'tests', 'web', 'consumer-app'), src, { recursive: true });
    const out = join(app, `${name}-dist`);
    build(src, out);
    expect(readdirSync(out, { recursive: true }).some((f) => f.endsWith('.wasm'))).toBe(true);
    const { results, problems, requests } = await runBundle(out);
    if (results.error) throw new Error(`${name} bundle: ${results.error}`);
    for (const place of ['main', 'worker']) {
      expect(Object.keys(results[place])).toEqual(Object.keys(CALLS));
      for (const call of Object.keys(CALLS))
        expect({ place, call, ...results[place][call] }).toEqual({ place, call, ...expected[call] });
    }
    expect(requests.filter((r) => !r.startsWith('200 '))).toEqual([]);
    expect(requests.filter((r) => r.endsWith('.wasm')).length).toBeGreaterThanOrEqual(2); // the page's and the worker's
    expect(problems).toEqual([]);
  });
}

test('esbuild without init({ wasmUrl }): init rejects, naming the URL it tried and what to do', async () => {
  const src = join(app, 'esbuild-no-wasm-url');
  cpSync(join(repo, 'tests', 'web', 'consumer-app'), src, { recursive: true });
  const out = join(app, 'esbuild-no-wasm-url-dist');
  esbuild(src, out);
  const { results, requests } = await runBundle(out);
  // The package's own URL, ../dist/ from the bundle in /app/, points outside the served folder.
  expect(results.error).toMatch(
    /init: could not load the WebAssembly module from http:\/\/127\.0\.0\.1:\d+\/dist\/restricted-lod\.web\.wasm .*init\(\{ wasmUrl \}\)/,
  );
  expect(requests).toContain('404 /dist/restricted-lod.web.wasm');
});
