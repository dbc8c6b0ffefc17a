// The npm package as users meet it: `npm pack`, install the tarball into an empty project outside the
// repository, import it there from Node (and its browser entry, with fetch stubbed), type-check a
// usage example against the shipped declarations. Also the declarations themselves, in the repo.
import { execFileSync, spawnSync } from 'node:child_process';
import { copyFileSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, sep } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const tsc = join(root, 'node_modules', 'typescript', 'bin', 'tsc');

let work; // temp dir outside the repository
let consumer; // the empty project the tarball is installed into
let packed; // npm pack --json output for the tarball

// Runs a Node ES module inside the consumer project; returns what it printed as JSON.
function runInConsumer(name, source) {
  writeFileSync(join(consumer, name), source);
  const out = execFileSync(process.execPath, [name], { cwd: consumer, encoding: 'utf8', timeout: 30000 });
  return JSON.parse(out);
}

// A square grid of n x n vertices, two CCW triangles per cell (inlined: lib/ is not in the package).
const GRID_SOURCE = `
function grid(n) {
  const positions = new Float32Array(n * n * 3);
  for (let v = 0; v < n * n; v++) {
    positions[3 * v] = v % n;
    positions[3 * v + 1] = Math.floor(v / n);
    positions[3 * v + 2] = Math.sin(v);
  }
  const indices = [];
  for (let r = 0; r < n - 1; r++)
    for (let c = 0; c < n - 1; c++) {
      const a = r * n + c;
      indices.push(a, a + 1, a + n + 1, a, a + n + 1, a + n);
    }
  return { positions, indices: new Uint32Array(indices) };
}
function summary(lod) {
  const { positions, indices } = grid(9);
  const h = lod.buildHierarchy(positions, indices, { keepBoundary: true });
  const canon = (ids) => {
    const out = [];
    for (let t = 0; t < ids.length; t += 3) {
      const tri = [ids[t], ids[t + 1], ids[t + 2]];
      const m = tri.indexOf(Math.min(...tri));
      out.push([tri[m], tri[(m + 1) % 3], tri[(m + 2) % 3]].join());
    }
    return out.sort().join(' ');
  };
  const result = { levelCount: h.levelCount, triangles: h.stats.levelTriangleCounts, level0IsInput: canon(h.level(0).indices) === canon(indices) };
  h.delete();
  return result;
}
`;

