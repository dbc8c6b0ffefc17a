// `npm run fuzz -- --seconds N`: builds the libFuzzer targets of tests/fuzz (clang, with
// -fsanitize=fuzzer,address,undefined, in build/fuzz) and runs each in turn for N seconds, starting
// from a scratch copy of its seed corpus (tests/fuzz/corpus/<target>), so a run never writes into
// the repository. Ends with "fuzz: N passed, N failed" (one per target).
//
//   --seconds N        per target (default 60)
//   --target NAME      only this target (repeatable): triangulation_build, contract_sequence,
//                      hierarchy_adversarial
//   --keep             keep the scratch directories (the grown corpora) and print where they are
//   --no-build         use the binaries already built (in build/fuzz, or --build-dir)
//   --build-dir DIR    where the binaries are (with --no-build)
//   --nice             run the fuzzers under `nice -n 19` (for long runs on a shared machine)
//   -- ARGS            extra libFuzzer flags, e.g. -- -jobs=2
//
// A crash, leak or sanitizer report stops that target; the input is kept in the scratch directory
// (artifacts/) and its path printed: minimise it with `build/fuzz/<target>_fuzz -minimize_crash=1
// -runs=10000 <input>`, add a regression test, and put the input in the corpus.
import { spawn, spawnSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, readdirSync, rmSync } from 'node:fs';
import { cpus, tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
export const FUZZ_TARGETS = ['triangulation_build', 'contract_sequence', 'hierarchy_adversarial'];

function parseArgs(argv) {
  const args = { seconds: 60, targets: [], keep: false, build: true, nice: false, extra: [], buildDir: undefined };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--') {
      args.extra = argv.slice(i + 1);
      break;
    }
    if (a === '--seconds') args.seconds = Number(argv[++i]);
    else if (a.startsWith('--seconds=')) args.seconds = Number(a.slice(10));
    else if (a === '--target') args.targets.push(argv[++i]);
    else if (a === '--keep') args.keep = true;
    else if (a === '--no-build') args.build = false;
    else if (a === '--nice') args.nice = true;
    else if (a === '--build-dir') args.buildDir = resolve(argv[++i]);
    else throw new Error(`fuzz: unknown argument ${a}`);
  }
  if (!Number.isFinite(args.seconds) || args.seconds <= 0) throw new Error('fuzz: --seconds needs a positive number');
  for (const t of args.targets)
    if (!FUZZ_TARGETS.includes(t)) throw new Error(`fuzz: unknown target ${t} (known: ${FUZZ_TARGETS.join(', ')})`);
  if (!args.targets.length) args.targets = FUZZ_TARGETS;
  args.buildDir ??= FUZZ_BUILD_DIR;
  return args;
}

function run(command, args) {
  console.log(`> ${command} ${args.join(' ')}`);
  const r = spawnSync(command, args, { cwd: root, stdio: 'inherit' });
  if (r.status !== 0) throw new Error(`fuzz: ${command} failed`);
}

const FUZZ_BUILD_DIR = join(root, 'build', 'fuzz');

/** Configures and builds build/fuzz (incremental: cheap when nothing changed); returns the directory. */
export function buildFuzzers(targets = FUZZ_TARGETS) {
  const dir = FUZZ_BUILD_DIR;
  run('cmake', [
    '-S',
    '.',
    '-B',
    dir,
    '-DCMAKE_CXX_COMPILER=clang++',
    '-DCMAKE_BUILD_TYPE=RelWithDebInfo',
    '-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g',
    '-DCMAKE_CXX_FLAGS=',
    '-DRLOD_SANITIZE=address,undefined',
    '-DRLOD_FUZZ=ON',
  ]);
  run('cmake', [
    '--build',
    dir,
    '-j',
    String(Math.max(1, cpus().length)),
    '--target',
    ...targets.map((t) => `${t}_fuzz`),
  ]);
  return dir;
}

