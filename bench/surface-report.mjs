// Markdown of the surface benchmark (bench/surface.mjs): a summary over the meshes, then per mesh
// its time, memory and level-by-level table. The same tables go to the console and to
// docs/benchmarks.md (bench/doc/surface.mjs).

import { fmtInt, fmtMs } from './util.mjs';
import { defectsCell } from './surface-defects.mjs';
import { table } from './doc/markdown.mjs';

/** A distance normalised by the diagonal, as a percentage of it with three significant digits. */
const pct = (x) => (Number.isFinite(x) ? `${(100 * x).toPrecision(3)}%` : '-');
const ratio = (x) => (Number.isFinite(x) ? x.toFixed(2) : '-');

function medianOf(values) {
  const s = [...values].sort((a, b) => a - b);
  return s.length ? (s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : NaN;
}

const worst = (values) => (values.length ? Math.max(...values) : NaN);
// The level whose ratio is the worst, as "level (share)".
function worstLevel(levels, pick) {
  if (!levels.length) return '-';
  const at = levels.reduce((a, b) => (pick(b) > pick(a) ? b : a));
  return `${at.level} (${(100 * at.share).toFixed(1)}%)`;
}
const levelsWithDefects = (levels, pick) => levels.filter((l) => pick(l).defects.total > 0).length;

function summaryTable(meshes) {
  const head = [
    'mesh',
    'triangles',
    'ours ms',
    'meshopt chain ms',
    'time ratio',
    'peak B/vertex',
    'levels compared',
    'H ratio median / worst',
    'worst H at level (share)',
    'RMS ratio median / worst',
    'worst RMS at level (share)',
    'levels with defects: ours / meshopt / chain',
    'bound violations',
  ];
  const rows = meshes.map((m) => {
    const h = m.levels.map((l) => l.ratio.hausdorff),
      r = m.levels.map((l) => l.ratio.rms);
    return [
      m.name,
      fmtInt(m.triangles),
      fmtMs(m.time.oursMs),
      fmtMs(m.time.meshoptChainMs),
      ratio(m.time.ratio),
      m.memory.bytesPerVertex.toFixed(0),
      m.levels.length,
      `${ratio(medianOf(h))} / ${ratio(worst(h))}`,
      worstLevel(m.levels, (l) => l.ratio.hausdorff),
      `${ratio(medianOf(r))} / ${ratio(worst(r))}`,
      worstLevel(m.levels, (l) => l.ratio.rms),
      `${levelsWithDefects(m.levels, (l) => l.ours)} / ${levelsWithDefects(m.levels, (l) => l.meshopt)} / ` +
        `${m.chain.filter((l) => l.defects.total > 0).length} of ${m.chain.length}`,
      m.levels.filter((l) => !l.bound.holds).length,
    ];
  });
  return table(head, rows);
}

function repairsText(repairs) {
  const found = Object.entries(repairs ?? {}).filter(([, n]) => n);
  return found.length ? found.map(([k, n]) => `${k} ${fmtInt(n)}`).join(', ') : 'none';
}

function meshSection(m) {
  const used = m.usedVertices === m.vertices ? '' : ` (${fmtInt(m.usedVertices)} used)`;
  const lines = [
    `### ${m.name}`,
    '',
    `${m.note}: ${fmtInt(m.triangles)} triangles, ${fmtInt(m.vertices)} vertices${used}; ` +
      `our build: mode ${m.stats.mode}, ${m.stats.levelCount} levels, repairs ${repairsText(m.stats.repairs)}. ` +
      `${fmtInt(m.samples)} samples per surface.`,
    '',
    `Time, medians of ${m.runs} interleaved runs: ours ${fmtMs(m.time.oursMs)} ms (stats.buildMs ${fmtMs(m.time.oursCoreMs)}), ` +
      `meshopt halving chain ${fmtMs(m.time.meshoptChainMs)} ms (${m.time.chainCalls} simplify calls, down to ` +
      `${fmtInt(m.time.chainCoarsest)} triangles): **ours / meshopt ${ratio(m.time.ratio)}**. ` +
      `Peak memory of the build: **${m.memory.bytesPerVertex.toFixed(0)} B per input vertex** beyond the input ` +
      `(heap top +${(m.memory.peakBytes / 1048576).toFixed(1)} MiB).`,
    '',
  ];
  const head = [
    'level',
    'triangles ours / meshopt',
    'share',
    'H ours',
    'H meshopt',
    'H ratio',
    'RMS ours',
    'RMS meshopt',
    'RMS ratio',
    'maxError bound / measured',
    'defects ours / meshopt',
  ];
  const rows = m.levels.map((l) => [
    l.level,
    `${fmtInt(l.triangles)} / ${fmtInt(l.meshopt.triangles)}${l.meshopt.reachedCount ? '' : ' (not reached)'}`,
    `${(100 * l.share).toFixed(1)}%`,
    pct(l.ours.hausdorff),
    pct(l.meshopt.hausdorff),
    ratio(l.ratio.hausdorff),
    pct(l.ours.rms),
    pct(l.meshopt.rms),
    ratio(l.ratio.rms),
    `${pct(l.bound.maxError)} / ${pct(l.bound.measured)}${l.bound.holds ? '' : ' **VIOLATED**'}`,
    `${defectsCell(l.ours.defects)} / ${defectsCell(l.meshopt.defects)}`,
  ]);
  lines.push(table(head, rows), '');
  const chain = m.chain.map((l) => `${fmtInt(l.triangles)}: ${defectsCell(l.defects)}`).join('; ');
  lines.push(`meshopt's halving chain, defects per level (triangles: defects): ${chain}.`, '');
  return lines.join('\n');
}

/** The summary table, then one section per mesh. */
export function surfaceTables({ meshes }) {
  return [summaryTable(meshes), '', ...meshes.map(meshSection)].join('\n');
}

/** The console's report: which run and build, then the tables. */
export function surfaceMarkdown(result) {
  const { meta, band } = result;
  const { commit, sourceModified, moduleBuilt } = meta.build ?? {};
  const build = commit
    ? `library at ${commit}${sourceModified ? ' with uncommitted changes in src/ or wasm/' : ''}, `
    : '';
  return [
    `Run ${meta.date}, Node ${meta.node}, ${meta.platform}; ${build}module built ${moduleBuilt ?? '?'}; ` +
      `levels holding ${100 * band.min}%–${100 * band.max}% of the input's triangles.`,
    '',
    surfaceTables(result),
  ].join('\n');
}
