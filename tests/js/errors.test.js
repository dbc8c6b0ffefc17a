// Bad input, bad options, queries at the edges of the API, and memory: every listed bad input throws
// an Error naming the item, from both `new Triangulation` and `buildHierarchy` where it applies, and
// the module keeps working afterwards (checked after every test); memory grows as needed, a too-large
// input is refused with an Error, results are copies, and repeated builds do not leak.
import { init } from '../../wasm/node.js';
import { gridMesh } from '../../lib/terrain.js';

let lod;
beforeAll(async () => {
  lod = await init();
});

const P = (...xy) => new Float64Array(xy); // stride-2 positions
const U = (...ids) => new Uint32Array(ids);

// A valid small build: proves the module still works after an error.
function expectModuleWorks() {
  const { positions, indices } = gridMesh(
    5,
    Float32Array.from({ length: 25 }, (_, i) => i % 3),
  );
  const h = lod.buildHierarchy(positions, indices);
  expect(h.levelCount).toBeGreaterThan(1);
  expect(h.level(0).triangleCount).toBe(32);
  expect(h.level(h.levelCount - 1).triangleCount).toBeLessThan(32);
  h.delete();
  const t = new lod.Triangulation(positions, indices);
  expect(t.validate().ok).toBe(true);
  t.delete();
}

// A fan of 8 triangles of 60 degrees around vertex 0: a topological disk whose boundary winds 480
// degrees round, so it crosses itself (radii grow so that no two vertices coincide).
function overwoundFan() {
  const xy = [0, 0];
  for (let i = 0; i <= 8; i++) {
    const angle = (i * Math.PI) / 3;
    const r = 1 + 0.1 * i;
    xy.push(r * Math.cos(angle), r * Math.sin(angle));
  }
  const ids = [];
  for (let i = 1; i <= 8; i++) ids.push(0, i, i + 1);
  return [new Float64Array(xy), new Uint32Array(ids)];
}

// A 4x4-vertex grid without its middle cell: a ring, one outer and one inner boundary loop.
function ring() {
  const { positions, indices } = gridMesh(4, null);
  const keep = [];
  for (let t = 0; t < indices.length / 3; t++) if (t !== 8 && t !== 9) keep.push(...indices.subarray(3 * t, 3 * t + 3));
  return [positions, new Uint32Array(keep), 3];
}

// A 3x3 grid (vertex 4 in the middle, its fan closed) plus one more triangle at vertex 4.
function twoFans() {
  const { positions, indices } = gridMesh(3, null);
  const xy = [];
  for (let v = 0; v < 9; v++) xy.push(positions[3 * v], positions[3 * v + 1]);
  xy.push(1.5, 1.2, 1.2, 1.5);
  return [new Float64Array(xy), new Uint32Array([...indices, 4, 9, 10])];
}

const gridPositions = (() => {
  const p = gridMesh(3, null).positions.slice();
  p[3 * 4 + 2] = Infinity; // vertex 4's height
  return p;
})();

