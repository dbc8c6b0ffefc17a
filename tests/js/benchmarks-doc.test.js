// docs/benchmarks.md and the README's headline as `npm run bench` writes them, from a small
// fabricated results object (no benchmark runs here): every part and table is there with the data's
// numbers, the README changes only between its markers, and a partial run keeps the other parts.
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { renderDocument } from '../../bench/doc/document.mjs';
import { PARTS } from '../../bench/doc/parts.mjs';
import { HEADLINE_END, HEADLINE_START, headlineMarkdown, replaceHeadline } from '../../bench/doc/headline.mjs';
import { formatResults, mergeParts, recordParts } from '../../bench/results-file.mjs';

const README = readFileSync(new URL('../../README.md', import.meta.url), 'utf8');

const machine = {
  cpu: 'Test CPU 9000',
  cpus: 4,
  memoryBytes: 16 * 2 ** 30,
  os: 'Testix 1, Linux 9.9 x64',
  node: 'v99.1.0',
  emcc: '9.8.7',
};
const meta = {
  date: '2030-01-02T03:04:05.000Z',
  command: 'npm run bench',
  commit: 'abc1234',
  sourceModified: true,
  moduleBuilt: '2030-01-02T02:00:00.000Z',
  machine,
};

const oursBuild = (label, buildMs, peak) => ({
  label,
  buildMs,
  buildTimesMs: [buildMs],
  levelsMs: 42.5,
  levelCount: 31,
  stats: { buildMs: buildMs - 4, dagNodes: 5000, dagEdges: 9000, rounds: 30 },
  memoryBytes: 1e8,
  heapPeakBytes: 3e7,
  peakBytesPerVertex: peak,
  shape: { levels: 31, dagNodesPerVertex: 5.18, stepRatio: { min: 1.25, median: 1.26, max: 2 } },
});
const terrain = {
  datasets: [
    {
      name: 'testland',
      size: 257,
      cellSize: 15,
      triangles: 131072,
      runs: 5,
      ours: {
        error: oursBuild("ours, priority 'error' (default)", 1234, 103.4),
        index: oursBuild("ours, priority 'index'", 246, 87.6),
      },
      oursErrors: {},
      meshopt: { chainMs: 567, timesMs: [567], calls: 9, coarsestTriangles: 300 },
      martini: { buildMs: 61, timesMs: [61], createTileMs: 13 },
    },
  ],
};
const measured = (triangles, max, rms) => ({ triangles, max, rms, uncovered: 0 });
const quality = {
  band: { min: 0.002, max: 0.25 },
  datasets: [
    {
      name: 'testland',
      size: 257,
      triangles: 131072,
      variant: 'error',
      label: "ours, priority 'error' (default)",
      plot: 'quality-testland.svg',
      rows: [
        {
          level: 5,
          triangles: 30000,
          ours: measured(30000, 1.23, 0.31),
          martini: { triangles: 30000, max: 2.46, rms: 0.62 },
          delatin: measured(30002, 1.3, 0.3),
          meshopt: measured(29990, 4.56, 0.4),
          ratios: {
            maxVsMartini: 0.5,
            rmsVsMartini: 0.5,
            maxVsDelatin: 0.946,
            maxVsMeshopt: 0.27,
            rmsVsMeshopt: 0.775,
          },
        },
        {
          level: 30,
          triangles: 100,
          ours: measured(100, 77.7, 20.1),
          martini: null,
          delatin: null,
          meshopt: { ...measured(100, 88.8, 25.2), uncovered: 12 },
          ratios: { maxVsMeshopt: 0.875, rmsVsMeshopt: 0.798 },
        },
      ],
      summary: {
        levels: [5],
        maxVsMartini: { worst: 0.5, geoMean: 0.5 },
        rmsVsMeshopt: { worst: 0.775, geoMean: 0.775 },
        maxVsDelatin: { worst: 0.946, geoMean: 0.946 },
      },
      timesMs: { ours: 1, martini: 2, delatin: 3, meshopt: 4 },
    },
  ],
};
const cuts = {
  datasets: [
    {
      name: 'testland',
      rows: [
        {
          bound: 5,
          ours: { triangles: 4321, max: 4.9, reported: 4.9, extractMs: 2.5 },
          level: { level: 12, triangles: 8642, max: 4.5 },
          martini: { triangles: 6000, max: 4.8, threshold: 3, getMeshMs: 1.25 },
        },
      ],
      orbit: {
        steps: 200,
        updateMedianMs: 0.75,
        updateP95Ms: 1.5,
        changedMedian: 321,
        trianglesMedian: 65432,
        extractViewMs: 9.5,
      },
    },
  ],
};
const noDefects = { added: {}, changed: {}, total: 0 };
const surface = {
  options: { mode: 'surface', stride: 3 },
  band: { min: 0.01, max: 0.5 },
  meshes: [
    {
      name: 'teapotty',
      note: 'a fabricated mesh',
      triangles: 6000,
      vertices: 3002,
      usedVertices: 3002,
      diagonal: 2,
      runs: 15,
      samples: 1000,
      input: {},
      stats: { mode: 'surface', repairs: {}, levelCount: 40, levelTriangleCounts: [6000, 3000] },
      time: { oursMs: 14.1, oursCoreMs: 13.8, meshoptChainMs: 4.4, chainCalls: 8, chainCoarsest: 22, ratio: 3.21 },
      memory: { peakBytes: 4e5, bytesPerVertex: 121.4 },
      levels: [
        {
          level: 11,
          triangles: 3000,
          share: 0.5,
          ours: { hausdorff: 0.00163, rms: 0.000317, defects: noDefects },
          meshopt: {
            triangles: 3000,
            reachedCount: true,
            hausdorff: 0.00207,
            rms: 0.000365,
            defects: { added: { duplicateTriangles: 2 }, changed: {}, total: 2 },
          },
          ratio: { hausdorff: 0.787, rms: 0.868 },
          bound: { maxError: 0.00163, measured: 0.00163, holds: true },
        },
      ],
      chain: [{ triangles: 3000, defects: noDefects }],
    },
  ],
};
const native = {
  binaries: [
    { name: 'predicates_bench', missing: 'not built (Google Benchmark missing)' },
    {
      name: 'hierarchy_bench',
      context: {
        numCpus: 4,
        mhzPerCpu: 3000,
        loadAvg: [0.5, 0.25, 0.125],
        libraryBuildType: 'release',
        cpuScalingEnabled: false,
      },
      benchmarks: [
        {
          name: 'BM_BuildHierarchy/101',
          realTime: 23.4,
          cpuTime: 23.2,
          timeUnit: 'ms',
          cv: 0.011,
          counters: { time_per_vertex: 2.345e-6 },
        },
        {
          name: 'BM_ContractGridVertex',
          realTime: 1.44,
          cpuTime: 1.43,
          timeUnit: 'ms',
          cv: 0.02,
          counters: { time_per_contract: 1.44e-7 },
        },
      ],
    },
  ],
};
const contraction = { rows: [{ case: 'degree 6 (fuji grid), k = 1', contractibilityNs: 1417.4, contractNs: 4868.2 }] };
const workers = {
  workers: 2,
  cores: 2,
  projectedCores: [4, 8],
  rows: [
    {
      name: 'testland',
      kind: 'terrain grid',
      triangles: 131072,
      runs: 3,
      singleMs: 1000,
      workersMs: 600,
      ratio: 0.6,
      serialMs: 150,
      regionMs: 450,
      serialShare: 0.25,
      projected: { 4: 0.375, 8: 0.2625 },
      errorRatio: { worst: 1.0123, geoMean: 1.0012 },
      levels: { single: 30, workers: 31 },
      workerMemoryBytes: 50 * 2 ** 20,
      mainMemoryBytes: 120 * 2 ** 20,
    },
  ],
};

