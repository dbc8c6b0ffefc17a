// What the browser test (tests/web/demo.test.js) reads from the page, kept apart so that the app's
// code holds no test logic: how many builds have been shown, where their time went, the CPU
// time of each level switch, the error figures the page works from, the cuts shown in the cut modes,
// the look of a surface-mode mesh and its vertex buffer, and two drivers: an orbit of the camera that measures frames per second, and a simulated crash of
// the build worker. Published as window.__demo only when the page's URL has ?test (the test opens it
// so; it is handy in the console too).
import * as THREE from 'three';

const enabled = new URLSearchParams(location.search).has('test');
const hooks = {
  builds: 0,
  lastBuild: null,
  pinned: null,
  levelTriangleCounts: null,
  switchTimes: [],
  maxError: null,
  martini: null,
  look: null, // a surface mesh's look: { source: 'file' | 'checker' | 'plain', textured }
  cuts: [], // per cut shown: { mode, triangleCount, vertexCount, maxError, ms (cut.update or extract in the worker), roundTripMs }
  orbitResult: null,
  // tileset mode: the tileset opened, the last draw's figures (web/tileset-mode.js), draws so far,
  // and a GeoTIFF tiled in the page
  tileset: null,
  tilesetStats: null,
  tilesetDraws: 0,
  demTiled: null,
};
let app = null; // { viewer, cutMode, workers }
if (enabled) window.__demo = hooks;

const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted.length ? sorted[sorted.length >> 1] : NaN;
};

/**
 * Turns the camera about the vertical axis through the orbit target by `degrees` over `ms`, one step
 * per animation frame (the viewer's own frame loop sees the camera move, draws, and the view mode
 * asks for a cut). Resolves with { fps, frames, seconds, cuts, medianCutMs, medianRoundTripMs,
 * triangles: [min, max] }, also kept as orbitResult. With meshHidden the mesh is not drawn: the
 * frame rate of an empty scene on the same canvas and renderer, the ceiling the machine's WebGL
 * (software GL, headless) puts on any frame rate of the page.
 */
hooks.orbit = (ms = 4000, degrees = 90, { meshHidden = false } = {}) =>
  new Promise((resolve) => {
    const { camera, controls } = app.viewer;
    const terrain = app.viewer.terrain;
    const wasVisible = terrain.visible;
    if (meshHidden) terrain.visible = false;
    const axis = new THREE.Vector3(0, 0, 1);
    const offset = new THREE.Vector3();
    const firstCut = hooks.cuts.length;
    let frames = 0,
      turned = 0;
    const t0 = performance.now();
    const step = (now) => {
      const t = Math.min((now - t0) / ms, 1);
      const angle = THREE.MathUtils.degToRad(degrees) * t - turned;
      turned += angle;
      offset.copy(camera.position).sub(controls.target).applyAxisAngle(axis, angle);
      camera.position.copy(controls.target).add(offset);
      camera.lookAt(controls.target);
      frames++;
      if (t < 1) {
        requestAnimationFrame(step);
        return;
      }
      const seconds = (performance.now() - t0) / 1000;
      terrain.visible = wasVisible;
      const cuts = hooks.cuts.slice(firstCut);
      const triangles = cuts.map((c) => c.triangleCount);
      hooks.orbitResult = {
        fps: frames / seconds,
        frames,
        seconds,
        cuts: cuts.length,
        medianCutMs: median(cuts.map((c) => c.ms)),
        medianRoundTripMs: median(cuts.map((c) => c.roundTripMs)),
        triangles: [Math.min(...triangles), Math.max(...triangles)],
      };
      resolve(hooks.orbitResult);
    };
    requestAnimationFrame(step);
  });

/** The tileset mode's renderer has nothing queued, downloading or parsing. */
hooks.tilesetIdle = () => Boolean(app?.tilesetMode.active && hooks.tilesetStats && hooks.tilesetStats.pending === 0);

/**
 * Where the tileset mode's camera stands against the tileset: { radius of its bounding sphere,
 * distance of the camera from the sphere's centre, centre in normalised device coordinates,
 * maxDistance of the orbit, coloured: tile materials with vertex colours / all of them }.
 */
hooks.tilesetView = () => {
  const { camera, controls } = app.viewer;
  const tiles = app.tilesetMode.tiles;
  const sphere = new THREE.Sphere();
  if (!tiles?.getBoundingSphere(sphere)) return null;
  sphere.applyMatrix4(tiles.group.matrixWorld);
  const ndc = sphere.center.clone().project(camera);
  const materials = [...(app.tilesetMode.look?.materials ?? [])];
  return {
    radius: sphere.radius,
    distance: camera.position.distanceTo(sphere.center),
    centre: [ndc.x, ndc.y, ndc.z],
    maxDistance: controls.maxDistance,
    coloured: materials.filter((m) => m.vertexColors).length,
    materials: materials.length,
  };
};