// [what, positions, indices, stride, message naming the item]
const BAD_MESHES = [
  ['out-of-range index', P(0, 0, 1, 0, 0, 1), U(0, 1, 7), 2, /index 7 in triangle 0 is out of range/],
  ['non-finite x or y', P(0, 0, NaN, 0, 0, 1), U(0, 1, 2), 2, /vertex 1 has a non-finite coordinate/],
  ['non-finite height z', gridPositions, gridMesh(3, null).indices, 3, /vertex 4 has a non-finite coordinate/],
  ['repeated vertex in a triangle', P(0, 0, 1, 0, 0, 1), U(0, 1, 1), 2, /triangle 0 repeats vertex 1/],
  ['zero-area triangle', P(0, 0, 1, 0, 2, 0), U(0, 1, 2), 2, /triangle 0 has zero area/],
  ['overlapping triangles', P(0, 0, 1, 0, 0, 1, 1, 1), U(0, 1, 2, 0, 1, 3), 2, /triangles overlap along edge \(0, 1\)/],
  [
    'mixed orientation',
    P(0, 0, 1, 0, 0, 1, 1, 1),
    U(0, 1, 2, 1, 2, 3),
    2,
    /mixed orientation: triangle 1 is clockwise/,
  ],
  [
    'edge in three triangles',
    P(0, 0, 1, 0, 0, 1, 0.5, -1, 1, 1),
    U(0, 1, 2, 1, 0, 3, 0, 1, 4),
    2,
    /edge \(0, 1\) is in 3 triangles/,
  ],
  [
    'non-manifold vertex (bow tie)',
    P(0, 0, 1, 0, 0, 1, -1, 0, 0, -1),
    U(0, 1, 2, 0, 3, 4),
    2,
    /vertex 0 is non-manifold/,
  ],
  ['non-manifold vertex (two fans)', ...twoFans(), 2, /vertex 4 is non-manifold: its triangles form more than one fan/],
  [
    'more than one component',
    P(0, 0, 1, 0, 0, 1, 5, 5, 6, 5, 5, 6),
    U(0, 1, 2, 3, 4, 5),
    2,
    /more than one component: triangle 1/,
  ],
  ['a hole', ...ring(), /hole: 2 boundary loops \(vertex \d+ is on a second loop\)/],
  [
    'boundary not a simple polygon (fan past 360 degrees)',
    ...overwoundFan(),
    2,
    /boundary is not a simple polygon: boundary edges \(\d+, \d+\) and \(\d+, \d+\)/,
  ],
  ['no triangles', P(0, 0, 1, 0, 0, 1), U(), 2, /no triangles/],
];

