// The demo page: wires the controls to the workers (which load meshes, build hierarchies and cut
// through them; web/build-workers.js) and to the viewer (which shows one level or one cut at a time,
// web/cut-mode.js), plus pinning and export. Terrains build in planar mode; 3D models (the bunny,
// Spot, fandisk, any mesh file that is not a height field) in surface mode, with their own look
// (web/surface-look.js) and a panel without the planar-only parts (web/surface-panel.js).
import * as THREE from 'three';
// The samples are files of the repository: Vite serves them (and copies them into a static build).
import fujiUrl from '../fixtures/fuji.png?url';
import bunnyUrl from '../fixtures/stanford-bunny.obj?url';
import spotUrl from '../fixtures/web-spot.obj?url';
import fandiskUrl from '../fixtures/fandisk.obj?url';
import { Viewer } from './viewer.js';
import { Pins } from './pins.js';
import { BuildWorkers } from './build-workers.js';
import { CutMode } from './cut-mode.js';
import { exportObj, exportGlb } from './exporters.js';
import { ErrorChart } from './error-chart.js';
import { levelForError } from './error-levels.js';
import { testHooks } from './test-hooks.js';
import { surfaceLook, gltfMaterials } from './surface-look.js';
import { setPanelMode, formatBound, showRepairs } from './surface-panel.js';
import { TilesetMode } from './tileset-mode.js';
import { tileDem, TILE_OPTIONS } from './tile-dem.js';
import { showTilesetUi, renderTilesetStats } from './tileset-panel.js';
import {
  $,
  fmt,
  formatError,
  setStatus,
  showMessage,
  escapeHtml,
  sampleSizes,
  defaultSize,
  renderTheory,
  renderChart,
  highlightChart,
} from './ui.js';

const viewer = new Viewer($('canvas'));
$('software-gl-note').hidden = !viewer.softwareRendering;
const pins = new Pins(viewer);
const errorChart = new ErrorChart($('error-chart'), { onSelect: (i) => showLevel(i) });
const workers = new BuildWorkers({ onMessage, onLost });

const state = {
  requestId: 0,
  busy: false, // a load or build is running
  built: null, // the last 'built' message: counts, stats, figures, presence, applied pins
  info: null,
  baseName: 'mesh',
  level: 0,
  appliedKey: '', // pins of the shown build, to tell "pending" pins apart
  loading: null, // the last load request: { kind: 'sample', name, size } or { kind: 'file', name, materials? }
  surface: false, // the mesh on screen is a 3D model (surface mode)
  diagonal: 0, // of its bounding box: surface errors are also shown as a share of it
  shownSource: null, // the source of the mesh on screen, for the pickers after a cancelled load
};

const cutMode = new CutMode({
  viewer,
  context: () => ({
    unit: state.info?.unit || '',
    errors: state.built?.stats?.maxError ?? null,
    triangleCounts: state.built?.levels.triangleCounts ?? [],
    level: state.level,
  }),
  onLevels: () => {
    errorChart.setCut(null);
    selectLevel(state.level);
  },
  onShown: (cut) => {
    pins.update(viewer.shownIndices());
    errorChart.setCut({ triangles: cut.triangleCount, error: cut.maxError });
    testHooks.cutShown(cut);
  },
});
const tilesetMode = new TilesetMode(viewer, {
  onStats: (stats) => {
    renderTilesetStats(stats);
    testHooks.tilesetDrawn(stats);
  },
});
testHooks.attach({ viewer, cutMode, workers, tilesetMode });

// ---- talking to the worker ----

function send(message, transfer = []) {
  message.id = ++state.requestId;
  workers.start(message, transfer);
  setBusy(true);
}

/** While a load or build runs: Build is off and Cancel is offered. */
function setBusy(busy) {
  state.busy = busy;
  $('build-button').disabled = busy || !workers.canRebuild;
  $('cancel-build').hidden = !busy;
}

const sampleUrls = Object.fromEntries(
  Object.entries({ fuji: fujiUrl, bunny: bunnyUrl, spot: spotUrl, fandisk: fandiskUrl }).map(([name, url]) => [
    name,
    new URL(url, location.href).href,
  ]),
);