beforeAll(() => {
  work = mkdtempSync(join(tmpdir(), 'restricted-lod-pack-'));
  const out = execFileSync('npm', ['pack', '--json', '--pack-destination', work], {
    cwd: root,
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  [packed] = JSON.parse(out);
  consumer = join(work, 'consumer');
  mkdirSync(consumer);
  writeFileSync(join(consumer, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
  // The package's own dependencies (geotiff, fast-png) come from npm's cache when it has them and
  // from the registry otherwise: `npm ci` caches tarballs but not the registry's package documents
  // that resolving a tarball's dependency ranges needs, so an --offline install fails on a machine
  // whose cache is new.
  execFileSync('npm', ['install', '--prefer-offline', '--no-audit', '--no-fund', join(work, packed.filename)], {
    cwd: consumer,
    stdio: ['ignore', 'pipe', 'pipe'],
  });
}, 120000);

afterAll(() => {
  if (work) rmSync(work, { recursive: true, force: true });
});

describe('npm pack', () => {
  test('the tarball holds the built wasm and JS, the types and the licence, nothing else', () => {
    const files = packed.files.map((f) => f.path);
    for (const needed of [
      'package.json',
      'LICENSE',
      'wasm/api.js',
      'wasm/options.js',
      'wasm/handles.js',
      'wasm/cuts.js',
      'wasm/node.js',
      'wasm/browser.js',
      'wasm/index.d.ts',
      'dist/restricted-lod.node.cjs',
      'dist/restricted-lod.node.wasm',
      'dist/restricted-lod.web.js',
      'dist/restricted-lod.web.wasm',
    ])
      expect(files).toContain(needed);
    for (const f of files) {
      expect(f).not.toMatch(/^(src|tests|web|bench|build|node_modules|scripts|fixtures|lib)\//);
      expect(f).not.toMatch(/\.(cpp|h|cmake)$|CMakeLists/);
    }
    // Everything outside the required set is README.md (which npm adds when it exists).
    // The terrain tiles (docs/tiles.md) add their worker pool, the tile modules and the command line.
    const extra = files.filter(
      (f) =>
        !/^(package\.json|LICENSE|README\.md|wasm\/(api|options|handles|cuts|seams|node|browser|worker-pool|worker-jobs|worker-node|worker-web|node-workers|async-build|heap|region-jobs|library-jobs|node-platform|web-platform|module-of|describe|progress|input-checks|memory-reserve|triangulation|hierarchy)\.js|wasm\/index\.d\.ts|tiles\/[a-z-]+\.js|bin\/restricted-lod\.js|dist\/restricted-lod\.(node\.cjs|node\.wasm|web\.js|web\.wasm))$/.test(
          f,
        ),
    );
    expect(extra).toEqual([]);
  });

  test('every target named in package.json "exports" is in the tarball', () => {
    const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));
    const targets = [];
    const walk = (node) => (typeof node === 'string' ? targets.push(node) : Object.values(node).forEach(walk));
    walk(pkg.exports);
    targets.push(pkg.types);
    const files = packed.files.map((f) => f.path);
    expect(targets.length).toBeGreaterThan(3);
    for (const t of targets) expect(files).toContain(t.replace(/^\.\//, ''));
  });
});

describe('installed into an empty project outside the repository', () => {
  test('the project is outside the repository', () => {
    expect(consumer.startsWith(root + sep)).toBe(false);
  });

  test("`import { init } from 'restricted-lod'` in Node builds a hierarchy from the installed copy", () => {
    const r = runInConsumer(
      'node-entry.mjs',
      `${GRID_SOURCE}
import { init } from 'restricted-lod';
const lod = await init();
console.log(JSON.stringify({ resolved: import.meta.resolve('restricted-lod'), ...summary(lod) }));
`,
    );
    expect(r.resolved).toBe(pathToFileURL(join(consumer, 'node_modules', 'restricted-lod', 'wasm', 'node.js')).href);
    expect(r.triangles[0]).toBe(128); // 2 * 8 * 8
    expect(r.levelCount).toBeGreaterThan(2);
    expect(r.triangles.length).toBe(r.levelCount);
    // keepBoundary: the 32 boundary vertices stay, so the coarsest level still has >= 30 triangles
    // (a disk with B boundary vertices and no interior ones has B - 2 triangles).
    expect(r.triangles.at(-1)).toBeGreaterThanOrEqual(30);
    expect(r.level0IsInput).toBe(true);
  });

  test('the runtime objects have exactly the fields wasm/index.d.ts declares', () => {
    const r = runInConsumer(
      'shapes.mjs',
      `${GRID_SOURCE}
import { init } from 'restricted-lod';
const lod = await init();
const keys = (o) => Object.keys(o).sort();
const { positions, indices } = grid(9);
const h = lod.buildHierarchy(positions, indices);
const t = new lod.Triangulation(positions, indices);
const plan = t.contractibility(40);
const shapes = {
  lod: keys(lod), level: keys(h.level(0)), stats: keys(h.stats), round0: keys(h.stats.rounds[0]),
  contractibility: keys(plan), contract: keys(t.contract(40)), round: keys(t.round()), validate: keys(t.validate()),
  types: [h.locate(1.5, 1.2, 0).constructor.name, h.level(0).indices.constructor.name, t.link(41).constructor.name,
    t.oneStepTargets(41).constructor.name, t.indices().constructor.name, Array.isArray(plan.flipped), typeof t.flip(41, 42),
    Array.isArray(h.stats.maxError), typeof t.vertexCount, typeof h.levelCount],
};
h.delete();
t.delete();
console.log(JSON.stringify(shapes));
`,
    );
    expect(r).toEqual({
      lod: [
        'Triangulation',
        'buildHierarchy',
        'buildHierarchyAsync',
        'buildTiles',
        'defaultOptions',
        'heapTopBytes',
        'memoryBytes',
        'weldByPosition',
      ],
      level: ['indices', 'triangleCount', 'vertexCount'],
      stats: [
        'buildMs',
        'dagEdges',
        'dagNodes',
        'levelTriangleCounts',
        'levelVertexCounts',
        'maxError',
        'memoryBytes',
        'mode',
        'rounds',
      ],
      round0: ['removed', 'steps'],
      contractibility: ['flipped', 'flips', 'k', 'target'],
      contract: ['flips', 'k', 'target'],
      round: ['contracted', 'steps', 'targets'],
      validate: ['message', 'ok'],
      types: [
        'Uint32Array',
        'Uint32Array',
        'Uint32Array',
        'Uint32Array',
        'Uint32Array',
        true,
        'boolean',
        true,
        'number',
        'number',
      ],
    });
  });

  test('buildHierarchyAsync runs its workers from the installed copy and gives a valid hierarchy', () => {
    const r = runInConsumer(
      'async.mjs',
      `${GRID_SOURCE}
import { init } from 'restricted-lod';
const lod = await init();
const { positions, indices } = grid(129);
let regionsSeen = 0;
const onProgress = (round, count, detail) => { if (detail.inWorkers) regionsSeen = Math.max(regionsSeen, detail.regions.length); };
const h = await lod.buildHierarchyAsync(positions, indices, { workers: 2, onProgress });
const result = { regionsSeen, levelCount: h.levelCount, first: h.stats.levelTriangleCounts[0], last: h.stats.levelTriangleCounts.at(-1) };
h.delete();
console.log(JSON.stringify(result));
`,
    );
    expect(r.regionsSeen).toBe(2); // the rounds ran in the package's own worker module
    expect(r.first).toBe(2 * 128 * 128);
    expect(r.levelCount).toBeGreaterThan(2);
    expect(r.last).toBeLessThan(r.first / 10);
  });

  test('init() returns one shared instance, also to concurrent calls; a failed load is retried', () => {
    const r = runInConsumer(
      'shared.mjs',
      `
import { init } from 'restricted-lod';
let failure = null;
try { await init({ wasmPath: '/nonexistent/restricted-lod.wasm' }); } catch (e) { failure = String(e.message); }
const p1 = init();
const p2 = init();
const [a, b] = await Promise.all([p1, p2, init()]);
const c = await init();
const d = await init({ wasmPath: '/ignored/once/loaded.wasm' });
console.log(JSON.stringify({ failure, samePromise: p1 === p2, same: a === b && b === c && c === d, hasApi: typeof a.buildHierarchy === 'function' && typeof a.Triangulation === 'function' }));
`,
    );
    // The option is honoured: the bad path is what failed.
    expect(r.failure).toMatch(/nonexistent\/restricted-lod\.wasm/);
    expect(r.samePromise).toBe(true);
    expect(r.same).toBe(true);
    expect(r.hasApi).toBe(true);
  });

  // The browser/bundler entry in Node, with fetch stubbed to serve the .wasm from disk and record
  // which URL was asked for: by default the file next to the installed module, else options.wasmUrl.
  const browserSource = (wasmUrl) => `${GRID_SOURCE}
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
const requested = [];
const wasm = new URL('./node_modules/restricted-lod/dist/restricted-lod.web.wasm', import.meta.url);
globalThis.fetch = async (url) => {
  requested.push(String(url));
  return new Response(readFileSync(fileURLToPath(wasm)), { headers: { 'Content-Type': 'application/wasm' } });
};
const { init } = await import('./node_modules/restricted-lod/wasm/browser.js');
const [lod, again] = await Promise.all([init(${wasmUrl ? JSON.stringify({ wasmUrl }) : ''}), init()]);
console.log(JSON.stringify({ requested, wasm: wasm.href, same: lod === again, ...summary(lod) }));
`;

  test('browser entry: fetches the .wasm next to the module, once, and gives the same results', () => {
    const node = runInConsumer(
      'node-summary.mjs',
      `${GRID_SOURCE}
import { init } from 'restricted-lod';
console.log(JSON.stringify(summary(await init())));
`,
    );
    const r = runInConsumer('browser-default.mjs', browserSource());
    expect(r.requested).toEqual([r.wasm]);
    expect(r.same).toBe(true);
    expect({ levelCount: r.levelCount, triangles: r.triangles, level0IsInput: r.level0IsInput }).toEqual(node);
  });

  test('browser entry: options.wasmUrl overrides where the .wasm comes from (CDNs)', () => {
    const url = 'https://cdn.example.com/restricted-lod@0.1.0/dist/restricted-lod.web.wasm';
    const r = runInConsumer('browser-cdn.mjs', browserSource(url));
    expect(r.requested).toEqual([url]);
    expect(r.triangles[0]).toBe(128);
  });

  test('the shipped declarations type-check a usage example in the consumer project', () => {
    copyFileSync(join(root, 'tests', 'types', 'usage.ts'), join(consumer, 'usage.ts'));
    const config = JSON.parse(
      readFileSync(join(root, 'tests', 'types', 'tsconfig.json'), 'utf8').replace(/^\s*\/\/.*$/gm, ''),
    );
    writeFileSync(join(consumer, 'tsconfig.json'), JSON.stringify(config));
    const r = spawnSync(process.execPath, [tsc, '-p', 'tsconfig.json'], { cwd: consumer, encoding: 'utf8' });
    expect(r.stdout + r.stderr).toBe('');
    expect(r.status).toBe(0);
  });
});

describe('TypeScript declarations (wasm/index.d.ts)', () => {
  // One tsc run over usage.ts and wrong.ts (tests/types/tsconfig.wrong.json); usage.ts alone with
  // tests/types/tsconfig.json is checked against the installed package above.
  test('usage.ts type-checks under strict; wrong.ts fails on every line marked `// wrong` and no other', () => {
    const types = join(root, 'tests', 'types');
    const r = spawnSync(process.execPath, [tsc, '-p', join(types, 'tsconfig.wrong.json')], {
      cwd: root,
      encoding: 'utf8',
    });
    expect(r.status).not.toBe(0);
    const errors = [...r.stdout.matchAll(/^(\S+)\((\d+),\d+\): error/gm)];
    expect(errors.length).toBeGreaterThan(0);
    expect(errors.filter((m) => !m[1].endsWith('wrong.ts')).map((m) => m[0])).toEqual([]);
    const reported = [...new Set(errors.map((m) => Number(m[2])))].sort((a, b) => a - b);
    const marked = readFileSync(join(types, 'wrong.ts'), 'utf8')
      .split('\n')
      .flatMap((line, i) => (/\/\/ wrong$/.test(line) ? [i + 1] : []));
    expect(marked.length).toBeGreaterThan(20);
    expect(reported).toEqual(marked);
  });
});
