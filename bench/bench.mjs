// Benchmark: our LOD hierarchy against meshoptimizer's LOD chain and Martini on terrain grids, then
// surface mode against meshoptimizer on 3D meshes (bench/surface.mjs).
//
//   node bench/bench.mjs [--large] [--runs N] [--priority index|error|both] [--no-quality] [--no-cuts]
//                        [--no-surface | --surface-only] [--surface-meshes a,b] [--surface-samples N]
//                        [--surface-dir DIR]
//
// --runs N sets the timing runs of every terrain and every surface mesh (each has its own default).
// --surface-dir DIR adds every .obj file in DIR to the surface meshes (named by file name).
//
// Every tool gets the same (2^k+1)^2 height grid (Martini needs that size), the two mesh simplifiers
// the same full triangulation of it. Times are medians over several runs in one process; the
// quality tables use the true vertical error of every mesh against the input grid. For the default
// options (priority 'error') every level is compared with Martini, Delatin and meshoptimizer at its
// own triangle count (bench/quality.mjs), and the comparison is plotted to docs/quality-<name>.svg;
// cuts by error bound are compared with Martini and whole levels, and incremental view-dependent
// cuts timed along an orbit (bench/cuts.mjs; --no-cuts or --no-quality skips them).
// The results go to docs/benchmarks.json as the parts terrain, quality, cuts and surface, and from
// there to docs/benchmarks.md and the README's headline (bench/results-file.mjs); a part that is
// skipped keeps its earlier results; a surface run with --surface-dir or --surface-meshes is printed only.

import { mkdirSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { datasets } from './datasets.mjs';
import { loadOurs, benchOurs } from './ours.mjs';
import { readyMeshopt, benchMeshopt } from './meshopt.mjs';
import { benchMartini, martiniThresholds } from './martini.mjs';
import { compareLevels } from './compare.mjs';
import { printDataset } from './report.mjs';
import { compareQuality, hierarchyShape, qualitySvg } from './quality.mjs';
import { compareCuts } from './cuts.mjs';
import { printCuts } from './cuts-report.mjs';
import { benchSurface } from './surface.mjs';
import { SURFACE_MESH_NAMES } from './surface-meshes.mjs';
import { surfaceMarkdown } from './surface-report.mjs';
import { runInfo } from './run-info.mjs';
import { recordParts } from './results-file.mjs';

// Our configurations: the defaults of docs/API.md (priority 'error', named so that a change of the
// default cannot silently change what is measured), and the geometry-only order.
const VARIANTS = {
  index: { label: "ours, priority 'index'", options: { stride: 3, priority: 'index' } },
  error: { label: "ours, priority 'error' (default)", options: { stride: 3, priority: 'error' } },
};
// The configuration compared level by level with every tool and plotted; the others keep the
// nearest-count table against the meshopt chain and Martini.
const QUALITY_VARIANT = 'error';
const PLOT_DIR = new URL('../docs/', import.meta.url);

function parseArgs(argv) {
  const args = {
    large: false,
    runs: undefined,
    priority: 'both',
    quality: true,
    terrain: true,
    surface: true,
    cuts: true,
    surfaceMeshes: [],
    surfaceSamples: undefined,
    surfaceDir: undefined,
  };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--large') args.large = true;
    else if (argv[i] === '--no-surface') args.surface = false;
    else if (argv[i] === '--surface-only') args.terrain = false;
    else if (argv[i] === '--surface-meshes') args.surfaceMeshes = argv[++i].split(',');
    else if (argv[i] === '--surface-samples') args.surfaceSamples = Number(argv[++i]);
    else if (argv[i] === '--surface-dir') args.surfaceDir = argv[++i];
    else if (argv[i] === '--no-quality') args.quality = false;
    else if (argv[i] === '--no-cuts') args.cuts = false;
    else if (argv[i] === '--runs') args.runs = Number(argv[++i]);
    else if (argv[i] === '--priority') args.priority = argv[++i];
    else {
      throw new Error(
        `unknown argument ${argv[i]} (use --large, --runs N, --priority index|error|both, --no-quality, --no-cuts, ` +
          '--no-surface, --surface-only, --surface-meshes a,b, --surface-samples N, --surface-dir DIR)',
      );
    }
  }
  if (!args.terrain && !args.surface) throw new Error('--no-surface and --surface-only leave nothing to run');
  for (const name of args.surfaceMeshes)
    if (!args.surfaceDir && !SURFACE_MESH_NAMES.includes(name))
      throw new Error(`--surface-meshes: no mesh ${name} (${SURFACE_MESH_NAMES.join(', ')})`);
  if (args.surfaceSamples !== undefined && !(Number.isInteger(args.surfaceSamples) && args.surfaceSamples > 0))
    throw new Error('--surface-samples needs a positive integer');
  if (args.runs !== undefined && !(Number.isInteger(args.runs) && args.runs > 0))
    throw new Error('--runs needs a positive integer');
  if (!['index', 'error', 'both'].includes(args.priority)) throw new Error('--priority must be index, error or both');
  args.variants = args.priority === 'both' ? Object.keys(VARIANTS) : [args.priority];
  return args;
}

