// Checks of the demo page that run against both servers: the Vite dev server (tests/web/demo.test.js,
// tests/web/surface-demo.test.js) and the production build served as static files
// (tests/web/built-demo.test.js). Each takes the session of tests/web/page-harness.js (pageSession)
// and reads the page's data-testid contract and test hooks (web/test-hooks.js).
import { expect } from '@jest/globals';
import { validateLevel } from '../js/validator.js';
import { typed } from './page-harness.js';
import { PNG } from 'pngjs';

export const shownLevel = async (s) => Number((await s.text('level-label')).split('/')[0]);
/** The HUD's error figure as a number; it must read "<digits> m" (thousands separated). */
export async function shownError(s) {
  const shown = await s.text('level-error');
  expect(shown).toMatch(/^\d{1,3}(,\d{3})*(\.\d+)? m$/);
  return Number(shown.replace(/[, m]/g, ''));
}
/** The page shows three significant digits, whole numbers from 1000: the rounding allowed. */
export const rounding = (e) => (e >= 1000 ? 0.5 : 0.005 * e);

/** Waits for a cut newer than the `after`-th one, answering the camera at rest (web/test-hooks.js). */
export async function waitForCut(page, after) {
  await page.waitForFunction((n) => window.__demo.cuts.length > n && window.__demo.cutSettled(), after, {
    timeout: 60_000,
    polling: 100,
  });
  return page.evaluate(() => window.__demo.cuts.at(-1));
}
export const cutsShown = (page) => page.evaluate(() => window.__demo.cuts.length);
/** Waits until the newest view has been answered and the camera is at rest. */
export const waitForSettled = (page) =>
  page.waitForFunction(() => window.__demo.cutSettled(), null, { timeout: 60_000, polling: 100 });

/** Wheel notches over the view's centre: negative zooms in. Resolves with the new camera distance. */
async function zoom(page, notches) {
  const box = await page.getByTestId('canvas').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let i = 0; i < Math.abs(notches); i++) {
    await page.mouse.wheel(0, Math.sign(notches) * 200);
    await page.waitForTimeout(60);
  }
  return page.evaluate(() => window.__demo.cameraDistance());
}

/** The shown triangles checked by the tests' independent validator against level 0 of the shown mesh. */
export async function validateShown(page) {
  const { positions, level0, shown } = await page.evaluate(() => window.__demo.shownMesh());
  return validateLevel(
    { positions: typed(positions, Float32Array), stride: 3, indices: typed(level0, Uint32Array) },
    typed(shown, Uint32Array),
  );
}

/** Opens the page at `s.url` (fuji, the default sample) and checks the build it shows. */
export async function opensOnFuji(s) {
  const { page } = s;
  await page.goto(`${s.url}?test`); // ?test publishes window.__demo (web/test-hooks.js)
  await s.waitForBuild(0);
  expect(await s.text('status')).toBe('ready');
  expect(await s.count('triangle-count')).toBeGreaterThan(500_000); // 511 x 511 cells, two triangles each
  expect(await s.count('vertex-count')).toBe(512 * 512);
  expect(Number(await page.getByTestId('level-slider').getAttribute('max'))).toBeGreaterThan(2);
  await expect(page.getByTestId('canvas').isVisible()).resolves.toBe(true);
  // The theory panel and the level error fill in once the stats arrive (right after the levels).
  await page.waitForFunction(() => document.getElementById('fig-nodes').textContent !== '-', null, { timeout: 60_000 });
  expect(Number(await page.locator('#fig-nodes').textContent())).toBeGreaterThan(1); // DAG nodes / n
  expect(Number(await page.locator('#fig-levels').textContent())).toBe(
    Number(await page.getByTestId('level-slider').getAttribute('max')) + 1,
  );
  await expect(page.getByTestId('level-error').textContent()).resolves.toMatch(/^0(\.0+)? m$/); // level 0 is the input
  // The build ran in workers, one per core the browser reports, each with its bar while it built.
  const cores = await page.evaluate(() => navigator.hardwareConcurrency);
  if (cores > 1) expect(await page.evaluate(() => window.__demo.mostWorkersShown)).toBe(Math.min(8, cores));
  await expect(page.getByTestId('worker-progress').isVisible()).resolves.toBe(false); // gone once built
  await s.shot('1-fuji');
}

