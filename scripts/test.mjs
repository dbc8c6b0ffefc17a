// Runs every test: the native GoogleTest suites through ctest, then the Jest suites in Node (the
// library against the built wasm, and the demo page in headless Chromium). Ends with one line
// "N passed, N failed" over all of them.
//
// With CI set it also runs the native suites under AddressSanitizer and UBSan (scripts/sanitize.mjs,
// counted like ctest's) and a 30-second burst of each fuzz target (scripts/fuzz.mjs, one test each);
// RLOD_FUZZ_SECONDS changes the burst, 0 leaves it out.
import { spawnSync } from 'node:child_process';
import { readFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
let passed = 0;
let failed = 0;

const ctest = spawnSync('ctest', ['--test-dir', 'build/native', '--output-on-failure'], {
  cwd: root,
  encoding: 'utf8',
});
process.stdout.write(ctest.stdout ?? '');
process.stderr.write(ctest.stderr ?? '');
const summary = /(\d+)% tests passed, (\d+) tests failed out of (\d+)/.exec(ctest.stdout ?? '');
if (summary) {
  failed += Number(summary[2]);
  passed += Number(summary[3]) - Number(summary[2]);
} else {
  failed += 1;
  console.error('ctest did not run');
}

mkdirSync(join(root, 'build'), { recursive: true });
const report = join(root, 'build', 'jest-report.json');
const jest = spawnSync(
  process.execPath,
  [
    '--experimental-vm-modules',
    '--expose-gc',
    'node_modules/jest/bin/jest.js',
    '--runInBand',
    '--json',
    `--outputFile=${report}`,
    ...process.argv.slice(2),
  ],
  { cwd: root, stdio: 'inherit' },
);
try {
  const results = JSON.parse(readFileSync(report, 'utf8'));
  passed += results.numPassedTests;
  failed += results.numFailedTests + results.numRuntimeErrorTestSuites;
} catch {
  failed += 1;
  console.error('jest did not produce a report');
}
if (jest.status !== 0 && failed === 0) failed += 1;
let extraFailed = 0;

if (process.env.CI) {
  const { sanitize } = await import('./sanitize.mjs');
  console.log('\n== native suites under AddressSanitizer and UBSan (build/sanitize)');
  const s = sanitize();
  if (s.error) console.error(s.error);
  console.log(`sanitize: ${s.passed} passed, ${s.failed} failed (${s.seconds.toFixed(0)} s)`);
  passed += s.passed;
  failed += s.failed;
  extraFailed += s.failed;

  const seconds = Number(process.env.RLOD_FUZZ_SECONDS ?? 30);
  if (seconds > 0) {
    const { FUZZ_TARGETS, buildFuzzers, runTarget } = await import('./fuzz.mjs');
    console.log(`\n== fuzz burst: ${seconds} s per target (build/fuzz)`);
    const started = Date.now();
    try {
      const buildDir = buildFuzzers();
      for (const target of FUZZ_TARGETS) {
        const r = await runTarget(target, { seconds, buildDir });
        if (r.ok) passed += 1;
        else ((failed += 1), (extraFailed += 1));
      }
    } catch (error) {
      console.error(error.message);
      failed += 1;
      extraFailed += 1;
    }
    console.log(`fuzz burst took ${((Date.now() - started) / 1000).toFixed(0)} s`);
  }
}

console.log(`\n${passed} passed, ${failed} failed`);
process.exit(failed === 0 && extraFailed === 0 && ctest.status === 0 && jest.status === 0 ? 0 : 1);
