// Browser test of the demo page on terrains (planar mode); tests/web/surface-demo.test.js has the 3D
// models. Run: node --experimental-vm-modules node_modules/.bin/jest tests/web
// The server, browser and page come from tests/web/page-harness.js (DEMO_URL: test a running server).
import { readFileSync, writeFileSync } from 'node:fs';
import { jest } from '@jest/globals';
import { stlText, plyText } from './mesh-writers.js';
import { validateLevel } from '../js/validator.js';
import * as harness from './page-harness.js';

const { fixture, shots, READY_MS } = harness;

let demo = null;
let page = null;
let problems = []; // console errors and page errors, asserted empty at the end

jest.setTimeout(15 * 60_000);

const { text, count, builds, waitForBuild, shot } = harness.pageSession('demo', (started) => {
  demo = started;
  ({ page, problems } = started);
});

const chart = '[data-testid=error-chart]';
const shownLevel = async () => Number((await text('level-label')).split('/')[0]);
/** The HUD's error figure as a number; it must read "<digits> m" (thousands separated). */
async function shownError() {
  const shown = await text('level-error');
  expect(shown).toMatch(/^\d{1,3}(,\d{3})*(\.\d+)? m$/);
  return Number(shown.replace(/[, m]/g, ''));
}
/** The page shows three significant digits, whole numbers from 1000: the rounding allowed. */
const rounding = (e) => (e >= 1000 ? 0.5 : 0.005 * e);
/** Waits for Martini's measured series (it follows the stats, measured in the worker). */
const waitForMartini = () => page.waitForFunction((sel) => document.querySelectorAll(`${sel} path.martini`).length > 3,
  chart, { timeout: READY_MS, polling: 250 });

