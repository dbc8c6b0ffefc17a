// Quality at equal triangle counts: each of our levels against Martini, Delatin and meshoptimizer
// refined or simplified to the same number of triangles T.
//
// One metric for every tool: |interpolated height - true height| at every grid sample
// (lib/mesh-error.js), its maximum and its root mean square. No tool's own error estimate is used:
// Martini's thresholds bound errors in its own triangle tree and meshopt returns a relative 3D
// distance; measuring every mesh the same way also keeps one conversion bug from favouring a tool.
//
//   Martini cannot be asked for T triangles, only for an error bound: its meshes over a dense
//     ladder of bounds give a curve (triangles, max, rms), read log-log between the two meshes
//     that bracket T.
//   Delatin adds one point per refine() and never removes one, so a single refinement run per
//     dataset passes every target count in increasing order; a snapshot is taken at each.
//   meshoptimizer: one simplify() of the full grid per target (not its LOD chain, which would
//     carry the errors of the previous levels into each one).

import Delatin from 'delatin';
import { MeshoptSimplifier } from 'meshoptimizer';
import { verticalErrorStats } from '../lib/mesh-error.js';
import { gridCoordsToPositions, martiniMeshPositions, martiniThresholds } from './martini.mjs';
import { fmtInt, median, nowMs } from './util.mjs';
import { logLogSvg } from './plot.mjs';

// Levels holding these shares of the input's triangles make the summary: the range a level of
// detail is used in (below it a few hundred triangles are left for the whole terrain, above it
// the mesh is nearly the grid). Delatin is refined only up to the upper end.
export const BAND = { min: 0.002, max: 0.25 };

// Successive Martini bounds differ by this factor: about that ratio between successive triangle
// counts too, dense enough that reading between two meshes adds little error of its own.
const MARTINI_LADDER_RATIO = 1.1;
// The ladder stops descending once Martini keeps this share of the full grid (our level 1 has
// about 80%);
// the full grid itself (error 0) is the last point.
const MARTINI_LADDER_TOP = 0.98;
// At most this many meshes are added to fill the ladder's gaps.
const MARTINI_MAX_FILL = 200;

const NO_ERROR_LIMIT = 1e9; // meshopt: relative to the mesh extent, so only the count limits it
const PROGRESS_EVERY_MS = 10000;

/** A reporter that logs at most every PROGRESS_EVERY_MS: long stages show they are alive. */
function throttled(log) {
  let last = nowMs();
  return (message) => {
    if (nowMs() - last < PROGRESS_EVERY_MS) return;
    last = nowMs();
    log(typeof message === 'function' ? message() : message);
  };
}

/** The measured error of one mesh: { triangles, max, rms, uncovered }. */
function measure(grid, positions, indices) {
  const s = verticalErrorStats(grid, positions, indices);
  return { triangles: indices.length / 3, max: s.max, rms: s.rms, uncovered: s.uncovered };
}