/** From level 0 of fuji: every level with the arrow keys and back, timed, then End for the coarsest. */
export async function scrubsToCoarsest(s) {
  const { page } = s;
  const fine = await s.count('triangle-count');
  const slider = page.getByTestId('level-slider');
  const last = Number(await slider.getAttribute('max'));
  // Step through every level with the keyboard (the page's arrow keys), then back, to time switches.
  await page.evaluate(() => {
    window.__demo.switchTimes.length = 0;
    document.activeElement?.blur();
  });
  for (let i = 0; i < last; i++) await page.keyboard.press('ArrowRight');
  expect(await s.text('level-label')).toMatch(new RegExp(`^${last}\\b`));
  for (let i = 0; i < last; i++) await page.keyboard.press('ArrowLeft');
  const times = await page.evaluate(() => window.__demo.switchTimes.slice());
  const sorted = [...times].sort((a, b) => a - b);
  const median = sorted[sorted.length >> 1];
  const revisits = times.slice(last).sort((a, b) => a - b); // second pass: index buffers already on the GPU
  console.log(
    `fuji level switch (CPU side, software GL): median ${median.toFixed(2)} ms, max ${sorted.at(-1).toFixed(2)} ms ` +
      `over ${times.length} switches; revisits max ${revisits.at(-1).toFixed(2)} ms`,
  );
  expect(median).toBeLessThan(16); // the goal is <= 16 ms per switch on fuji
  // The slider itself, as a user drags it.
  await slider.focus();
  await page.keyboard.press('End');
  expect(Number(await slider.inputValue())).toBe(last);
  const coarse = await s.count('triangle-count');
  expect(coarse).toBeLessThan(fine / 10);
  expect(await s.text('level-label')).toMatch(new RegExp(`^${last}\\b`));
  await s.shot('2-fuji-coarsest');
}

