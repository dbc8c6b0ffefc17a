// Browser test of the demo page: a real Vite dev server (root web/) and Debian's Chromium driven by
// playwright-core. Run: node --experimental-vm-modules node_modules/.bin/jest tests/web
// Set DEMO_URL to test an already running server instead (e.g. a static build of web/dist).
// Vite runs as a child process: inside Jest's VM-module sandbox its config bundling fails.
// Screenshots go to test-results/ (gitignored).
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { spawn } from 'node:child_process';
import { createServer as netServer } from 'node:net';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { jest } from '@jest/globals';
import { stlText, plyText } from './mesh-writers.js';

const repo = fileURLToPath(new URL('../../', import.meta.url));
const fixture = (name) => `${repo}fixtures/${name}`;
const shots = `${repo}test-results/`;
const READY_MS = 240_000; // 2 cores: the first visit optimises deps, and fuji builds in the worker

let server = null;
let browser = null;
let page = null;
let url = process.env.DEMO_URL;
const problems = []; // console errors and page errors, asserted empty at the end

jest.setTimeout(15 * 60_000);

beforeAll(async () => {
  mkdirSync(shots, { recursive: true });
  if (!url) url = await startVite();
  browser = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--no-sandbox', '--headless', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'],
  });
  page = await browser.newPage({ viewport: { width: 1400, height: 860 } });
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
});

afterAll(async () => {
  await browser?.close();
  server?.kill();
});

async function freePort() {
  const probe = netServer().listen(0, '127.0.0.1');
  await new Promise((resolve) => probe.once('listening', resolve));
  const { port } = probe.address();
  await new Promise((resolve) => probe.close(resolve));
  return port;
}

/** `vite web` on a free port; resolves with its URL once it listens. */
async function startVite() {
  const port = await freePort();
  server = spawn(process.execPath, [`${repo}node_modules/vite/bin/vite.js`, 'web', '--port', String(port), '--strictPort', '--host', '127.0.0.1'],
    { cwd: repo, stdio: ['ignore', 'pipe', 'pipe'], env: { ...process.env, NO_COLOR: '1' } });
  let log = '';
  await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`vite did not start:\n${log}`)), 120_000);
    const onData = (chunk) => {
      log += chunk;
      if (log.includes(`:${port}`)) { clearTimeout(timer); resolve(); }
    };
    server.stdout.on('data', onData);
    server.stderr.on('data', onData);
    server.once('exit', (code) => { clearTimeout(timer); reject(new Error(`vite exited (${code}):\n${log}`)); });
  });
  return `http://127.0.0.1:${port}/`;
}

const text = (id) => page.getByTestId(id).textContent();
const count = async (id) => Number((await text(id)).replace(/[^\d]/g, ''));
const builds = () => page.evaluate(() => window.__demo?.builds ?? 0);

/** Waits until a build newer than `after` is shown and the status reads exactly "ready". */
async function waitForBuild(after) {
  // Stop early on an error status, so a failure shows its message instead of a timeout.
  await page.waitForFunction((n) => (window.__demo?.builds ?? 0) > n ||
    document.querySelector('[data-testid=status]').textContent.startsWith('error'), after, { timeout: READY_MS, polling: 250 });
  const status = await text('status');
  if (status !== 'ready') throw new Error(`status "${status}": ${await page.getByTestId('message').textContent()}`);
}

async function shot(name) {
  await page.waitForTimeout(300); // let the render loop draw the last change
  await page.screenshot({ path: `${shots}demo-${name}.png` });
}

test('opens on fuji with the hierarchy built', async () => {
  await page.goto(`${url}?test`); // ?test publishes window.__demo (web/test-hooks.js)
  await waitForBuild(0);
  expect(await text('status')).toBe('ready');
  expect(await count('triangle-count')).toBeGreaterThan(500_000); // 511 x 511 cells, two triangles each
  expect(await count('vertex-count')).toBe(512 * 512);
  expect(Number(await page.getByTestId('level-slider').getAttribute('max'))).toBeGreaterThan(2);
  await expect(page.getByTestId('canvas').isVisible()).resolves.toBe(true);
  // The theory panel and the level error fill in once the stats arrive (right after the levels).
  await page.waitForFunction(() => document.getElementById('fig-nodes').textContent !== '-', null, { timeout: 60_000 });
  expect(Number(await page.locator('#fig-nodes').textContent())).toBeGreaterThan(1); // DAG nodes / n
  expect(Number(await page.locator('#fig-levels').textContent())).toBe(Number(await page.getByTestId('level-slider').getAttribute('max')) + 1);
  await expect(page.getByTestId('level-error').textContent()).resolves.toMatch(/^0(\.0+)? m$/); // level 0 is the input
  await shot('1-fuji');
});

