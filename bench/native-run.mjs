// The native Google Benchmark suites (bench/native/, built into build/native by scripts/build.mjs):
// each binary prints its console table as usual and writes its JSON, which becomes the `native` part
// of docs/benchmarks.json.
//   node bench/native-run.mjs [--filter REGEX]   (REGEX goes to --benchmark_filter)

import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { runInfo } from './run-info.mjs';
import { recordParts } from './results-file.mjs';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
export const NATIVE_BINARIES = ['predicates_bench', 'hierarchy_bench'];
// Medians of 3: at n = 4*10^6 one iteration takes seconds, and the first one also pays the kernel's
// first touch of fresh pages (see hierarchy_bench.cpp).
const ARGS = ['--benchmark_min_time=0.2', '--benchmark_repetitions=3', '--benchmark_report_aggregates_only=true'];
// Fields of a Google Benchmark JSON entry that are not user counters.
const STANDARD_FIELDS = new Set([
  'name',
  'family_index',
  'per_family_instance_index',
  'run_name',
  'run_type',
  'repetitions',
  'repetition_index',
  'threads',
  'aggregate_name',
  'aggregate_unit',
  'iterations',
  'real_time',
  'cpu_time',
  'time_unit',
  'label',
  'error_occurred',
  'error_message',
]);

/**
 * One row per benchmark from Google Benchmark's JSON: the median aggregate (or the single run
 * without repetitions), the cv of its wall time, and its user counters as Google Benchmark
 * finalised them (a kIsRate | kInvert counter is seconds per unit).
 */
export function benchmarkRows(json) {
  const byRun = new Map();
  for (const b of json.benchmarks) {
    const key = b.run_name ?? b.name;
    if (!byRun.has(key)) byRun.set(key, {});
    const entry = byRun.get(key);
    if (b.run_type !== 'aggregate') entry.single = b;
    else entry[b.aggregate_name] = b;
  }
  return [...byRun.entries()].map(([name, { median, cv, single }]) => {
    const b = median ?? single;
    const counters = Object.fromEntries(Object.entries(b).filter(([k]) => !STANDARD_FIELDS.has(k)));
    return { name, realTime: b.real_time, cpuTime: b.cpu_time, timeUnit: b.time_unit, cv: cv?.real_time, counters };
  });
}

/** Google Benchmark writes NaN and inf as bare words (a cv of counters that are all zero, say). */
export function parseBenchmarkJson(text) {
  return JSON.parse(text.replace(/:\s*-?(nan|inf(inity)?)\b/gi, ': null'));
}

function contextOf({ context: c }) {
  // No host name: the document is committed, and the CPU line says what matters.
  return {
    numCpus: c.num_cpus,
    mhzPerCpu: c.mhz_per_cpu,
    loadAvg: c.load_avg ?? [],
    libraryBuildType: c.library_build_type,
    cpuScalingEnabled: c.cpu_scaling_enabled,
  };
}

function runBinary(name, filter) {
  const binary = join(ROOT, 'build/native', name);
  if (!existsSync(binary)) {
    console.log(`(${name} not built: Google Benchmark missing)`);
    return { name, missing: 'not built (Google Benchmark missing)' };
  }
  const out = join(ROOT, 'build/bench', `${name}.json`);
  mkdirSync(join(ROOT, 'build/bench'), { recursive: true });
  rmSync(out, { force: true }); // a filter matching nothing writes no file: never read an old one
  const args = [
    ...ARGS,
    ...(filter ? [`--benchmark_filter=${filter}`] : []),
    `--benchmark_out=${out}`,
    '--benchmark_out_format=json',
  ];
  console.log(`\n> ${binary} ${args.join(' ')}`);
  const r = spawnSync(binary, args, { cwd: ROOT, stdio: 'inherit' });
  if (r.status !== 0) throw new Error(`${name} exited with ${r.status ?? r.signal}`);
  const text = existsSync(out) ? readFileSync(out, 'utf8') : '';
  if (!text.trim()) return { name, missing: filter ? `no benchmark matches ${filter}` : 'the binary wrote no results' };
  const json = parseBenchmarkJson(text);
  return { name, context: contextOf(json), benchmarks: benchmarkRows(json) };
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const argv = process.argv.slice(2);
  const i = argv.indexOf('--filter');
  const filter = i >= 0 ? argv[i + 1] : undefined;
  if (argv.length !== (i >= 0 ? 2 : 0) || (i >= 0 && !filter))
    throw new Error('usage: node bench/native-run.mjs [--filter REGEX]');
  const meta = runInfo();
  const binaries = NATIVE_BINARIES.map((name) => runBinary(name, filter));
  recordParts({ native: { filter, binaries } }, meta);
}