/** Picks fuji, then the view-dependent mode: closer, orbited, farther, coarser tolerance, frozen, and back. */
export async function viewDependentCut(s) {
  const { page } = s;
  const before = await s.builds();
  await page.evaluate(() => {
    window.__demo.maxError = null;
  });
  await page.getByTestId('sample-select').selectOption('fuji');
  await s.waitForBuild(before);
  await page.waitForFunction(() => window.__demo.maxError, null, { timeout: 60_000 });
  const levels = await page.evaluate(() => window.__demo.levelTriangleCounts);
  expect(await page.getByTestId('pixel-error').inputValue()).toBe('1'); // the default: 1 px
  const n = await cutsShown(page);
  await page.getByTestId('cut-mode').selectOption('view');
  const first = await waitForCut(page, n);
  expect(first.mode).toBe('view');
  const start = await s.count('triangle-count');
  expect(start).toBe(first.triangleCount);
  expect(start).toBeGreaterThan(0);
  expect(levels).not.toContain(start); // levels mixed, not a whole level
  expect(await s.text('level-label')).toBe('mixed');
  expect(await s.text('cut-time')).toMatch(/^\d+(\.\d)? \/ \d+ ms$/);
  expect(await page.getByTestId('level-slider').isVisible()).toBe(false);
  expect(await validateShown(page)).toBe(''); // a planar triangulation of the same domain
  await page.getByTestId('wireframe-toggle').check();
  await s.shot('8-view-mode-wireframe');

  // Closer: every triangle is nearer, so more of them are needed within a pixel.
  const d0 = await page.evaluate(() => window.__demo.cameraDistance());
  let m = await cutsShown(page);
  const d1 = await zoom(page, -6);
  expect(d1).toBeLessThan(d0 * 0.8);
  await waitForCut(page, m);
  const near = await s.count('triangle-count');
  expect(near).toBeGreaterThan(start * 1.2);
  expect(levels).not.toContain(near);
  await s.shot('8b-view-mode-closer-wireframe');
  // An orbit drag: the cut follows the camera round (a new cut, the detail moved with the eye).
  m = await cutsShown(page);
  const box = await page.getByTestId('canvas').boundingBox();
  await page.mouse.move(box.x + box.width * 0.6, box.y + box.height * 0.4);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.35, box.y + box.height * 0.45, { steps: 8 });
  await page.mouse.up();
  await page.evaluate(() => window.__demo.stopCamera()); // no damped glide for a minute at software GL's frame rate
  await waitForCut(page, m);
  expect(await validateShown(page)).toBe('');
  await s.shot('8c-view-mode-orbited-wireframe');
  // Farther: fewer triangles than at the start.
  m = await cutsShown(page);
  const d2 = await zoom(page, 14);
  expect(d2).toBeGreaterThan(d0 * 1.5);
  await waitForCut(page, m);
  const far = await s.count('triangle-count');
  expect(far).toBeLessThan(start);
  console.log(
    `fuji view mode, 1 px: ${start} triangles at the start (distance ${d0.toFixed(0)}), ${near} closer (${d1.toFixed(0)}), ${far} farther (${d2.toFixed(0)})`,
  );
  await s.shot('8d-view-mode-farther-wireframe');

  // A coarser tolerance: fewer triangles for the same camera.
  m = await cutsShown(page);
  await page.getByTestId('pixel-error').fill('4');
  await waitForCut(page, m);
  expect(await s.count('triangle-count')).toBeLessThan(far);
  await s.shot('8e-view-mode-farther-4px-wireframe');
  // Frozen: the cut of a close camera, seen from the first camera - fine near that eye, coarse away from it.
  m = await cutsShown(page);
  await zoom(page, -30);
  await waitForCut(page, m);
  const close = await s.count('triangle-count');
  m = await cutsShown(page);
  await page.getByTestId('freeze-cut').check();
  await page.evaluate(() => window.__demo.frameCamera());
  await waitForSettled(page);
  expect(await cutsShown(page)).toBe(m + 1); // the freeze itself (the same eye), none for the camera move
  expect(await s.count('triangle-count')).toBe(close);
  await s.shot('8f-view-mode-frozen-close-cut-from-afar-4px-wireframe');
  m = await cutsShown(page);
  await page.getByTestId('freeze-cut').uncheck();
  await waitForCut(page, m);
  expect(await s.count('triangle-count')).toBeLessThan(close); // the cut of this farther camera again
  await page.getByTestId('wireframe-toggle').uncheck();
  await page.getByTestId('pixel-error').fill('1');
  // Back to levels: instant, the level on screen again.
  await page.getByTestId('cut-mode').selectOption('levels');
  expect(await page.getByTestId('level-slider').isVisible()).toBe(true);
  expect(await s.count('triangle-count')).toBe(levels[await shownLevel(s)]);
  m = await cutsShown(page);
  await page.getByTestId('cut-mode').selectOption('view');
  await waitForCut(page, m);
}

/** The error-bound mode on the fuji shown: for a few bounds, the cut within each, coarser than the level within it. */
export async function errorBoundCut(s) {
  const { page } = s;
  const maxError = await page.evaluate(() => window.__demo.maxError);
  const levels = await page.evaluate(() => window.__demo.levelTriangleCounts);
  let m = await cutsShown(page);
  await page.getByTestId('cut-mode').selectOption('error');
  const input = page.getByTestId('cut-error-bound');
  expect(await input.isVisible()).toBe(true);
  expect(Number(await input.inputValue())).toBeGreaterThan(0); // a first bound is suggested
  await waitForCut(page, m);
  for (const bound of [10, 50, 2.5]) {
    m = await cutsShown(page);
    await input.fill(String(bound));
    const cut = await waitForCut(page, m);
    expect(cut.mode).toBe('error');
    expect(cut.maxError).toBeLessThanOrEqual(bound);
    expect(await shownError(s)).toBeLessThanOrEqual(bound + rounding(bound));
    const triangles = await s.count('triangle-count');
    expect(triangles).toBe(cut.triangleCount);
    let level = 0; // the coarsest whole level within the bound (levelForError)
    maxError.forEach((e, i) => {
      if (e <= bound) level = i;
    });
    expect(triangles).toBeLessThanOrEqual(levels[level]);
    expect(levels).not.toContain(triangles);
    expect(await s.text('cut-note')).toMatch(
      new RegExp(`level ${level}, has ${levels[level].toLocaleString('en-US')} triangles`),
    );
    console.log(
      `fuji error-bound cut, ${bound} m: ${triangles} triangles, max error ${cut.maxError.toFixed(2)} m, extract ${cut.ms.toFixed(1)} ms; level ${level} within it: ${levels[level]} triangles`,
    );
  }
  expect(await validateShown(page)).toBe('');
  await s.shot('9-error-bound-mode');
  await page.getByTestId('cut-mode').selectOption('levels');
}

