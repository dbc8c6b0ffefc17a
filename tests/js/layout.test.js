// The JavaScript's layout (docs/DESIGN.md "Layout"): no import cycle among the modules of wasm/,
// tiles/, lib/, web/ and bin/ (static, re-exported and literal dynamic imports alike), and no module
// that lets another set its module-level state (an exported set...() function): what a feature needs
// of its environment comes down as the entry's platform object.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const FOLDERS = ['wasm', 'tiles', 'lib', 'web', 'bin'];

function modulesUnder(dir) {
  const out = [];
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (name === 'node_modules' || name === 'dist') continue;
    if (statSync(path).isDirectory()) out.push(...modulesUnder(path));
    else if (/\.(m?js)$/.test(name)) out.push(path);
  }
  return out;
}

const SPECIFIERS = [
  /\bimport\s+(?:[\w*{}\s,$]+\s+from\s+)?['"]([^'"]+)['"]/g, // import x from '...', import '...'
  /\bexport\s+(?:\*|\{[^}]*\})\s*(?:as\s+\w+\s+)?from\s+['"]([^'"]+)['"]/g, // export ... from '...'
  /\bimport\(\s*['"]([^'"]+)['"]\s*\)/g, // import('...')
];

/** The modules `file` imports, as absolute paths (relative specifiers only; queries such as ?url dropped). */
function importsOf(file) {
  const source = readFileSync(file, 'utf8').replace(/^\s*\/\/.*$/gm, '');
  const found = new Set();
  for (const pattern of SPECIFIERS)
    for (const m of source.matchAll(pattern)) {
      const spec = m[1].split('?')[0];
      if (spec.startsWith('.') && /\.(m?js)$/.test(spec)) found.add(resolve(dirname(file), spec));
    }
  return [...found];
}

const modules = FOLDERS.flatMap((f) => modulesUnder(join(root, f)));
const graph = new Map(modules.map((m) => [m, importsOf(m).filter((d) => modules.includes(d))]));

/** Every cycle's modules (strongly connected components of more than one module, or a self-import). */
function cycles() {
  let index = 0;
  const order = new Map(),
    low = new Map(),
    stack = [],
    onStack = new Set(),
    found = [];
  const visit = (v) => {
    order.set(v, index);
    low.set(v, index++);
    stack.push(v);
    onStack.add(v);
    for (const w of graph.get(v)) {
      if (!order.has(w)) {
        visit(w);
        low.set(v, Math.min(low.get(v), low.get(w)));
      } else if (onStack.has(w)) low.set(v, Math.min(low.get(v), order.get(w)));
    }
    if (low.get(v) === order.get(v)) {
      const component = [];
      let w;
      do {
        w = stack.pop();
        onStack.delete(w);
        component.push(relative(root, w));
      } while (w !== v);
      if (component.length > 1 || graph.get(v).includes(v)) found.push(component.sort());
    }
  };
  for (const v of graph.keys()) if (!order.has(v)) visit(v);
  return found;
}

test('the import graph is read: entries reach the features', () => {
  expect(modules.length).toBeGreaterThan(60);
  const node = graph.get(join(root, 'wasm', 'node.js')).map((d) => relative(root, d));
  expect(node).toEqual(expect.arrayContaining(['wasm/api.js', 'wasm/node-platform.js', 'tiles/write-tileset.js']));
  expect(graph.get(join(root, 'wasm', 'worker-node.js')).map((d) => relative(root, d))).toContain(
    'wasm/library-jobs.js',
  );
});

test('no import cycle in wasm/, tiles/, lib/, web/ and bin/', () => {
  expect(cycles()).toEqual([]);
});

test('the worker layer knows no kind of job; the features bring theirs', () => {
  for (const layer of ['wasm/worker-pool.js', 'wasm/worker-jobs.js']) {
    const deps = graph.get(join(root, layer)).map((d) => relative(root, d));
    expect(deps.filter((d) => /tiles\/|region|library-jobs|api\.js/.test(d))).toEqual([]);
    expect(readFileSync(join(root, layer), 'utf8')).not.toMatch(/'(tiles|region|pool)\.\w+'/);
  }
});

test('no module lets another set its module-level state', () => {
  const setters = modules.filter(
    (m) =>
      /^export\s+(async\s+)?function\s+set[A-Z]/m.test(readFileSync(m, 'utf8')) && !m.includes(`${join(root, 'web')}`),
  );
  expect(setters.map((m) => relative(root, m))).toEqual([]);
});

// src/ in folders by layer, lowest first (docs/DESIGN.md "Where each part lives"): a file includes
// only its own folder's headers and those of lower layers; the public header and the internal one
// at the top may include any.
const LAYERS = [
  'base',
  'geometry',
  'mesh',
  'contraction',
  'errors',
  'rounds',
  'hierarchy',
  'build',
  'build/regions',
  '.',
];

function sourcesUnder(dir) {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? sourcesUnder(path) : /\.(h|cpp)$/.test(name) ? [path] : [];
  });
}

const layerOf = (path) => LAYERS.indexOf(dirname(relative(join(root, 'src'), path)) || '.');

test('every file of src/ is in a layer, and no include goes up a layer', () => {
  const sources = sourcesUnder(join(root, 'src'));
  expect(sources.length).toBeGreaterThan(60);
  const unplaced = sources.filter((f) => layerOf(f) < 0).map((f) => relative(root, f));
  expect(unplaced).toEqual([]);
  const upward = [];
  for (const file of sources)
    for (const m of readFileSync(file, 'utf8').matchAll(/^#include "([^"]+)"/gm)) {
      const target = join(root, 'src', m[1]);
      const layer = layerOf(target);
      if (layer < 0)
        upward.push(`${relative(root, file)} includes "${m[1]}", which is in no layer (includes are src-relative)`);
      else if (layer > layerOf(file))
        upward.push(
          `${relative(root, file)} includes "${m[1]}" (layer ${LAYERS[layer]} is above ${LAYERS[layerOf(file)]})`,
        );
    }
  expect(upward).toEqual([]);
});
