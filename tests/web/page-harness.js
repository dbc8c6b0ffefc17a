// The browser tests' harness (tests/web/*.test.js): a real Vite dev server (root web/) and Debian's
// Chromium driven by playwright-core, one page per test file, and helpers that read the page's
// data-testid contract. Set DEMO_URL to test an already running server instead; a test file can
// also bring its own server (tests/web/built-demo.test.js serves the static build). Vite runs as a
// child process: inside Jest's VM-module sandbox its config bundling fails. Screenshots go to
// test-results/ (gitignored).
import { mkdirSync } from 'node:fs';
import { spawn } from 'node:child_process';
import { createServer as netServer } from 'node:net';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll } from '@jest/globals';
import { chromium } from 'playwright-core';

export const repo = fileURLToPath(new URL('../../', import.meta.url));
export const fixture = (name) => `${repo}fixtures/${name}`;
export const shots = `${repo}test-results/`;
export const READY_MS = 240_000; // 2 cores: the first visit optimises deps, and fuji builds in the worker

async function freePort() {
  const probe = netServer().listen(0, '127.0.0.1');
  await new Promise((resolve) => probe.once('listening', resolve));
  const { port } = probe.address();
  await new Promise((resolve) => probe.close(resolve));
  return port;
}

/** `vite web` on a free port; resolves with { server, url } once it listens. */
async function startVite() {
  const port = await freePort();
  const server = spawn(
    process.execPath,
    [`${repo}node_modules/vite/bin/vite.js`, 'web', '--port', String(port), '--strictPort', '--host', '127.0.0.1'],
    // DEMO_NO_HMR (web/vite.config.js): a file edited elsewhere in the repository mid-run must not reload the page.
    { cwd: repo, stdio: ['ignore', 'pipe', 'pipe'], env: { ...process.env, NO_COLOR: '1', DEMO_NO_HMR: '1' } },
  );
  let log = '';
  await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`vite did not start:\n${log}`)), 120_000);
    const onData = (chunk) => {
      log += chunk;
      if (log.includes(`:${port}`)) {
        clearTimeout(timer);
        resolve();
      }
    };
    server.stdout.on('data', onData);
    server.stderr.on('data', onData);
    server.once('exit', (code) => {
      clearTimeout(timer);
      reject(new Error(`vite exited (${code}):\n${log}`));
    });
  });
  return { server, url: `http://127.0.0.1:${port}/` };
}

/**
 * Debian's Chromium, headless, as every browser test starts it: no sandbox (root), no background
 * networking (this machine's network is closed), plus `extraArgs` (e.g. SwiftShader for WebGL).
 */
export function launchChromium(extraArgs = []) {
  return chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: [
      '--no-sandbox',
      '--headless',
      '--disable-gpu',
      ...extraArgs,
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--no-first-run',
      '--disable-quic',
    ],
  });
}

/**
 * Starts the server and a browser page. The server: `serve()` when given (it resolves with
 * { url, close() }), else DEMO_URL when set, else the Vite dev server. Returns { page, url,
 * problems, failedRequests, close() }: problems collects console errors and page errors,
 * failedRequests every request of the page and its workers that failed or was answered with a
 * status of 400 or more, for a test to assert empty.
 */
export async function startDemo({ serve } = {}) {
  mkdirSync(shots, { recursive: true });
  let server = null,
    served = null,
    url = process.env.DEMO_URL;
  if (serve) ({ url } = served = await serve());
  else if (!url) ({ server, url } = await startVite());
  const browser = await launchChromium();
  const page = await browser.newPage({ viewport: { width: 1400, height: 860 } });
  const problems = [];
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  // The context hears the page's workers' requests too, but Chromium need not report every import
  // of a worker script that fails to load: a test that owns the server reads its log as well.
  const failedRequests = [];
  page.context().on('requestfailed', (r) => failedRequests.push(`${r.failure()?.errorText} ${r.url()}`));
  page.context().on('response', (r) => {
    if (r.status() >= 400) failedRequests.push(`${r.status()} ${r.url()}`);
  });
  // Vite allows one dev server per project at a time: the next test file's may start only once
  // this one has exited.
  const exited = server ? new Promise((resolve) => server.once('exit', resolve)) : null;
  const close = async () => {
    await browser.close();
    server?.kill();
    await exited;
    await served?.close();
  };
  return { page, url, problems, failedRequests, close };
}

/**
 * One page session per test file: the demo starts before the file's tests (onStart(demo) takes its
 * page; options go to startDemo) and closes after them. Returns the page helpers below bound to
 * that page, screenshots named `${shotPrefix}-name`, and the session's page and url.
 */
export function pageSession(shotPrefix, onStart, options = {}) {
  let demo = null;
  beforeAll(async () => {
    demo = await startDemo(options);
    onStart(demo);
  });
  afterAll(async () => {
    await demo?.close();
  });
  return {
    get page() {
      return demo.page;
    },
    get url() {
      return demo.url;
    },
    text: (id) => text(demo.page, id),
    count: (id) => count(demo.page, id),
    builds: () => builds(demo.page),
    waitForBuild: (after) => waitForBuild(demo.page, after),
    shot: (name) => shot(demo.page, `${shotPrefix}-${name}`),
  };
}

export const text = (page, id) => page.getByTestId(id).textContent();
export const count = async (page, id) => Number((await text(page, id)).replace(/[^\d]/g, ''));
export const builds = (page) => page.evaluate(() => window.__demo?.builds ?? 0);

/** Waits until a build newer than `after` is shown and the status reads exactly "ready". */
export async function waitForBuild(page, after) {
  // Stop early on an error status, so a failure shows its message instead of a timeout.
  await page.waitForFunction(
    (n) =>
      (window.__demo?.builds ?? 0) > n ||
      document.querySelector('[data-testid=status]').textContent.startsWith('error'),
    after,
    { timeout: READY_MS, polling: 250 },
  );
  const status = await text(page, 'status');
  if (status !== 'ready') throw new Error(`status "${status}": ${await page.getByTestId('message').textContent()}`);
}

export async function shot(page, name) {
  await page.waitForTimeout(300); // let the render loop draw the last change
  await page.screenshot({ path: `${shots}${name}.png` });
}

/** A typed array from a base64 string the page's test hooks sent. */
export function typed(b64, Type) {
  const b = Buffer.from(b64, 'base64');
  return new Type(b.buffer, b.byteOffset, b.byteLength / Type.BYTES_PER_ELEMENT);
}
