// Console output of the benchmark: a summary per dataset and level-by-level tables. The notes on a
// quality row are shared with docs/benchmarks.md (bench/doc/quality.mjs).

import { fmtInt, fmtMs, fmtErr, fmtRatio, fmtBytes } from './util.mjs';

function pad(cells, widths) {
  return cells.map((c, i) => String(c).padStart(widths[i])).join('  ');
}

function errCell(m) {
  if (!m) return '-';
  const notes = [];
  if (m.uncovered) notes.push(`${fmtInt(m.uncovered)} uncov`);
  if (m.notCCW) notes.push(`${fmtInt(m.notCCW)} cw`);
  return notes.length ? `${fmtErr(m.maxError)} (${notes.join(', ')})` : fmtErr(m.maxError);
}

function printRows(title, rows) {
  const head = ['level', 'ours tris', 'ours err', 'mopt lvl', 'mopt tris', 'mopt err', 'martini tris', 'martini err'];
  const widths = [5, 10, 24, 8, 10, 20, 12, 12];
  console.log(
    `${title}: max vertical error in metres against the input grid (uncov = grid points outside the mesh, cw = our triangles not counter-clockwise)`,
  );
  console.log(pad(head, widths));
  for (const r of rows) {
    console.log(
      pad(
        [
          r.level,
          r.ours ? fmtInt(r.ours.triangles) : '-',
          r.ours ? errCell(r.ours) : '-',
          r.meshopt.level,
          fmtInt(r.meshopt.triangles),
          errCell(r.meshopt),
          fmtInt(r.martini.triangles),
          errCell(r.martini),
        ],
        widths,
      ),
    );
  }
}

export function printDataset(result) {
  const { name, size, triangles, runs, ours, oursErrors, meshopt, martini, rows } = result;
  console.log(
    `\n== ${name}: ${size}x${size} grid, ${fmtInt(triangles)} triangles, cell ${result.cellSize} m; median of ${runs} runs ==`,
  );
  console.log(
    `meshopt  LOD chain ${fmtMs(meshopt.chainMs)} ms (${meshopt.levels.length - 1} simplify calls, ` +
      `down to ${fmtInt(meshopt.levels[meshopt.levels.length - 1].triangleCount)} triangles)`,
  );
  console.log(
    `martini  new Martini + createTile ${fmtMs(martini.buildMs)} ms (createTile alone ${fmtMs(martini.createTileMs)} ms)`,
  );
  for (const message of Object.values(oursErrors)) console.log(`ours: ${message}`);
  for (const o of Object.values(ours)) {
    console.log(
      `${o.label}: buildHierarchy ${fmtMs(o.buildMs)} ms (stats.buildMs ${fmtMs(o.stats.buildMs)}), ` +
        `${o.levelCount} levels, ${fmtInt(o.stats.dagNodes)} DAG nodes, all level(i) ${fmtMs(o.levelsMs)} ms, ` +
        `wasm memory ${fmtBytes(o.memoryBytes)}, heap peak ${fmtBytes(o.heapPeakBytes)}` +
        (o.peakBytesPerVertex === undefined ? '' : ` (${o.peakBytesPerVertex.toFixed(0)} B/vertex beyond the input)`) +
        `; ours/meshopt ${fmtRatio(o.buildMs, meshopt.chainMs)}, ` +
        `ours/martini ${fmtRatio(o.buildMs, martini.buildMs)}`,
    );
    if (o.shape) printShape(o.shape);
  }
  for (const [key, r] of Object.entries(rows)) printRows(ours[key]?.label ?? 'meshopt levels (ours not built)', r);
  if (result.quality) printQuality(ours[result.quality.variant].label, result.quality, triangles);
}

function printShape({ levels, dagNodesPerVertex, stepRatio }) {
  const step = stepRatio
    ? `successive triangle-count ratio min ${stepRatio.min.toFixed(2)} / median ${stepRatio.median.toFixed(2)} / max ${stepRatio.max.toFixed(2)}`
    : 'one level';
  console.log(`  ${levels} levels, DAG nodes / n ${dagNodesPerVertex.toFixed(2)}, ${step}`);
}

