// Defaults are written once, in src/base/options.h (and the wrapper's stride); the types and the API
// document repeat them for readers. This test reads both documents and compares every default with
// what the built module says, so that neither can drift.
import { readFileSync } from 'node:fs';
import { init } from '../../wasm/node.js';
import { TILE_DEFAULTS } from '../../tiles/tile-options.js';

const read = (path) => readFileSync(new URL(`../../${path}`, import.meta.url), 'utf8');

// A documented default: a number (or "a / b"), Infinity, true/false, or a quoted string.
function valueOf(text) {
  const t = text.trim();
  const quoted = /^'([^']*)'$/.exec(t);
  if (quoted) return quoted[1];
  if (t === 'true' || t === 'false') return t === 'true';
  if (t === 'Infinity') return Infinity;
  const ratio = /^(-?[\d.]+)\s*\/\s*([\d.]+)$/.exec(t);
  if (ratio) return Number(ratio[1]) / Number(ratio[2]);
  if (/^-?[\d.]+(e-?\d+)?$/.test(t)) return Number(t);
  throw new Error(`not a default value: ${text}`);
}

/** name -> default, from the `@default` tags of an interface (HierarchyOptions) in wasm/index.d.ts. */
function typedDefaults(name = 'HierarchyOptions') {
  const source = read('wasm/index.d.ts');
  const body = new RegExp(`export interface ${name} \\{([\\s\\S]*?)\\n\\}`).exec(source)[1];
  const found = {};
  for (const m of body.matchAll(/\/\*\*((?:(?!\*\/)[\s\S])*)\*\/\s*(\w+)\?:/g)) {
    const tag = /@default\s+(.+)/.exec(m[1]);
    if (tag) found[m[2]] = valueOf(tag[1]);
  }
  return found;
}

/** name -> default, from the buildHierarchy options block of docs/API.md. */
function documentedDefaults() {
  const source = read('docs/API.md');
  const block = /lod\.buildHierarchy\(positions, indices, \{\n([\s\S]*?)\n\}\);/.exec(source)[1];
  const found = {};
  for (const m of block.matchAll(/^\s+(\w+):\s*([^,/][^,]*?),\s*(\/\/|$)/gm)) {
    if (/^[A-Z]/.test(m[2]) && m[2] !== 'Infinity') continue; // a type (Uint32Array, AbortSignal), not a value
    if (m[2].startsWith('(')) continue; // a callback
    found[m[1]] = valueOf(m[2]);
  }
  return found;
}

let defaults;
beforeAll(async () => {
  defaults = (await init()).defaultOptions();
});

test('the module states a default for every option the types list as defaulted', () => {
  expect(Object.keys(defaults).sort()).toEqual(Object.keys(typedDefaults()).sort());
});

test("wasm/index.d.ts documents the module's defaults", () => {
  const typed = typedDefaults();
  for (const [name, value] of Object.entries(defaults)) expect([name, typed[name]]).toEqual([name, value]);
});

test("docs/API.md documents the module's defaults", () => {
  const documented = documentedDefaults();
  for (const [name, value] of Object.entries(defaults)) {
    expect(documented).toHaveProperty(name);
    if (typeof value === 'number' && Number.isFinite(value)) expect(documented[name]).toBeCloseTo(value, 12);
    else expect([name, documented[name]]).toEqual([name, value]);
  }
});

test('a changed default would be caught: the parsers read real values', () => {
  expect(valueOf('1 / 28')).toBeCloseTo(1 / 28, 15);
  expect(valueOf("'auto'")).toBe('auto');
  expect(Object.keys(documentedDefaults()).length).toBeGreaterThanOrEqual(Object.keys(defaults).length);
});

/** name -> default, from the lod.buildTiles options block of docs/API.md (several options a line). */
function documentedTileDefaults() {
  const block = /lod\.buildTiles\(dem, \{[^\n]*\n([\s\S]*?)\n\}\);/.exec(read('docs/API.md'))[1];
  const found = {};
  for (const line of block.split('\n')) {
    const code = line.split('//')[0];
    for (const m of code.matchAll(/(\w+):\s*(-?[\d.]+|'[^']*')\s*(?=,|$)/g)) found[m[1]] = valueOf(m[2]);
  }
  return found;
}

test("the tile options' defaults, written once in tiles/tile-options.js, are the ones the types and docs/API.md give", () => {
  expect(typedDefaults('TileOptions')).toEqual({ ...TILE_DEFAULTS });
  expect(documentedTileDefaults()).toEqual({ ...TILE_DEFAULTS });
});