const tiles = {
  build: {
    dem: 'generated 513^2',
    size: 513,
    samples: 263169,
    workers: 2,
    tileSize: 64,
    maxError: 1,
    seconds: 12.345,
    secondsPerMillion: 46.91,
    tiles: 85,
    triangles: 123456,
    perWorker: { wasmBytes: 40 * 2 ** 20, heapBytes: 30 * 2 ** 20, arrayBufferBytes: 8 * 2 ** 20 },
    peakRssBytes: 400 * 2 ** 20,
    perLevel: {},
  },
  martini: [{ dem: 'generated 513^2', tileSize: 64, tiles: 64, ours: 1000, martini: 2000, ratio: 0.5 }],
};

const results = mergeParts({}, { terrain, quality, cuts, surface, native, contraction, workers, tiles }, meta);
const doc = renderDocument(results);

const tableHeads = (text) =>
  text.split('\n').filter((line, i, lines) => line.startsWith('|') && /^\| ---/.test(lines[i + 1] ?? ''));

test('the document has the header, every part with its date and commit, and every table', () => {
  for (const field of [
    '2030-01-02 03:04 UTC',
    'Test CPU 9000, 4 logical CPUs',
    '16.0 GiB',
    'Testix 1, Linux 9.9 x64',
    'v99.1.0',
    '9.8.7',
    'abc1234 with uncommitted changes in src/ or wasm/',
  ])
    expect(doc).toContain(field);
  for (const { title } of PARTS) expect(doc).toContain(`## ${title}\n\n_Measured 2030-01-02 03:04 UTC at abc1234`);
  expect(doc).not.toContain('Not measured yet');

  const heads = tableHeads(doc);
  for (const start of [
    '|  | latest run |',
    '| terrain | build | ms | stats.buildMs |',
    '| terrain | levels in the band |',
    '| level | triangles | ours max | ours RMS | Martini max |',
    '| maxError (m) | cut triangles |',
    '| mesh | triangles | ours ms |',
    '| level | triangles ours / meshopt |',
    '| benchmark | wall time per iteration |',
    '| case | contractibility ns | contract ns |',
    '| input | triangles | 1 worker ms | 2 workers ms |',
    '| DEM | workers | tiles |',
    '| DEM | tile size | finest tiles |',
  ]) {
    expect(heads.filter((h) => h.startsWith(start))).toHaveLength(1);
  }
  expect(heads).toHaveLength(12);
});

