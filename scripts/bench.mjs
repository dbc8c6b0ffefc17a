// `npm run bench`: the native Google Benchmark suites (predicates, contractions, hierarchy time per
// vertex over n = 10^4 .. 4*10^6), then the Node benchmark against meshoptimizer and Martini on
// terrains and against meshoptimizer on 3D meshes (surface mode). Arguments after `--` go to
// bench/bench.mjs (e.g. `npm run bench -- --large`, `-- --no-surface`); `--surface-only` also skips
// the native and contraction benchmarks, `--no-native` the native ones.
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const surfaceOnly = process.argv.includes('--surface-only');
const skipNative = surfaceOnly || process.argv.includes('--no-native');
const forward = process.argv.slice(2).filter((a) => a !== '--no-native');

function run(command, args) {
  console.log(`\n> ${command} ${args.join(' ')}`);
  const r = spawnSync(command, args, { cwd: root, stdio: 'inherit' });
  if (r.status !== 0) process.exit(r.status ?? 1);
}

if (!skipNative) {
  for (const name of ['predicates_bench', 'hierarchy_bench']) {
    const binary = join(root, 'build/native', name);
    // Medians of 3: at n = 4*10^6 one iteration takes seconds, and the first one also pays the
    // kernel's first touch of fresh pages (see hierarchy_bench.cpp).
    if (existsSync(binary))
      run(binary, ['--benchmark_min_time=0.2', '--benchmark_repetitions=3', '--benchmark_report_aggregates_only=true']);
    else console.log(`(${name} not built: Google Benchmark missing)`);
  }
}
if (!surfaceOnly) run(process.execPath, ['bench/contraction.mjs']);
run(process.execPath, ['--expose-gc', 'bench/bench.mjs', ...forward]);