export const lastLevel = async (page) => Number(await page.getByTestId('level-slider').getAttribute('max'));
export const waitForStats = (page) =>
  page.waitForFunction(() => window.__demo.maxError, null, { timeout: 60_000, polling: 100 });

/** Opens the page on the bunny sample: surface mode, with the planar-only parts off. */
export async function bunnyInSurfaceMode(s) {
  const { page } = s;
  await page.goto(`${s.url}?test&sample=bunny`); // ?sample= opens on a sample other than fuji
  await s.waitForBuild(0);
  await waitForStats(page);
  expect(await page.evaluate(() => window.__demo.lastBuild.mode)).toBe('surface');
  const { buildMs, extractMs } = await page.evaluate(() => window.__demo.lastBuild);
  console.log(
    `bunny in the page's worker: build ${buildMs.toFixed(0)} ms, levels extracted in ${extractMs.toFixed(0)} ms`,
  );
  await expect(page.locator('#mesh-info').textContent()).resolves.toMatch(/Stanford bunny.*surface mode/);
  expect(await s.count('vertex-count')).toBe(34_834); // the vertices its triangles use
  expect(await s.count('triangle-count')).toBe(69_451);
  expect(await lastLevel(page)).toBeGreaterThan(10);
  expect(await page.getByTestId('cut-mode').isDisabled()).toBe(true);
  expect(await page.getByTestId('surface-note').isVisible()).toBe(true);
  expect(await page.locator('#exaggeration').isDisabled()).toBe(true);
  await expect(page.locator('#level-error-label').textContent()).resolves.toMatch(/error bound/);
  await page.waitForFunction(
    () => /planar mode/.test(document.querySelector('[data-testid=martini-note]').textContent),
    null,
    { timeout: 60_000 },
  );
  expect(await page.locator('[data-testid=error-chart] path.martini').count()).toBe(0);
  expect(await page.evaluate(() => window.__demo.look)).toEqual({ source: 'plain', textured: false });
  await s.shot('1-bunny');
}

// ---- tileset mode (web/tileset-mode.js) ----

/**
 * Waits until the tileset mode's renderer has nothing queued, downloading or parsing and no draw
 * has come for half a second (the view draws on demand: once every tile for this camera is in,
 * it stops). Resolves with the last draw's figures.
 */
export async function waitForTilesetIdle(page) {
  for (;;) {
    await page.waitForFunction(() => window.__demo.tilesetIdle(), null, { timeout: 120_000, polling: 100 });
    const draws = await page.evaluate(() => window.__demo.tilesetDraws);
    await page.waitForTimeout(500);
    const still = await page.evaluate((n) => window.__demo.tilesetDraws === n && window.__demo.tilesetIdle(), draws);
    if (still) return page.evaluate(() => window.__demo.tilesetStats);
  }
}

/** The HUD's figures agree with the draw's. */
async function expectHud(s, stats) {
  expect(await s.count('tileset-tiles-loaded')).toBe(stats.loaded);
  expect(await s.count('tileset-tiles-shown')).toBe(stats.shown);
  expect(await s.count('tileset-triangles')).toBe(stats.triangles);
}

/**
 * Opens the page on the bundled tileset (scripts/demo-tileset.mjs): 3d-tiles-renderer streams it,
 * and the screen-space error slider changes what is drawn: finer draws more tiles and triangles,
 * coarser fewer. Returns the figures at each error.
 */