test('the tables hold the numbers of the data', () => {
  const line = (start) => doc.split('\n').find((l) => l.startsWith(start)) ?? '';
  // terrain: time, ratios to the chain (1234 / 567) and Martini, shape, memory
  expect(line("| testland, 257², 131,072 triangles, cell 15 m, 5 runs | ours, priority 'error'")).toMatch(
    /\| 1234 \| 1230 \| 2\.18 \| 20\.23 \| 31 \| 5\.18 \| 1\.25 \/ 1\.26 \/ 2\.00 \| 103 \| 42\.5 \|/,
  );
  expect(line("|  | ours, priority 'index'")).toContain('| 246 |');
  expect(line('|  | meshoptimizer LOD chain (9 simplify calls, to 300 triangles)')).toContain('| 567 |');
  // quality: the summary, the levels (5 in the band), notes, the plot
  expect(line('| testland | 1 (5–5) |')).toContain('| 0.50 (0.50) | 0.78 (0.78) | 0.95 (0.95) |');
  expect(line('| 5* | 30,000 |')).toContain('| 1.23 | 0.31 | 2.46 | 0.62 | 0.50 | 1.30 | 0.95 | 4.56 | 0.40 | 0.78 |');
  expect(line('| 30 | 100 |')).toContain('meshopt 12 uncov');
  expect(doc).toContain('](quality-testland.svg)');
  // cuts and the orbit
  expect(line('| 5 | 4,321 |')).toContain('| 4.90 | 8,642 (level 12) | 6,000 | 0.72 | 0.50 | 2.5 | 1.3 | 2.00 |');
  expect(doc).toContain(
    'cut.update median 0.8 ms, 95th percentile 1.5 ms, 321 triangles changed per step (median), 65,432 in the cut',
  );
  // surface: summary and the mesh's level table
  expect(line('| teapotty | 6,000 |')).toContain('| 14.1 | 4.4 | 3.21 | 121 | 1 |');
  expect(line('| 11 | 3,000 / 3,000 |')).toContain('| 0.163% | 0.207% | 0.79 | 0.0317% | 0.0365% | 0.87 |');
  expect(line('| 11 | 3,000 / 3,000 |')).toContain('| 0 / 2D |');
  // native: the missing binary, time per iteration, ns per vertex, other counters
  expect(doc).toContain('### predicates_bench\n\nNo figures: not built (Google Benchmark missing).');
  expect(line('| BM_BuildHierarchy/101 |')).toBe('| BM_BuildHierarchy/101 | 23.4 ms | 23.2 ms | 1.1% | 2345 |  |');
  expect(line('| BM_ContractGridVertex |')).toContain('144 ns per contract');
  expect(line('| degree 6 (fuji grid), k = 1 |')).toBe('| degree 6 (fuji grid), k = 1 | 1417 | 4868 |');
  // workers: times, ratio, serial part and share, projections, quality
  expect(line('| testland (terrain grid) |')).toBe(
    '| testland (terrain grid) | 131,072 | 1000 | 600 | 0.60× | 150 ms (25%) | 0.38× | 0.26× | 1.012 (1.001) | 50 MiB / 120 MiB |',
  );
  // tiles: time per million samples, memory per worker, triangles against Martini
  expect(line('| generated 513^2 | 2 |')).toBe(
    '| generated 513^2 | 2 | 85 | 123,456 | 12.3 | 46.91 | 40 MiB / 30 MiB / 8 MiB | 400 MiB |',
  );
  expect(line('| generated 513^2 | 64 |')).toBe('| generated 513^2 | 64 | 64 | 1,000 | 2,000 | 0.500× |');
});