test('scrubbing to the coarsest level drops the triangle count, quickly', async () => {
  const fine = await count('triangle-count');
  const slider = page.getByTestId('level-slider');
  const last = Number(await slider.getAttribute('max'));
  // Step through every level with the keyboard (the page's arrow keys), then back, to time switches.
  await page.evaluate(() => { window.__demo.switchTimes.length = 0; document.activeElement?.blur(); });
  for (let i = 0; i < last; i++) await page.keyboard.press('ArrowRight');
  expect(await text('level-label')).toMatch(new RegExp(`^${last}\\b`));
  for (let i = 0; i < last; i++) await page.keyboard.press('ArrowLeft');
  const times = await page.evaluate(() => window.__demo.switchTimes.slice());
  const sorted = [...times].sort((a, b) => a - b);
  const median = sorted[sorted.length >> 1];
  const revisits = times.slice(last).sort((a, b) => a - b); // second pass: index buffers already on the GPU
  console.log(`fuji level switch (CPU side, software GL): median ${median.toFixed(2)} ms, max ${sorted.at(-1).toFixed(2)} ms ` +
    `over ${times.length} switches; revisits max ${revisits.at(-1).toFixed(2)} ms`);
  expect(median).toBeLessThan(16); // the goal is <= 16 ms per switch on fuji
  // The slider itself, as a user drags it.
  await slider.focus();
  await page.keyboard.press('End');
  expect(Number(await slider.inputValue())).toBe(last);
  const coarse = await count('triangle-count');
  expect(coarse).toBeLessThan(fine / 10);
  expect(await text('level-label')).toMatch(new RegExp(`^${last}\\b`));
  await shot('2-fuji-coarsest');
});

test('click pins, shift-click unpins, alt-click pins an edge; a rebuild keeps them at every level', async () => {
  const slider = page.getByTestId('level-slider');
  await slider.focus();
  await page.keyboard.press('Home'); // level 0: the nearest vertex is then an interior one
  expect(Number(await slider.inputValue())).toBe(0);
  await page.getByTestId('clear-pins').click();
  const canvas = page.getByTestId('canvas');
  const box = await canvas.boundingBox();
  const centre = { x: box.width / 2, y: box.height / 2 }; // the camera looks at the terrain's centre
  await canvas.click({ position: centre });
  expect(await text('pin-count')).toBe('1');
  await canvas.click({ position: centre, modifiers: ['Shift'] });
  expect(await text('pin-count')).toBe('0');
  await canvas.click({ position: centre });
  expect(await text('pin-count')).toBe('1');
  await canvas.click({ position: { x: centre.x + 90, y: centre.y + 40 }, modifiers: ['Alt'] });
  expect(await text('pin-count')).toBe('3'); // the edge's two endpoints
  expect(await text('pin-check')).toMatch(/not built yet/);

  const before = await builds();
  await page.getByTestId('build-button').click();
  await waitForBuild(before);
  expect(await text('pin-count')).toBe('3');
  expect(await text('pin-check')).toMatch(/all 3 pinned vertices and 1 pinned edge present in all \d+ levels/);
  // At the coarsest level the three pins are still there (green markers), plus the boundary corners.
  await slider.focus();
  await page.keyboard.press('End');
  expect(await count('vertex-count')).toBeGreaterThanOrEqual(3);
  await page.getByTestId('wireframe-toggle').check();
  await shot('3-fuji-pinned-coarsest-wireframe');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  await shot('3b-fuji-pinned-wireframe');
  await page.getByTestId('wireframe-toggle').uncheck();
});