/** materials: a promise of a glTF file's own materials (web/surface-look.js), or null. */
function loadSource(source, transfer = [], materials = null) {
  leaveTileset();
  state.loading = { kind: source.kind, name: source.name, size: source.size, materials };
  showMessage(null);
  setStatus(source.kind === 'file' ? `loading ${source.name}...` : 'loading...', 0);
  send({ type: 'load', source, sampleUrls }, transfer);
}

function build() {
  if (state.busy || !state.built || !workers.canRebuild) return;
  showMessage(null);
  setStatus('building...', 0.05);
  send({ type: 'build', pinned: pins.pinnedArray(), pinnedEdges: pins.edgeArray() });
}

function onMessage(data, from) {
  if (data.type === 'cut') {
    // from the current worker: it holds the hierarchy on screen
    cutMode.requests.receive(data);
    return;
  }
  if (data.id !== state.requestId) return; // a newer request superseded this one
  if (data.type === 'progress') {
    setStatus(data.text, data.fraction, data.regions);
    if (data.regions) testHooks.workersShown(data.regions.length);
  } else if (data.type === 'built') {
    workers.promote(); // its worker keeps the hierarchy for cuts; the previous one is ended
    setBusy(false);
    showBuilt(data);
    cutMode.attach(state.surface ? null : workers.current); // cuts are planar only: none are asked for
  } else if (data.type === 'stats') {
    if (!state.built) return;
    state.built.stats = data.stats;
    renderTheory(state.built.figures, data.stats);
    showRepairs(state.surface ? data.stats.repairs : null);
    if (cutMode.mode === 'levels') showLevelError(state.level);
    const errors = data.stats.maxError ?? null;
    errorChart.set({ triangles: state.built.levels.triangleCounts, errors });
    $('error-bound').disabled = !errors;
    testHooks.statsShown(data.stats);
    cutMode.statsShown();
  } else if (data.type === 'martini') {
    if (!state.built) return;
    errorChart.set({ martini: data.points });
    $('martini-note').textContent = data.points
      ? `Martini (@mapbox/martini): ${data.points.length} meshes, one per error threshold, from the same heights.`
      : data.note;
    testHooks.martiniShown(data.points);
  } else if (data.type === 'error' && from === 'builder') {
    workers.cancel(); // the builder has nothing to keep; the current worker still holds what is shown
    setBusy(false);
    restorePickers();
    setStatus('error');
    const [headline, ...rest] = data.message.split(' Details - ');
    showMessage(
      `<b>${escapeHtml(headline)}</b>${rest.length ? `<br><small>${escapeHtml(rest.join(' '))}</small>` : ''}` +
        (state.built ? '<br><small>The previous mesh is still shown.</small>' : ''),
    );
  }
}

/** A worker failed outside any request: it could not start (e.g. the wasm build is missing), or it crashed. */
function onLost(from, message) {
  if (from === 'builder') {
    // mid-load or mid-build: the shown mesh and its hierarchy are untouched
    setBusy(false);
    restorePickers();
    setStatus('error');
    showMessage(
      `<b>The worker failed:</b> ${escapeHtml(message)}` +
        (state.built ? '<br><small>The previous mesh is still shown; you can build again.</small>' : ''),
    );
    return;
  }
  // The worker holding the hierarchy: the levels stay on the page, cuts and rebuilds need a new load.
  cutMode.attach(null);
  setBusy(state.busy);
  showMessage(
    `<b>The worker holding the hierarchy failed:</b> ${escapeHtml(message)}` +
      '<br><small>The levels are still shown; load a mesh to build again.</small>',
  );
}

/** Cancel: the builder is ended; what is shown stays, with its hierarchy. */
function cancelBuild() {
  if (!workers.cancel()) return;
  state.requestId++; // nothing the ended request sent is wanted
  setBusy(false);
  restorePickers();
  showMessage(null);
  setStatus(state.built ? 'cancelled - the previous mesh is still shown' : 'cancelled');
}

/** A load or build still running is not wanted: the page turns to a tileset. */
function stopBuilder() {
  if (!workers.cancel()) return;
  state.requestId++;
  setBusy(false);
}

/** After a load that did not happen, the sample pickers name what is shown again. */
function restorePickers() {
  const shown = state.shownSource;
  if (!shown) return;
  if (shown.kind === 'file') {
    $('sample-select').value = 'file';
    $('size-row').hidden = true;
  } else {
    $('sample-select').value = shown.name;
    fillSizes(shown.name);
    if (shown.size) $('sample-size').value = String(shown.size);
  }
}

