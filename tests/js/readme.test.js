// The README's first example runs as written (against this checkout instead of the installed
// package) and prints what its comments say: level 0 is the input with no error, and each level
// after it has fewer triangles and a finite error.
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { execFileSync } from 'node:child_process';

const root = new URL('../../', import.meta.url);
const readme = readFileSync(new URL('README.md', root), 'utf8');

test('the first example builds coarser and coarser levels of the grid it makes', () => {
  const section = readme.slice(readme.indexOf('## A first example'));
  const code = /```js\n([\s\S]*?)```/.exec(section)[1];
  expect(code).toContain("from 'restricted-lod'");
  const entry = pathToFileURL(join(root.pathname, 'wasm', 'node.js')).href;
  // The example logs "level triangles error" per level; the check reads them back.
  const program = code
    .replace("from 'restricted-lod'", `from '${entry}'`)
    .replace(/onProgress: \(round, vertexCount\) => console\.log\(round, vertexCount\),/, '');
  const dir = mkdtempSync(join(tmpdir(), 'rlod-readme-'));
  try {
    writeFileSync(join(dir, 'example.mjs'), `${program}\n`);
    const lines = execFileSync(process.execPath, [join(dir, 'example.mjs')], { encoding: 'utf8' })
      .trim()
      .split('\n');
    const levels = lines.map((l) => l.split(' ').map(Number));
    expect(levels.length).toBeGreaterThan(10);
    expect(levels[0]).toEqual([0, 2 * 256 * 256, 0]);
    for (let i = 1; i < levels.length; i++) {
      expect(levels[i][0]).toBe(i);
      expect(levels[i][1]).toBeLessThan(levels[i - 1][1]);
      expect(levels[i][2]).toBeGreaterThanOrEqual(0);
      expect(Number.isFinite(levels[i][2])).toBe(true);
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
