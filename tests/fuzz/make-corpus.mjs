// Writes the seed corpora of the fuzz targets, tests/fuzz/corpus/<target>/seed-*, in the byte
// layouts their sources describe. The seeds are committed; run this again only when a layout
// changes (`node tests/fuzz/make-corpus.mjs`). Inputs that the fuzzers found and that became
// regression tests are committed beside them as other names, which this script leaves alone.
import { mkdirSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const corpus = join(dirname(fileURLToPath(import.meta.url)), 'corpus');

function write(target, name, bytes) {
  const dir = join(corpus, target);
  mkdirSync(dir, { recursive: true });
  writeFileSync(join(dir, `seed-${name}`), Uint8Array.from(bytes));
}

function clearSeeds(target) {
  const dir = join(corpus, target);
  mkdirSync(dir, { recursive: true });
  for (const f of readdirSync(dir)) if (f.startsWith('seed-')) rmSync(join(dir, f));
}

const le32 = (v) => [v & 255, (v >>> 8) & 255, (v >>> 16) & 255, v >>> 24];
const f32 = (x) => [...new Uint8Array(Float32Array.of(x).buffer)];
const f64 = (x) => [...new Uint8Array(Float64Array.of(x).buffer)];
const int8 = (v) => v & 255;

// ---- triangulation_build (tests/fuzz/triangulation_build_fuzz.cpp) ----

const F = { double: 1, stride3: 2, quantCoords: 4, quantIndices: 8, edgesFromTriangles: 16, clockwise: 32 };

// A w x h grid (ids row-major), two counter-clockwise triangles per cell.
function grid(w, h, alternate = false) {
  const xy = [];
  const tris = [];
  for (let r = 0; r < h; r++) for (let c = 0; c < w; c++) xy.push([c, r]);
  for (let r = 0; r + 1 < h; r++)
    for (let c = 0; c + 1 < w; c++) {
      const a = r * w + c,
        b = a + 1,
        d = a + w,
        e = d + 1;
      if (alternate && (r + c) % 2) tris.push([a, b, d], [b, e, d]);
      else tris.push([a, b, e], [a, e, d]);
    }
  return { xy, tris };
}

// One build input. `mesh`: { xy: [[x, y]], tris: [[a, b, c]] }, heights from z(v) when stride 3.
function buildInput(
  mesh,
  {
    flags = F.quantCoords | F.quantIndices,
    optionBytes = [0],
    scale = 0,
    z = (v) => (v * 7) % 11,
    pins = [],
    edges = [],
    queries = [17, 200, 128, 128, 5, 250, 90, 30, 3, 4, 5, 6, 7, 8, 9, 10],
  } = {},
) {
  const stride = flags & F.stride3 ? 3 : 2;
  const out = [flags, mesh.xy.length, mesh.tris.length, pins.length, edges.length, ...optionBytes, scale];
  mesh.xy.forEach(([x, y], v) => {
    const values = stride === 3 ? [x, y, z(v)] : [x, y];
    for (const value of values) {
      if (flags & F.quantCoords) out.push(int8(value));
      else out.push(...(flags & F.double ? f64(value) : f32(value)));
    }
  });
  for (const t of mesh.tris) for (const id of t) out.push(...(flags & F.quantIndices ? [id] : le32(id)));
  for (const p of pins) out.push(...(flags & F.quantIndices ? [p] : le32(p)));
  for (const e of edges) out.push(...(flags & F.edgesFromTriangles ? e : [...le32(e[0]), ...le32(e[1])]));
  out.push(...queries);
  return out;
}

function triangulationBuildSeeds() {
  const t = 'triangulation_build';
  clearSeeds(t);
  const Q = F.quantCoords | F.quantIndices;
  write(t, 'grid-3x3-stride2', buildInput(grid(3, 3)));
  write(t, 'grid-5x5-heights', buildInput(grid(5, 5), { flags: Q | F.stride3 }));
  write(t, 'grid-11x11-heights', buildInput(grid(11, 11), { flags: Q | F.stride3, z: (v) => ((v * 37) % 23) - 11 }));
  write(
    t,
    'grid-8x8-alternate-pins-edges',
    buildInput(grid(8, 8, true), {
      flags: Q | F.stride3 | F.edgesFromTriangles,
      pins: [0, 9, 27, 63],
      edges: [
        [3, 0],
        [40, 1],
        [77, 2],
      ],
    }),
  );
  // Options byte: 1 maxDegree, 2 maxSteps, 4 keepBoundary, 8 priority index, 16 roundFraction,
  // 32 stopFraction, 64 minVertices, 128 maxLevels; a choice byte follows each set bit that has one.
  write(t, 'grid-9x7-keep-boundary-index', buildInput(grid(9, 7), { flags: Q | F.stride3, optionBytes: [4 | 8] }));
  write(
    t,
    'grid-9x9-all-options',
    buildInput(grid(9, 9), {
      flags: Q | F.stride3,
      optionBytes: [1 | 2 | 16 | 32 | 64 | 128, 4, 2, 1, 1, 1, 3],
    }),
  );
  write(t, 'grid-6x6-bad-options', buildInput(grid(6, 6), { flags: Q | F.stride3, optionBytes: [1 | 2, 8, 6] }));
  write(t, 'grid-7x7-clockwise', buildInput(grid(7, 7), { flags: Q | F.stride3 | F.clockwise }));
  write(t, 'grid-6x6-scale-2p100', buildInput(grid(6, 6), { flags: Q | F.stride3, scale: 3 }));
  write(t, 'grid-6x6-scale-1e-30', buildInput(grid(6, 6), { flags: Q | F.stride3, scale: 4 }));
  write(t, 'grid-6x6-offset-1e15', buildInput(grid(6, 6), { flags: Q | F.stride3, scale: 8 }));
  write(t, 'grid-4x4-double-raw', buildInput(grid(4, 4), { flags: F.double | F.stride3 }));
  write(t, 'grid-4x4-float-raw', buildInput(grid(4, 4), { flags: F.stride3 }));
  write(t, 'grid-4x4-float-raw-stride2', buildInput(grid(4, 4), { flags: 0 }));
  // Broken meshes: each must be refused with a message.
  const g = grid(4, 4);
  write(t, 'bad-index-out-of-range', buildInput({ xy: g.xy, tris: [...g.tris.slice(1), [0, 1, 200]] }));
  write(t, 'bad-duplicate-triangle', buildInput({ xy: g.xy, tris: [...g.tris, g.tris[4]] }));
  write(
    t,
    'bad-flipped-triangle',
    buildInput({ xy: g.xy, tris: g.tris.map((tri, i) => (i === 5 ? [tri[0], tri[2], tri[1]] : tri)) }),
  );
  write(t, 'bad-hole', buildInput({ xy: g.xy, tris: g.tris.filter((_, i) => i !== 8 && i !== 9) }));
  write(t, 'bad-nan', buildInput(g, { flags: F.double | F.stride3, z: (v) => (v === 5 ? NaN : 1) }));
  write(t, 'bad-pin-out-of-range', buildInput(g, { pins: [3, 99] }));
  write(t, 'bad-pinned-edge', buildInput(g, { edges: [[0, 15]], flags: Q }));
  // A fan of 12 triangles round vertex 0: a high-degree interior vertex.
  const fan = { xy: [[0, 0]], tris: [] };
  for (let i = 0; i < 12; i++) {
    const a = (2 * Math.PI * i) / 12;
    fan.xy.push([Math.round(60 * Math.cos(a)), Math.round(60 * Math.sin(a))]);
    fan.tris.push([0, 1 + i, 1 + ((i + 1) % 12)]);
  }
  write(t, 'fan-12', buildInput(fan, { flags: Q | F.stride3 }));
}

// ---- contract_sequence and hierarchy_adversarial (fuzz_meshes.h generateMesh) ----

// kind 0 grid, 1 jittered Delaunay, 2 near-collinear, 3 Figure 5 hexagon in rings, 4 k-step
// pinwheel, 5 high-degree star, 6 alternating grid, 7 jittered Delaunay; w, h in 2..15 / 2..13.
// shape: 1 insert points, 2 random flips, 4 decimal factor, 8 heights scaled too, 16 no heights.
function meshBytes({
  kind,
  w = 8,
  h = 7,
  seed = 1,
  a = 0,
  b = 0,
  c = 0,
  shape = 0,
  insert = 0,
  flips = 0,
  exponent = 0,
  factor = 0,
}) {
  return [kind, w - 2, h - 2, seed & 255, seed >> 8, a, b, c, shape, insert, flips, exponent, factor];
}

const MESHES = {
  grid: { kind: 0, w: 9, h: 8 },
  'grid-alternate': { kind: 6, w: 10, h: 9 },
  delaunay: { kind: 1, w: 10, h: 9, seed: 7, a: 200 },
  'near-collinear': { kind: 2, w: 12, h: 9, seed: 3 },
  'figure5-rings': { kind: 3, seed: 5, a: 2, b: 40 },
  'pinwheel-k-step': { kind: 4, seed: 11, a: 7, b: 1, c: 80 },
  'star-degree-40': { kind: 5, a: 37, b: 0, c: 1 },
  'delaunay-flipped': { kind: 7, w: 9, h: 9, seed: 9, shape: 2, flips: 30 },
  'delaunay-inserted': { kind: 7, w: 6, h: 6, seed: 4, shape: 1, insert: 50 },
  'grid-2p100': { kind: 0, w: 8, h: 8, exponent: 1 },
  'delaunay-2m100': { kind: 1, w: 8, h: 8, seed: 2, exponent: 2 },
  'delaunay-1e30': { kind: 1, w: 8, h: 8, seed: 3, shape: 4 | 8, factor: 1 },
  'pinwheel-1e-30': { kind: 4, seed: 12, a: 4, b: 2, shape: 4, factor: 2 },
  'grid-no-heights': { kind: 0, w: 7, h: 7, shape: 16 },
};

function contractSequenceSeeds() {
  const t = 'contract_sequence';
  clearSeeds(t);
  // Operations (contract_sequence_fuzz.cpp): 0/1 contract [vertex u16], 2/3 round [index?, degree,
  // steps, fraction, minVertices? (+ byte), compact?], 4 flip at [vertex u16, neighbour], 5 flip any
  // [u16, u16], 6 pin [vertex u16, vertex? , neighbour], 7 compact.
  const ops = [
    0,
    12,
    0,
    0,
    30,
    0,
    1,
    45,
    0, // contractions
    4,
    20,
    0,
    2,
    4,
    33,
    0,
    5, // flips at vertices
    2,
    1,
    0,
    0,
    0,
    0,
    0, // a round by index, defaults
    3,
    0,
    0,
    0,
    0,
    0,
    1, // a round by error, then compact the runner
    6,
    7,
    0,
    1,
    6,
    9,
    0,
    0,
    2, // a pin and a pinned edge
    2,
    0,
    4,
    4,
    1,
    1,
    20,
    0, // a round: degree 8, 100 steps, fraction 1, minVertices 20
    7,
    0,
    50,
    0,
    5,
    3,
    0,
    9,
    0, // compact, contract, flip of a pair
    2,
    1,
    6,
    2,
    2,
    0,
    0, // degree 64, 3 steps
  ];
  for (const [name, mesh] of Object.entries(MESHES)) {
    write(t, name, [...meshBytes(mesh), 0, ...ops]);
    write(t, `${name}-float-keep-boundary`, [...meshBytes(mesh), 3, ...ops.slice(17), ...ops.slice(0, 17)]);
  }
  // Rounds only, by error: down to the corners.
  write(t, 'delaunay-rounds', [...meshBytes(MESHES.delaunay), 0, ...Array(12).fill([3, 0, 0, 0, 0, 0, 0]).flat()]);
}

function hierarchyAdversarialSeeds() {
  const t = 'hierarchy_adversarial';
  clearSeeds(t);
  const tail = [9, 17, 33, 200, 50, 100, 150, 250, 3, 80, 160, 240, 20, 40, 60, 1, 2, 3, 4, 5, 6, 7, 8];
  // After the mesh: mode (1 float, 2 no heights, 4 cancel at round 1 + mode >> 4), pin stride,
  // pinned-edge stride, options bytes.
  for (const [name, mesh] of Object.entries(MESHES)) write(t, name, [...meshBytes(mesh), 0, 0, 0, 0, ...tail]);
  write(t, 'figure5-pins-edges', [...meshBytes(MESHES['figure5-rings']), 0, 5, 7, 0, ...tail]);
  write(t, 'delaunay-float-index-keep', [...meshBytes(MESHES.delaunay), 1, 0, 0, 4 | 8, ...tail]);
  write(t, 'pinwheel-steps-3-degree-12', [...meshBytes(MESHES['pinwheel-k-step']), 0, 0, 0, 1 | 2, 7, 2, ...tail]);
  write(t, 'star-stop-0-levels-3', [...meshBytes(MESHES['star-degree-40']), 0, 0, 0, 32 | 128, 1, 3, ...tail]);
  write(t, 'grid-cancel-round-3', [...meshBytes(MESHES.grid), 4 | (2 << 4), 0, 0, 0, ...tail]);
  write(t, 'flipped-round-fraction-1', [...meshBytes(MESHES['delaunay-flipped']), 0, 13, 0, 16, 1, ...tail]);
}

triangulationBuildSeeds();
contractSequenceSeeds();
hierarchyAdversarialSeeds();
console.log(`seed corpora written under ${corpus}`);