// ---- showing a build ----

function showBuilt(data) {
  const received = performance.timeOrigin + performance.now();
  if (data.mesh) {
    state.surface = data.mesh.info.mode === 'surface';
    viewer.setMesh(data.mesh.positions, state.surface ? surfaceOf(data.mesh) : null);
    state.diagonal = viewer.geometry.boundingBox.getSize(new THREE.Vector3()).length();
    pins.clear();
    state.info = data.mesh.info;
    state.baseName = (state.info.name || 'mesh')
      .replace(/\.[^.]+$/, '')
      .replace(/[^\w-]+/g, '-')
      .toLowerCase();
    $('mesh-info').textContent = `${state.info.name} - ${state.info.kind}, ${fmt(data.figures.n)} vertices`;
    state.level = 0;
    // Martini's curve belongs to the mesh: a rebuild with other pins gets it back from the worker's cache.
    errorChart.set({ martini: null, unit: state.info.unit || '', title: setPanelMode(state.surface) });
    $('martini-note').textContent = 'Martini: measuring\u2026';
    $('error-unit').textContent = state.info.unit || '';
    $('cut-error-unit').textContent = state.info.unit || '';
    $('error-bound').value = '';
    $('cut-error-bound').value = ''; // bounds are in the mesh's units
    state.shownSource = state.loading;
    if (state.loading?.kind === 'file') {
      // the picker names what is shown
      $('sample-select').value = 'file';
      $('size-row').hidden = true;
    }
  }
  state.built = data;
  data.stats = null; // arrives in a 'stats' message right after
  state.appliedKey = pinKey(data.pinned, data.pinnedEdges);
  viewer.setLevels(data.levels);
  pins.resetPicking();
  const last = data.levels.vertexCounts.length - 1;
  const slider = $('level-slider');
  slider.max = String(last);
  slider.disabled = false;
  state.level = Math.min(state.level, last);
  slider.value = String(state.level);
  renderTheory(data.figures, {});
  renderChart(data.levels.vertexCounts, state.level);
  errorChart.set({ triangles: data.levels.triangleCounts, errors: null }); // the errors come with the stats
  $('error-bound').disabled = true;
  $('error-bound-level').textContent = '\u00a0';
  if ($('wireframe').checked) viewer.setWireframe(true);
  selectLevel(state.level, false);
  updatePinText();
  setStatus('ready');
  testHooks.buildShown({
    triangleCounts: data.levels.triangleCounts,
    mode: state.surface ? 'surface' : 'planar',
    pinned: data.pinned,
    buildMs: data.figures.wallMs,
    extractMs: data.figures.extractMs,
    presenceMs: data.figures.presenceMs,
    handOverMs: received - data.postedAt,
    showMs: performance.timeOrigin + performance.now() - received,
  });
}

/**
 * A surface mesh for the viewer: the file's attributes, its up axis, and its look. A glTF file's own
 * materials are parsed on the page while the worker builds; if they come later than the build, the
 * model shows with the default look until then.
 */
function surfaceOf(mesh) {
  const look = surfaceLook(mesh);
  const pending = state.loading?.materials;
  pending?.then((materials) => {
    if (materials && state.info === mesh.info) {
      // still the mesh on screen
      viewer.setLook(surfaceLook(mesh, materials));
      testHooks.lookShown(viewer.surface);
    }
  });
  testHooks.lookShown(look);
  return { attributes: mesh.attributes, up: mesh.info.up, look };
}

/** Shows level i. timed: false for the first draw after a build (shader compile, buffer upload). */
function selectLevel(i, timed = true) {
  const { built } = state;
  if (!built) return;
  const t0 = performance.now();
  state.level = i;
  viewer.showLevel(i);
  pins.update(viewer.shownIndices());
  viewer.render(); // now, not on the next frame: the switch time below includes the draw submission
  $('level-label').textContent = `${i} / ${built.levels.vertexCounts.length - 1}`;
  $('triangle-count').textContent = fmt(built.levels.triangleCounts[i]);
  $('vertex-count').textContent = fmt(built.levels.vertexCounts[i]);
  showLevelError(i);
  highlightChart(i);
  errorChart.setCurrent(i);
  if (!timed) return;
  // CPU time of the switch (index swap, draw submission, labels, pin markers); the GPU finishes later.
  const ms = performance.now() - t0;
  testHooks.levelSwitched(ms);
  $('switch-time').textContent = `${ms.toFixed(1)} ms`;
}

