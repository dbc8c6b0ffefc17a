// Builds in workers: buildHierarchyAsync with 1 worker (the single-instance build in this thread)
// and with 2, alternating in one process, on terrains and on a surface; medians of the wall times,
// the serial part of the 2-worker build (stats.workers: the time this thread did not wait for the
// regions) and what that projects for more cores, and the levels' max error against the
// single-instance build's at equal triangle counts. Run as a script, it prints the rows and records
// them as the `workers` part of docs/benchmarks.json.
//
//   node bench/workers.mjs [--large] [--runs N]
import { availableParallelism } from 'node:os';
import { init } from '../wasm/node.js';
import { datasets } from './datasets.mjs';
import { surfaceMeshes } from './surface-meshes.mjs';
import { errorRatios } from '../lib/level-errors.js';
import { median, fmtMs } from './util.mjs';
import { runInfo } from './run-info.mjs';
import { recordParts } from './results-file.mjs';

const WORKERS = 2;
const PROJECTED_CORES = [4, 8, 16];
const SURFACE = 'bunny-loop'; // the largest surface of the surface benchmark, 280k triangles

function parseArgs(argv) {
  const args = { large: false, runs: undefined };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--large') args.large = true;
    else if (argv[i] === '--runs') args.runs = Number(argv[++i]);
    else throw new Error(`unknown argument ${argv[i]} (use --large, --runs N)`);
  }
  if (args.runs !== undefined && !(Number.isInteger(args.runs) && args.runs > 0))
    throw new Error('--runs needs a positive integer');
  return args;
}

async function timed(build) {
  globalThis.gc?.();
  const t0 = performance.now();
  const h = await build();
  return { ms: performance.now() - t0, h };
}

/** One input: `runs` pairs of builds (1 worker, then 2), alternating so that drift hits both alike. */
export async function benchWorkers(lod, { name, kind, positions, indices }, runs) {
  const single = [],
    multi = [],
    serial = [],
    region = [];
  let workerBytes = 0;
  let quality = { worst: NaN, geoMean: NaN },
    levels = {};
  for (let run = 0; run < runs; run++) {
    const one = await timed(() => lod.buildHierarchyAsync(positions, indices, { workers: 1 }));
    const two = await timed(() => lod.buildHierarchyAsync(positions, indices, { workers: WORKERS }));
    single.push(one.ms);
    multi.push(two.ms);
    const split = two.h.stats.workers;
    if (!split) throw new Error(`${name}: the ${WORKERS}-worker build ran in this thread (is the mesh too small?)`);
    serial.push(split.serialMs);
    region.push(split.regionMs);
    workerBytes = Math.max(workerBytes, split.memoryBytes);
    if (run === 0) {
      quality = errorRatios(two.h.stats, one.h.stats);
      levels = { single: one.h.levelCount, workers: two.h.levelCount };
    }
    one.h.delete();
    two.h.delete();
  }
  const singleMs = median(single),
    workersMs = median(multi);
  const serialMs = median(serial),
    regionMs = median(region);
  // Amdahl with what the 2-worker build measured: the serial part stays, the regions' part divides.
  const projected = Object.fromEntries(
    PROJECTED_CORES.map((n) => [n, (serialMs + (regionMs * WORKERS) / n) / singleMs]),
  );
  return {
    name,
    kind,
    triangles: indices.length / 3,
    runs,
    singleMs,
    workersMs,
    ratio: workersMs / singleMs,
    serialMs,
    regionMs,
    serialShare: serialMs / (serialMs + regionMs),
    projected,
    errorRatio: quality,
    levels,
    workerMemoryBytes: workerBytes,
    mainMemoryBytes: lod.memoryBytes(),
    timesMs: { single, workers: multi },
  };
}

function* inputs({ large, runs }) {
  for (const d of datasets({ large, runs }))
    yield { name: d.name, kind: 'terrain grid', positions: d.positions, indices: d.indices, runs: runs ?? d.runs };
  for (const m of surfaceMeshes({ only: [SURFACE], runs }))
    yield { name: m.name, kind: 'surface', positions: m.positions, indices: m.indices, runs: runs ?? 3 };
}

function printRow(r) {
  const proj = PROJECTED_CORES.map((n) => `${n} cores ${r.projected[n].toFixed(2)}×`).join(', ');
  console.log(
    `${r.name.padEnd(16)} 1 worker ${fmtMs(r.singleMs)} ms, ${WORKERS} workers ${fmtMs(r.workersMs)} ms (${r.ratio.toFixed(2)}×); ` +
      `serial ${fmtMs(r.serialMs)} ms = ${(100 * r.serialShare).toFixed(0)}%; projected ${proj}; max error / single worst ${r.errorRatio.worst.toFixed(3)}, geometric mean ${r.errorRatio.geoMean.toFixed(3)}`,
  );
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const meta = runInfo();
  const lod = await init();
  const rows = [];
  console.log(`== builds in workers (${WORKERS} workers; this machine has ${availableParallelism()} cores) ==`);
  for (const input of inputs(args)) {
    const row = await benchWorkers(lod, input, input.runs);
    printRow(row);
    rows.push(row);
  }
  recordParts(
    { workers: { workers: WORKERS, cores: availableParallelism(), projectedCores: PROJECTED_CORES, rows } },
    meta,
  );
}

if (import.meta.url === `file://${process.argv[1]}`) await main();