export async function streamsBundledTileset(s) {
  const { page } = s;
  await page.goto(`${s.url}?test&sample=tileset`);
  await page.waitForFunction(() => window.__demo.tileset, null, { timeout: 120_000, polling: 100 });
  const started = Date.now();
  const first = await waitForTilesetIdle(page);
  const firstMs = Date.now() - started;
  expect(await s.text('status')).toBe('ready');
  expect(await page.evaluate(() => window.__demo.tileset.source)).toBe('url');
  expect(await page.getByTestId('tileset-error').inputValue()).toBe('8'); // the default: 8 px
  expect(first.errorTarget).toBe(8);
  expect(first.loaded).toBeGreaterThan(1);
  expect(first.shown).toBeGreaterThan(0);
  expect(first.triangles).toBeGreaterThan(1000);
  await expectHud(s, first);
  expect(await page.getByTestId('level-slider').isVisible()).toBe(false); // the mesh's controls are away
  await expect(page.getByTestId('tileset-info').textContent()).resolves.toMatch(/2049 x 2049.*341 tiles/);
  await s.shot('tileset-1-8px');

  await page.getByTestId('tileset-error').fill('2');
  const fine = await waitForTilesetIdle(page);
  expect(fine.errorTarget).toBe(2);
  expect(await s.text('tileset-error-value')).toBe('2 px');
  expect(fine.triangles).toBeGreaterThan(first.triangles * 1.3);
  expect(fine.loaded).toBeGreaterThan(first.loaded);
  await expectHud(s, fine);
  await s.shot('tileset-2-2px');

  await page.getByTestId('tileset-error').fill('64');
  const coarse = await waitForTilesetIdle(page);
  expect(coarse.triangles).toBeLessThan(first.triangles);
  expect(coarse.shown).toBeLessThanOrEqual(first.shown);
  await s.shot('tileset-3-64px');

  // Closer, at the same error: finer tiles come in for the part in view.
  await page.getByTestId('tileset-error').fill('8');
  await waitForTilesetIdle(page);
  await page.evaluate(() => window.__demo.dolly(0.35));
  const near = await waitForTilesetIdle(page);
  const nearTiles = near.loaded;
  expect(near.loaded).toBeGreaterThan(first.loaded);
  await s.shot('tileset-4-closer-8px');
  console.log(
    `bundled tileset: first view in ${firstMs} ms: ${first.loaded} tiles loaded, ${first.shown} shown, ${first.triangles} triangles at 8 px; ` +
      `2 px: ${fine.loaded} loaded, ${fine.shown} shown, ${fine.triangles} triangles; 64 px: ${coarse.shown} shown, ${coarse.triangles} triangles; ` +
      `closer at 8 px: ${nearTiles} loaded, ${near.shown} shown, ${near.triangles} triangles`,
  );
  return { first, fine, coarse, near };
}

/**
 * A GeoTIFF given to the page (the file input; a drop goes the same way) is tiled in the page's
 * workers by lod.buildTiles and streamed from memory. `bytes`: the GeoTIFF; `expected`: its tile count.
 */
/**
 * Before a file is given to the page: a check run alone (jest -t) first opens the page on the
 * bundled tileset; what the last file left (its tileset, its tiling) is forgotten.
 */
async function readyForFile(s) {
  if (!s.page.url().includes('?test')) {
    await s.page.goto(`${s.url}?test&sample=tileset`);
    await s.page.waitForFunction(() => window.__demo.tileset, null, { timeout: 120_000, polling: 100 });
  }
  await s.page.evaluate(() => {
    window.__demo.tileset = null;
    window.__demo.demTiled = null;
  });
}

