// Benchmark: our LOD hierarchy against meshoptimizer's LOD chain and Martini on terrain grids.
//
//   node bench/bench.mjs [--large] [--runs N] [--priority index|error|both] [--json PATH]
//
// Every tool gets the same (2^k+1)^2 height grid (Martini needs that size), the two mesh simplifiers
// the same full triangulation of it. Times are medians over several runs in one process; the
// quality table uses the true vertical error of every mesh against the input grid. Results also go
// to bench/results.json for the README table.

import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { datasets } from './datasets.mjs';
import { loadOurs, benchOurs } from './ours.mjs';
import { readyMeshopt, benchMeshopt } from './meshopt.mjs';
import { benchMartini, martiniThresholds } from './martini.mjs';
import { compareLevels } from './compare.mjs';
import { printDataset } from './report.mjs';

// Our configurations: the defaults of docs/API.md, and the error-driven order meant for terrains.
const VARIANTS = {
  index: { label: "ours, priority 'index' (default)", options: { stride: 3 } },
  error: { label: "ours, priority 'error'", options: { stride: 3, priority: 'error' } },
};

function parseArgs(argv) {
  const args = { large: false, runs: undefined, priority: 'both', json: fileURLToPath(new URL('./results.json', import.meta.url)) };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--large') args.large = true;
    else if (argv[i] === '--runs') args.runs = Number(argv[++i]);
    else if (argv[i] === '--priority') args.priority = argv[++i];
    else if (argv[i] === '--json') args.json = argv[++i];
    else throw new Error(`unknown argument ${argv[i]} (use --large, --runs N, --priority index|error|both, --json PATH)`);
  }
  if (args.runs !== undefined && !(Number.isInteger(args.runs) && args.runs > 0)) throw new Error('--runs needs a positive integer');
  if (!['index', 'error', 'both'].includes(args.priority)) throw new Error('--priority must be index, error or both');
  args.variants = args.priority === 'both' ? Object.keys(VARIANTS) : [args.priority];
  return args;
}

// Keeps the JSON small: index buffers and the Martini tile are dropped, numbers kept.
function summarize(result) {
  const strip = ({ indices, ...rest }) => rest;
  const ours = {};
  for (const [key, o] of Object.entries(result.ours)) ours[key] = { ...o, levels: o.levels.map(strip) };
  return {
    ...result,
    ours,
    meshopt: { ...result.meshopt, levels: result.meshopt.levels.map(strip) },
    martini: { buildMs: result.martini.buildMs, timesMs: result.martini.timesMs, createTileMs: result.martini.createTileMs },
  };
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const { lod, error: loadError } = await loadOurs();
  await readyMeshopt();

  const results = [];
  for (const dataset of datasets({ large: args.large, runs: args.runs })) {
    const ours = {};
    const oursErrors = {};
    for (const key of lod ? args.variants : []) {
      try {
        ours[key] = { label: VARIANTS[key].label, ...benchOurs(lod, dataset, VARIANTS[key].options) };
      } catch (e) {
        oursErrors[key] = `buildHierarchy failed: ${e.message}`;
      }
    }
    if (!lod) oursErrors.all = loadError;

    // The chain goes down to our coarsest level, or as far as meshopt will go without us.
    const coarsest = Object.values(ours).map((o) => o.levels[o.levels.length - 1].triangleCount);
    const meshopt = benchMeshopt(dataset, coarsest.length ? Math.min(...coarsest) : 2);
    const martini = benchMartini(dataset);
    const thresholds = martiniThresholds(martini.tile);
    const rows = {};
    for (const [key, o] of Object.entries(ours)) rows[key] = compareLevels(dataset, o, meshopt, martini, thresholds);
    if (!Object.keys(ours).length) rows.meshopt = compareLevels(dataset, null, meshopt, martini, thresholds);

    const result = {
      name: dataset.name,
      size: dataset.size,
      cellSize: dataset.cellSize,
      triangles: dataset.indices.length / 3,
      runs: dataset.runs,
      ours,
      oursErrors,
      meshopt,
      martini,
      rows,
    };
    printDataset(result);
    results.push(summarize(result));
  }

  const meta = { date: new Date().toISOString(), node: process.version, platform: `${process.platform} ${process.arch}` };
  writeFileSync(args.json, JSON.stringify({ meta, results }, null, 1));
  console.log(`\nwrote ${args.json}`);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