/**
 * Level i's error as the build gave it (stats.maxError): on a terrain the exact max vertical error,
 * with the unit; on a 3D model a bound on the distance to the input, with its share of the diagonal.
 */
function showLevelError(i) {
  const stats = state.built.stats;
  $('level-error').textContent = stats ? levelErrorText(stats.maxError?.[i]) : '\u2026';
}

const levelErrorText = (e) => (state.surface ? formatBound(e, state.diagonal) : formatError(e, state.info?.unit));

/** Shows level i from a control other than the slider (chart, error bound): the slider follows. */
function showLevel(i) {
  if (!state.built) return;
  $('level-slider').value = String(i);
  if (cutMode.mode === 'levels') {
    selectLevel(i);
    return;
  }
  state.level = i;
  cutMode.setMode('levels'); // a level was asked for: levels mode, showing it
}

// An error bound shows the coarsest level within it, as h.levelForError would (web/error-levels.js).
$('error-bound').addEventListener('input', (e) => {
  const bound = e.target.valueAsNumber;
  const errors = state.built?.stats?.maxError;
  const out = $('error-bound-level');
  if (!errors || !Number.isFinite(bound) || bound < 0) {
    out.textContent = '\u00a0';
    return;
  }
  const level = levelForError(errors, bound);
  out.textContent =
    `\u2192 level ${level}: ${state.surface ? 'error bound' : 'max error'} ${levelErrorText(errors[level])}, ${fmt(state.built.levels.triangleCounts[level])} triangles` +
    (level === errors.length - 1 ? ' (the coarsest)' : '');
  showLevel(level);
});

// ---- pins ----

const pinKey = (vertices, edges) => `${[...vertices].sort((a, b) => a - b)}|${[...edges]}`;

function updatePinText() {
  $('pin-count').textContent = String(pins.count);
  const el = $('pin-check');
  const { built } = state;
  if (!built) return;
  if (pinKey(pins.pinnedArray(), pins.edgeArray()) !== state.appliedKey) {
    el.className = 'meta warn';
    el.textContent = `${pins.count} pinned, not built yet - press Build to apply.`;
    return;
  }
  const p = built.pinned.length,
    e = built.pinnedEdges.length / 2;
  if (!p) {
    el.className = 'meta';
    el.textContent = 'No pins in this build.';
    return;
  }
  const levels = built.presence.length;
  const bad = built.presence.findIndex((x) => x.vertices !== p || x.edges !== e);
  if (bad < 0) {
    el.className = 'meta good';
    el.textContent = `\u2713 all ${p} pinned vertices${e ? ` and ${e} pinned edge${e > 1 ? 's' : ''}` : ''} present in all ${levels} levels`;
  } else {
    el.className = 'meta warn';
    el.textContent = `level ${bad} has ${built.presence[bad].vertices}/${p} pinned vertices, ${built.presence[bad].edges}/${e} pinned edges`;
  }
}

function pointerNdc(event) {
  const r = viewer.canvas.getBoundingClientRect();
  return new THREE.Vector2(((event.clientX - r.left) / r.width) * 2 - 1, -((event.clientY - r.top) / r.height) * 2 + 1);
}

let down = null;
viewer.canvas.addEventListener('pointerdown', (e) => {
  down = { x: e.clientX, y: e.clientY };
});
viewer.canvas.addEventListener('click', (event) => {
  if (!state.built || !down || tilesetMode.active) return;
  if (Math.hypot(event.clientX - down.x, event.clientY - down.y) > 4) return; // that was an orbit drag
  const ndc = pointerNdc(event);
  const edgeMode = event.altKey || $('edge-mode').checked;
  // Pinned edges must be edges of the input, so edge picking always uses level 0. So does picking on a
  // cut: it has no picking structure of its own, and it is within a pixel or the bound of level 0.
  const hit = pins.hit(ndc, (edgeMode && !event.shiftKey) || cutMode.mode !== 'levels' ? 0 : state.level);
  if (!hit) return;
  if (event.shiftKey) {
    const v = nearestPinned(hit);
    if (v >= 0) pins.unpinVertex(v);
  } else if (edgeMode) {
    const [a, b] = pins.nearestEdge(hit);
    pins.pinEdge(a, b);
  } else {
    pins.pinVertex(pins.nearestVertex(hit));
  }
  pins.update(viewer.shownIndices());
  updatePinText();
});