export async function tilesDroppedGeoTiff(s, bytes, expectedTiles) {
  const { page } = s;
  await readyForFile(s);
  await page
    .getByTestId('file-input')
    .setInputFiles({ name: 'dem.tif', mimeType: 'image/tiff', buffer: Buffer.from(bytes) });
  await page.waitForFunction(
    () =>
      window.__demo.tileset?.source === 'memory' ||
      document.querySelector('[data-testid=status]').textContent.startsWith('error'),
    null,
    { timeout: 180_000, polling: 100 },
  );
  const status = await s.text('status');
  if (status === 'error') throw new Error(await page.getByTestId('message').textContent());
  const tiled = await page.evaluate(() => window.__demo.demTiled);
  expect(tiled.name).toBe('dem.tif');
  expect(tiled.tiles).toBe(expectedTiles);
  expect(tiled.files).toBe(expectedTiles + 1); // the GLBs and tileset.json; no resume state
  const cores = await page.evaluate(() => navigator.hardwareConcurrency);
  expect(tiled.workers).toBe(Math.max(1, Math.min(4, cores)));
  expect(await page.evaluate(() => window.__demo.tileset.source)).toBe('memory');
  const stats = await waitForTilesetIdle(page);
  expect(stats.loaded).toBeGreaterThan(0);
  expect(stats.shown).toBeGreaterThan(0);
  expect(stats.triangles).toBeGreaterThan(100);
  await expectHud(s, stats);
  await expect(page.getByTestId('tileset-info').textContent()).resolves.toMatch(
    new RegExp(`dem\\.tif: .* ${expectedTiles} tiles .*tiled in ${tiled.workers} workers .*streamed from memory`),
  );
  await s.shot('tileset-5-geotiff');
  // Closer and at a finer error, the finer tiles come in, from memory too (from afar the root's
  // 4 m error is under a pixel).
  await page.getByTestId('tileset-error').fill('1');
  await page.evaluate(() => window.__demo.dolly(0.15));
  const fine = await waitForTilesetIdle(page);
  expect(fine.loaded).toBeGreaterThan(stats.loaded);
  expect(fine.shown).toBeGreaterThan(stats.shown);
  await page.getByTestId('tileset-error').fill('8');
  console.log(
    `GeoTIFF tiled in the page: ${tiled.tiles} tiles, ${tiled.triangles} triangles in ${tiled.workers} workers, ${tiled.ms.toFixed(0)} ms; ` +
      `streamed from memory: ${stats.loaded} loaded, ${stats.shown} shown, ${stats.triangles} triangles drawn at 8 px, ${fine.loaded} loaded, ${fine.shown} shown at 1 px and closer`,
  );
  return { tiled, stats };
}

/**
 * A damaged DEM given to the page: a GeoTIFF cut short is refused with a message naming it, and
 * a truncated PNG with the browser's own word; nothing is streamed, and the page goes on (the
 * caller loads something else next).
 */
export async function refusesDamagedDem(s, tiffBytes, pngBytes) {
  const { page } = s;
  await readyForFile(s);
  const status = () => s.text('status');
  await page
    .getByTestId('file-input')
    .setInputFiles({ name: 'cut.tif', mimeType: 'image/tiff', buffer: Buffer.from(tiffBytes) });
  await page.waitForFunction(
    () => document.querySelector('[data-testid=status]').textContent.startsWith('error'),
    null,
    { timeout: 60_000, polling: 100 },
  );
  const message = await page.getByTestId('message').textContent();
  expect(message).toMatch(
    /^cut\.tif could not be tiled: buildTiles: cut\.tif is truncated: (strip|tile) [\d,]+ of [\d,]+ ends at byte [\d,]+ but the file has [\d,]+ bytes$/,
  );
  expect(await page.getByTestId('message').isVisible()).toBe(true);
  expect(await page.evaluate(() => window.__demo.demTiled)).toBeNull();
  await s.shot('tileset-6-damaged-geotiff');
  const before = await s.builds();
  await page
    .getByTestId('file-input')
    .setInputFiles({ name: 'cut.png', mimeType: 'image/png', buffer: Buffer.from(pngBytes) });
  await page.waitForFunction(
    () =>
      /error/.test(document.querySelector('[data-testid=status]').textContent) &&
      /cut\.png/.test(document.querySelector('[data-testid=message]').textContent),
    null,
    { timeout: 60_000, polling: 100 },
  );
  expect(await s.builds()).toBe(before);
  expect(await status()).toMatch(/error/);
}

