// A small log-log line plot written as SVG text, without dependencies, for the quality figures in
// docs/. Coordinates are rounded to 0.1 px and only decade grid lines are drawn, which keeps a
// plot of a few hundred points to a few kilobytes that a diff can still be read in.

const WIDTH = 680;
const HEIGHT = 460;
const MARGIN = { left: 72, right: 18, top: 34, bottom: 56 };
const NOTE_LINE = 14; // each line of notes under the title makes the plot this much taller
const FONT = 'font-family="Helvetica, Arial, sans-serif"';

function escapeXml(text) {
  return String(text).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
}

function round1(v) {
  return Math.round(v * 10) / 10;
}

/** The decades [lo, hi] (exponents of 10) that enclose every positive value, at least one wide. */
function decadeRange(values) {
  const logs = values.filter((v) => v > 0 && Number.isFinite(v)).map(Math.log10);
  if (!logs.length) return [0, 1];
  const lo = Math.floor(Math.min(...logs));
  const hi = Math.max(lo + 1, Math.ceil(Math.max(...logs)));
  return [lo, hi];
}

/** 10^k as a tick label people read without exponents: 0.01, 1, 100, 10k, 1M. */
function decadeLabel(k) {
  if (k < 0) return (10 ** k).toFixed(-k);
  if (k < 3) return String(10 ** k);
  const [suffix, scale] = k < 6 ? ['k', 3] : k < 9 ? ['M', 6] : ['G', 9];
  return `${10 ** (k - scale)}${suffix}`;
}

/** Maps a value to pixels along one logarithmic axis spanning decades [lo, hi]. */
function logScale([lo, hi], fromPx, toPx) {
  return (v) => fromPx + ((Math.log10(v) - lo) / (hi - lo)) * (toPx - fromPx);
}

// Decade grid lines with labels, and unlabelled minor ticks at 2..9 on the axis itself.
function axes(xRange, yRange, sx, sy, box) {
  const out = [];
  for (let k = xRange[0]; k <= xRange[1]; k++) {
    const x = round1(sx(10 ** k));
    out.push(`<line x1="${x}" y1="${box.top}" x2="${x}" y2="${box.bottom}" stroke="#ddd"/>`);
    out.push(`<text x="${x}" y="${box.bottom + 18}" text-anchor="middle">${decadeLabel(k)}</text>`);
    for (let m = 2; k < xRange[1] && m <= 9; m++) {
      const xm = round1(sx(m * 10 ** k));
      out.push(`<line x1="${xm}" y1="${box.bottom}" x2="${xm}" y2="${box.bottom - 4}" stroke="#888"/>`);
    }
  }
  for (let k = yRange[0]; k <= yRange[1]; k++) {
    const y = round1(sy(10 ** k));
    out.push(`<line x1="${box.left}" y1="${y}" x2="${box.right}" y2="${y}" stroke="#ddd"/>`);
    out.push(`<text x="${box.left - 6}" y="${y + 4}" text-anchor="end">${decadeLabel(k)}</text>`);
    for (let m = 2; k < yRange[1] && m <= 9; m++) {
      const ym = round1(sy(m * 10 ** k));
      out.push(`<line x1="${box.left}" y1="${ym}" x2="${box.left + 4}" y2="${ym}" stroke="#888"/>`);
    }
  }
  out.push(
    `<rect x="${box.left}" y="${box.top}" width="${box.right - box.left}" height="${box.bottom - box.top}" fill="none" stroke="#444"/>`,
  );
  return out;
}

// One series: a polyline through its points in x order, and small circles where `markers` is set.
function seriesPath(s, sx, sy) {
  const pts = s.points.filter(([x, y]) => x > 0 && y > 0).sort((a, b) => a[0] - b[0]);
  if (!pts.length) return [];
  const d = pts.map(([x, y], i) => `${i ? 'L' : 'M'}${round1(sx(x))} ${round1(sy(y))}`).join('');
  const dash = s.dash ? ` stroke-dasharray="${s.dash}"` : '';
  const out = [`<path d="${d}" fill="none" stroke="${s.color}" stroke-width="${s.width ?? 1.5}"${dash}/>`];
  if (s.markers) {
    out.push(`<g fill="${s.color}">`);
    for (const [x, y] of pts) out.push(`<circle cx="${round1(sx(x))}" cy="${round1(sy(y))}" r="2.5"/>`);
    out.push('</g>');
  }
  return out;
}

