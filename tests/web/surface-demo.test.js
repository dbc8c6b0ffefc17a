// Browser test of the demo page on 3D models (surface mode): the bunny, Spot and fandisk samples, a
// closed OBJ dropped on the page, a textured GLB. Each level's index buffer is read from the page
// (web/test-hooks.js) and checked here: pins in every level, and for meshes with UV seams, ids of
// the file's own (unwelded) vertices with their UVs as the file gives them.
// Run: node --experimental-vm-modules node_modules/.bin/jest tests/web -t surface
import { readFileSync, writeFileSync } from 'node:fs';
import { jest } from '@jest/globals';
import { PNG } from 'pngjs';
import { sphereObj, uvSphere, texturedGlb } from './mesh-writers.js';
import * as harness from './page-harness.js';
import * as checks from './demo-checks.js';

const { fixture, shots, typed } = harness;

let page = null;
let problems = [];

jest.setTimeout(10 * 60_000);

const session = harness.pageSession('surface', (started) => {
  ({ page, problems } = started);
});
const { text, count, builds, waitForBuild, shot } = session;
const hooks = (f, arg) => page.evaluate(f, arg);
const lastLevel = () => checks.lastLevel(page);
const levelIndices = async (i) => typed(await hooks((k) => window.__demo.levelIndices(k), i), Uint32Array);
const waitForStats = () => checks.waitForStats(page);

async function loadSample(name) {
  const before = await builds();
  await hooks(() => {
    window.__demo.maxError = null;
  });
  await page.getByTestId('sample-select').selectOption(name);
  await waitForBuild(before);
  await waitForStats();
}

/** Drops `body` on the view as a file called `name`, as a visitor's drag and drop would. */
async function drop(name, body, type) {
  const before = await builds();
  await hooks(() => {
    window.__demo.maxError = null;
  });
  await page.evaluate(
    ([fileName, bytes, mime]) => {
      const data = new DataTransfer();
      data.items.add(new File([Uint8Array.from(atob(bytes), (c) => c.charCodeAt(0))], fileName, { type: mime }));
      const target = document.getElementById('viewport');
      target.dispatchEvent(new DragEvent('dragover', { dataTransfer: data, bubbles: true, cancelable: true }));
      target.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
    },
    [name, Buffer.from(body).toString('base64'), type],
  );
  await waitForBuild(before);
  await waitForStats();
}

/** The page's vertex buffer: positions and UVs (Float32Array) as it draws them. */
async function vertexBuffer() {
  const attributes = await hooks(() => window.__demo.vertexAttributes());
  return {
    positions: typed(attributes.position, Float32Array),
    uvs: attributes.uv ? typed(attributes.uv, Float32Array) : null,
  };
}

/** The OBJ's face corners as "x,y,z|u,v" keys in float32, as the file gives them. */
function objCorners(source) {
  const v = [],
    vt = [],
    keys = new Set();
  for (const line of source.split('\n')) {
    const [kind, ...rest] = line.trim().split(/\s+/);
    if (kind === 'v') v.push(rest.slice(0, 3).map((x) => Math.fround(Number(x))));
    else if (kind === 'vt') vt.push(rest.slice(0, 2).map((x) => Math.fround(Number(x))));
    else if (kind === 'f') {
      for (const corner of rest) {
        const [a, b] = corner.split('/').map(Number);
        keys.add(`${v[a - 1].join(',')}|${vt[b - 1].join(',')}`);
      }
    }
  }
  return keys;
}

const vertexKey = (positions, uvs, i) =>
  `${positions[3 * i]},${positions[3 * i + 1]},${positions[3 * i + 2]}|${uvs[2 * i]},${uvs[2 * i + 1]}`;

/**
 * Checks each level of a mesh with UV seams against its vertex buffer: every id is one of the
 * buffer's vertices; every triangle's three corners lie in one UV chart of the input (connected
 * through shared vertex ids at level 0: a triangle named across a seam would join two charts'
 * copies); and levels use more ids than positions, so the index buffers name the unwelded copies.
 */
