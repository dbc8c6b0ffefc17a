// `npm run bench`: the native Google Benchmark suites (predicates, contractions, hierarchy time per
// vertex over n = 10^4 .. 4*10^6), single wasm operations, then the Node benchmark against
// meshoptimizer and Martini on terrains and against meshoptimizer on 3D meshes (surface mode). Each
// records its parts in docs/benchmarks.json and writes docs/benchmarks.md and the README's headline
// from the whole file (bench/results-file.mjs), so a partial run keeps the other parts.
//
// Arguments after `--` go to bench/bench.mjs (e.g. `npm run bench -- --large`, `-- --no-surface`);
// `--surface-only` also skips the native, contraction and worker benchmarks, `--no-native` the native
// ones. The worker benchmarks (bench/workers.mjs, then bench/tiles.mjs on a 4097² DEM) run last,
// after the one-thread figures.
import { spawnSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { RUN_ENV } from '../bench/run-info.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const surfaceOnly = process.argv.includes('--surface-only');
const skipNative = surfaceOnly || process.argv.includes('--no-native');
const forward = process.argv.slice(2).filter((a) => a !== '--no-native');
// Every part of this run carries its start and its command line.
const env = {
  ...process.env,
  [RUN_ENV.date]: new Date().toISOString(),
  [RUN_ENV.command]: ['npm run bench', ...(process.argv.length > 2 ? ['--', ...process.argv.slice(2)] : [])].join(' '),
};

function run(command, args) {
  console.log(`\n> ${command} ${args.join(' ')}`);
  const r = spawnSync(command, args, { cwd: root, stdio: 'inherit', env });
  if (r.status !== 0) process.exit(r.status ?? 1);
}

if (!skipNative) run(process.execPath, ['bench/native-run.mjs']);
if (!surfaceOnly) run(process.execPath, ['bench/contraction.mjs']);
run(process.execPath, ['--expose-gc', 'bench/bench.mjs', ...forward]);
if (!surfaceOnly)
  run(process.execPath, ['--expose-gc', 'bench/workers.mjs', ...(forward.includes('--large') ? ['--large'] : [])]);
if (!surfaceOnly)
  run(process.execPath, ['bench/tiles.mjs', '--size', '4097', '--workers', '2', '--martini', 'both', '--record']);
