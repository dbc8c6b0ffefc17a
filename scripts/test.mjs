// Runs every test: the native GoogleTest suites through ctest, then the Jest suites in Node (the
// library against the built wasm, and the demo page in headless Chromium). Ends with one line
// "N passed, N failed" over all of them.
import { spawnSync } from 'node:child_process';
import { readFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
let passed = 0;
let failed = 0;

const ctest = spawnSync('ctest', ['--test-dir', 'build/native', '--output-on-failure'], { cwd: root, encoding: 'utf8' });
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
  ['--experimental-vm-modules', '--expose-gc', 'node_modules/jest/bin/jest.js', '--runInBand', '--json', `--outputFile=${report}`, ...process.argv.slice(2)],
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

console.log(`\n${passed} passed, ${failed} failed`);
process.exit(failed === 0 && ctest.status === 0 && jest.status === 0 ? 0 : 1);