/** Mean saturation (max - min of R, G, B) of the canvas as it is on screen, from 0 to 1. */
async function colourfulness(page) {
  const png = PNG.sync.read(await page.getByTestId('canvas').screenshot());
  let sum = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
    sum += (Math.max(r, g, b) - Math.min(r, g, b)) / 255;
  }
  return sum / (png.data.length / 4);
}

/** Opens the bundled tileset from the sample picker and checks that it is framed, coloured and named alone. */
async function tilesetAfter(s, what) {
  const { page } = s;
  await page.evaluate(() => {
    window.__demo.tileset = null;
  });
  await page.getByTestId('sample-select').selectOption('tileset');
  await page.waitForFunction(() => window.__demo.tileset, null, { timeout: 120_000, polling: 100 });
  const stats = await waitForTilesetIdle(page);
  const view = await page.evaluate(() => window.__demo.tilesetView());
  // Framed: the whole bounding sphere in front of the camera, its centre near the middle of the view.
  expect(view.distance / view.radius).toBeGreaterThan(1);
  expect(view.distance / view.radius).toBeLessThan(4);
  expect(view.maxDistance).toBeGreaterThan(view.distance);
  expect(Math.abs(view.centre[0])).toBeLessThan(0.5);
  expect(Math.abs(view.centre[1])).toBeLessThan(0.5);
  expect(stats.shown).toBeGreaterThan(0);
  expect(stats.triangles).toBeGreaterThan(1000);
  // Coloured by height like the mesh mode (the box is checked), every tile.
  expect(view.materials).toBeGreaterThan(0);
  expect(view.coloured).toBe(view.materials);
  // The panel names the tileset only; the colour box works.
  for (const id of ['#mesh-info', '#errors-section', '#theory-section'])
    expect(await page.locator(id).isHidden()).toBe(true);
  expect(await page.getByTestId('surface-note').isHidden()).toBe(true);
  expect(await page.getByTestId('colour-toggle').isEnabled()).toBe(true);
  await expect(page.getByTestId('tileset-info').textContent()).resolves.toMatch(/2049 x 2049/);
  await s.shot(`after-${what}`);
  return { stats, view, colourfulness: await colourfulness(page) };
}

/**
 * The tileset mode looks like the mesh mode whatever was shown before: after fuji (a terrain) and
 * after Spot (a 3D model, whose orbit limits and panel notes used to stay), the bundled tileset is
 * framed, coloured by height, lit by the same lights, and the panel names only it; the "colour by
 * height" box turns its colours off and on. Returns the figures.
 */
export async function tilesetLooksLikeMeshMode(s) {
  const { page } = s;
  await page.goto(`${s.url}?test&sample=fuji`);
  await s.waitForBuild(0);
  const afterFuji = await tilesetAfter(s, 'fuji');
  await page.getByTestId('colour-toggle').uncheck();
  await page.waitForTimeout(500);
  expect(await page.evaluate(() => window.__demo.tilesetView().coloured)).toBe(0);
  const grey = await colourfulness(page);
  await s.shot('uncoloured');
  await page.getByTestId('colour-toggle').check();
  await page.waitForTimeout(500);
  expect(afterFuji.colourfulness).toBeGreaterThan(grey * 1.5);
  const builds = await s.builds();
  await page.getByTestId('sample-select').selectOption('spot');
  await s.waitForBuild(builds);
  const afterSpot = await tilesetAfter(s, 'spot');
  expect(afterSpot.colourfulness).toBeGreaterThan(grey * 1.5);
  console.log(
    `tileset mode: after fuji ${afterFuji.stats.shown} tiles shown, distance ${(afterFuji.view.distance / afterFuji.view.radius).toFixed(2)} radii, ` +
      `colourfulness ${afterFuji.colourfulness.toFixed(3)} (box unchecked ${grey.toFixed(3)}); after Spot ${afterSpot.stats.shown} shown, ` +
      `${(afterSpot.view.distance / afterSpot.view.radius).toFixed(2)} radii, colourfulness ${afterSpot.colourfulness.toFixed(3)}`,
  );
  return { afterFuji, afterSpot, grey };
}