/** Shift-click: the hit triangle's pinned corner, else the closest pin within a few marker radii. */
function nearestPinned(hit) {
  const corner = pins.nearestVertex(hit);
  if (pins.vertices.has(corner)) return corner;
  let best = -1,
    bestD = (viewer.markerRadius * 4) ** 2;
  const p = new THREE.Vector3();
  for (const v of pins.vertices) {
    const d = viewer.vertexWorld(v, p).distanceToSquared(hit.point);
    if (d < bestD) {
      bestD = d;
      best = v;
    }
  }
  return best;
}

$('clear-pins').addEventListener('click', () => {
  pins.clear();
  pins.update(state.built ? viewer.shownIndices() : null);
  updatePinText();
});
$('build-button').addEventListener('click', build);
$('cancel-build').addEventListener('click', cancelBuild);

// ---- mesh sources ----

function fillSizes(sample) {
  const sizes = sampleSizes(sample);
  $('size-row').hidden = sizes.length === 0;
  $('sample-size').innerHTML = sizes.map(([v, label]) => `<option value="${v}">${label}</option>`).join('');
  if (sizes.length) $('sample-size').value = String(defaultSize(sample));
}

function loadSample() {
  const name = $('sample-select').value;
  if (name === 'tileset') {
    // ?tileset=URL streams another tileset.json (yours, from `npx restricted-lod tiles`; another
    // origin must allow CORS) in place of the bundled one.
    const own = new URLSearchParams(location.search).get('tileset');
    if (own) openTileset({ url: new URL(own, document.baseURI).href }, `${own}, streamed by 3d-tiles-renderer`);
    else
      openTileset(
        { url: new URL('tileset/tileset.json', document.baseURI).href },
        'Generated 2049 x 2049 terrain (10 m cells), ' +
          '341 tiles of 128 cells, 3D Tiles built by scripts/demo-tileset.mjs and streamed by 3d-tiles-renderer',
      );
    return;
  }
  loadSource({ kind: 'sample', name, size: Number($('sample-size').value) || undefined });
}

// ---- tileset mode: a tileset streamed by 3d-tiles-renderer (web/tileset-mode.js) ----

let tiling = null; // the AbortController of a GeoTIFF being tiled

/** source: { url } of a tileset.json, or { files } of one in memory. */
async function openTileset(source, info) {
  stopBuilder();
  tiling?.abort(new Error('superseded'));
  tiling = null;
  showMessage(null);
  showTilesetUi(true, info);
  setStatus('streaming tileset...', 0.5);
  try {
    await tilesetMode.open(source);
    setStatus('ready');
    testHooks.tilesetOpened({ info, source: source.url ? 'url' : 'memory' });
  } catch (error) {
    setStatus('error');
    showMessage(`<b>The tileset did not load:</b> ${escapeHtml(error.message)}`);
  }
}

function leaveTileset() {
  tiling?.abort(new Error('superseded'));
  tiling = null;
  if (!tilesetMode.active && $('tileset-figures').hidden) return;
  tilesetMode.close();
  showTilesetUi(false);
}

/** A GeoTIFF: tiled in this page's workers (lod.buildTiles), then streamed from memory. */
async function tileGeoTiff(file) {
  leaveTileset();
  stopBuilder();
  const controller = new AbortController();
  tiling = controller;
  showMessage(null);
  setStatus(`tiling ${file.name}...`, 0);
  try {
    const result = await tileDem(file, {
      signal: controller.signal,
      onProgress: ({ done, total }) =>
        setStatus(`tiling ${file.name} in workers: ${done} / ${total} tiles`, done / Math.max(1, total)),
    });
    if (tiling !== controller) return;
    tiling = null;
    const { info, summary } = result;
    $('sample-select').value = 'file';
    testHooks.demTiled({
      name: file.name,
      tiles: summary.tiles,
      triangles: summary.triangles,
      workers: result.workers,
      ms: result.ms,
      files: result.files.size,
    });
    await openTileset(
      { files: result.files },
      `${file.name}: ${fmt(info.width)} x ${fmt(info.height)} samples, ${fmt(summary.tiles)} tiles of ` +
        `${TILE_OPTIONS.tileSize} cells (max error ${TILE_OPTIONS.maxError}), tiled in ${result.workers} workers in ${(result.ms / 1000).toFixed(1)} s, streamed from memory`,
    );
  } catch (error) {
    if (tiling !== controller) return;
    tiling = null;
    setStatus('error');
    showMessage(`<b>${escapeHtml(file.name)} could not be tiled:</b> ${escapeHtml(error.message)}`);
  }
}

