// Builds the native library and tests (CMake) and the two wasm modules (emcmake), into build/ and dist/.
//   node scripts/build.mjs              both
//   node scripts/build.mjs --wasm-only  only the wasm modules (the demo needs nothing else)
import { execFileSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync } from 'node:fs';
import { cpus } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const jobs = String(Math.max(1, cpus().length));
const wasmOnly = process.argv.includes('--wasm-only');

function run(command, args, env = {}) {
  console.log(`> ${command} ${args.join(' ')}`);
  execFileSync(command, args, { cwd: root, stdio: 'inherit', env: { ...process.env, ...env } });
}

if (!wasmOnly) {
  run('cmake', ['-S', '.', '-B', 'build/native', '-DCMAKE_BUILD_TYPE=Release']);
  run('cmake', ['--build', 'build/native', '-j', jobs]);
}

// Debian's Emscripten runs its JS optimizer with the node on PATH; when that is not Debian's own
// node it cannot find its packages without NODE_PATH.
const emEnv = existsSync('/usr/share/nodejs') ? { NODE_PATH: '/usr/share/nodejs' } : {};
run('emcmake', ['cmake', '-S', '.', '-B', 'build/wasm', '-DCMAKE_BUILD_TYPE=Release'], emEnv);
run('cmake', ['--build', 'build/wasm', '-j', jobs], emEnv);
mkdirSync(join(root, 'dist'), { recursive: true });
for (const name of [
  'restricted-lod.node.cjs',
  'restricted-lod.node.wasm',
  'restricted-lod.web.js',
  'restricted-lod.web.wasm',
])
  copyFileSync(join(root, 'build/wasm', name), join(root, 'dist', name));
console.log('built dist/');
