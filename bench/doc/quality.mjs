// docs/benchmarks.md, quality part: each of our levels against Martini, Delatin and meshoptimizer
// at its own triangle count (bench/quality.mjs), a summary over the band of useful levels, and the
// plots bench/bench.mjs writes beside the document.

import { fmtInt } from '../util.mjs';
import { pct, qualityCells } from '../report.mjs';
import { table } from './markdown.mjs';

function how(band) {
  return `Each level of our default build against Martini, Delatin and meshoptimizer at the level's own
triangle count T, every mesh measured the same way: |interpolated − true height| at every grid sample
(\`lib/mesh-error.js\`), its maximum and its RMS, in metres. No tool's own error estimate is used
(Martini's thresholds bound errors in its own triangle tree, meshoptimizer's error is a relative 3D
distance).

- **Martini** cannot be asked for T triangles, only for an error bound: its meshes over a dense ladder
  of bounds give a curve (triangles, max, RMS), read log-log between the two meshes that bracket T.
- **Delatin** adds one point per \`refine()\`: one refinement run passes every target count in turn and
  a snapshot is taken at each, up to ${pct(band.max)} of the input's triangles.
- **meshoptimizer**: one \`simplify\` of the full grid per target (not its LOD chain, which would carry
  the errors of the previous levels into each one).

Ratios are ours / theirs (below 1: ours is closer). The summary takes the levels holding
${pct(band.min)}–${pct(band.max)} of the input's triangles (marked *), the range a level of detail is used in: below it a few
hundred triangles are left for the whole terrain, above it the mesh is nearly the grid. Notes name a
tool that stopped short of the count or left grid points uncovered.`;
}

const worstAndMean = (s) => (s ? `${s.worst.toFixed(2)} (${s.geoMean.toFixed(2)})` : '-');

function summaryTable(datasets) {
  const head = [
    'terrain',
    'levels in the band',
    'max / Martini worst (geo mean)',
    'RMS / meshopt worst (geo mean)',
    'max / Delatin worst (geo mean)',
  ];
  return table(
    head,
    datasets.map(({ name, summary: s }) => [
      name,
      s.levels.length ? `${s.levels.length} (${s.levels[0]}–${s.levels[s.levels.length - 1]})` : 'none',
      worstAndMean(s.maxVsMartini),
      worstAndMean(s.rmsVsMeshopt),
      worstAndMean(s.maxVsDelatin),
    ]),
  );
}

function levelTable(d, band) {
  const inBand = (t) => t >= band.min * d.triangles && t <= band.max * d.triangles;
  const head = [
    'level',
    'triangles',
    'ours max',
    'ours RMS',
    'Martini max',
    'Martini RMS',
    'max / Martini',
    'Delatin max',
    'max / Delatin',
    'meshopt max',
    'meshopt RMS',
    'RMS / meshopt',
    'notes',
  ];
  return table(
    head,
    d.rows.map((r) => qualityCells(r, inBand(r.triangles) ? '*' : '')),
  );
}

function datasetSection(d, band) {
  return `### ${d.name} (${d.size}²)

${d.label}, ${fmtInt(d.triangles)} input triangles. [![${d.name}: max vertical error against triangle count](${d.plot})](${d.plot})

${levelTable(d, band)}`;
}

export function qualitySection(part) {
  return [how(part.band), summaryTable(part.datasets), ...part.datasets.map((d) => datasetSection(d, part.band))].join(
    '\n\n',
  );
}
