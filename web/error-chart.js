// The "error vs triangles" chart: maximum vertical error against triangle count, log-log, as SVG.
// Two series: our levels (one point each; a click selects that level) and Martini's curve measured
// the same way (web/mesh/martini-curve.js). The shown level is ringed, with guides to both axes; in
// the cut modes the ring marks the cut on screen instead (levels mixed: it lies off the levels' line).
// An error of 0 (level 0 is the input itself) has no place on a log axis, so zeros get a row of
// their own under the axis break, labelled 0.

const W = 288,
  H = 196; // viewBox = CSS pixels in the 320 px panel, so text stays at its font size
const LEFT = 34,
  RIGHT = 8,
  TOP = 22,
  BOTTOM = 30;
const ZERO_ROW = 22; // height of the row for zero errors, between the log range and the x axis
const CHAR_WIDTH = 5.6; // of a 10 px digit, to keep tick labels inside the chart
const PICK_RADIUS = 12; // a click this close (in chart pixels) to one of our points selects it

const number = new Intl.NumberFormat('en-US');
const short = new Intl.NumberFormat('en-US', { maximumSignificantDigits: 3 });

/** 10^k as a short axis label: 1e-4, 0.001, 1, 100, 10k, 1M (float round-off can reach 1e-6). */
function decadeLabel(k) {
  if (k >= 6) return `${10 ** (k - 6)}M`;
  if (k >= 3) return `${10 ** (k - 3)}k`;
  if (k >= 0) return String(10 ** k);
  return k >= -3 ? (10 ** k).toFixed(-k) : `1e${k}`;
}

/** Whole decades [lo, hi] around the positive values, at least one decade wide. */
function decades(values) {
  const positive = values.filter((v) => v > 0);
  if (!positive.length) return [0, 1];
  const lo = Math.floor(Math.log10(Math.min(...positive)));
  const hi = Math.ceil(Math.log10(Math.max(...positive)));
  return [lo, Math.max(hi, lo + 1)];
}

const escapeXml = (s) =>
  String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);