$('sample-select').addEventListener('change', () => {
  fillSizes($('sample-select').value);
  loadSample();
});
$('sample-size').addEventListener('change', loadSample);

async function loadFile(file) {
  if (!file) return;
  if (/\.tiff?$/i.test(file.name)) {
    tileGeoTiff(file);
    return;
  }
  const buffer = await file.arrayBuffer();
  // The worker keeps a file's geometry only: the page reads a glTF's materials (textures) itself.
  const materials = /\.(gltf|glb)$/i.test(file.name) ? gltfMaterials(buffer.slice(0)) : null;
  loadSource({ kind: 'file', name: file.name, buffer }, [buffer], materials);
}
$('file-input').addEventListener('change', (e) => {
  loadFile(e.target.files[0]);
  e.target.value = ''; // the same file again should reload
});

const viewport = $('viewport');
viewport.addEventListener('dragover', (e) => {
  e.preventDefault();
  $('drop-hint').hidden = false;
});
viewport.addEventListener('dragleave', (e) => {
  if (e.target === viewport || !viewport.contains(e.relatedTarget)) $('drop-hint').hidden = true;
});
viewport.addEventListener('drop', (e) => {
  e.preventDefault();
  $('drop-hint').hidden = true;
  loadFile(e.dataTransfer.files[0]);
});

// ---- level scrubbing and view options ----

$('level-slider').addEventListener('input', (e) => selectLevel(Number(e.target.value)));

window.addEventListener('keydown', (e) => {
  // Controls that use arrows themselves (the slider steps itself) keep them; checkboxes and buttons don't.
  if (
    !state.built ||
    tilesetMode.active ||
    cutMode.mode !== 'levels' ||
    e.target.closest?.('input[type=range], input[type=text], input[type=number], select, textarea')
  )
    return;
  const step = { ArrowRight: 1, ArrowUp: 1, ArrowLeft: -1, ArrowDown: -1 }[e.key];
  if (!step) return;
  e.preventDefault();
  const next = Math.min(Math.max(state.level + step, 0), state.built.levels.vertexCounts.length - 1);
  if (next === state.level) return;
  $('level-slider').value = String(next);
  selectLevel(next);
});

$('wireframe').addEventListener('change', (e) => viewer.setWireframe(e.target.checked));
$('colour').addEventListener('change', (e) => {
  viewer.setColourByHeight(e.target.checked);
  tilesetMode.setColourByHeight(e.target.checked);
});
$('exaggeration').addEventListener('input', (e) => {
  const s = Number(e.target.value);
  $('exaggeration-value').textContent = `${s}\u00d7`;
  viewer.setExaggeration(s);
  if (state.built) pins.update(viewer.shownIndices());
  cutMode.viewChanged(); // the eye's height in the mesh and the pixel tolerance depend on it
});
$('tileset-error').addEventListener('input', (e) => {
  const pixels = Number(e.target.value);
  $('tileset-error-value').textContent = `${pixels} px`;
  tilesetMode.setErrorTarget(pixels);
});
$('export-obj').addEventListener('click', () => state.built && exportObj(viewer, state.baseName));
$('export-glb').addEventListener('click', () => state.built && exportGlb(viewer, state.baseName));

// ---- start: the embedded default, fuji, built right away (or the sample named by ?sample=) ----
const asked = new URLSearchParams(location.search).get('sample');
const first = [...$('sample-select').options].some((o) => o.value === asked && !o.disabled) ? asked : 'fuji';
$('sample-select').value = first;
fillSizes(first);
loadSample();