export function fmtX(r) {
  return r === undefined || r === null ? '-' : r.toFixed(2);
}

export function pct(share) {
  return `${+(share * 100).toFixed(1)}%`;
}

// What a row's numbers do not show: a tool that stopped short of the count or cut into the domain.
export function rowNotes(r) {
  const notes = [];
  for (const [name, m] of [
    ['delatin', r.delatin],
    ['meshopt', r.meshopt],
  ]) {
    if (!m) continue;
    if (Math.abs(m.triangles - r.triangles) > Math.max(2, 0.01 * r.triangles))
      notes.push(`${name} ${fmtInt(m.triangles)} tris`);
    if (m.uncovered) notes.push(`${name} ${fmtInt(m.uncovered)} uncov`);
  }
  if (r.ours.uncovered) notes.push(`ours ${fmtInt(r.ours.uncovered)} uncov`);
  return notes.join(', ');
}

function printQuality(label, quality, inputTriangles) {
  const { rows, summary, band } = quality;
  const inBand = (t) => t >= band.min * inputTriangles && t <= band.max * inputTriangles;
  console.log(
    `\nQuality of ${label} at equal triangle counts: measured |interpolated - true height| over every grid sample, metres`,
  );
  console.log(
    `(Martini read log-log between its two bracketing meshes; Delatin refined to the count, up to ${pct(band.max)} of the input; ` +
      `meshopt one simplify of the full grid; ratios are ours / theirs; * = in the summary band)`,
  );
  const head = [
    'level',
    'triangles',
    'ours max',
    'ours rms',
    'mart max',
    'mart rms',
    'max/mart',
    'del max',
    'max/del',
    'mopt max',
    'mopt rms',
    'rms/mopt',
    ' ',
  ];
  const widths = [6, 10, 9, 9, 9, 9, 8, 9, 8, 9, 9, 8, 0];
  console.log(pad(head, widths));
  for (const r of rows) {
    console.log(pad(qualityCells(r, inBand(r.triangles) ? '*' : ' '), widths).trimEnd());
  }
  console.log(summaryLine(summary, band));
}

/**
 * One level's cells of the quality table, for the console and docs/benchmarks.md alike: the level
 * with `mark` (in the summary's band or not), ours, Martini's, Delatin's and meshopt's errors and
 * the ratios, then the notes.
 */
export function qualityCells(r, mark) {
  return [
    `${r.level}${mark}`,
    fmtInt(r.triangles),
    fmtErr(r.ours.max),
    fmtErr(r.ours.rms),
    fmtErr(r.martini?.max),
    fmtErr(r.martini?.rms),
    fmtX(r.ratios.maxVsMartini),
    fmtErr(r.delatin?.max),
    fmtX(r.ratios.maxVsDelatin),
    fmtErr(r.meshopt?.max),
    fmtErr(r.meshopt?.rms),
    fmtX(r.ratios.rmsVsMeshopt),
    rowNotes(r),
  ];
}

function summaryLine({ levels, maxVsMartini, rmsVsMeshopt, maxVsDelatin }, band) {
  if (!levels.length) return `summary: no level holds ${pct(band.min)}-${pct(band.max)} of the input's triangles`;
  const part = (name, s) =>
    s ? `${name} worst ${s.worst.toFixed(2)} (geo mean ${s.geoMean.toFixed(2)})` : `${name} -`;
  return (
    `summary over levels ${levels[0]}-${levels[levels.length - 1]} (${levels.length} levels holding ${pct(band.min)}-${pct(band.max)} ` +
    `of the input's triangles): ${part('max/Martini', maxVsMartini)}, ${part('rms/meshopt', rmsVsMeshopt)}, ` +
    `${part('max/Delatin', maxVsDelatin)}`
  );
}
