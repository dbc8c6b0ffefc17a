// DOM side of the page: element lookup, number formatting, the status line and progress bar, the
// error message box, and the "hierarchy vs theory" panel.

export const $ = (id) => document.getElementById(id);

const number = new Intl.NumberFormat('en-US');
export const fmt = (x) => (Number.isFinite(x) ? number.format(x) : '-');
export const fixed = (x, digits = 2) => (Number.isFinite(x) ? x.toFixed(digits) : '-');

const wholeNumber = new Intl.NumberFormat('en-US', { maximumFractionDigits: 0 });
const threeDigits = new Intl.NumberFormat('en-US', { maximumSignificantDigits: 3 });
/**
 * A vertical error for reading: three significant digits (whole numbers from 1000 up, where
 * rounding to three would hide metres), exactly "0" for the input level, then the unit if any.
 */
export function formatError(e, unit = '') {
  if (!Number.isFinite(e)) return '-';
  return `${(e >= 1000 ? wholeNumber : threeDigits).format(e)}${unit ? ` ${unit}` : ''}`;
}

export function setStatus(text, fraction = null, regions = null) {
  const status = $('status');
  status.textContent = text;
  status.className = 'status' + (text === 'ready' ? ' ready' : text.startsWith('error') ? ' error' : '');
  const bar = $('progress');
  bar.classList.toggle('done', fraction === null);
  if (fraction !== null) $('progress-fill').style.width = `${Math.round(fraction * 100)}%`;
  setWorkerProgress(regions);
}

// While a build runs in workers, one bar per worker: its region's triangles, against the largest
// region's when the bars first showed (each worker's share of the work still to do).
let regionScale = 0;
function setWorkerProgress(regions) {
  const box = $('worker-progress');
  box.hidden = !regions;
  if (!regions) {
    regionScale = 0;
    return;
  }
  regionScale = Math.max(regionScale, ...regions.map((r) => r.triangles));
  while (box.children.length < regions.length) box.appendChild(document.createElement('div'));
  while (box.children.length > regions.length) box.lastChild.remove();
  regions.forEach((r, i) => {
    const row = box.children[i];
    row.className = 'worker-bar';
    row.title = `worker ${i + 1}: ${r.triangles.toLocaleString()} triangles in its region`;
    row.style.setProperty('--share', `${Math.max(2, Math.round((100 * r.triangles) / regionScale))}%`);
    row.dataset.triangles = String(r.triangles);
  });
}

export function showMessage(html) {
  const box = $('message');
  box.hidden = !html;
  box.innerHTML = html || '';
}

export function escapeHtml(s) {
  return String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
}

export function sampleSizes(sample) {
  if (sample === 'fractal')
    return [
      [129, '129 x 129'],
      [257, '257 x 257'],
      [513, '513 x 513'],
      [1025, '1025 x 1025'],
      [2049, '2049 x 2049'],
    ];
  if (sample === 'random')
    return [
      [5000, '5,000 points'],
      [20000, '20,000 points'],
      [100000, '100,000 points'],
      [500000, '500,000 points'],
    ];
  return [];
}

export function defaultSize(sample) {
  return sample === 'fractal' ? 513 : sample === 'random' ? 20000 : null;
}

/** The figures next to the theory: levels vs log2(n/m), DAG size / n, build time. */
export function renderTheory(figures, stats) {
  const { n, m, mSource, levelCount } = figures;
  const log = Math.log2(n / Math.max(1, m));
  $('fig-n').textContent = fmt(n);
  $('fig-m-label').innerHTML = `${mSource} <i>m</i>`;
  $('fig-m').textContent = fmt(m);
  $('fig-levels').textContent = fmt(levelCount);
  $('fig-log').textContent = fixed(log, 2);
  $('fig-ratio').textContent = log > 0 ? fixed(levelCount / log, 2) : '-';
  $('fig-nodes').textContent = Number.isFinite(stats.dagNodes) ? fixed(stats.dagNodes / n, 2) : '-';
  $('fig-edges').textContent = Number.isFinite(stats.dagEdges) ? fixed(stats.dagEdges / n, 2) : '-';
  $('fig-memory').textContent = Number.isFinite(stats.memoryBytes)
    ? `${fixed(stats.memoryBytes / 2 ** 20, 1)} MiB`
    : '-';
  const ms = Number.isFinite(stats.buildMs) ? stats.buildMs : figures.wallMs;
  $('fig-build').textContent = ms >= 1000 ? `${fixed(ms / 1000, 2)} s` : `${fixed(ms, 0)} ms`;
}

/** Bars of vertices per level on a log scale; the shown level highlighted. */
export function renderChart(vertexCounts, current) {
  const svg = $('level-chart');
  const W = 280,
    H = 80,
    pad = 4;
  const top = Math.log10(Math.max(...vertexCounts, 10));
  const bottom = Math.max(0, Math.log10(Math.max(Math.min(...vertexCounts), 1)) - 0.3);
  const w = (W - pad * 2) / vertexCounts.length;
  svg.innerHTML = vertexCounts
    .map((c, i) => {
      const h = Math.max(2, ((Math.log10(Math.max(c, 1)) - bottom) / (top - bottom || 1)) * (H - pad * 2));
      return `<rect class="${i === current ? 'current' : ''}" x="${(pad + i * w + w * 0.12).toFixed(2)}" y="${(H - pad - h).toFixed(2)}" width="${(w * 0.76).toFixed(2)}" height="${h.toFixed(2)}"><title>level ${i}: ${fmt(c)} vertices</title></rect>`;
    })
    .join('');
}

export function highlightChart(current) {
  const rects = $('level-chart').children;
  for (let i = 0; i < rects.length; i++) rects[i].classList.toggle('current', i === current);
}