test('opens on fuji with the hierarchy built', async () => {
  await page.goto(`${demo.url}?test`); // ?test publishes window.__demo (web/test-hooks.js)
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

test('the level error is the build\'s measured figure, with its unit, at every level', async () => {
  const maxError = await page.evaluate(() => window.__demo.maxError);
  const last = Number(await page.getByTestId('level-slider').getAttribute('max'));
  expect(maxError).toHaveLength(last + 1);
  expect(maxError[0]).toBe(0);
  expect(maxError.every((e) => Number.isFinite(e) && e >= 0)).toBe(true);
  expect(maxError[last]).toBeGreaterThan(100); // a few triangles over a 3.7 km mountain
  const slider = page.getByTestId('level-slider');
  for (let level = 0; level <= last; level++) {
    await slider.fill(String(level));
    expect(await shownLevel()).toBe(level);
    const shown = await shownError();
    expect(Math.abs(shown - maxError[level])).toBeLessThanOrEqual(rounding(maxError[level]));
  }
  await slider.fill('0');
  expect(await shownError()).toBe(0);
});

test('the error chart has a point per level, rings the shown one, and a click selects a level', async () => {
  const maxError = await page.evaluate(() => window.__demo.maxError);
  const dots = page.locator(`${chart} circle.ours`);
  await expect(dots.count()).resolves.toBe(maxError.length);
  const current = async () => page.locator(`${chart} circle.ours.current`).evaluateAll((els) => els.map((e) => Number(e.dataset.level)));
  expect(await current()).toEqual([await shownLevel()]);
  // Martini's series: measured in the worker after the build, for fuji padded to 513^2.
  await waitForMartini();
  const martini = await page.evaluate(() => window.__demo.martini);
  await expect(page.locator(`${chart} path.martini`).count()).resolves.toBe(martini.length);
  await expect(page.getByTestId('martini-note').textContent()).resolves.toMatch(/Martini.*\d+ meshes/);
  for (let i = 1; i < martini.length; i++) {
    expect(martini[i].threshold).toBeLessThan(martini[i - 1].threshold); // finer and finer meshes
    expect(martini[i].triangles).toBeGreaterThan(martini[i - 1].triangles);
  }
  // Measured, not Martini's own estimate: finite everywhere, and above the threshold at the coarse end.
  expect(martini.every((p) => Number.isFinite(p.maxError) && p.maxError >= 0)).toBe(true);
  expect(martini[0].maxError).toBeGreaterThan(martini[0].threshold);
  expect(martini.at(-1).triangles).toBeGreaterThan(400_000); // the curve spans our range
  // A click on a point shows that level; the slider and the ring follow.
  for (const level of [Math.floor(maxError.length / 3), maxError.length - 1]) {
    await page.locator(`${chart} circle.ours[data-level="${level}"]`).click();
    expect(await shownLevel()).toBe(level);
    expect(Number(await page.getByTestId('level-slider').inputValue())).toBe(level);
    expect(await current()).toEqual([level]);
  }
});

test('an error bound shows the coarsest level within it', async () => {
  const maxError = await page.evaluate(() => window.__demo.maxError);
  const last = maxError.length - 1;
  const input = page.getByTestId('error-bound');
  await expect(input.isEnabled()).resolves.toBe(true);
  for (const bound of [10, 100, 1, 0.01, maxError[5], maxError[last] + 1, 25.5]) {
    await input.fill(String(bound));
    const level = await shownLevel();
    expect(maxError[level]).toBeLessThanOrEqual(bound);
    // Every coarser level exceeds the bound, so the next one does (or this is the coarsest).
    for (let i = level + 1; i <= last; i++) expect(maxError[i]).toBeGreaterThan(bound);
    expect(await shownError()).toBeLessThanOrEqual(bound + rounding(bound));
    await expect(page.getByTestId('error-bound-level').textContent()).resolves.toMatch(new RegExp(`level ${level}\\b`));
  }
  expect(await shownLevel()).toBeGreaterThan(0); // 25.5 m: some way up the hierarchy
  await page.locator('section.errors').scrollIntoViewIfNeeded();
  await shot('1b-error-chart');
  await page.locator('section.errors').screenshot({ path: `${shots}demo-1c-error-panel.png` });
  await page.getByTestId('level-slider').fill('0'); // the next tests start at the input level
  await input.fill('');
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
  await waitForMartini(); // the same heights: the worker sends its curve again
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
  await waitForMartini(); // 129 = 2^7 + 1: Martini takes it as it is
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

test('a closed mesh (not a height field) builds in surface mode; a terrain afterwards gets the planar controls back', async () => {
  let before = await builds();
  await page.getByTestId('file-input').setInputFiles(fixture('web-spot.obj'));
  await waitForBuild(before);
  await expect(page.locator('#mesh-info').textContent()).resolves.toMatch(/web-spot\.obj.*surface mode/);
  expect(await page.evaluate(() => window.__demo.lastBuild.mode)).toBe('surface');
  expect(await page.getByTestId('cut-mode').isDisabled()).toBe(true); // cuts are planar only
  await shot('6-surface-mode-file');
  // A terrain sample afterwards: planar mode, cuts offered again.
  before = await builds();
  await page.getByTestId('sample-select').selectOption('random');
  await waitForBuild(before);
  expect(await page.evaluate(() => window.__demo.lastBuild.mode)).toBe('planar');
  expect(await page.getByTestId('cut-mode').isDisabled()).toBe(false);
  expect(await page.getByTestId('surface-note').isVisible()).toBe(false);
  // Not a grid: our series only, and a note saying why Martini is missing.
  await page.waitForFunction(() => /Martini is not shown: it needs a height grid/.test(document.querySelector('[data-testid=martini-note]').textContent),
    null, { timeout: READY_MS, polling: 250 });
  const levels = Number(await page.getByTestId('level-slider').getAttribute('max')) + 1;
  await page.waitForFunction(([sel, n]) => document.querySelectorAll(`${sel} circle.ours`).length === n, [chart, levels], { timeout: READY_MS });
  expect(await page.locator(`${chart} path.martini`).count()).toBe(0);
  await shot('7-random-points');
});

// ---- cuts through the hierarchy: view-dependent and error-bound modes ----

/** Waits for a cut newer than the `after`-th one, answering the camera at rest (web/test-hooks.js). */
async function waitForCut(after) {
  await page.waitForFunction((n) => window.__demo.cuts.length > n && window.__demo.cutSettled(), after, { timeout: 60_000, polling: 100 });
  return page.evaluate(() => window.__demo.cuts.at(-1));
}
const cutsShown = () => page.evaluate(() => window.__demo.cuts.length);
/** Waits until the newest view has been answered and the camera is at rest. */
const waitForSettled = () => page.waitForFunction(() => window.__demo.cutSettled(), null, { timeout: 60_000, polling: 100 });

/** Wheel notches over the view's centre: negative zooms in. Resolves with the new camera distance. */
async function zoom(notches) {
  const box = await page.getByTestId('canvas').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let i = 0; i < Math.abs(notches); i++) {
    await page.mouse.wheel(0, Math.sign(notches) * 200);
    await page.waitForTimeout(60);
  }
  return page.evaluate(() => window.__demo.cameraDistance());
}

/** The shown triangles checked by the tests' independent validator against level 0 of the shown mesh. */
async function validateShown() {
  const { positions, level0, shown } = await page.evaluate(() => window.__demo.shownMesh());
  const { typed } = harness;
  return validateLevel({ positions: typed(positions, Float32Array), stride: 3, indices: typed(level0, Uint32Array) }, typed(shown, Uint32Array));
}

test('view-dependent mode: a valid cut that gets finer as the camera comes closer and coarser as it leaves', async () => {
  const before = await builds();
  await page.evaluate(() => { window.__demo.maxError = null; });
  await page.getByTestId('sample-select').selectOption('fuji');
  await waitForBuild(before);
  await page.waitForFunction(() => window.__demo.maxError, null, { timeout: 60_000 });
  const levels = await page.evaluate(() => window.__demo.levelTriangleCounts);
  expect(await page.getByTestId('pixel-error').inputValue()).toBe('1'); // the default: 1 px
  const n = await cutsShown();
  await page.getByTestId('cut-mode').selectOption('view');
  const first = await waitForCut(n);
  expect(first.mode).toBe('view');
  const start = await count('triangle-count');
  expect(start).toBe(first.triangleCount);
  expect(start).toBeGreaterThan(0);
  expect(levels).not.toContain(start); // levels mixed, not a whole level
  expect(await text('level-label')).toBe('mixed');
  expect(await text('cut-time')).toMatch(/^\d+(\.\d)? \/ \d+ ms$/);
  expect(await page.getByTestId('level-slider').isVisible()).toBe(false);
  expect(await validateShown()).toBe(''); // a planar triangulation of the same domain
  await page.getByTestId('wireframe-toggle').check();
  await shot('8-view-mode-wireframe');

  // Closer: every triangle is nearer, so more of them are needed within a pixel.
  const d0 = await page.evaluate(() => window.__demo.cameraDistance());
  let m = await cutsShown();
  const d1 = await zoom(-6);
  expect(d1).toBeLessThan(d0 * 0.8);
  await waitForCut(m);
  const near = await count('triangle-count');
  expect(near).toBeGreaterThan(start * 1.2);
  expect(levels).not.toContain(near);
  await shot('8b-view-mode-closer-wireframe');
  // An orbit drag: the cut follows the camera round (a new cut, the detail moved with the eye).
  m = await cutsShown();
  const box = await page.getByTestId('canvas').boundingBox();
  await page.mouse.move(box.x + box.width * 0.6, box.y + box.height * 0.4);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.35, box.y + box.height * 0.45, { steps: 8 });
  await page.mouse.up();
  await page.evaluate(() => window.__demo.stopCamera()); // no damped glide for a minute at software GL's frame rate
  await waitForCut(m);
  expect(await validateShown()).toBe('');
  await shot('8c-view-mode-orbited-wireframe');
  // Farther: fewer triangles than at the start.
  m = await cutsShown();
  const d2 = await zoom(14);
  expect(d2).toBeGreaterThan(d0 * 1.5);
  await waitForCut(m);
  const far = await count('triangle-count');
  expect(far).toBeLessThan(start);
  console.log(`fuji view mode, 1 px: ${start} triangles at the start (distance ${d0.toFixed(0)}), ${near} closer (${d1.toFixed(0)}), ${far} farther (${d2.toFixed(0)})`);
  await shot('8d-view-mode-farther-wireframe');

  // A coarser tolerance: fewer triangles for the same camera.
  m = await cutsShown();
  await page.getByTestId('pixel-error').fill('4');
  await waitForCut(m);
  expect(await count('triangle-count')).toBeLessThan(far);
  await shot('8e-view-mode-farther-4px-wireframe');
  // Frozen: the cut of a close camera, seen from the first camera - fine near that eye, coarse away from it.
  m = await cutsShown();
  await zoom(-30);
  await waitForCut(m);
  const close = await count('triangle-count');
  m = await cutsShown();
  await page.getByTestId('freeze-cut').check();
  await page.evaluate(() => window.__demo.frameCamera());
  await waitForSettled();
  expect(await cutsShown()).toBe(m + 1); // the freeze itself (the same eye), none for the camera move
  expect(await count('triangle-count')).toBe(close);
  await shot('8f-view-mode-frozen-close-cut-from-afar-4px-wireframe');
  m = await cutsShown();
  await page.getByTestId('freeze-cut').uncheck();
  await waitForCut(m);
  expect(await count('triangle-count')).toBeLessThan(close); // the cut of this farther camera again
  await page.getByTestId('wireframe-toggle').uncheck();
  await page.getByTestId('pixel-error').fill('1');
  // Back to levels: instant, the level on screen again.
  await page.getByTestId('cut-mode').selectOption('levels');
  expect(await page.getByTestId('level-slider').isVisible()).toBe(true);
  expect(await count('triangle-count')).toBe(levels[await shownLevel()]);
  m = await cutsShown();
  await page.getByTestId('cut-mode').selectOption('view');
  await waitForCut(m);
});

test('view-dependent mode: frames per second while orbiting fuji at 1 px', async () => {
  // The framing a visitor starts with (where the previous test may have left the camera already).
  await page.evaluate(() => window.__demo.frameCamera());
  await waitForSettled();
  const orbit = await page.evaluate(() => window.__demo.orbit(4000, 90));
  console.log(`fuji view mode orbit (pixelError 1, software GL): ${orbit.fps.toFixed(1)} fps over ${orbit.frames} frames in ${orbit.seconds.toFixed(1)} s; ` +
    `${orbit.cuts} cuts shown, cut.update median ${orbit.medianCutMs.toFixed(1)} ms in the worker, round trip median ${orbit.medianRoundTripMs.toFixed(0)} ms; ` +
    `${orbit.triangles[0]}-${orbit.triangles[1]} triangles`);
  expect(orbit.frames).toBeGreaterThan(2);
  expect(orbit.cuts).toBeGreaterThan(1);
  expect(orbit.medianCutMs).toBeLessThan(orbit.medianRoundTripMs + 1);
  // The tests' Chromium draws with SwiftShader: the page says that frames are slow because of it.
  expect(await page.getByTestId('software-gl-note').isVisible()).toBe(true);
  // The same orbit with nothing drawn: the ceiling this machine's WebGL puts on the page's frame rate.
  const empty = await page.evaluate(() => window.__demo.orbit(4000, 90, { meshHidden: true }));
  console.log(`empty scene orbit (same canvas and renderer, software GL): ${empty.fps.toFixed(1)} fps over ${empty.frames} frames`);
  expect(empty.frames).toBeGreaterThan(2);
  // The same orbit showing level 0, for comparison: what the cut saves the renderer.
  await page.getByTestId('cut-mode').selectOption('levels');
  await page.getByTestId('level-slider').fill('0');
  const whole = await page.evaluate(() => window.__demo.orbit(4000, 90));
  console.log(`fuji levels mode orbit at level 0 (${await text('triangle-count')} triangles, software GL): ${whole.fps.toFixed(1)} fps over ${whole.frames} frames`);
});

test('error-bound mode: the coarsest cut within the typed bound, coarser than the level within it', async () => {
  const maxError = await page.evaluate(() => window.__demo.maxError);
  const levels = await page.evaluate(() => window.__demo.levelTriangleCounts);
  let m = await cutsShown();
  await page.getByTestId('cut-mode').selectOption('error');
  const input = page.getByTestId('cut-error-bound');
  expect(await input.isVisible()).toBe(true);
  expect(Number(await input.inputValue())).toBeGreaterThan(0); // a first bound is suggested
  await waitForCut(m);
  for (const bound of [10, 50, 2.5]) {
    m = await cutsShown();
    await input.fill(String(bound));
    const cut = await waitForCut(m);
    expect(cut.mode).toBe('error');
    expect(cut.maxError).toBeLessThanOrEqual(bound);
    expect(await shownError()).toBeLessThanOrEqual(bound + rounding(bound));
    const triangles = await count('triangle-count');
    expect(triangles).toBe(cut.triangleCount);
    let level = 0; // the coarsest whole level within the bound (levelForError)
    maxError.forEach((e, i) => { if (e <= bound) level = i; });
    expect(triangles).toBeLessThanOrEqual(levels[level]);
    expect(levels).not.toContain(triangles);
    expect(await text('cut-note')).toMatch(new RegExp(`level ${level}, has ${levels[level].toLocaleString('en-US')} triangles`));
    console.log(`fuji error-bound cut, ${bound} m: ${triangles} triangles, max error ${cut.maxError.toFixed(2)} m, extract ${cut.ms.toFixed(1)} ms; level ${level} within it: ${levels[level]} triangles`);
  }
  expect(await validateShown()).toBe('');
  await shot('9-error-bound-mode');
  await page.getByTestId('cut-mode').selectOption('levels');
});

/** Picks the fractal sample at 2049 x 2049 (about a minute to build here) and waits until it builds. */
async function startLongBuild() {
  await page.getByTestId('sample-select').selectOption('fractal');
  await page.getByTestId('sample-size').selectOption('2049');
  await page.waitForFunction(() => /^building\.\.\. round [1-9]/.test(document.querySelector('[data-testid=status]').textContent),
    null, { timeout: READY_MS, polling: 100 });
  expect(await page.getByTestId('cancel-build').isVisible()).toBe(true);
}

/** The shown fuji hierarchy still answers: a level, a view-dependent cut, and back. */
async function expectFujiUsable() {
  expect(await page.getByTestId('sample-select').inputValue()).toBe('fuji'); // the picker names what is shown
  await page.getByTestId('level-slider').fill('3');
  expect(await shownLevel()).toBe(3);
  const m = await cutsShown();
  await page.getByTestId('cut-mode').selectOption('view');
  expect((await waitForCut(m)).triangleCount).toBeGreaterThan(0);
  await page.getByTestId('cut-mode').selectOption('levels');
}

test('Cancel ends a long build; the previous hierarchy stays usable and a build after it succeeds', async () => {
  const vertices = await count('vertex-count');
  const shown = await builds();
  await startLongBuild();
  await shot('10a-long-build-cancel-button');
  await page.getByTestId('cancel-build').click();
  expect(await text('status')).toMatch(/^cancelled/);
  expect(await page.getByTestId('cancel-build').isVisible()).toBe(false);
  expect(await builds()).toBe(shown);
  expect(await count('vertex-count')).toBe(vertices);
  await expectFujiUsable();
  await shot('10-cancelled');
  // Pins and a rebuild of the shown mesh, after the cancel.
  await page.getByTestId('clear-pins').click();
  const box = await page.getByTestId('canvas').boundingBox();
  await page.getByTestId('canvas').click({ position: { x: box.width / 2, y: box.height / 2 } });
  expect(await text('pin-count')).toBe('1');
  await page.getByTestId('build-button').click();
  await waitForBuild(shown);
  expect(await text('pin-check')).toMatch(/all 1 pinned vertices present in all \d+ levels/);
});

test('a build worker that dies mid-build leaves the page working, and it builds again', async () => {
  const shown = await builds();
  // It crashes: the page hears of it (the worker's error event).
  await startLongBuild();
  expect(await page.evaluate(() => window.__demo.killBuildWorker())).toBe(true);
  await page.waitForFunction(() => document.querySelector('[data-testid=status]').textContent === 'error', null, { timeout: 10_000 });
  expect(await text('message')).toMatch(/worker failed: simulated crash.*still shown/);
  expect(await page.getByTestId('cancel-build').isVisible()).toBe(false);
  await expectFujiUsable();
  // It ends silently: the page still shows the build running, and Cancel gets it out.
  await startLongBuild();
  expect(await page.evaluate(() => window.__demo.killBuildWorker({ silently: true }))).toBe(true);
  await page.getByTestId('cancel-build').click();
  expect(await text('status')).toMatch(/^cancelled/);
  await expectFujiUsable();
  await page.getByTestId('build-button').click();
  await waitForBuild(shown);
  expect(await builds()).toBe(shown + 1);
  expect(await text('pin-check')).toMatch(/all 1 pinned vertices present/);
});

test('no console errors or page errors', () => {
  expect(problems).toEqual([]);
});
