// Sets up what `npm test`, `npm run demo` and `npm run bench` need on a fresh Debian machine:
// Debian packages (through apt-get when running as root, otherwise it names the exact command) and
// the npm packages of package-lock.json. Safe to run again: it only installs what is missing.
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const forTests = !process.argv.includes('--no-browser');

// package -> how to tell it is installed
const packages = [
  ['cmake', () => has('cmake')],
  ['g++', () => has('g++')],
  ['make', () => has('make')],
  ['emscripten', () => has('emcc')],
  ['libgtest-dev', () => existsSync('/usr/include/gtest/gtest.h')],
  ['libbenchmark-dev', () => existsSync('/usr/include/benchmark/benchmark.h')],
];
if (forTests) packages.push(['chromium', () => existsSync('/usr/bin/chromium')]);
// clang-format: the C++ half of the style check (tests/js/format.test.js, npm run format).
if (forTests) packages.push(['clang-format', () => has('clang-format')]);
// clang with libFuzzer and the sanitizer runtimes: npm run fuzz, npm run test:sanitize, and npm test
// under CI, which runs both. Debian 12's clang is clang-14, whose runtimes are libclang-rt-14-dev.
if (forTests || process.argv.includes('--sanitizers')) {
  packages.push(['clang', () => has('clang++')]);
  packages.push([`libclang-rt-${clangMajor()}-dev`, () => hasFuzzerRuntime()]);
}

function clangMajor() {
  const r = spawnSync('clang++', ['--version'], { encoding: 'utf8' });
  const m = /clang version (\d+)/.exec(r.stdout ?? '');
  return m ? m[1] : '14';
}

function hasFuzzerRuntime() {
  const r = spawnSync('clang++', ['-print-file-name=libclang_rt.fuzzer-x86_64.a'], { encoding: 'utf8' });
  const path = (r.stdout ?? '').trim();
  if (path.startsWith('/') && existsSync(path)) return true;
  // Older clang spells it by resource directory.
  const dir = spawnSync('clang++', ['-print-resource-dir'], { encoding: 'utf8' }).stdout?.trim();
  return !!dir && existsSync(join(dir, 'lib', 'linux', 'libclang_rt.fuzzer-x86_64.a'));
}

function has(command) {
  return spawnSync('sh', ['-c', `command -v ${command}`], { stdio: 'ignore' }).status === 0;
}

const missing = packages.filter(([, installed]) => !installed()).map(([name]) => name);
if (missing.length) {
  const command = `apt-get install -y --no-install-recommends ${missing.join(' ')}`;
  if (process.getuid?.() !== 0) {
    console.error(
      `restricted-lod needs these Debian packages: ${missing.join(', ')}.\nInstall them with:\n  sudo apt-get update && sudo ${command}`,
    );
    process.exit(1);
  }
  console.log(`installing Debian packages: ${missing.join(' ')}`);
  const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
  execFileSync('apt-get', ['update'], { stdio: 'inherit', env });
  execFileSync('sh', ['-c', command], { stdio: 'inherit', env });
}

// npm packages: install when node_modules is missing or older than the lock file.
const lock = join(root, 'package-lock.json');
const installed = join(root, 'node_modules', '.package-lock.json');
if (!existsSync(installed) || (existsSync(lock) && statSync(lock).mtimeMs > statSync(installed).mtimeMs + 1000)) {
  console.log('installing npm packages (npm ci)');
  execFileSync('npm', ['ci', '--no-audit', '--no-fund'], { cwd: root, stdio: 'inherit' });
}
