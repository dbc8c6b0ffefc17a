// Applies the project's style: Prettier on the JavaScript (.prettierrc.json, .prettierignore) and
// clang-format on the C++ (.clang-format). `npm run format`; `--check` only reports (exit 1 when a
// file would change), as tests/js/format.test.js does.
import { spawnSync } from 'node:child_process';
import { readdirSync, statSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const check = process.argv.includes('--check');
export const JS_FOLDERS = ['wasm', 'tiles', 'lib', 'web', 'bin', 'scripts', 'bench', 'tests'];
export const CPP_FOLDERS = ['src', 'wasm', 'tests/native', 'tests/fuzz', 'bench/native'];

/** The C++ sources under the folders (not the fuzz corpora). */
export function cppFiles() {
  const out = [];
  const walk = (dir) => {
    for (const name of readdirSync(dir)) {
      const path = join(dir, name);
      if (statSync(path).isDirectory()) {
        if (name !== 'corpus') walk(path);
      } else if (/\.(h|cpp)$/.test(name)) out.push(relative(root, path));
    }
  };
  for (const folder of CPP_FOLDERS) walk(join(root, folder));
  return [...new Set(out)];
}

/** Runs both formatters (or checks); returns the files that are not formatted (check) or []. */
export function format({ check: checkOnly = check } = {}) {
  const prettier = spawnSync(
    process.execPath,
    [
      join(root, 'node_modules/prettier/bin/prettier.cjs'),
      checkOnly ? '--list-different' : '--write',
      ...JS_FOLDERS.map((f) => `${f}/**/*.{js,mjs}`),
    ],
    { cwd: root, encoding: 'utf8' },
  );
  const unformatted = checkOnly ? prettier.stdout.split('\n').filter(Boolean) : [];
  if (prettier.status !== 0 && !(checkOnly && prettier.status === 1))
    throw new Error(`prettier failed: ${prettier.stderr}`);
  for (const file of cppFiles()) {
    const r = spawnSync('clang-format', checkOnly ? ['--dry-run', '-Werror', file] : ['-i', file], {
      cwd: root,
      encoding: 'utf8',
    });
    if (r.error) throw new Error(`clang-format: ${r.error.message} (Debian's clang-format package)`);
    if (r.status !== 0) {
      if (!checkOnly) throw new Error(`clang-format failed on ${file}: ${r.stderr}`);
      unformatted.push(file);
    }
  }
  return unformatted;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const left = format();
  if (check && left.length) {
    console.error(`not formatted (npm run format):\n  ${left.join('\n  ')}`);
    process.exit(1);
  }
}