// The legend in the plot's bottom-left corner: error falls as triangles grow, so no curve gets there.
function legend(series, box) {
  const rowHeight = 18;
  const w = 22 + 7 * Math.max(...series.map((s) => s.name.length)) + 16;
  const h = rowHeight * series.length + 8;
  const x0 = box.left + 8,
    y0 = box.bottom - h - 8;
  const out = [`<rect x="${x0}" y="${y0}" width="${w}" height="${h}" fill="#fff" fill-opacity="0.9" stroke="#bbb"/>`];
  series.forEach((s, i) => {
    const y = y0 + 4 + rowHeight * (i + 0.5);
    const dash = s.dash ? ` stroke-dasharray="${s.dash}"` : '';
    out.push(
      `<line x1="${x0 + 8}" y1="${y}" x2="${x0 + 30}" y2="${y}" stroke="${s.color}" stroke-width="${s.width ?? 1.5}"${dash}/>`,
    );
    if (s.markers) out.push(`<circle cx="${x0 + 19}" cy="${y}" r="2.5" fill="${s.color}"/>`);
    out.push(`<text x="${x0 + 36}" y="${y + 4}">${escapeXml(s.name)}</text>`);
  });
  return out;
}

/**
 * A log-log plot as an SVG document.
 * @param {{ title: string, notes?: string[], xLabel: string, yLabel: string,
 *   series: { name: string, color: string, points: [number, number][], dash?: string,
 *             width?: number, markers?: boolean }[] }} spec
 *   points are [x, y]; those with x or y not positive (an exact mesh has error 0) are left out;
 *   `notes` are lines of small print under the title.
 * @returns {string}
 */
export function logLogSvg({ title, notes = [], xLabel, yLabel, series }) {
  const top = MARGIN.top + NOTE_LINE * notes.length;
  const height = HEIGHT + NOTE_LINE * notes.length;
  const box = { left: MARGIN.left, right: WIDTH - MARGIN.right, top, bottom: height - MARGIN.bottom };
  const all = series.flatMap((s) => s.points.filter(([x, y]) => x > 0 && y > 0));
  const xRange = decadeRange(all.map((p) => p[0]));
  const yRange = decadeRange(all.map((p) => p[1]));
  const sx = logScale(xRange, box.left, box.right);
  const sy = logScale(yRange, box.bottom, box.top);
  const midX = (box.left + box.right) / 2,
    midY = (box.top + box.bottom) / 2;
  return [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${WIDTH}" height="${height}" viewBox="0 0 ${WIDTH} ${height}" ${FONT} font-size="12">`,
    `<rect width="${WIDTH}" height="${height}" fill="#fff"/>`,
    `<text x="${midX}" y="20" text-anchor="middle" font-size="15" font-weight="bold">${escapeXml(title)}</text>`,
    ...notes.map(
      (line, i) =>
        `<text x="${midX}" y="${36 + NOTE_LINE * i}" text-anchor="middle" font-size="11" fill="#555">${escapeXml(line)}</text>`,
    ),
    ...axes(xRange, yRange, sx, sy, box),
    ...series.flatMap((s) => seriesPath(s, sx, sy)),
    ...legend(series, box),
    `<text x="${midX}" y="${height - 14}" text-anchor="middle" font-size="13">${escapeXml(xLabel)}</text>`,
    `<text transform="translate(18 ${midY}) rotate(-90)" text-anchor="middle" font-size="13">${escapeXml(yLabel)}</text>`,
    '</svg>',
    '',
  ].join('\n');
}
