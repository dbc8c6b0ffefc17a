// The page in tileset mode (web/tileset-mode.js): the HUD shows the tileset's figures and its
// screen-space error slider instead of the mesh's level figures and controls, and the mesh-only
// controls (build, pins, cut modes, export) are off: they act on a mesh that is not on screen.
import { $, fmt } from './ui.js';

const MESH_ONLY = ['build-button', 'export-obj', 'export-glb', 'clear-pins', 'error-bound', 'exaggeration'];

export function showTilesetUi(on, info = '') {
  // The panel names the tileset only: the last mesh's line, its error chart and figures and the
  // surface-mode and repairs notes go, and the colour box works (web/tileset-look.js) whatever mesh
  // was shown before.
  for (const id of ['mesh-info', 'errors-section', 'theory-section']) $(id).hidden = on;
  if (on) {
    $('exaggeration-row').classList.add('off'); // the tiles keep their heights (a mesh sets it again)
    $('surface-note').hidden = true;
    $('repairs-note').hidden = true;
    $('colour').disabled = false;
    $('colour-label').classList.remove('off');
  }
  $('mesh-figures').hidden = on;
  $('mesh-controls').hidden = on;
  $('tileset-figures').hidden = !on;
  $('tileset-controls').hidden = !on;
  $('tileset-info').hidden = !on;
  $('tileset-info').textContent = info || '\u00a0';
  $('hud-hint').textContent = on
    ? 'drag to orbit \u00b7 right-drag to pan \u00b7 wheel to zoom \u00b7 tiles stream in for the view'
    : '\u2190 \u2192 step levels \u00b7 drag to orbit \u00b7 right-drag to pan \u00b7 wheel to zoom';
  for (const id of MESH_ONLY) $(id).disabled = on; // leaving starts a load, which sets build and bound again
}

export function renderTilesetStats({ loaded, shown, triangles, pending }) {
  $('tileset-tiles-loaded').textContent = fmt(loaded);
  $('tileset-tiles-shown').textContent = fmt(shown);
  $('tileset-triangles').textContent = fmt(triangles);
  $('tileset-pending').textContent = fmt(pending);
}
