// The panel's planar-only parts, switched with the kind of mesh on screen. A terrain (planar mode)
// has heights: vertical scale, colour by height, cuts through the hierarchy (view-dependent and
// error-bound; the library answers them in planar mode only) and Martini's comparison, and its
// errors are exact vertical maxima. A 3D model (surface mode) has none of these: those controls are
// disabled with a note, and its levels' errors are *bounds* on the distance from every input
// vertex to the level, in the model's units, shown also as a share of the bounding-box diagonal so
// that they read the same at any scale.
import { $ } from './ui.js';

const threeDigits = new Intl.NumberFormat('en-US', { maximumSignificantDigits: 3 });
const PLANAR = {
  errorsTitle: 'Error vs triangles',
  errorsHint:
    'Both series are exact: the largest height difference between mesh and input over every input vertex. ' +
    'Click a point to show its level; a bound shows the coarsest level within it.',
  errorLabel: 'max vertical error',
  chartTitle: 'max vertical error',
};
const SURFACE = {
  errorsTitle: 'Error bound vs triangles',
  errorsHint:
    'Our levels\u2019 error bounds: no input vertex is farther than this from the level\u2019s surface (computed ' +
    'by the build, in model units). Click a point to show its level; a bound shows the coarsest level within it.',
  errorLabel: 'error bound (% of diagonal)',
  chartTitle: 'error bound',
};

/** Sets the panel for a terrain (surface false) or a 3D model; returns the error chart's title. */
export function setPanelMode(surface) {
  const text = surface ? SURFACE : PLANAR;
  $('surface-note').hidden = !surface;
  for (const id of ['exaggeration', 'colour']) $(id).disabled = surface;
  $('exaggeration-row').classList.toggle('off', surface);
  $('colour-label').classList.toggle('off', surface);
  $('errors-title').textContent = text.errorsTitle;
  $('errors-hint').textContent = text.errorsHint;
  $('level-error-label').textContent = text.errorLabel;
  $('cut-mode').title = surface
    ? 'Cuts through the hierarchy need planar mode (a terrain); this model shows whole levels'
    : 'What the view shows: whole levels, or a cut through the hierarchy (levels mixed)';
  return text.chartTitle;
}

const count = (n, one, many) => `${n.toLocaleString('en-US')} ${n === 1 ? one : many}`;

/**
 * What the build worked round in a 3D model (stats.repairs), in a sentence, or '' for a clean one:
 * repeated triangles are kept once, the other defects stay as they are and their vertices never move.
 */
export function repairsText(repairs) {
  if (!repairs) return '';
  const {
    repeatedTriangles = 0,
    droppedTriangles = 0,
    cutEdges = 0,
    splitVertices = 0,
    zeroAreaTriangles = 0,
  } = repairs;
  const left = [];
  if (repeatedTriangles) left.push(`${count(repeatedTriangles, 'repeated triangle', 'repeated triangles')} kept once`);
  if (droppedTriangles) left.push(`${count(droppedTriangles, 'triangle', 'triangles')} naming a vertex twice left out`);
  const kept = [];
  if (cutEdges) kept.push(count(cutEdges, 'non-manifold edge', 'non-manifold edges'));
  if (splitVertices) kept.push(count(splitVertices, 'non-manifold vertex', 'non-manifold vertices'));
  if (zeroAreaTriangles) kept.push(count(zeroAreaTriangles, 'zero-area triangle', 'zero-area triangles'));
  if (kept.length) left.push(`${kept.join(', ')} kept as they are (their vertices never move)`);
  return left.length ? `Repaired for the levels after the input: ${left.join('; ')}.` : '';
}

/** Shows repairsText(repairs) under the surface note, or hides it. */
export function showRepairs(repairs) {
  const text = repairsText(repairs);
  $('repairs-note').textContent = text;
  $('repairs-note').hidden = !text;
}

/** A surface level's error bound: "0.0123 (0.52%)", the share of the bounding-box diagonal. */
export function formatBound(e, diagonal) {
  if (!Number.isFinite(e)) return '-';
  if (e === 0) return '0';
  const share = diagonal > 0 ? ` (${threeDigits.format((100 * e) / diagonal)}%)` : '';
  return `${threeDigits.format(e)}${share}`;
}