describe('bad meshes', () => {
  afterEach(expectModuleWorks);

  test.each(BAD_MESHES)('%s: buildHierarchy throws an Error naming it', (_, positions, indices, stride, message) => {
    let error;
    try {
      lod.buildHierarchy(positions, indices, { stride, mode: 'planar' });
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(Error);
    expect(error.message).toMatch(/^buildHierarchy: /);
    expect(error.message).toMatch(message);
  });

  test.each(BAD_MESHES)('%s: new Triangulation throws an Error naming it', (_, positions, indices, stride, message) => {
    expect(() => new lod.Triangulation(positions, indices, { stride })).toThrow(message);
    expect(() => new lod.Triangulation(positions, indices, { stride })).toThrow(/^Triangulation: /);
  });

  test('the same meshes are fine once repaired (the checks are not over-eager)', () => {
    const h = lod.buildHierarchy(P(0, 0, 1, 0, 0, 1, 1, 1), U(0, 1, 2, 1, 3, 2), { stride: 2 });
    expect(h.level(0).triangleCount).toBe(2);
    h.delete();
    // All clockwise is accepted, and an unused vertex with a NaN coordinate is ignored.
    const t = new lod.Triangulation(P(0, 0, 1, 0, 0, 1, NaN, NaN), U(0, 2, 1), { stride: 2 });
    expect(t.triangleCount).toBe(1);
    expect(t.degree(3)).toBe(0);
    t.delete();
  });
});

describe('pins', () => {
  const { positions, indices } = gridMesh(9, null); // vertices 0..80
  const unused = new Float32Array([...positions, 100, 100, 0]); // vertex 81 is in no triangle
  afterEach(expectModuleWorks);

  test.each([
    ['pinned id out of range', { pinned: [99] }, /pinned vertex 99 is out of range/],
    ['pinned id of an unused vertex', { pinned: [81] }, /pinned vertex 81 is not a vertex of the triangulation/],
    ['negative pinned id', { pinned: [-1] }, /'pinned'\[0\] is not a vertex index/],
    ['pinned edge that is not an edge', { pinnedEdges: [0, 80] }, /pinned edge \(0, 80\) is not an edge/],
    ['pinned edge out of range', { pinnedEdges: [0, 999] }, /pinned edge \(0, 999\) has a vertex out of range/],
    ['pinned edges of odd length', { pinnedEdges: [0, 1, 2] }, /'pinnedEdges' has odd length 3/],
  ])('buildHierarchy: %s', (_, options, message) => {
    expect(() => lod.buildHierarchy(unused, indices, options)).toThrow(message);
  });

  test.each([
    ['pin: id out of range', (t) => t.pin([40, 99]), /^pin: pinned vertex 99 is out of range/],
    ['pin: unused vertex', (t) => t.pin(U(40, 81)), /^pin: pinned vertex 81 is not a vertex/],
    ['pinEdges: not an edge', (t) => t.pinEdges([40, 41, 0, 80]), /^pinEdges: pinned edge \(0, 80\) is not an edge/],
    ['pinEdges: odd length', (t) => t.pinEdges([40, 41, 0]), /^pinEdges: pairs length 3 is odd/],
  ])('Triangulation %s throws and pins nothing', (_, act, message) => {
    const t = new lod.Triangulation(unused, indices);
    expect(t.contractibility(40)).not.toBeNull();
    expect(() => act(t)).toThrow(message);
    // Nothing half-done: the valid id before the bad one was not pinned either.
    expect(t.contractibility(40)).not.toBeNull();
    expect(t.validate().ok).toBe(true);
    t.pin([40]);
    expect(t.contractibility(40)).toBeNull();
    t.delete();
  });
});

describe('bad and malformed options', () => {
  const { positions, indices } = gridMesh(5, null);
  afterEach(expectModuleWorks);

  // [what, options, message]; these apply to buildHierarchy only.
  test.each([
    ['unknown option name', { maxDegre: 6 }, /unknown option 'maxDegre'/],
    ['maxDegree of the wrong type', { maxDegree: '6' }, /'maxDegree' must be an integer/],
    ['maxDegree not an integer', { maxDegree: 6.5 }, /'maxDegree' must be an integer/],
    ['maxDegree too small', { maxDegree: 2 }, /'maxDegree' must be between 3/],
    ['negative maxSteps', { maxSteps: -1 }, /'maxSteps' must be between 1/],
    ['negative minVertices', { minVertices: -5 }, /'minVertices' must be between 0/],
    ['maxLevels 0', { maxLevels: 0 }, /'maxLevels' must be between 1/],
    ['maxLevels NaN', { maxLevels: NaN }, /'maxLevels' must be an integer/],
    ['stopFraction above 1', { stopFraction: 2 }, /'stopFraction' must be a number in \[0, 1\]/],
    ['stopFraction negative', { stopFraction: -0.1 }, /'stopFraction'/],
    ['stopFraction a string', { stopFraction: '0.1' }, /'stopFraction'/],
    ['unknown priority', { priority: 'fast' }, /'priority' must be 'index' or 'error'/],
    ['keepBoundary not a boolean', { keepBoundary: 'yes' }, /'keepBoundary' must be a boolean/],
    ['onProgress not a function', { onProgress: 3 }, /'onProgress' must be a function/],
    ['pinned not an array', { pinned: 7 }, /'pinned' must be a Uint32Array/],
    ['stride 4', { stride: 4 }, /'stride' must be 2 or 3/],
    ['stride 1', { stride: 1 }, /'stride' must be 2 or 3/],
    ['options not an object', 5, /options must be an object/],
    ['options an array', [1], /options must be an object/],
  ])('buildHierarchy: %s', (_, options, message) => {
    expect(() => lod.buildHierarchy(positions, indices, options)).toThrow(message);
  });

  // [what, (positions, indices) -> arguments, message]; these apply to both entries.
  test.each([
    ['unknown option name', () => [positions, indices, { colour: 'red' }], /unknown option 'colour'/],
    ['stride other than 2 or 3', () => [positions, indices, { stride: 4 }], /'stride' must be 2 or 3/],
    ['stride as a string', () => [positions, indices, { stride: '3' }], /'stride' must be 2 or 3/],
    ['keepBoundary not a boolean', () => [positions, indices, { keepBoundary: 1 }], /'keepBoundary' must be a boolean/],
    ['options not an object', () => [positions, indices, 'x'], /options must be an object/],
    [
      'positions length not a multiple of stride',
      () => [positions.subarray(1), indices],
      /positions length 74 is not a multiple of stride 3/,
    ],
    [
      'positions length not a multiple of stride 2',
      () => [positions, indices, { stride: 2 }],
      /positions length 75 is not a multiple of stride 2/,
    ],
    [
      'positions a plain Array',
      () => [Array.from(positions), indices],
      /positions must be a Float32Array or Float64Array/,
    ],
    [
      'positions an Int32Array',
      () => [new Int32Array(positions), indices],
      /positions must be a Float32Array or Float64Array/,
    ],
    [
      'indices length not a multiple of 3',
      () => [positions, indices.subarray(1)],
      /indices length 95 is not a multiple of 3/,
    ],
    ['indices not integers', () => [positions, [0, 1, 1.5]], /indices\[2\] is not a vertex index/],
    ['negative index', () => [positions, [0, -1, 6]], /indices\[1\] is not a vertex index/],
    ['indices missing', () => [positions, undefined], /indices must be a Uint32Array/],
  ])('%s: both buildHierarchy and new Triangulation throw', (_, args, message) => {
    const a = args();
    const options = a[2];
    expect(() => lod.buildHierarchy(a[0], a[1], options)).toThrow(message);
    expect(() => lod.buildHierarchy(a[0], a[1], options)).toThrow(/^buildHierarchy: /);
    expect(() => new lod.Triangulation(a[0], a[1], options)).toThrow(message);
    expect(() => new lod.Triangulation(a[0], a[1], options)).toThrow(/^Triangulation: /);
  });

  test('Triangulation: hierarchy-only option names are unknown to it', () => {
    expect(() => new lod.Triangulation(positions, indices, { pinned: [1] })).toThrow(
      /^Triangulation: unknown option 'pinned'/,
    );
    expect(() => new lod.Triangulation(positions, indices, { maxDegree: 6 })).toThrow(/unknown option 'maxDegree'/);
  });

  test('round: unknown option and negative counts', () => {
    const t = new lod.Triangulation(positions, indices);
    expect(() => t.round({ foo: 1 })).toThrow(/round: unknown option 'foo'/);
    expect(() => t.round({ maxDegree: -1 })).toThrow(/round: option 'maxDegree'/);
    expect(() => t.round({ maxSteps: 0 })).toThrow(/round: option 'maxSteps'/);
    expect(t.round().contracted.length).toBeGreaterThan(0); // still usable
    t.delete();
  });
});

describe('queries at the edges', () => {
  const { positions, indices } = gridMesh(
    9,
    Float32Array.from({ length: 81 }, (_, i) => Math.sin(i)),
  );
  afterEach(expectModuleWorks);

  test('a removed vertex: degree 0, no one-step targets, contractibility null, contract throws', () => {
    const t = new lod.Triangulation(positions, indices);
    expect(t.degree(40)).toBe(6);
    const plan = t.contractibility(40);
    expect(plan).not.toBeNull();
    const done = t.contract(40);
    expect(done.target).toBe(plan.target);
    expect(t.vertexCount).toBe(80);
    expect(t.degree(40)).toBe(0);
    expect(Array.from(t.oneStepTargets(40))).toEqual([]);
    expect(t.contractibility(40)).toBeNull();
    expect(() => t.contract(40)).toThrow(/^contract: vertex 40 is not in the triangulation/);
    expect(t.validate()).toEqual({ ok: true, message: 'valid' });
    // An id past the input is not a removed vertex but an error.
    expect(() => t.degree(81)).toThrow(RangeError);
    t.delete();
    expect(() => t.degree(0)).toThrow(/used after delete/);
  });

  test('locate outside the domain is null; a level outside 0..levelCount-1 is a RangeError', () => {
    const h = lod.buildHierarchy(positions, indices);
    const last = h.levelCount - 1;
    expect(h.locate(3.3, 4.6, 0)).not.toBeNull();
    expect(h.locate(3.3, 4.6, last)).not.toBeNull();
    for (const [x, y] of [
      [-0.5, 4],
      [8.01, 4],
      [4, -1e-3],
      [4, 1e9],
      [NaN, 2],
    ]) {
      expect(h.locate(x, y, 0)).toBeNull();
      expect(h.locate(x, y, last)).toBeNull();
    }
    for (const bad of [-1, h.levelCount, 0.5, '0', undefined]) {
      expect(() => h.level(bad)).toThrow(RangeError);
      expect(() => h.locate(4, 4, bad)).toThrow(RangeError);
    }
    h.delete();
    expect(() => h.level(0)).toThrow(/used after delete/);
  });
});

describe('memory', () => {
  afterEach(expectModuleWorks);

  test('building and deleting the same hierarchy 25 times does not grow memory', () => {
    // 129 x 129 vertices: each hierarchy holds about 3 MB, so leaking even half of it per build
    // would outgrow the initial 32 MiB heap well before 25 builds.
    const { positions, indices } = gridMesh(
      129,
      Float32Array.from({ length: 129 * 129 }, (_, i) => Math.sin(i * 0.37)),
    );
    const sizes = [];
    let levels;
    for (let i = 0; i < 25; i++) {
      const h = lod.buildHierarchy(positions, indices, { priority: i % 2 ? 'error' : 'index' });
      levels ??= h.levelCount;
      if (i % 2 === 0) expect(h.levelCount).toBe(levels);
      h.delete();
      const t = new lod.Triangulation(positions, indices);
      t.round();
      t.delete();
      sizes.push(lod.memoryBytes());
    }
    expect(sizes.every((s) => s === sizes[0])).toBe(true);
  });

  test('a too-large input is an Error that says so, not an abort, and grows nothing', () => {
    // 2^28 floats claim 134 million stride-2 vertices, far beyond the 4 GiB limit once the build's
    // per-vertex needs are counted. The array is 1 GB of address space but is never written or read
    // (the size is refused from its length, before anything is copied), so its pages stay unbacked
    // and the test costs almost no real memory. The count also checks that the estimate (4.6 GB) is
    // not wrapped round to 32 bits on its way to malloc.
    const before = lod.memoryBytes();
    const huge = new Float32Array(2 ** 28);
    const tri = U(0, 1, 2);
    expect(() => lod.buildHierarchy(huge, tri, { stride: 2 })).toThrow(
      /input too large for wasm memory: 134217728 vertices/,
    );
    expect(() => new lod.Triangulation(huge, tri, { stride: 2 })).toThrow(/input too large for wasm memory/);
    // 2^27 floats: 67.1 million vertices, about 2.1 GiB, just past the limit without wrapping.
    expect(() => lod.buildHierarchy(huge.subarray(0, 2 ** 27), tri, { stride: 2 })).toThrow(RangeError);
    expect(lod.memoryBytes()).toBe(before);
  });

  test('memory grows past the initial heap as needed; results handed back are copies', () => {
    const small = gridMesh(
      9,
      Float32Array.from({ length: 81 }, (_, i) => i % 4),
    );
    const h = lod.buildHierarchy(small.positions, small.indices);
    const level = h.level(1);
    const kept = Array.from(level.indices);
    const stats = h.stats;
    const keptStats = JSON.stringify(stats);
    const hit = h.locate(2.5, 2.2, 1);
    const keptHit = Array.from(hit);
    const t = new lod.Triangulation(small.positions, small.indices);
    const link = t.link(40);
    const tIndices = t.indices();
    const keptLink = Array.from(link);
    const keptTIndices = Array.from(tIndices);
    h.delete();
    t.delete();

    // Other builds reuse the freed memory, then a 641 x 641 grid (about 48 MB of estimated need)
    // grows the heap, which replaces the wasm memory buffer: views into it would change or detach.
    for (let i = 0; i < 3; i++) {
      const other = gridMesh(9 + i, null);
      lod.buildHierarchy(other.positions, other.indices, { keepBoundary: true }).delete();
    }
    const before = lod.memoryBytes();
    const n = 641;
    const big = gridMesh(
      n,
      Float32Array.from({ length: n * n }, (_, i) => Math.cos(i * 0.11)),
    );
    const hb = lod.buildHierarchy(big.positions, big.indices);
    expect(lod.memoryBytes()).toBeGreaterThan(before);
    expect(hb.level(0).triangleCount).toBe(2 * (n - 1) ** 2);
    expect(hb.levelCount).toBeGreaterThan(10);
    expect(hb.stats.levelVertexCounts.at(-1)).toBeLessThan((n * n) / 100);
    hb.delete();

    expect(level.indices.length).toBe(kept.length);
    expect(Array.from(level.indices)).toEqual(kept);
    expect(JSON.stringify(stats)).toBe(keptStats);
    expect(Array.from(hit)).toEqual(keptHit);
    expect(Array.from(link)).toEqual(keptLink);
    expect(Array.from(tIndices)).toEqual(keptTIndices);
  });
});
