// What a benchmark run measured on: the machine, the toolchain and the library's commit. Every part
// of docs/benchmarks.json keeps its own copy, since parts are rerun separately (--surface-only, say)
// and figures only compare within one machine and one build.

import { execFileSync } from 'node:child_process';
import { readFileSync, statSync } from 'node:fs';
import { cpus, totalmem, type, release, arch } from 'node:os';
import { relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = fileURLToPath(new URL('..', import.meta.url));

function output(command, args) {
  return execFileSync(command, args, { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim();
}

function distribution() {
  try {
    return /^PRETTY_NAME="?([^"\n]*)"?$/m.exec(readFileSync('/etc/os-release', 'utf8'))?.[1];
  } catch {
    return undefined; // not Linux, or no os-release: the kernel line alone
  }
}

/** The version `emcc --version` names (the wasm figures depend on it), or undefined without emcc. */
function emscriptenVersion() {
  try {
    const first = output('emcc', ['--version']).split('\n')[0];
    return /\b(\d+\.\d+\.\d+)\b/.exec(first)?.[1] ?? first;
  } catch {
    return undefined;
  }
}

export function machineInfo() {
  const list = cpus();
  const distro = distribution();
  return {
    cpu: list[0]?.model.trim() ?? 'unknown',
    cpus: list.length,
    memoryBytes: totalmem(),
    os: `${distro ? `${distro}, ` : ''}${type()} ${release()} ${arch()}`,
    node: process.version,
    emcc: emscriptenVersion(),
  };
}

/**
 * Which build was measured: the commit, whether src/ or wasm/ differ from it, and when the module
 * was built (the figures move with the library, and builds happen while work is in progress).
 */
export function buildInfo() {
  // --no-optional-locks: git status would otherwise refresh the index, under others' git commands.
  const git = (...args) => output('git', ['--no-optional-locks', ...args]);
  const info = {};
  try {
    info.commit = git('rev-parse', '--short', 'HEAD');
    info.sourceModified = git('status', '--porcelain', '--', 'src', 'wasm') !== '';
  } catch {
    // not a git checkout: the module's date alone
  }
  try {
    info.moduleBuilt = statSync(new URL('../dist/restricted-lod.node.wasm', import.meta.url)).mtime.toISOString();
  } catch {
    // no module: the run fails before this matters
  }
  return info;
}

// scripts/bench.mjs runs each part in a process of its own and passes these down, so that the parts
// of one `npm run bench` carry its start and its command line.
export const RUN_ENV = { date: 'RLOD_BENCH_DATE', command: 'RLOD_BENCH_COMMAND' };

function thisCommand() {
  return ['node', ...process.execArgv, relative(ROOT, process.argv[1]), ...process.argv.slice(2)].join(' ');
}

/**
 * The record a part carries: when it ran, how it was invoked, the build and the machine. Taken
 * before the part runs, so that the commit is the one the measured module was built from.
 */
export function runInfo() {
  return {
    date: process.env[RUN_ENV.date] ?? new Date().toISOString(),
    command: process.env[RUN_ENV.command] ?? thisCommand(),
    ...buildInfo(),
    machine: machineInfo(),
  };
}