async function checkUnwelded(positions, vertexTotal) {
  const level0 = await levelIndices(0);
  const parent = Int32Array.from({ length: vertexTotal }, (_, i) => i);
  const find = (x) => {
    while (parent[x] !== x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (let t = 0; t < level0.length; t += 3) {
    parent[find(level0[t + 1])] = find(level0[t]);
    parent[find(level0[t + 2])] = find(level0[t]);
  }
  const last = await lastLevel();
  let seamCopies = 0;
  for (let level = 1; level <= last; level++) {
    const indices = await levelIndices(level);
    for (const v of indices) expect(v).toBeLessThan(vertexTotal);
    for (let t = 0; t < indices.length; t += 3) {
      const chart = find(indices[t]);
      if (find(indices[t + 1]) !== chart || find(indices[t + 2]) !== chart)
        throw new Error(`level ${level}, triangle ${t / 3} spans two UV charts`);
    }
    const ids = new Set(indices);
    const places = new Set([...ids].map((v) => `${positions[3 * v]},${positions[3 * v + 1]},${positions[3 * v + 2]}`));
    expect(places.size).toBe(hierarchyVertexCounts[level]); // the library's count: one per position
    if (ids.size > places.size) seamCopies++;
  }
  expect(seamCopies).toBe(last); // every level crosses seams, named by both sides' vertices
}
let hierarchyVertexCounts = [];

test('surface: the bunny sample builds in surface mode, with the planar-only parts off', () =>
  checks.bunnyInSurfaceMode(session));

test("surface: scrubbing the bunny's levels lowers the triangle count; the panel shows each level's error bound", async () => {
  const triangles = await hooks(() => window.__demo.levelTriangleCounts);
  const bounds = await hooks(() => window.__demo.maxError);
  const last = await lastLevel();
  expect(bounds).toHaveLength(last + 1);
  const slider = page.getByTestId('level-slider');
  let previous = Infinity;
  for (let level = 0; level <= last; level++) {
    await slider.fill(String(level));
    const shown = await count('triangle-count');
    expect(shown).toBe(triangles[level]);
    expect(shown).toBeLessThan(previous);
    previous = shown;
    // "<bound> (<share of the diagonal>%)", the bound rounded to three digits.
    const error = await text('level-error');
    if (level === 0) {
      expect(error).toBe('0');
      continue;
    }
    const [, value, share] = error.match(/^([\d.e-]+) \(([\d.]+)%\)$/);
    expect(Math.abs(Number(value) - bounds[level])).toBeLessThanOrEqual(0.005 * bounds[level]);
    expect(Number(share)).toBeGreaterThan(0);
    expect(Number(share)).toBeLessThan(100);
  }
  expect(previous).toBeLessThan(triangles[0] / 50);
  await page.getByTestId('wireframe-toggle').check();
  await slider.fill(String(Math.floor(last / 2)));
  await shot('2-bunny-mid-level-wireframe');
  await page.getByTestId('wireframe-toggle').uncheck();
});

test("surface: a click pins the bunny's nearest vertex, shift-click unpins; after a rebuild the pin is in every level", async () => {
  const slider = page.getByTestId('level-slider');
  await slider.fill('0');
  await page.getByTestId('clear-pins').click();
  const canvas = page.getByTestId('canvas');
  const box = await canvas.boundingBox();
  const at = { x: box.width / 2, y: box.height * 0.45 }; // the camera looks at the model's centre
  await canvas.click({ position: at });
  expect(await text('pin-count')).toBe('1');
  await canvas.click({ position: at, modifiers: ['Shift'] });
  expect(await text('pin-count')).toBe('0');
  await canvas.click({ position: at });
  await canvas.click({ position: { x: at.x - 60, y: at.y + 30 } });
  expect(await text('pin-count')).toBe('2');
  expect(await text('pin-check')).toMatch(/not built yet/);
  const before = await builds();
  await page.getByTestId('build-button').click();
  await waitForBuild(before);
  const pinned = await hooks(() => window.__demo.pinned);
  expect(pinned).toHaveLength(2);
  expect(await text('pin-check')).toMatch(/all 2 pinned vertices present in all \d+ levels/);
  const last = await lastLevel();
  for (let level = 0; level <= last; level++) {
    const ids = new Set(await levelIndices(level));
    for (const v of pinned) expect(ids.has(v)).toBe(true);
  }
  await slider.fill(String(last));
  await shot('3-bunny-pinned-coarsest');
});

test('surface: Spot shows its checker texture; every level names its own (unwelded) vertices, UVs as in the file', async () => {
  await loadSample('spot');
  expect(await hooks(() => window.__demo.look)).toEqual({ source: 'checker', textured: true });
  await expect(page.locator('#mesh-info').textContent()).resolves.toMatch(/Spot the cow.*surface mode.*2,930 vertices/);
  const { positions, uvs } = await vertexBuffer();
  expect(uvs).not.toBeNull();
  const total = positions.length / 3;
  // The page draws the file's vertices as the file has them: each one of its (v, vt) corners.
  const corners = objCorners(readFileSync(fixture('web-spot.obj'), 'utf8'));
  expect(total).toBe(corners.size);
  for (let i = 0; i < total; i++) expect(corners.has(vertexKey(positions, uvs, i))).toBe(true);
  hierarchyVertexCounts = [];
  const slider = page.getByTestId('level-slider');
  for (let level = 0; level <= (await lastLevel()); level++) {
    await slider.fill(String(level));
    hierarchyVertexCounts.push(await count('vertex-count'));
  }
  await checkUnwelded(positions, total);
  await slider.fill('0');
  await shot('4-spot-level-0');
  await slider.fill(String(await lastLevel()));
  await shot('4b-spot-coarsest');
  await page.getByTestId('wireframe-toggle').check();
  await shot('4c-spot-coarsest-wireframe');
  await page.getByTestId('wireframe-toggle').uncheck();
});

test('surface: fandisk builds down to a few triangles', async () => {
  await loadSample('fandisk');
  const triangles = await hooks(() => window.__demo.levelTriangleCounts);
  expect(triangles[0]).toBe(12_946);
  expect(triangles.at(-1)).toBeLessThan(100);
  await page.getByTestId('level-slider').fill(String(Math.floor(triangles.length / 2)));
  await shot('5-fandisk');
});

test('surface: a closed OBJ dropped on the page (not a height field) builds in surface mode', async () => {
  const { text: body, vertices } = sphereObj(4);
  await drop('dropped-sphere.obj', body, 'text/plain');
  await expect(page.locator('#mesh-info').textContent()).resolves.toMatch(/dropped-sphere\.obj.*surface mode/);
  expect(await hooks(() => window.__demo.lastBuild.mode)).toBe('surface');
  expect(await count('vertex-count')).toBe(vertices);
  const triangles = await hooks(() => window.__demo.levelTriangleCounts);
  expect(triangles.length).toBeGreaterThan(3);
  expect(triangles.at(-1)).toBeLessThan(triangles[0] / 4);
  await page.getByTestId('level-slider').fill(String(triangles.length - 1));
  await shot('6-dropped-sphere-coarsest');
});

test('surface: an OBJ with flipped duplicate triangles names its repairs and coarsens as a clean one', async () => {
  expect(await page.getByTestId('repairs-note').isHidden()).toBe(true); // the clean sphere before
  const { text: clean } = sphereObj(4);
  const faces = clean.split('\n').filter((line) => line.startsWith('f '));
  // Every tenth face again with the opposite winding, as a scan's duplicates come.
  const flipped = faces
    .filter((_, i) => i % 10 === 0)
    .map((line) => {
      const [, a, b, c] = line.split(/\s+/);
      return `f ${a} ${c} ${b}`;
    });
  await drop('flipped-duplicates.obj', `${clean}\n${flipped.join('\n')}\n`, 'text/plain');
  await expect(page.getByTestId('repairs-note').textContent()).resolves.toBe(
    `Repaired for the levels after the input: ${flipped.length} repeated triangles kept once.`,
  );
  const triangles = await hooks(() => window.__demo.levelTriangleCounts);
  expect(triangles[0]).toBe(faces.length + flipped.length);
  expect(triangles.at(-1)).toBeLessThan(faces.length / 4);
});

/** Drops a textured GLB of uvSphere(layout) and checks that the page draws it with the file's texture and UVs. */
async function dropTexturedGlobe(layout) {
  const png = new PNG({ width: 8, height: 8 });
  for (let i = 0; i < 64; i++)
    png.data.set(((i % 8) + (i >> 3)) % 2 ? [220, 50, 40, 255] : [245, 240, 230, 255], 4 * i);
  const sphere = uvSphere(layout, 8);
  const glb = texturedGlb(sphere, PNG.sync.write(png));
  writeFileSync(`${shots}textured-${layout}-globe.glb`, glb);
  await drop(`textured-${layout}-globe.glb`, glb, 'model/gltf-binary');
  expect(await hooks(() => window.__demo.lastBuild.mode)).toBe('surface');
  // The file's materials are read on the page while the worker builds: they may come just after.
  await page.waitForFunction(() => window.__demo.look?.source === 'file', null, { timeout: 30_000 });
  expect(await hooks(() => window.__demo.look)).toEqual({ source: 'file', textured: true });
  const { positions, uvs } = await vertexBuffer();
  const file = new Set();
  for (let i = 0; i < sphere.positions.length / 3; i++) file.add(vertexKey(sphere.positions, sphere.uvs, i));
  for (let i = 0; i < positions.length / 3; i++) expect(file.has(vertexKey(positions, uvs, i))).toBe(true);
  hierarchyVertexCounts = [];
  const slider = page.getByTestId('level-slider');
  for (let level = 0; level <= (await lastLevel()); level++) {
    await slider.fill(String(level));
    hierarchyVertexCounts.push(await count('vertex-count'));
  }
  expect(hierarchyVertexCounts.length).toBeGreaterThan(2);
  return { positions, uvs };
}

test('surface: a textured GLB keeps its own texture and UVs at every level', async () => {
  const { positions } = await dropTexturedGlobe('cube'); // six charts, seams between them
  await checkUnwelded(positions, positions.length / 3);
  await shot('7-textured-glb-coarsest');
});

// A chart that meets itself along a seam (a latitude-longitude sphere's wrap-round meridian, its
// poles' fans of split vertices): each side of the seam keeps its own copies (wasm/seams.js names
// a corner's copy by the sector between seam edges it lies in), so no triangle stretches across
// the texture.
test('surface: a GLB whose UV chart wraps round (one seam inside one chart) keeps its UVs', async () => {
  const { uvs } = await dropTexturedGlobe('latlong');
  for (let level = 0; level <= (await lastLevel()); level++) {
    const indices = await levelIndices(level);
    for (let t = 0; t < indices.length; t += 3) {
      const u = [0, 1, 2].map((k) => uvs[2 * indices[t + k]]);
      if (Math.max(...u) - Math.min(...u) >= 0.5)
        throw new Error(
          `level ${level}, triangle ${t / 3} spans the texture from u ${Math.min(...u)} to ${Math.max(...u)}`,
        );
    }
  }
});

test('surface: no console errors or page errors', () => {
  expect(problems).toEqual([]);
});
