// `npm run test:sanitize`: the native GoogleTest suites (tests/native) built with
// -fsanitize=address,undefined -fno-sanitize-recover=undefined in build/sanitize (clang when
// present, else g++), and run through ctest with leak detection on. Any sanitizer report fails
// its suite. Ends with "sanitize: N passed, N failed" (ctest's test counts).
//
//   --no-build   run what build/sanitize already has
//   -- ARGS      extra ctest arguments, e.g. -- -R cuts_test
import { spawnSync } from 'node:child_process';
import { cpus } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const dir = join(root, 'build', 'sanitize');

function has(command) {
  return spawnSync('sh', ['-c', `command -v ${command}`], { stdio: 'ignore' }).status === 0;
}

function run(command, args) {
  console.log(`> ${command} ${args.join(' ')}`);
  return spawnSync(command, args, { cwd: root, stdio: 'inherit' }).status === 0;
}

/** Builds and runs the sanitized suites; returns { passed, failed, seconds }. */
export function sanitize({ build = true, ctestArgs = [] } = {}) {
  const started = Date.now();
  if (build) {
    const compiler = has('clang++') ? 'clang++' : 'g++';
    const configured = run('cmake', [
      '-S',
      '.',
      '-B',
      dir,
      `-DCMAKE_CXX_COMPILER=${compiler}`,
      '-DCMAKE_BUILD_TYPE=RelWithDebInfo',
      // -O1 keeps the sanitizers' reports exact and the suites fast enough; no NDEBUG.
      '-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g',
      '-DRLOD_SANITIZE=address,undefined',
      '-DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON',
    ]);
    if (!configured || !run('cmake', ['--build', dir, '-j', String(Math.max(1, cpus().length))]))
      return { passed: 0, failed: 1, seconds: (Date.now() - started) / 1000, error: 'the sanitizer build failed' };
  }
  const ctest = spawnSync('ctest', ['--test-dir', dir, '--output-on-failure', ...ctestArgs], {
    cwd: root,
    encoding: 'utf8',
    maxBuffer: 1 << 28,
    env: {
      ...process.env,
      ASAN_OPTIONS: 'detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1',
      UBSAN_OPTIONS: 'print_stacktrace=1:halt_on_error=1',
    },
  });
  process.stdout.write(ctest.stdout ?? '');
  process.stderr.write(ctest.stderr ?? '');
  const summary = /(\d+)% tests passed, (\d+) tests failed out of (\d+)/.exec(ctest.stdout ?? '');
  const seconds = (Date.now() - started) / 1000;
  if (!summary) return { passed: 0, failed: 1, seconds, error: 'ctest did not run' };
  const failed = Number(summary[2]);
  return {
    passed: Number(summary[3]) - failed,
    failed: failed + (ctest.status !== 0 && failed === 0 ? 1 : 0),
    seconds,
  };
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const argv = process.argv.slice(2);
  const dash = argv.indexOf('--');
  const r = sanitize({ build: !argv.includes('--no-build'), ctestArgs: dash >= 0 ? argv.slice(dash + 1) : [] });
  if (r.error) console.error(r.error);
  console.log(`\n(${r.seconds.toFixed(0)} s)\nsanitize: ${r.passed} passed, ${r.failed} failed`);
  process.exit(r.failed === 0 ? 0 : 1);
}
