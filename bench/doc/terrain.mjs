// docs/benchmarks.md, terrain part: build time and memory of ours, meshoptimizer's LOD chain and
// Martini on the same grids (bench/bench.mjs).

import { fmtInt, fmtMs, fmtRatio } from '../util.mjs';
import { table } from './markdown.mjs';

const HOW = `Every tool gets the same (2^k+1)² height grid (Martini needs that size), meshoptimizer the same
full triangulation of it (x, y in metres: the spacing changes only meshoptimizer's choices, since its
error is a 3D distance). Times are medians over the runs shown, in one Node process, with a garbage
collection before every run.

- **ours**: \`buildHierarchy\` on the full grid, wall time of the call (\`stats.buildMs\`: the module's
  own figure, without the wrapper's copying and checks), with the defaults (priority \`'error'\`) and
  with priority \`'index'\` (geometry-only order). Reading every level out (\`h.level(i)\`) is timed apart.
- **meshoptimizer LOD chain**: each level simplifies the previous one to half its triangles, with an
  error bound so large that only the count stops it, no flags, down to our coarsest level's count.
- **Martini**: \`new Martini(size)\` + \`createTile\` (the hierarchy it cuts its meshes from).
- **levels, DAG nodes / n, level ratio**: the shape of our hierarchy: its levels, its DAG nodes per
  input vertex, and the spread of the triangle-count ratio between successive levels.
- **peak B / vertex**: the growth of the wasm heap top during the build, minus the input arrays, per
  input vertex (builds free everything and the terrains run smallest first, so the top after a build
  is its own peak).`;

function oursRow(o, d) {
  const step = o.shape?.stepRatio;
  return [
    o.label,
    fmtMs(o.buildMs),
    fmtMs(o.stats?.buildMs),
    fmtRatio(o.buildMs, d.meshopt.chainMs),
    fmtRatio(o.buildMs, d.martini.buildMs),
    o.levelCount,
    o.shape ? o.shape.dagNodesPerVertex.toFixed(2) : '-',
    step ? `${step.min.toFixed(2)} / ${step.median.toFixed(2)} / ${step.max.toFixed(2)}` : '-',
    Number.isFinite(o.peakBytesPerVertex) ? o.peakBytesPerVertex.toFixed(0) : '-',
    fmtMs(o.levelsMs),
  ];
}

function datasetRows(d) {
  const rows = Object.values(d.ours).map((o) => oursRow(o, d));
  for (const message of Object.values(d.oursErrors ?? {})) rows.push(['ours', message, '', '', '', '', '', '', '', '']);
  rows.push([
    `meshoptimizer LOD chain (${d.meshopt.calls} simplify calls, to ${fmtInt(d.meshopt.coarsestTriangles)} triangles)`,
    fmtMs(d.meshopt.chainMs),
    '-',
    '1.00',
    fmtRatio(d.meshopt.chainMs, d.martini.buildMs),
    d.meshopt.calls + 1,
    '-',
    '-',
    '-',
    '-',
  ]);
  rows.push([
    `Martini (createTile alone ${fmtMs(d.martini.createTileMs)} ms)`,
    fmtMs(d.martini.buildMs),
    '-',
    fmtRatio(d.martini.buildMs, d.meshopt.chainMs),
    '1.00',
    '-',
    '-',
    '-',
    '-',
    '-',
  ]);
  const where = `${d.name}, ${d.size}², ${fmtInt(d.triangles)} triangles, cell ${d.cellSize} m, ${d.runs} run${d.runs === 1 ? '' : 's'}`;
  return rows.map((r, i) => [i ? '' : where, ...r]);
}

export function terrainSection(part) {
  const head = [
    'terrain',
    'build',
    'ms',
    'stats.buildMs',
    '/ meshopt chain',
    '/ Martini',
    'levels',
    'DAG nodes / n',
    'level ratio min / median / max',
    'peak B / vertex',
    'all level(i) ms',
  ];
  return `${HOW}\n\n${table(head, part.datasets.flatMap(datasetRows))}`;
}
