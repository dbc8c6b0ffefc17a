// Browser test of the demo page on terrains (planar mode); tests/web/surface-demo.test.js has the 3D
// models. Run: node --experimental-vm-modules node_modules/.bin/jest tests/web
// The server, browser and page come from tests/web/page-harness.js (DEMO_URL: test a running server).
import { readFileSync, writeFileSync } from 'node:fs';
import { jest } from '@jest/globals';
import { stlText, plyText } from './mesh-writers.js';
import * as harness from './page-harness.js';
import * as checks from './demo-checks.js';

const { fixture, shots, READY_MS } = harness;

let page = null;
let problems = []; // console errors and page errors, asserted empty at the end

jest.setTimeout(15 * 60_000);

const session = harness.pageSession('demo', (started) => {
  ({ page, problems } = started);
});
const { text, count, builds, waitForBuild, shot } = session;

const chart = '[data-testid=error-chart]';
const shownLevel = () => checks.shownLevel(session);
const shownError = () => checks.shownError(session);
const { rounding } = checks;
/** Waits for Martini's measured series (it follows the stats, measured in the worker). */
const waitForMartini = () =>
  page.waitForFunction((sel) => document.querySelectorAll(`${sel} path.martini`).length > 3, chart, {
    timeout: READY_MS,
    polling: 250,
  });

test('opens on fuji with the hierarchy built', () => checks.opensOnFuji(session));

test("the level error is the build's measured figure, with its unit, at every level", async () => {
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
  const current = async () =>
    page.locator(`${chart} circle.ours.current`).evaluateAll((els) => els.map((e) => Number(e.dataset.level)));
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

test('scrubbing to the coarsest level drops the triangle count, quickly', () => checks.scrubsToCoarsest(session));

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
  for (const [name, body] of [
    ['bump.stl', stlText(33)],
    ['bump.ply', plyText(33)],
  ]) {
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
  await page.waitForFunction(
    () =>
      /Martini is not shown: it needs a height grid/.test(
        document.querySelector('[data-testid=martini-note]').textContent,
      ),
    null,
    { timeout: READY_MS, polling: 250 },
  );
  const levels = Number(await page.getByTestId('level-slider').getAttribute('max')) + 1;
  await page.waitForFunction(
    ([sel, n]) => document.querySelectorAll(`${sel} circle.ours`).length === n,
    [chart, levels],
    { timeout: READY_MS },
  );
  expect(await page.locator(`${chart} path.martini`).count()).toBe(0);
  await shot('7-random-points');
});

// ---- cuts through the hierarchy: view-dependent and error-bound modes ----

const waitForCut = (after) => checks.waitForCut(page, after);
const cutsShown = () => checks.cutsShown(page);
const waitForSettled = () => checks.waitForSettled(page);

test('view-dependent mode: a valid cut that gets finer as the camera comes closer and coarser as it leaves', () =>
  checks.viewDependentCut(session));

test('view-dependent mode: frames per second while orbiting fuji at 1 px', async () => {
  // The framing a visitor starts with (where the previous test may have left the camera already).
  await page.evaluate(() => window.__demo.frameCamera());
  await waitForSettled();
  const orbit = await page.evaluate(() => window.__demo.orbit(4000, 90));
  console.log(
    `fuji view mode orbit (pixelError 1, software GL): ${orbit.fps.toFixed(1)} fps over ${orbit.frames} frames in ${orbit.seconds.toFixed(1)} s; ` +
      `${orbit.cuts} cuts shown, cut.update median ${orbit.medianCutMs.toFixed(1)} ms in the worker, round trip median ${orbit.medianRoundTripMs.toFixed(0)} ms; ` +
      `${orbit.triangles[0]}-${orbit.triangles[1]} triangles`,
  );
  expect(orbit.frames).toBeGreaterThan(2);
  expect(orbit.cuts).toBeGreaterThan(1);
  expect(orbit.medianCutMs).toBeLessThan(orbit.medianRoundTripMs + 1);
  // The page tells a visitor whose WebGL runs on the CPU that frames are slow because of it, and
  // only then: the renderer is read here from a WebGL context of the test's own.
  const renderer = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl');
    const info = gl?.getExtension('WEBGL_debug_renderer_info');
    return gl ? String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER)) : 'none';
  });
  const software = /swiftshader|llvmpipe|softpipe|software|basic render/i.test(renderer);
  console.log(`WebGL renderer: ${renderer} (${software ? 'software' : 'hardware'})`);
  expect(await page.getByTestId('software-gl-note').isVisible()).toBe(software);
  // The same orbit with nothing drawn: the ceiling this machine's WebGL puts on the page's frame rate.
  const empty = await page.evaluate(() => window.__demo.orbit(4000, 90, { meshHidden: true }));
  console.log(`empty scene orbit (same canvas and renderer): ${empty.fps.toFixed(1)} fps over ${empty.frames} frames`);
  expect(empty.frames).toBeGreaterThan(2);
  // The same orbit showing level 0: the cut draws a fraction of its triangles, so on any machine it
  // orbits at least about as fast (on a GPU both may be held at the display's rate).
  await page.getByTestId('cut-mode').selectOption('levels');
  await page.getByTestId('level-slider').fill('0');
  const levelTriangles = await count('triangle-count');
  const whole = await page.evaluate(() => window.__demo.orbit(4000, 90));
  console.log(
    `fuji levels mode orbit at level 0 (${levelTriangles} triangles): ${whole.fps.toFixed(1)} fps over ${whole.frames} frames`,
  );
  expect(orbit.triangles[1]).toBeLessThan(levelTriangles / 4);
  expect(orbit.fps).toBeGreaterThan(0.8 * whole.fps);
});

test('error-bound mode: the coarsest cut within the typed bound, coarser than the level within it', () =>
  checks.errorBoundCut(session));

/** Picks the fractal sample at 2049 x 2049 (about a minute to build here) and waits until it builds. */
async function startLongBuild() {
  await page.getByTestId('sample-select').selectOption('fractal');
  await page.getByTestId('sample-size').selectOption('2049');
  await page.waitForFunction(
    () => /^building\.\.\. round [1-9]/.test(document.querySelector('[data-testid=status]').textContent),
    null,
    { timeout: READY_MS, polling: 100 },
  );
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
  await page.waitForFunction(() => document.querySelector('[data-testid=status]').textContent === 'error', null, {
    timeout: 10_000,
  });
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