export class ErrorChart {
  /** svg: an empty <svg>; onSelect(level) is called when one of our points is clicked. */
  constructor(svg, { onSelect }) {
    this.svg = svg;
    this.onSelect = onSelect;
    this.ours = null; // [{ level, triangles, error }]
    this.martini = null; // [{ threshold, triangles, maxError }] or null (hidden)
    this.unit = '';
    this.title = 'max vertical error'; // what the errors are: surface mode's are bounds in space
    this.current = 0;
    this.cut = null; // { triangles, error } of the cut on screen, or null when a level is shown
    this.scale = null; // { x(v), y(v) } of the last render
    svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
    svg.addEventListener('click', (event) => this.#click(event));
    this.render();
  }

  /**
   * Sets what is drawn. triangles: per level; errors: per level, or null while they are measured;
   * martini: measured points or null to hide the series; unit: of the errors ('' if none); title: what they are.
   */
  set({ triangles, errors, martini, unit, title }) {
    if (title !== undefined) this.title = title;
    if (triangles !== undefined) {
      this.ours = errors ? triangles.map((t, level) => ({ level, triangles: t, error: errors[level] })) : null;
    }
    if (martini !== undefined) this.martini = martini;
    if (unit !== undefined) this.unit = unit;
    this.render();
  }

  /** Rings level i; cheap, since it runs on every level switch. */
  setCurrent(i) {
    this.current = i;
    for (const dot of this.svg.querySelectorAll('circle.ours'))
      dot.classList.toggle('current', !this.cut && Number(dot.dataset.level) === i);
    this.#placeMarker();
  }

  /** Rings a cut ({ triangles, error }) instead of the current level; null: the level again. */
  setCut(point) {
    this.cut = point;
    this.setCurrent(this.current);
  }

  render() {
    const ours = (this.ours ?? []).filter((p) => p.triangles > 0 && Number.isFinite(p.error));
    const martini = (this.martini ?? []).filter((p) => p.triangles > 0 && Number.isFinite(p.maxError));
    if (!ours.length) {
      this.scale = null;
      this.svg.innerHTML = `<text class="empty" x="${W / 2}" y="${H / 2}" text-anchor="middle">${this.ours ? 'no errors to show' : 'measuring errors\u2026'}</text>`;
      return;
    }
    const [x0, x1] = decades([...ours, ...martini].map((p) => p.triangles));
    const [y0, y1] = decades([...ours.map((p) => p.error), ...martini.map((p) => p.maxError)]);
    const hasZero = [...ours.map((p) => p.error), ...martini.map((p) => p.maxError)].some((e) => e === 0);
    const left = LEFT,
      right = W - RIGHT,
      top = TOP,
      axis = H - BOTTOM;
    const logBottom = hasZero ? axis - ZERO_ROW : axis;
    const zeroY = axis - ZERO_ROW / 2 + 3;
    const x = (v) => left + ((Math.log10(v) - x0) / (x1 - x0)) * (right - left);
    const y = (v) => (v === 0 ? zeroY : logBottom - ((Math.log10(v) - y0) / (y1 - y0)) * (logBottom - top));
    this.scale = { x, y };

    const unit = this.unit ? ` ${escapeXml(this.unit)}` : '';
    const parts = [];
    // Decade grid and labels; labels thinned only when decades would crowd them.
    const xStep = Math.ceil((x1 - x0) / 7),
      yStep = Math.ceil((y1 - y0) / 7);
    for (let k = x0; k <= x1; k++) {
      parts.push(`<line class="grid" x1="${x(10 ** k)}" x2="${x(10 ** k)}" y1="${top}" y2="${axis}"/>`);
      if ((k - x0) % xStep) continue;
      const label = decadeLabel(k);
      const at = Math.min(x(10 ** k), W - 1 - (label.length * CHAR_WIDTH) / 2); // the last one may not fit centred
      parts.push(`<text class="tick" x="${at}" y="${axis + 12}" text-anchor="middle">${label}</text>`);
    }
    for (let k = y0; k <= y1; k++) {
      parts.push(`<line class="grid" x1="${left}" x2="${right}" y1="${y(10 ** k)}" y2="${y(10 ** k)}"/>`);
      if ((k - y0) % yStep === 0)
        parts.push(
          `<text class="tick" x="${left - 4}" y="${y(10 ** k) + 3.5}" text-anchor="end">${decadeLabel(k)}</text>`,
        );
    }
    if (hasZero) {
      parts.push(`<line class="break" x1="${left}" x2="${right}" y1="${logBottom + 5}" y2="${logBottom + 5}"/>`);
      parts.push(`<text class="tick" x="${left - 4}" y="${zeroY + 3.5}" text-anchor="end">0</text>`);
    }
    parts.push(`<path class="axis" d="M${left} ${top} V${axis} H${right}"/>`);
    parts.push(`<text class="title" x="2" y="11">${escapeXml(this.title)}${unit ? ` (${unit.trim()})` : ''}</text>`);
    parts.push(`<text class="title" x="${right}" y="${H - 3}" text-anchor="end">triangles</text>`);
    // Legend, top right: Martini only when it is shown.
    const legendY = 11;
    let lx = right;
    if (martini.length) {
      parts.push(`<text class="legend" x="${lx}" y="${legendY}" text-anchor="end">Martini</text>`);
      lx -= 44;
      parts.push(`<path class="martini-mark" d="${diamond(lx, legendY - 3.5)}"/>`);
      lx -= 14;
    }
    parts.push(`<text class="legend" x="${lx}" y="${legendY}" text-anchor="end">ours</text>`);
    parts.push(`<circle class="ours-mark" cx="${lx - 27}" cy="${legendY - 3.5}" r="3"/>`);

    // Lines join positive points only: a segment into the zero row would cross the axis break.
    const line = (points, value, cls) => {
      const sorted = points.filter((p) => value(p) > 0).sort((a, b) => a.triangles - b.triangles);
      if (sorted.length > 1)
        parts.push(
          `<polyline class="${cls}" points="${sorted.map((p) => `${x(p.triangles).toFixed(1)},${y(value(p)).toFixed(1)}`).join(' ')}"/>`,
        );
    };
    line(martini, (p) => p.maxError, 'martini-line');
    line(ours, (p) => p.error, 'ours-line');
    for (const p of martini) {
      parts.push(
        `<path class="martini" d="${diamond(x(p.triangles), y(p.maxError))}"><title>Martini, threshold ${short.format(p.threshold)}${unit}: ` +
          `${number.format(p.triangles)} triangles, max error ${short.format(p.maxError)}${unit}</title></path>`,
      );
    }
    parts.push('<g class="marker"><line class="guide gx"/><line class="guide gy"/><circle class="ring" r="6"/></g>');
    for (const p of ours) {
      parts.push(
        `<circle class="ours" data-level="${p.level}" cx="${x(p.triangles).toFixed(1)}" cy="${y(p.error).toFixed(1)}" r="3">` +
          `<title>level ${p.level}: ${number.format(p.triangles)} triangles, max error ${short.format(p.error)}${unit}</title></circle>`,
      );
    }
    this.svg.innerHTML = parts.join('');
    this.setCurrent(this.current);
  }

  #placeMarker() {
    const marker = this.svg.querySelector('.marker');
    if (!marker) return;
    const p = this.cut ?? this.ours?.[this.current];
    const shown = this.scale && p && p.triangles > 0 && Number.isFinite(p.error);
    marker.style.display = shown ? '' : 'none';
    marker.classList.toggle('cut', Boolean(this.cut));
    if (!shown) return;
    // A cut may lie beyond the levels' and Martini's range the axes were made for: kept inside.
    const clamp = (v, lo, hi) => Math.min(Math.max(v, lo), hi);
    const cx = clamp(this.scale.x(p.triangles), LEFT, W - RIGHT),
      cy = clamp(this.scale.y(p.error), TOP, H - BOTTOM);
    const set = (el, attrs) => {
      for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
    };
    set(marker.querySelector('.ring'), { cx, cy });
    set(marker.querySelector('.gx'), { x1: cx, x2: cx, y1: cy, y2: H - BOTTOM });
    set(marker.querySelector('.gy'), { x1: LEFT, x2: cx, y1: cy, y2: cy });
  }

  #click(event) {
    if (!this.scale || !this.ours) return;
    const direct = event.target.closest?.('circle.ours');
    if (direct) {
      this.onSelect(Number(direct.dataset.level));
      return;
    }
    // Otherwise the nearest of our points within reach, in chart coordinates.
    const m = this.svg.getScreenCTM();
    if (!m) return;
    const at = new DOMPoint(event.clientX, event.clientY).matrixTransform(m.inverse());
    let best = -1,
      bestD = PICK_RADIUS ** 2;
    for (const dot of this.svg.querySelectorAll('circle.ours')) {
      const d = (dot.cx.baseVal.value - at.x) ** 2 + (dot.cy.baseVal.value - at.y) ** 2;
      if (d < bestD) {
        bestD = d;
        best = Number(dot.dataset.level);
      }
    }
    if (best >= 0) this.onSelect(best);
  }
}

/** A diamond of half-width r centred on (cx, cy), Martini's marker. */
function diamond(cx, cy, r = 3.2) {
  return `M${cx.toFixed(1)} ${(cy - r).toFixed(1)}l${r} ${r}l${-r} ${r}l${-r} ${-r}z`;
}