// The last "cov: N ft: N corp: N/..." status line and libFuzzer's final stats.
function parseStats(log) {
  const stats = {};
  const statusLines = log.match(/#\d+\s+\w+\s+cov: \d+ ft: \d+ corp: \d+\/\S+/g) ?? [];
  const last = statusLines.at(-1);
  if (last) {
    const m = /cov: (\d+) ft: (\d+) corp: (\d+)\/(\S+)/.exec(last);
    Object.assign(stats, { cov: Number(m[1]), ft: Number(m[2]), corpus: Number(m[3]), corpusSize: m[4] });
  }
  const execs = /stat::number_of_executed_units: (\d+)/.exec(log);
  if (execs) stats.execs = Number(execs[1]);
  return stats;
}

/** Runs one target for `seconds` from a scratch copy of its corpus; resolves to its result. */
export function runTarget(target, { seconds, keep = false, nice = false, extra = [], buildDir = FUZZ_BUILD_DIR }) {
  const binary = join(buildDir, `${target}_fuzz`);
  if (!existsSync(binary)) throw new Error(`fuzz: ${binary} is not built`);
  const scratch = mkdtempSync(join(tmpdir(), `rlod-fuzz-${target}-`));
  const corpus = join(scratch, 'corpus');
  const artifacts = join(scratch, 'artifacts');
  mkdirSync(artifacts);
  const seeds = join(root, 'tests', 'fuzz', 'corpus', target);
  if (existsSync(seeds)) cpSync(seeds, corpus, { recursive: true });
  else mkdirSync(corpus);
  const seedCount = readdirSync(corpus).length;
  const flags = [
    `-max_total_time=${seconds}`,
    '-max_len=4096',
    '-timeout=60',
    '-rss_limit_mb=4096',
    '-print_final_stats=1',
    `-artifact_prefix=${artifacts}/`,
    ...extra,
    corpus,
  ];
  const [command, args] = nice ? ['nice', ['-n', '19', binary, ...flags]] : [binary, flags];
  console.log(`\n> ${target}: ${seconds} s from ${seedCount} seeds (scratch ${scratch})`);
  const started = Date.now();
  return new Promise((resolve) => {
    const child = spawn(command, args, {
      cwd: scratch,
      env: {
        ...process.env,
        ASAN_OPTIONS: 'detect_leaks=1:abort_on_error=0',
        UBSAN_OPTIONS: 'print_stacktrace=1:halt_on_error=1',
      },
      stdio: ['ignore', 'pipe', 'pipe'],
    });
    let log = '';
    const collect = (chunk) => {
      const text = chunk.toString();
      log += text;
      // Progress lines are many; show the new-coverage ones sparsely and every report in full.
      for (const line of text.split('\n'))
        if (/^#\d+\s+(INITED|DONE)|ERROR|SUMMARY|\*\*\*|runtime error|artifact|Test unit written/.test(line))
          console.log(`  ${line}`);
    };
    child.on('error', (error) => collect(Buffer.from(`ERROR: could not start ${command}: ${error.message}\n`)));
    child.stdout.on('data', collect);
    child.stderr.on('data', collect);
    child.on('close', (code) => {
      const stats = parseStats(log);
      // A slow unit is an input that took over 10 s once (under a loaded machine, a nice'd run is
      // stalled for that long); it is kept to look at, not a failure. Crashes, leaks, timeouts and
      // out-of-memory inputs are.
      const found = readdirSync(artifacts);
      const ok = code === 0 && found.every((f) => f.startsWith('slow-unit-'));
      const result = {
        target,
        ok,
        code,
        seconds: (Date.now() - started) / 1000,
        ...stats,
        artifacts: found.map((f) => join(artifacts, f)),
        scratch,
      };
      console.log(
        `  ${target}: ${ok ? 'ok' : 'FAILED'} in ${result.seconds.toFixed(0)} s, ${stats.execs ?? '?'} executions, cov ${stats.cov ?? '?'}, ft ${stats.ft ?? '?'}, corpus ${stats.corpus ?? '?'} (${stats.corpusSize ?? '?'})`,
      );
      for (const a of result.artifacts) console.log(`  input kept: ${a}`);
      if (ok && !keep) rmSync(scratch, { recursive: true, force: true });
      else console.log(`  scratch directory kept: ${scratch}`);
      resolve(result);
    });
  });
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  if (args.build) args.buildDir = buildFuzzers(args.targets);
  const results = [];
  for (const target of args.targets) results.push(await runTarget(target, args));
  const passed = results.filter((r) => r.ok).length;
  console.log(`\nfuzz: ${passed} passed, ${results.length - passed} failed`);
  process.exit(passed === results.length ? 0 : 1);
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  main().catch((error) => {
    console.error(error.message);
    console.log('\nfuzz: 0 passed, 1 failed');
    process.exit(1);
  });
}