test('exports the shown level as OBJ and GLB, and both load back', async () => {
  const slider = page.getByTestId('level-slider');
  await slider.focus();
  await page.keyboard.press('End');
  for (let i = 0; i < 8; i++) await page.keyboard.press('ArrowLeft'); // a mid-coarse level: small files
  const vertices = await count('vertex-count');
  for (const kind of ['obj', 'glb']) {
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId(`export-${kind}`).click()]);
    expect(download.suggestedFilename()).toMatch(new RegExp(`^mount-fuji-level\\d+\\.${kind}$`));
    await download.saveAs(`${shots}exported.${kind}`);
  }
  const objLines = readFileSync(`${shots}exported.obj`, 'utf8').split('\n');
  expect(objLines.filter((l) => l.startsWith('v ')).length).toBe(vertices); // compacted to the level
  expect(readFileSync(`${shots}exported.glb`).subarray(0, 4).toString()).toBe('glTF');
  for (const kind of ['obj', 'glb']) {
    const before = await builds();
    await page.getByTestId('file-input').setInputFiles(`${shots}exported.${kind}`);
    await waitForBuild(before);
    expect(await count('vertex-count')).toBe(vertices);
    // OBJ keeps z up; GLB is written y-up as glTF wants, and the page finds that axis.
    await expect(page.locator('#mesh-info').textContent()).resolves.toMatch(kind === 'obj' ? /up axis z/ : /up axis y/);
  }
  await shot('3c-glb-roundtrip');
});

test('loads a y-up OBJ terrain through the file input', async () => {
  const before = await builds();
  await page.getByTestId('file-input').setInputFiles(fixture('web-terrain.obj'));
  await waitForBuild(before);
  await expect(page.locator('#mesh-info').textContent()).resolves.toMatch(/web-terrain\.obj.*up axis y/);
  expect(await count('vertex-count')).toBe(49 * 49);
  expect(await text('pin-count')).toBe('0'); // a new mesh starts without pins
  await shot('4-obj-terrain');
});

test('loads a grey-scale heightmap through the file input', async () => {
  const before = await builds();
  await page.getByTestId('file-input').setInputFiles(fixture('web-heightmap.png'));
  await waitForBuild(before);
  await expect(page.locator('#mesh-info').textContent()).resolves.toMatch(/grey-scale heightmap 129x129/);
  expect(await count('vertex-count')).toBe(129 * 129);
  await shot('5-heightmap');
});

test('loads STL (a triangle soup, welded) and PLY meshes, and a dropped file', async () => {
  for (const [name, body] of [['bump.stl', stlText(33)], ['bump.ply', plyText(33)]]) {
    writeFileSync(`${shots}${name}`, body);
    const before = await builds();
    await page.getByTestId('file-input').setInputFiles(`${shots}${name}`);
    await waitForBuild(before);
    expect(await count('vertex-count')).toBe(33 * 33);
  }
  // Drag and drop onto the view.
  const before = await builds();
  await page.evaluate((obj) => {
    const data = new DataTransfer();
    data.items.add(new File([obj], 'dropped.obj', { type: 'text/plain' }));
    const target = document.getElementById('viewport');
    target.dispatchEvent(new DragEvent('dragover', { dataTransfer: data, bubbles: true, cancelable: true }));
    target.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
  }, 'v 0 0 0\nv 1 0 0\nv 1 1 0.2\nv 0 1 0.1\nv 0.5 0.5 0.4\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n');
  await waitForBuild(before);
  await expect(page.locator('#mesh-info').textContent()).resolves.toMatch(/dropped\.obj/);
  expect(await count('vertex-count')).toBe(5);
});

test('a closed mesh (not a height field) gets a plain message, and the page keeps working', async () => {
  await page.getByTestId('file-input').setInputFiles(fixture('web-spot.obj'));
  const message = page.getByTestId('message');
  await message.waitFor({ state: 'visible', timeout: READY_MS });
  expect(await message.textContent()).toMatch(/not a height field/);
  expect(await text('status')).toBe('error: not a height field');
  await shot('6-not-a-height-field');
  // Not stuck: a sample loads afterwards and clears the message.
  const before = await builds();
  await page.getByTestId('sample-select').selectOption('random');
  await waitForBuild(before);
  expect(await message.isVisible()).toBe(false);
  await shot('7-random-points');
});

test('no console errors or page errors', () => {
  expect(problems).toEqual([]);
});