test('the README headline changes between its markers only', () => {
  const block = headlineMarkdown(results);
  expect(block).toContain('docs/benchmarks.md');
  expect(tableHeads(block)).toEqual([
    "| input | our build / meshoptimizer's LOD chain | max error / Martini's | RMS / meshoptimizer's | max error / Delatin's | Hausdorff / meshoptimizer's |",
  ]);
  expect(block).toContain('| testland terrain, 257² | 2.18× | 0.50 | 0.78 | 0.95 | – |');
  expect(block).toContain('| surface mode, 1 mesh | 3.2× | – | 0.87 | – | 0.79 |');

  const readme = replaceHeadline(README, block);
  const start = README.indexOf(HEADLINE_START),
    end = README.indexOf(HEADLINE_END);
  expect(start).toBeGreaterThan(0);
  expect(readme.slice(0, start)).toBe(README.slice(0, start));
  expect(readme.slice(readme.indexOf(HEADLINE_END))).toBe(README.slice(end));
  expect(readme).toContain(`${HEADLINE_START}\n${block}\n${HEADLINE_END}`);
  expect(replaceHeadline(readme, block)).toBe(readme);
  expect(replaceHeadline('no markers here', block)).toBeNull();
});

test('a partial run replaces its part and keeps the others', () => {
  const later = {
    ...meta,
    date: '2031-05-06T07:08:09.000Z',
    commit: 'def5678',
    sourceModified: false,
    command: 'npm run bench -- --surface-only',
  };
  const faster = {
    ...surface,
    meshes: [{ ...surface.meshes[0], time: { ...surface.meshes[0].time, oursMs: 9.9, ratio: 2.25 } }],
  };
  const dir = mkdtempSync(join(tmpdir(), 'rlod-benchdoc-'));
  try {
    const paths = {
      json: join(dir, 'benchmarks.json'),
      doc: join(dir, 'benchmarks.md'),
      readme: join(dir, 'README.md'),
    };
    writeFileSync(paths.json, formatResults(results));
    writeFileSync(paths.readme, README);
    const log = console.log;
    console.log = () => {};
    try {
      recordParts({ surface: faster }, later, paths);
    } finally {
      console.log = log;
    }
    const stored = JSON.parse(readFileSync(paths.json, 'utf8'));
    expect(Object.keys(stored).sort()).toEqual(Object.keys(results).sort());
    for (const key of ['terrain', 'quality', 'cuts', 'native', 'contraction', 'workers', 'tiles'])
      expect(stored[key]).toEqual(results[key]);
    expect(stored.surface.meta).toEqual(later);

    const written = readFileSync(paths.doc, 'utf8');
    expect(written).toContain('| date | 2031-05-06 07:08 UTC (surface) |');
    expect(written).toContain(
      '_Measured 2031-05-06 07:08 UTC at def5678 (src/ and wasm/ as committed) by `npm run bench -- --surface-only`._',
    );
    expect(written).toContain(
      '## Terrains: build time and memory\n\n_Measured 2030-01-02 03:04 UTC at abc1234 with uncommitted changes',
    );
    expect(written).toContain('| 1234 |');
    expect(written).toContain('| 9.9 | 4.4 | 2.25 |');
    const readme = readFileSync(paths.readme, 'utf8');
    expect(readme).toContain('| testland terrain, 257² | 2.18× |');
    expect(readme).toContain('| surface mode, 1 mesh | 2.3× |');
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('a part not measured yet says how to measure it', () => {
  const partial = renderDocument(mergeParts({}, { contraction }, meta));
  expect(partial).toContain(
    '## Surface mode against meshoptimizer\n\n_Not measured yet: `npm run bench -- --surface-only`._',
  );
  expect(headlineMarkdown(mergeParts({}, { contraction }, meta))).toContain('Nothing measured yet.');
});