/** The index of the largest threshold <= bound: getMesh(bound) is getMesh(thresholds[k]). */
function thresholdIndex(thresholds, bound) {
  let lo = 0,
    hi = thresholds.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (thresholds[mid] <= bound) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/**
 * Martini's quality curve: measured (triangles, max, rms) of its meshes for a geometric ladder of
 * error bounds, from the largest tile error (2 triangles) down until the mesh is almost the full
 * grid, plus the full grid; then gaps where the count jumps by more than the ladder ratio are
 * bisected over the distinct thresholds between them (each distinct threshold changes the mesh,
 * since Martini's errors grow towards the root). Sorted by triangle count.
 */
export function martiniCurve(tile, grid) {
  const thresholds = martiniThresholds(tile); // [-1 (full grid), ascending distinct errors]
  const fullTriangles = 2 * (grid.width - 1) * (grid.height - 1);
  const byIndex = new Map();
  const at = (k) => {
    if (!byIndex.has(k)) {
      const mm = martiniMeshPositions(tile.getMesh(thresholds[k]), grid);
      byIndex.set(k, { k, bound: thresholds[k], ...measure(grid, mm.positions, mm.indices) });
    }
    return byIndex.get(k);
  };
  for (let bound = thresholds[thresholds.length - 1]; bound > 0; bound /= MARTINI_LADDER_RATIO) {
    if (at(thresholdIndex(thresholds, bound)).triangles >= MARTINI_LADDER_TOP * fullTriangles) break;
  }
  at(0);

  for (let extra = 0; extra < MARTINI_MAX_FILL; extra++) {
    const points = [...byIndex.values()].sort((a, b) => b.k - a.k); // fewest triangles first
    const gap = points.findIndex(
      (p, i) => i > 0 && points[i - 1].k - p.k > 1 && p.triangles > MARTINI_LADDER_RATIO * points[i - 1].triangles,
    );
    if (gap < 0) break;
    at((points[gap - 1].k + points[gap].k) >> 1);
  }
  return [...byIndex.values()].sort((a, b) => a.triangles - b.triangles);
}

// Log-log interpolation needs positive values; a zero end (the full grid) falls back to linear.
function lerpLogLog(t0, v0, t1, v1, t) {
  if (t1 === t0) return v0;
  if (v0 > 0 && v1 > 0) {
    const f = (Math.log(t) - Math.log(t0)) / (Math.log(t1) - Math.log(t0));
    return Math.exp(Math.log(v0) + f * (Math.log(v1) - Math.log(v0)));
  }
  return v0 + ((t - t0) / (t1 - t0)) * (v1 - v0);
}

/**
 * The curve read at `triangles`: log(max) and log(rms) linear in log(triangles) between the two
 * measured meshes that bracket it. Returns { triangles, max, rms, below, above } (the bracketing
 * counts), or null outside the curve.
 */
export function interpolateCurve(curve, triangles) {
  if (!curve.length || triangles < curve[0].triangles || triangles > curve[curve.length - 1].triangles) return null;
  const hi = curve.findIndex((p) => p.triangles >= triangles);
  const lo = curve[hi].triangles === triangles ? hi : hi - 1;
  const a = curve[lo],
    b = curve[hi];
  return {
    triangles,
    max: lerpLogLog(a.triangles, a.max, b.triangles, b.max, triangles),
    rms: lerpLogLog(a.triangles, a.rms, b.triangles, b.rms, triangles),
    below: a.triangles,
    above: b.triangles,
  };
}

/**
 * One Delatin refinement run over the grid, measured at each target triangle count (ascending
 * order is taken care of here). Delatin adds one or two triangles per point, so a snapshot holds
 * the first mesh with at least that many. Returns a Map target -> { triangles, max, rms,
 * uncovered, points }, and the run's time (refinement only) in refineMs.
 */
export function delatinSnapshots(grid, targets, { log = console.log } = {}) {
  const sorted = [...new Set(targets)].sort((a, b) => a - b);
  const last = sorted[sorted.length - 1];
  const tin = new Delatin(grid.heights, grid.width, grid.height);
  const out = new Map();
  const progress = throttled(log);
  let refineMs = 0;
  for (const target of sorted) {
    const t0 = nowMs();
    // A max error of 0 means the mesh is exact: refining further would add a duplicate point.
    while (tin.triangles.length / 3 < target && tin.getMaxError() > 0) {
      tin.refine();
      progress(() => `  delatin: ${fmtInt(tin.triangles.length / 3)} of ${fmtInt(last)} triangles`);
    }
    refineMs += nowMs() - t0;
    // Copies: the arrays keep changing as refinement goes on.
    const positions = gridCoordsToPositions(tin.coords, grid);
    const indices = Uint32Array.from(tin.triangles);
    out.set(target, { ...measure(grid, positions, indices), points: tin.coords.length / 2 });
  }
  return { snapshots: out, refineMs };
}

/** meshoptimizer's simplify of the full grid to each target count: Map target -> measured mesh. */
export function meshoptAtCounts(dataset, targets, { log = console.log } = {}) {
  const { positions, indices, grid } = dataset;
  const distinct = [...new Set(targets)];
  const out = new Map();
  const progress = throttled(log);
  for (const target of distinct) {
    const [simplified] = MeshoptSimplifier.simplify(indices, positions, 3, 3 * target, NO_ERROR_LIMIT, []);
    out.set(target, measure(grid, positions, simplified));
    progress(() => `  meshopt: ${out.size} of ${distinct.length} simplify calls`);
  }
  return out;
}

/** Levels, DAG size per input vertex and the spread of the ratio between successive levels. */
export function hierarchyShape(ours, vertexCount) {
  const counts = ours.levels.map((l) => l.triangleCount);
  const ratios = counts.slice(1).map((c, i) => counts[i] / c);
  return {
    levels: counts.length,
    dagNodesPerVertex: ours.stats.dagNodes / vertexCount,
    stepRatio: ratios.length ? { min: Math.min(...ratios), median: median(ratios), max: Math.max(...ratios) } : null,
  };
}

function ratio(a, b) {
  return Number.isFinite(a) && Number.isFinite(b) && b > 0 ? a / b : undefined;
}

function worstAndGeoMean(values) {
  const v = values.filter((x) => x !== undefined && x > 0);
  if (!v.length) return null;
  return { worst: Math.max(...v), geoMean: Math.exp(v.reduce((s, x) => s + Math.log(x), 0) / v.length) };
}

/** Worst and geometric-mean ratios over the rows inside BAND of the input's triangle count. */
function summarizeBand(rows, inputTriangles) {
  const band = rows.filter((r) => r.triangles >= BAND.min * inputTriangles && r.triangles <= BAND.max * inputTriangles);
  return {
    levels: band.map((r) => r.level),
    maxVsMartini: worstAndGeoMean(band.map((r) => r.ratios.maxVsMartini)),
    rmsVsMeshopt: worstAndGeoMean(band.map((r) => r.ratios.rmsVsMeshopt)),
    maxVsDelatin: worstAndGeoMean(band.map((r) => r.ratios.maxVsDelatin)),
  };
}

/**
 * The whole comparison for one dataset and one of our configurations (`ours` from benchOurs,
 * `tile` Martini's tile of the same grid). Returns { band, rows, summary, shape, martiniCurve, timesMs }:
 * one row per level with each tool's measured { triangles, max, rms } and our ratios to them.
 */
export function compareQuality(dataset, ours, tile, { log = console.log } = {}) {
  const { grid, positions } = dataset;
  const inputTriangles = dataset.indices.length / 3;
  const targets = ours.levels.map((l) => l.triangleCount);
  const timesMs = {};
  const timed = (name, fn) => {
    const t0 = nowMs();
    const r = fn();
    timesMs[name] = nowMs() - t0;
    return r;
  };

  const oursMeasured = timed('ours', () => ours.levels.map((l) => measure(grid, positions, l.indices)));
  const curve = timed('martini', () => martiniCurve(tile, grid));
  log(`  quality: martini curve of ${curve.length} meshes (${(timesMs.martini / 1000).toFixed(1)} s)`);
  const delatinTargets = targets.filter((t) => t <= BAND.max * inputTriangles);
  const delatin = timed('delatin', () => delatinSnapshots(grid, delatinTargets, { log }));
  log(
    `  quality: delatin ${delatinTargets.length} snapshots (refinement ${(delatin.refineMs / 1000).toFixed(1)} s, ` +
      `${(timesMs.delatin / 1000).toFixed(1)} s with measuring)`,
  );
  const meshopt = timed('meshopt', () => meshoptAtCounts(dataset, targets, { log }));
  log(
    `  quality: meshopt ${new Set(targets).size} simplify calls (${(timesMs.meshopt / 1000).toFixed(1)} s with measuring)`,
  );

  const rows = targets.map((t, level) => {
    const o = oursMeasured[level];
    const martini = interpolateCurve(curve, t);
    const del = delatin.snapshots.get(t) ?? null;
    const mopt = meshopt.get(t);
    return {
      level,
      triangles: t,
      ours: o,
      martini,
      delatin: del,
      meshopt: mopt,
      ratios: {
        maxVsMartini: ratio(o.max, martini?.max),
        rmsVsMartini: ratio(o.rms, martini?.rms),
        maxVsDelatin: ratio(o.max, del?.max),
        maxVsMeshopt: ratio(o.max, mopt.max),
        rmsVsMeshopt: ratio(o.rms, mopt.rms),
      },
    };
  });
  return {
    band: BAND,
    rows,
    summary: summarizeBand(rows, inputTriangles),
    shape: hierarchyShape(ours, positions.length / 3),
    martiniCurve: curve,
    timesMs: { ...timesMs, delatinRefine: delatin.refineMs },
  };
}

// Okabe-Ito colours (distinct for colour-blind readers), and dashes so that print in grey works too.
const SERIES_STYLE = {
  ours: { color: '#D55E00', width: 2, markers: true },
  martini: { color: '#0072B2' },
  delatin: { color: '#009E73', dash: '6 3' },
  meshopt: { color: '#CC79A7', dash: '2 2' },
};

/** Distinct [triangles, max] pairs of one tool's measured meshes, in the plot's point format. */
function maxPoints(meshes) {
  const byCount = new Map();
  for (const m of meshes) if (m) byCount.set(m.triangles, m.max);
  return [...byCount.entries()];
}

/**
 * The quality figure of one dataset: max vertical error against triangle count, log-log, with our
 * levels and each tool's measured meshes. `label` names our configuration. Returns SVG text.
 */
export function qualitySvg(name, size, label, quality) {
  const { rows, martiniCurve: curve } = quality;
  const cut = rows.filter((r) => r.meshopt.uncovered > 0).map((r) => r.meshopt.triangles);
  return logLogSvg({
    title: `${name} (${size}\u00d7${size}): max vertical error vs triangle count`,
    notes: [
      `Measured at every grid sample; one point per level of ours; Delatin up to ${BAND.max * 100}% of the input's triangles.`,
      ...(cut.length
        ? [
            `meshoptimizer leaves grid points uncovered at ${Math.max(...cut).toLocaleString('en-US')} triangles and fewer (max over the covered ones).`,
          ]
        : []),
    ],
    xLabel: 'triangles',
    yLabel: 'max |interpolated \u2212 true height| (m)',
    series: [
      { name: label, ...SERIES_STYLE.ours, points: maxPoints(rows.map((r) => r.ours)) },
      { name: 'Martini', ...SERIES_STYLE.martini, points: maxPoints(curve) },
      { name: 'Delatin', ...SERIES_STYLE.delatin, points: maxPoints(rows.map((r) => r.delatin)) },
      { name: 'meshoptimizer (one simplify)', ...SERIES_STYLE.meshopt, points: maxPoints(rows.map((r) => r.meshopt)) },
    ],
  });
}
