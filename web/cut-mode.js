// The view's three modes: 'levels' (whole levels, the slider), 'view' (the view-dependent cut for the
// current camera, moved through the hierarchy on every camera step) and 'error' (the coarsest cut
// within an error bound). The cuts come from the worker that holds the hierarchy; this module turns
// the camera into a view in the mesh's coordinates, asks for cuts (coalesced, web/cut-requests.js),
// and shows them in the view and the HUD. "Freeze" keeps the eye of the cut on screen while the
// camera moves on, so the cut can be seen from elsewhere: fine near that eye, coarse far from it.
import * as THREE from 'three';
import { CutRequests } from './cut-requests.js';
import { levelForError } from './error-levels.js';
import { $, fmt, formatError } from './ui.js';

const CAMERA_SETTLE_MS = 250; // no camera change for this long: damping has ended

export class CutMode {
  /**
   * viewer: web/viewer.js. context(): { unit, errors (per level, or null), triangleCounts, level } of
   * the build on screen. onLevels(): levels mode again, show the current level. onShown(cut): a
   * cut is on screen ({ indices, triangleCount, vertexCount, maxError, mode, ms, roundTripMs }).
   */
  constructor({ viewer, context, onLevels, onShown }) {
    this.viewer = viewer;
    this.context = context;
    this.onLevels = onLevels;
    this.onShown = onShown;
    this.mode = 'levels';
    this.worker = null;
    this.requests = new CutRequests((answer, roundTripMs) => this.#show(answer, roundTripMs));
    this.lastViewChange = 0;
    this.frozenView = null; // while frozen: the view whose eye the cut keeps
    this.shownCount = 0;

    $('cut-mode').addEventListener('change', (e) => this.setMode(e.target.value));
    $('pixel-error').addEventListener('input', () => {
      $('pixel-error-value').textContent = `${this.pixelError} px`;
      this.#viewParameterChanged();
    });
    $('freeze-cut').addEventListener('change', (e) => {
      this.frozenView = e.target.checked ? this.#cameraView() : null;
      this.#viewParameterChanged();
    });
    $('cut-error-bound').addEventListener('input', () => this.#requestErrorCut());
    viewer.onCameraChange.push(() => this.viewChanged());
  }

  get pixelError() {
    return Number($('pixel-error').value);
  }

  /** Cuts come from `worker` (which holds the hierarchy on screen), or from nowhere (null). */
  attach(worker) {
    this.worker = worker;
    this.requests.attach(worker);
    $('cut-mode').disabled = !worker;
    if (!worker) {
      this.setMode('levels');
      return;
    }
    // A frozen eye belongs to the mesh it was frozen on.
    $('freeze-cut').checked = false;
    this.frozenView = null;
    this.#requestCut(); // a new hierarchy: the mode's cut through it
  }

  /** The per-level errors arrived: a first bound can be suggested now. */
  statsShown() {
    if (this.mode === 'error' && !$('cut-error-bound').value) {
      this.#suggestBound();
      this.#requestCut();
    }
  }

  setMode(mode) {
    if (mode !== 'levels' && !this.worker) mode = 'levels';
    const previous = this.mode;
    this.mode = mode;
    $('cut-mode').value = mode;
    $('level-slider').hidden = mode !== 'levels';
    $('pixel-error-row').hidden = mode !== 'view';
    $('cut-error-row').hidden = mode !== 'error';
    $('switch-figure').hidden = mode !== 'levels';
    $('cut-time-figure').hidden = mode === 'levels';
    $('hud-hint').hidden = mode !== 'levels';
    $('cut-note').hidden = mode === 'levels';
    if (previous === 'view' && mode !== 'view') this.worker?.postMessage({ type: 'release-cut' }); // ~90 B per vertex
    if (previous !== mode) this.requests.drop(); // an answer for the old mode is not shown
    if (mode === 'levels') {
      if (previous !== 'levels') this.onLevels();
      return;
    }
    if (previous !== mode) {
      for (const id of ['level-label', 'triangle-count', 'vertex-count', 'level-error', 'cut-time'])
        $(id).textContent = '\u2026';
      $('cut-note').textContent = '\u00a0';
    }
    if (mode === 'error' && !$('cut-error-bound').value) this.#suggestBound();
    this.#requestCut();
  }

  /** The camera, the viewport or the exaggeration changed (a frozen cut stays). */
  viewChanged() {
    this.lastViewChange = performance.now();
    if (this.mode === 'view' && !this.frozenView) this.#requestCut();
  }

  #viewParameterChanged() {
    this.lastViewChange = performance.now();
    if (this.mode === 'view') this.#requestCut();
  }

  /** The newest view has been answered and the camera has come to rest (for the browser test). */
  get settled() {
    return this.requests.idle && performance.now() - this.lastViewChange > CAMERA_SETTLE_MS;
  }

  /**
   * The camera as the library's view. The terrain group scales z by the exaggeration s, so the eye
   * in the mesh's coordinates has z / s. The tolerance should be in screen pixels of the view as
   * drawn, where a vertical error e shows as s e but the library measures e at the distance d_m of
   * the unscaled mesh, not at the drawn distance d_w. Along a level line of sight d_w = d_m, looking
   * straight down d_w = s d_m; so a tolerance of p / s never lets a drawn error exceed p pixels when
   * s >= 1 (and is exact for level sight lines, which are where a terrain's triangles are many),
   * while for s < 1 the drawn error is at most the measured one, and p itself is safe. Hence
   * p / max(s, 1).
   */
  #cameraView() {
    const { camera, terrain, renderer, exaggeration } = this.viewer;
    const eye = terrain.worldToLocal(camera.position.clone());
    // three's fov is vertical and in degrees; a zoomed perspective camera narrows it.
    const fovY = 2 * Math.atan(Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2) / camera.zoom);
    return {
      eye: [eye.x, eye.y, eye.z],
      fovY,
      viewportHeight: renderer.domElement.height, // device pixels: the canvas's drawing buffer
      pixelError: this.pixelError / Math.max(exaggeration, 1),
    };
  }

  /** The camera's view, or the frozen one (with the pixel error as it is now). */
  #viewRequest() {
    if (!this.frozenView) return this.#cameraView();
    return { ...this.frozenView, pixelError: this.pixelError / Math.max(this.viewer.exaggeration, 1) };
  }

  #requestCut() {
    if (this.mode === 'view') this.requests.request(this.#viewRequest());
    else if (this.mode === 'error') this.#requestErrorCut();
  }

  #requestErrorCut() {
    if (this.mode !== 'error') return;
    const bound = $('cut-error-bound').valueAsNumber;
    if (Number.isFinite(bound) && bound >= 0) this.requests.request({ maxError: bound });
  }

  /** A first bound for the error mode: the shown level's error, so the two can be compared. */
  #suggestBound() {
    const { errors, level } = this.context();
    if (!errors) return;
    const e = errors[level] > 0 ? errors[level] : errors[errors.length >> 1];
    if (e > 0) $('cut-error-bound').value = String(Number(e.toPrecision(2)));
  }

  #show(answer, roundTripMs) {
    if (this.mode === 'levels') return;
    if (answer.error) {
      $('cut-note').textContent = `no cut: ${answer.error}`;
      return;
    }
    const { unit, errors, triangleCounts } = this.context();
    this.viewer.showCut(answer.indices);
    this.shownCount++;
    $('level-label').textContent = 'mixed';
    $('triangle-count').textContent = fmt(answer.triangleCount);
    $('vertex-count').textContent = fmt(answer.vertexCount);
    $('level-error').textContent = formatError(answer.maxError, unit);
    $('cut-time').textContent = `${answer.ms.toFixed(1)} / ${roundTripMs.toFixed(0)} ms`;
    if (this.mode === 'view') {
      $('cut-note').textContent =
        `Every triangle within ${this.pixelError} px on screen` +
        (this.frozenView
          ? ' as seen from the frozen eye \u00b7 move away to see the detail around it'
          : `${answer.changed !== null ? ` \u00b7 ${fmt(answer.changed)} triangles changed` : ''} \u00b7 drag, right-drag and wheel: the detail follows the camera`);
    } else {
      const bound = $('cut-error-bound').valueAsNumber;
      const level = errors ? levelForError(errors, bound) : null;
      $('cut-note').textContent =
        `The coarsest cut within ${formatError(bound, unit)}` +
        (level === null
          ? ''
          : ` \u00b7 the coarsest whole level within it, level ${level}, has ${fmt(triangleCounts[level])} triangles`);
    }
    this.onShown({ ...answer, mode: this.mode, roundTripMs });
  }
}