const mapValues = (object, fn) => Object.fromEntries(Object.entries(object).map(([k, v]) => [k, fn(v)]));

// What docs/benchmarks.json keeps of a terrain: numbers, no index buffers, Martini tiles or curves
// (the plot is drawn before they are dropped). Returns one entry per part that ran.
function terrainParts(result) {
  const { name, size, cellSize, triangles, runs, ours, oursErrors, meshopt, martini, quality, cuts } = result;
  const parts = {
    terrain: {
      name,
      size,
      cellSize,
      triangles,
      runs,
      ours: mapValues(ours, ({ levels, ...o }) => o),
      oursErrors,
      meshopt: {
        chainMs: meshopt.chainMs,
        timesMs: meshopt.timesMs,
        calls: meshopt.levels.length - 1,
        coarsestTriangles: meshopt.levels.at(-1).triangleCount,
      },
      martini: { buildMs: martini.buildMs, timesMs: martini.timesMs, createTileMs: martini.createTileMs },
    },
  };
  if (quality) {
    const { band, rows, summary, timesMs, variant } = quality;
    parts.quality = {
      band,
      dataset: {
        name,
        size,
        triangles,
        variant,
        label: ours[variant].label,
        plot: `quality-${name}.svg`,
        rows,
        summary,
        timesMs,
      },
    };
  }
  if (cuts) parts.cuts = { name, ...cuts };
  return parts;
}

/** Writes the dataset's quality figure to docs/quality-<name>.svg; returns its path. */
function writePlot(result) {
  const path = fileURLToPath(new URL(`quality-${result.name}.svg`, PLOT_DIR));
  mkdirSync(fileURLToPath(PLOT_DIR), { recursive: true });
  writeFileSync(path, qualitySvg(result.name, result.size, result.ours[result.quality.variant].label, result.quality));
  return path;
}

/** The terrain benchmark: the parts terrain, and quality and cuts when they ran, over every dataset. */
async function benchTerrains(args, lod, loadError) {
  const kept = [];
  for (const dataset of datasets({ large: args.large, runs: args.runs })) {
    const ours = {};
    const oursErrors = {};
    for (const key of lod ? args.variants : []) {
      try {
        ours[key] = { label: VARIANTS[key].label, ...benchOurs(lod, dataset, VARIANTS[key].options) };
        ours[key].shape = hierarchyShape(ours[key], dataset.positions.length / 3);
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
    const compareQualityOf = args.quality && ours[QUALITY_VARIANT] ? QUALITY_VARIANT : null;
    const rows = {};
    for (const [key, o] of Object.entries(ours)) {
      if (key !== compareQualityOf) rows[key] = compareLevels(dataset, o, meshopt, martini, thresholds);
    }
    if (!Object.keys(ours).length) rows.meshopt = compareLevels(dataset, null, meshopt, martini, thresholds);
    let quality;
    if (compareQualityOf) {
      console.log(
        `\n${dataset.name}: quality of ${ours[compareQualityOf].label} against Martini, Delatin and meshopt at each level's count`,
      );
      quality = { variant: compareQualityOf, ...compareQuality(dataset, ours[compareQualityOf], martini.tile) };
    }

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
      quality,
    };
    printDataset(result);
    if (quality) console.log(`wrote ${writePlot(result)}`);
    if (lod && args.quality && args.cuts) {
      result.cuts = compareCuts(dataset, lod);
      printCuts(dataset.name, result.cuts);
    }
    kept.push(terrainParts(result));
  }
  const parts = { terrain: { datasets: kept.map((k) => k.terrain) } };
  const quality = kept.filter((k) => k.quality);
  if (quality.length)
    parts.quality = { band: quality[0].quality.band, datasets: quality.map((k) => k.quality.dataset) };
  const cuts = kept.filter((k) => k.cuts);
  if (cuts.length) parts.cuts = { datasets: cuts.map((k) => k.cuts) };
  return parts;
}

/** The surface benchmark, printed; its part (the run's record is the part's meta). */
async function runSurface(args, lod) {
  console.log('\n== surface mode against meshoptimizer ==');
  const surface = await benchSurface(lod, {
    only: args.surfaceMeshes,
    runs: args.runs,
    samples: args.surfaceSamples,
    dir: args.surfaceDir,
  });
  console.log(`\n${surfaceMarkdown(surface)}`);
  const { meta, ...part } = surface;
  return part;
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const meta = runInfo(); // before the runs: the module measured is the one built by then
  const { lod, error: loadError } = await loadOurs();
  await readyMeshopt();
  // Each part is recorded as soon as it is done: a failure later in a long run keeps it.
  if (args.terrain) recordParts(await benchTerrains(args, lod, loadError), meta);
  if (args.surface) {
    if (!lod) throw new Error(`surface benchmark: ${loadError}`);
    const surface = await runSurface(args, lod);
    // docs/benchmarks.md is the benchmark's own meshes: a run on other meshes, or on some of them,
    // only prints.
    if (args.surfaceDir || args.surfaceMeshes.length)
      console.log('surface results not recorded in docs/ (--surface-dir or --surface-meshes given)');
    else recordParts({ surface }, meta);
  }
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
