// Console output of the benchmark: a summary per dataset and level-by-level tables.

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
  console.log(`${title}: max vertical error in metres against the input grid (uncov = grid points outside the mesh, cw = our triangles not counter-clockwise)`);
  console.log(pad(head, widths));
  for (const r of rows) {
    console.log(pad([
      r.level,
      r.ours ? fmtInt(r.ours.triangles) : '-',
      r.ours ? errCell(r.ours) : '-',
      r.meshopt.level,
      fmtInt(r.meshopt.triangles),
      errCell(r.meshopt),
      fmtInt(r.martini.triangles),
      errCell(r.martini),
    ], widths));
  }
}

export function printDataset(result) {
  const { name, size, triangles, runs, ours, oursErrors, meshopt, martini, rows } = result;
  console.log(`\n== ${name}: ${size}x${size} grid, ${fmtInt(triangles)} triangles, cell ${result.cellSize} m; median of ${runs} runs ==`);
  console.log(`meshopt  LOD chain ${fmtMs(meshopt.chainMs)} ms (${meshopt.levels.length - 1} simplify calls, ` +
    `down to ${fmtInt(meshopt.levels[meshopt.levels.length - 1].triangleCount)} triangles)`);
  console.log(`martini  new Martini + createTile ${fmtMs(martini.buildMs)} ms (createTile alone ${fmtMs(martini.createTileMs)} ms)`);
  for (const message of Object.values(oursErrors)) console.log(`ours: ${message}`);
  for (const o of Object.values(ours)) {
    console.log(`${o.label}: buildHierarchy ${fmtMs(o.buildMs)} ms (stats.buildMs ${fmtMs(o.stats.buildMs)}), ` +
      `${o.levelCount} levels, ${fmtInt(o.stats.dagNodes)} DAG nodes, all level(i) ${fmtMs(o.levelsMs)} ms, ` +
      `wasm memory ${fmtBytes(o.memoryBytes)}, heap peak ${fmtBytes(o.heapPeakBytes)}` +
      (o.peakBytesPerVertex === undefined ? '' : ` (${o.peakBytesPerVertex.toFixed(0)} B/vertex beyond the input)`) +
      `; ours/meshopt ${fmtRatio(o.buildMs, meshopt.chainMs)}, ` +
      `ours/martini ${fmtRatio(o.buildMs, martini.buildMs)}`);
  }
  for (const [key, r] of Object.entries(rows)) printRows(ours[key]?.label ?? 'meshopt levels (ours not built)', r);
}