/** Moves the camera to `factor` times its distance from the orbit target (a zoom without the wheel). */
hooks.dolly = (factor) => {
  const { camera, controls } = app.viewer;
  camera.position.sub(controls.target).multiplyScalar(factor).add(controls.target);
  controls.update();
  app.viewer.requestRender();
  return camera.position.distanceTo(controls.target);
};

/** The view mode has answered the newest camera, which has come to rest. */
hooks.cutSettled = () => Boolean(app?.cutMode.settled);

/** Base64 of a typed array's bytes, to carry large arrays out of the page cheaply. */
function base64(array) {
  const bytes = new Uint8Array(array.buffer, array.byteOffset, array.byteLength);
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

/** The mesh on screen for an outside validator: positions (float32), level 0 and shown indices (uint32), base64. */
hooks.shownMesh = () => {
  const { viewer } = app;
  return {
    positions: base64(viewer.geometry.attributes.position.array),
    level0: base64(viewer.levelIndices(0)),
    shown: base64(viewer.shownIndices()),
  };
};

/** Level i's index buffer as the page holds it (uint32, base64): ids into the vertex buffer on screen. */
hooks.levelIndices = (i) => base64(app.viewer.levelIndices(i));

/** The vertex buffer's attributes on screen (float32, base64), by name: position, uv, normal, ... */
hooks.vertexAttributes = () =>
  Object.fromEntries(Object.entries(app.viewer.geometry.attributes).map(([name, a]) => [name, base64(a.array)]));

/** The camera as a visitor first sees the mesh (the viewer's framing). */
hooks.frameCamera = () => app.viewer.frame();

/**
 * Ends the damped glide after a drag at once (the rest of it applied in one step). The damping
 * decays per frame, and at the frame rate of software GL it would go on for tens of seconds.
 */
hooks.stopCamera = () => {
  const { controls } = app.viewer;
  controls.enableDamping = false;
  controls.update();
  controls.enableDamping = true;
};

/** The camera's distance to its orbit target, in world units. */
hooks.cameraDistance = () => app.viewer.camera.position.distanceTo(app.viewer.controls.target);

/**
 * Ends the build worker as a crash would: terminated, then (unless `silently`) the error event the
 * browser fires for a worker that failed. Silently, the page is not told: only Cancel can tell it.
 * False when no build is running.
 */
hooks.killBuildWorker = ({ silently = false } = {}) => {
  const worker = app.workers.builder;
  if (!worker) return false;
  worker.terminate();
  if (!silently) worker.dispatchEvent(new ErrorEvent('error', { message: 'simulated crash', cancelable: true }));
  return true;
};

export const testHooks = {
  /** The page's parts the drivers above use. */
  attach(parts) {
    app = parts;
  },
  /** A build is shown; `timing` says where its time went (build, extraction, hand-over, drawing) and its mode. */
  buildShown({ triangleCounts, pinned, ...timing }) {
    hooks.builds++;
    hooks.lastBuild = timing;
    hooks.pinned = [...pinned]; // the vertex ids the build kept, as ids of the vertex buffer on screen
    hooks.levelTriangleCounts = [...triangleCounts];
  },
  /** The build's stats arrived: the per-level max errors the page shows and picks levels by. */
  statsShown(stats) {
    hooks.maxError = stats.maxError ? [...stats.maxError] : null;
  },
  /** Martini's measured points arrived (null: not shown for this mesh). */
  martiniShown(points) {
    hooks.martini = points ? points.map((p) => ({ ...p })) : null;
  },
  /** A surface mesh's look is on screen (web/surface-look.js). */
  lookShown({ source, textured }) {
    hooks.look = { source, textured };
  },
  /** A level switch took `ms` of CPU time. */
  levelSwitched(ms) {
    if (enabled) hooks.switchTimes.push(ms);
  },
  /** A build's round ran in `count` workers, each shown by its own bar. */
  workersShown(count) {
    hooks.mostWorkersShown = Math.max(hooks.mostWorkersShown ?? 0, count);
  },
  /** A tileset's root is loaded and framed. */
  tilesetOpened(tileset) {
    hooks.tileset = tileset;
  },
  /** A draw in tileset mode: { loaded, shown, triangles, pending, errorTarget }. */
  tilesetDrawn(stats) {
    hooks.tilesetStats = { ...stats };
    hooks.tilesetDraws++;
  },
  /** A GeoTIFF was tiled in the page: { name, tiles, triangles, workers, ms, files }. */
  demTiled(result) {
    hooks.demTiled = { ...result };
  },
  /** A cut is on screen. */
  cutShown({ mode, triangleCount, vertexCount, maxError, ms, roundTripMs }) {
    if (enabled) hooks.cuts.push({ mode, triangleCount, vertexCount, maxError, ms, roundTripMs });
  },
};
