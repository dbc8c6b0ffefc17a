// Property tests (fast-check) of the public JS API: random meshes -- valid grids and jittered
// triangulations, and deliberately broken ones (out-of-range indices, NaN coordinates, duplicate
// and flipped triangles, holes) -- with random pins, pinned edges and options, in float and double,
// stride 2 and 3. Every call either returns a valid result (each level checked by the independent
// validator, locate by brute force, cuts validated) or throws an Error whose message names the
// offending item; the module keeps working afterwards; and 1,000 builds with random failures do not
// grow the allocator's heap top beyond the largest single build plus a small slack.
//
// Seeded (RLOD_PROPERTY_SEED overrides the seed): a failure prints the seed and the shrunk case.
import fc from 'fast-check';
import { init } from '../../wasm/node.js';
import { bruteForceLocate, validateLevel } from './validator.js';
import { checkSurfaceLevel, summarizeSurface } from './surface-validator.js';
import { createRng } from '../../lib/random.js';

const SEED = Number(process.env.RLOD_PROPERTY_SEED ?? 20261215);

let lod;
beforeAll(async () => {
  lod = await init();
});

// ---- meshes ----

// A w x h grid (ids row-major), diagonals the same way or alternating, interior points jittered by
// up to `jitter` of a cell (0.15 keeps every triangle counter-clockwise: no vertex moves more than
// a third of its distance to an opposite edge), heights from the seed.
function makeMesh({ w, h, alternate, jitter, seed, stride, double, scale }) {
  const rng = createRng(seed);
  const n = w * h;
  const Type = double ? Float64Array : Float32Array;
  const positions = new Type(n * stride);
  for (let r = 0, v = 0; r < h; r++)
    for (let c = 0; c < w; c++, v++) {
      const interior = r > 0 && c > 0 && r < h - 1 && c < w - 1;
      const jx = interior ? (rng() * 2 - 1) * jitter : 0;
      const jy = interior ? (rng() * 2 - 1) * jitter : 0;
      positions[v * stride] = (c + jx) * scale;
      positions[v * stride + 1] = (r + jy) * scale;
      if (stride === 3) positions[v * stride + 2] = Math.round(rng() * 40) / 4;
    }
  const tris = [];
  for (let r = 0; r + 1 < h; r++)
    for (let c = 0; c + 1 < w; c++) {
      const a = r * w + c,
        b = a + 1,
        d = a + w,
        e = d + 1;
      if (alternate && (r + c) % 2) tris.push(a, b, d, b, e, d);
      else tris.push(a, b, e, a, e, d);
    }
  return { positions, indices: new Uint32Array(tris), n, w, h, stride };
}

// How a mesh is broken, and what the message must name. `at` picks the item (mod its count).
const BREAKS = {
  none: null,
  outOfRange: /index \d+ in triangle \d+ is out of range/,
  nanCoordinate: /vertex \d+ has a non-finite coordinate/,
  duplicateTriangle: /triangles overlap along edge \(\d+, \d+\)|edge \(\d+, \d+\) is in 3 triangles/,
  flippedTriangle: /mixed orientation: triangle \d+ is clockwise/,
  hole: /hole: 2 boundary loops \(vertex \d+ is on a second loop\)/,
};

function breakMesh(mesh, kind, at) {
  const { positions, stride, n, w, h } = mesh;
  let indices = mesh.indices;
  const triangles = indices.length / 3;
  switch (kind) {
    case 'outOfRange':
      indices = indices.slice();
      indices[at % indices.length] = n + (at % 7);
      break;
    case 'nanCoordinate': {
      const p = positions.slice();
      p[(at % n) * stride + (at % stride)] = at % 2 ? NaN : Infinity;
      return { ...mesh, positions: p };
    }
    case 'duplicateTriangle': {
      const t = at % triangles;
      indices = Uint32Array.from([...indices, ...indices.subarray(3 * t, 3 * t + 3)]);
      break;
    }
    case 'flippedTriangle': {
      indices = indices.slice();
      const t = 1 + (at % (triangles - 1)); // not triangle 0: the first decides the orientation
      [indices[3 * t + 1], indices[3 * t + 2]] = [indices[3 * t + 2], indices[3 * t + 1]];
      break;
    }
    case 'hole': {
      // Remove the two triangles of an interior cell.
      const cols = w - 1;
      const r = 1 + (at % (h - 3)),
        c = 1 + (Math.floor(at / 7) % (w - 3));
      const cell = r * cols + c;
      indices = Uint32Array.from([...indices].filter((_, i) => Math.floor(i / 6) !== cell));
      break;
    }
    default:
      break;
  }
  return { ...mesh, indices };
}

// ---- arbitraries ----

const meshArbitrary = fc
  .record({
    w: fc.integer({ min: 2, max: 11 }),
    h: fc.integer({ min: 2, max: 11 }),
    alternate: fc.boolean(),
    jitter: fc.constantFrom(0, 0.15, 0.07),
    seed: fc.integer({ min: 1, max: 2 ** 31 - 1 }),
    stride: fc.constantFrom(2, 3),
    double: fc.boolean(),
    scale: fc.constantFrom(1, 0.001, 1024, 3.5),
    broken: fc.constantFrom(...Object.keys(BREAKS), 'none', 'none', 'none', 'none', 'none'),
    at: fc.nat(10_000),
  })
  .map((m) => {
    // Holes need an interior cell, flips a second triangle.
    if (m.broken === 'hole' && (m.w < 4 || m.h < 4)) return { ...m, broken: 'none' };
    return m;
  });

const optionsArbitrary = fc.record(
  {
    maxDegree: fc.integer({ min: 3, max: 12 }),
    maxSteps: fc.integer({ min: 1, max: 4 }),
    keepBoundary: fc.boolean(),
    priority: fc.constantFrom('error', 'index'),
    roundFraction: fc.constantFrom(0.2, 1, 0.05, 0.5),
    minVertices: fc.integer({ min: 0, max: 40 }),
    stopFraction: fc.constantFrom(1 / 28, 0, 0.3, 1),
    maxLevels: fc.constantFrom(Infinity, 1, 2, 5, 30),
  },
  { requiredKeys: [] },
);

// Bad options and what the message must name.
const BAD_OPTIONS = [
  [{ maxDegree: 2 }, /option 'maxDegree'/],
  [{ maxSteps: 0 }, /option 'maxSteps'/],
  [{ stopFraction: 1.5 }, /option 'stopFraction'/],
  [{ roundFraction: 0 }, /option 'roundFraction'/],
  [{ maxLevels: 0 }, /option 'maxLevels'/],
  [{ priority: 'fast' }, /option 'priority'/],
  [{ colour: 'red' }, /unknown option 'colour'/],
];

const pinsArbitrary = fc.record({
  pins: fc.array(fc.nat(200), { maxLength: 6 }),
  edges: fc.array(fc.nat(400), { maxLength: 4 }), // triangle-edge picks
  badPin: fc.nat(5).map((k) => k === 0),
  badEdge: fc.nat(5).map((k) => k === 0),
  badOption: fc.nat(30).map((k) => (k < BAD_OPTIONS.length ? k : null)),
});

// ---- one case ----

// Pins and pinned edges for a mesh: picks mod the vertex count and existing edges, or (bad*) one
// out of range / not an edge, with the message that must name it.
function pinsFor(mesh, p) {
  const pinned = p.pins.map((v) => v % mesh.n);
  const pinnedEdges = [];
  const triangles = mesh.indices.length / 3;
  for (const e of p.edges) {
    const t = e % triangles,
      i = e % 3;
    pinnedEdges.push(mesh.indices[3 * t + i], mesh.indices[3 * t + ((i + 1) % 3)]);
  }
  let expect = null;
  if (p.badPin) {
    pinned.push(mesh.n + 3);
    expect = new RegExp(`pinned vertex ${mesh.n + 3} is out of range`);
  } else if (p.badEdge && mesh.n >= 4) {
    // Two opposite corners of a grid of at least 2 x 2 cells: never an edge.
    const far = mesh.n - 1;
    if (mesh.w > 2 && mesh.h > 2) {
      pinnedEdges.push(0, far);
      expect = new RegExp(`pinned edge \\(0, ${far}\\) is not an edge`);
    }
  }
  return { pinned, pinnedEdges, expect };
}

function checkLevels(h, input) {
  let previous;
  for (let i = 0; i < h.levelCount; i++) {
    const level = h.level(i);
    expect(level.indices.length).toBe(3 * level.triangleCount);
    const error = validateLevel(input, level.indices, previous);
    if (error) throw new Error(`level ${i}: ${error}`);
    previous = level.indices;
  }
  return previous;
}

function checkLocate(h, input, rng) {
  const { positions, stride } = input;
  const last = h.levelCount - 1;
  for (const level of [0, last]) {
    const indices = h.level(level).indices;
    for (let q = 0; q < 6; q++) {
      const t = Math.floor(rng() * (indices.length / 3));
      // A point inside a triangle of the level (its centroid) and one beyond the domain.
      let x = 0,
        y = 0;
      for (let k = 0; k < 3; k++) {
        x += positions[indices[3 * t + k] * stride] / 3;
        y += positions[indices[3 * t + k] * stride + 1] / 3;
      }
      const found = h.locate(x, y, level);
      const brute = bruteForceLocate(positions, stride, indices, x, y);
      expect(found === null).toBe(brute === null);
      if (found) {
        // Closed triangles: on a shared edge either one may be named; it must hold the point.
        expect(bruteForceLocate(positions, stride, Uint32Array.from(found), x, y)).not.toBeNull();
      }
    }
    const xs = [];
    for (let v = 0; v < positions.length; v += stride) xs.push(positions[v]);
    expect(h.locate(Math.max(...xs) * 2 + 10, 0.5, level)).toBeNull();
  }
}

/** Runs one case; returns 'ok' or 'threw' (with the message checked), throws when a property fails. */
function runCase(m, options, p) {
  const mesh = breakMesh(makeMesh(m), m.broken, m.at);
  const { pinned, pinnedEdges, expect: pinMessage } = pinsFor(mesh, p);
  const badOption = p.badOption === null ? null : BAD_OPTIONS[p.badOption];
  // Planar mode: these cases are planar triangulations, valid or broken in the ways the planar build
  // must name (mode 'auto' would build a broken stride-3 mesh as a surface; see the surface property).
  const all = {
    mode: 'planar',
    ...options,
    ...(badOption ? badOption[0] : {}),
    stride: mesh.stride,
    pinned,
    pinnedEdges,
  };
  // What must go wrong, if anything: options are checked first, then the mesh, then the pins.
  const expected = badOption ? badOption[1] : (BREAKS[m.broken] ?? pinMessage);
  let h;
  try {
    h = lod.buildHierarchy(mesh.positions, mesh.indices, all);
  } catch (error) {
    if (!(error instanceof Error)) throw new Error(`threw a non-Error: ${String(error)}`);
    if (!expected) throw new Error(`a valid input was refused: ${error.message}`);
    expect(error.message).toMatch(/^buildHierarchy: /);
    // Names the item: the expected message when the case has one cause; with several causes
    // (a bad option and a broken mesh), the first check that applies wins.
    if (!badOption && BREAKS[m.broken]) expect(error.message).toMatch(BREAKS[m.broken]);
    else if (badOption) expect(error.message).toMatch(badOption[1]);
    else expect(error.message).toMatch(expected);
    return 'threw';
  }
  try {
    if (expected) throw new Error(`an input that should fail (${expected}) built ${h.levelCount} levels`);
    const input = {
      positions: mesh.positions,
      stride: mesh.stride,
      indices: mesh.indices,
      pinned,
      pinnedEdges,
      keepBoundary: all.keepBoundary ?? false,
    };
    checkLevels(h, input);
    if (all.maxLevels !== undefined && all.maxLevels !== Infinity)
      expect(h.levelCount).toBeLessThanOrEqual(all.maxLevels);
    checkLocate(h, input, createRng(m.seed));
    const errors = h.stats.maxError;
    if (mesh.stride === 3) {
      expect(errors.length).toBe(h.levelCount);
      expect(errors[0]).toBe(0);
    }
    if (mesh.stride === 3 && (all.priority ?? 'error') === 'error') {
      for (const bound of [0, errors[Math.floor(errors.length / 2)], Infinity]) {
        const cut = h.extract({ maxError: bound });
        const error = validateLevel(input, cut.indices);
        if (error) throw new Error(`cut by error ${bound}: ${error}`);
        expect(cut.maxError).toBeLessThanOrEqual(bound);
      }
    } else {
      expect(() => h.extract({ maxError: 1 })).toThrow(/^extract: needs a hierarchy built with priority 'error'/);
    }
    return 'ok';
  } finally {
    h.delete();
  }
}

function expectModuleWorks() {
  const m = makeMesh({ w: 6, h: 5, alternate: false, jitter: 0, seed: 1, stride: 3, double: false, scale: 1 });
  const h = lod.buildHierarchy(m.positions, m.indices);
  expect(h.levelCount).toBeGreaterThan(1);
  const error = validateLevel(
    { positions: m.positions, stride: 3, indices: m.indices },
    h.level(h.levelCount - 1).indices,
  );
  expect(error).toBe('');
  h.delete();
}

// ---- properties ----

test('every build returns valid levels or throws an Error naming the item; the module keeps working', () => {
  const outcomes = { ok: 0, threw: 0 };
  fc.assert(
    fc.property(meshArbitrary, optionsArbitrary, pinsArbitrary, (m, options, p) => {
      const outcome = runCase(m, options, p);
      outcomes[outcome]++;
      if (outcome === 'threw') expectModuleWorks();
    }),
    { seed: SEED, numRuns: 1000 },
  );
  // Both halves of the property were exercised.
  expect(outcomes.ok).toBeGreaterThan(150);
  expect(outcomes.threw).toBeGreaterThan(250);
  expectModuleWorks();
});

test('surface mode: broken meshes build unless they are not meshes at all, and no level adds a defect', () => {
  const outcomes = { ok: 0, threw: 0 };
  fc.assert(
    fc.property(
      meshArbitrary.filter((m) => m.stride === 3),
      optionsArbitrary,
      pinsArbitrary,
      (m, options, p) => {
        const mesh = breakMesh(makeMesh(m), m.broken, m.at);
        const { pinned, pinnedEdges } = pinsFor(mesh, { ...p, badPin: false, badEdge: false });
        // A surface pins edges by the caller's ids and needs them to be edges; a broken mesh's pinned
        // edge may be one it cut (non-manifold): pin vertices only there.
        const edges = m.broken === 'none' ? pinnedEdges : [];
        const all = { ...options, mode: 'surface', stride: 3, pinned, pinnedEdges: edges };
        let h;
        try {
          h = lod.buildHierarchy(mesh.positions, mesh.indices, all);
        } catch (error) {
          if (!(error instanceof Error)) throw new Error(`threw a non-Error: ${String(error)}`);
          // Only what is not a mesh at all is refused.
          expect(['outOfRange', 'nanCoordinate']).toContain(m.broken);
          expect(error.message).toMatch(BREAKS[m.broken]);
          outcomes.threw++;
          return;
        }
        try {
          expect(['outOfRange', 'nanCoordinate']).not.toContain(m.broken);
          expect(h.mode).toBe('surface');
          const level0 = h.level(0).indices;
          const input = summarizeSurface(mesh.positions, level0);
          let previous = new Set(level0);
          for (let i = 1; i < h.levelCount; i++) {
            const level = h.level(i).indices;
            const error = checkSurfaceLevel(mesh.positions, input, level, { pinned, pinnedEdges: edges });
            if (error) throw new Error(`surface level ${i}: ${error}`);
            for (const v of level)
              if (!previous.has(v)) throw new Error(`surface level ${i}: vertex ${v} is not in level ${i - 1}`);
            previous = new Set(level);
          }
          expect(() => h.locate(0, 0, 0)).toThrow(/^locate: planar only/);
          outcomes.ok++;
        } finally {
          h.delete();
        }
      },
    ),
    { seed: SEED, numRuns: 300 },
  );
  expect(outcomes.ok).toBeGreaterThan(150);
  expectModuleWorks();
});

test('Triangulation: random steps on random meshes keep it valid, and bad steps throw Errors naming the item', () => {
  fc.assert(
    fc.property(
      meshArbitrary.filter((m) => m.broken === 'none'),
      fc.array(fc.tuple(fc.constantFrom('contract', 'flip', 'round', 'pin', 'bad'), fc.nat(10_000), fc.nat(10_000)), {
        maxLength: 25,
      }),
      (m, steps) => {
        const mesh = makeMesh(m);
        const t = new lod.Triangulation(mesh.positions, mesh.indices, { stride: mesh.stride });
        try {
          const pinned = new Set();
          for (const [op, a, b] of steps) {
            const v = a % mesh.n;
            if (op === 'contract') {
              const plan = t.contractibility(v);
              if (plan) {
                const done = t.contract(v);
                expect(done.target).toBe(plan.target);
                expect(t.degree(v)).toBe(0);
              } else if (t.degree(v) === 0) {
                expect(() => t.contract(v)).toThrow(new RegExp(`^contract: vertex ${v} `));
              } else {
                expect(() => t.contract(v)).toThrow(/^contract: vertex \d+/);
              }
            } else if (op === 'flip') {
              const link = t.link(v);
              if (link.length) {
                const u = link[b % link.length];
                // (flipping a pinned edge away is a known bug: see tests/native/fuzz_regressions_test.cpp)
                if (!(pinned.has(v) && pinned.has(u))) t.flip(v, u);
              }
            } else if (op === 'round') {
              const r = t.round({ maxDegree: 3 + (b % 8), maxSteps: 1 + (b % 3) });
              for (const c of r.contracted) expect(pinned.has(c)).toBe(false);
            } else if (op === 'pin') {
              if (t.degree(v) > 0) {
                t.pin([v]);
                pinned.add(v);
              } else {
                expect(() => t.pin([v])).toThrow(new RegExp(`^pin: pinned vertex ${v} is not a vertex`));
              }
            } else {
              expect(() => t.degree(mesh.n + b)).toThrow(
                new RegExp(`^degree: vertex number ${mesh.n + b} is out of range`),
              );
              expect(() => t.pinEdges([v, mesh.n + 1])).toThrow(
                new RegExp(`pinned edge \\(${v}, ${mesh.n + 1}\\) has a vertex out of range`),
              );
            }
            const valid = t.validate();
            if (!valid.ok) throw new Error(`after ${op}: ${valid.message}`);
          }
          for (const v of pinned) expect(t.degree(v)).toBeGreaterThan(0);
        } finally {
          t.delete();
        }
      },
    ),
    { seed: SEED, numRuns: 300 },
  );
  expectModuleWorks();
});

test('1,000 builds with random failures do not grow the heap beyond the largest single build', () => {
  // The cases: sizes up to the largest below, every kind of failure (bad meshes, bad pins and
  // options, a callback that throws mid-build, an aborted signal), hierarchies read, cut and deleted.
  const cases = fc.sample(fc.tuple(meshArbitrary, optionsArbitrary, pinsArbitrary, fc.nat(9)), {
    seed: SEED + 1,
    numRuns: 1000,
  });
  // The largest single build first: its peak is the bound (the heap top never comes down).
  const largest = {
    w: 11,
    h: 11,
    alternate: true,
    jitter: 0.15,
    seed: 7,
    stride: 3,
    double: true,
    scale: 1,
    broken: 'none',
    at: 0,
  };
  const big = makeMesh(largest);
  for (const priority of ['error', 'index']) {
    const h = lod.buildHierarchy(big.positions, big.indices, { priority, stopFraction: 0 });
    for (let i = 0; i < h.levelCount; i++) h.level(i);
    if (priority === 'error') {
      h.extract({ maxError: 1 });
      const cut = h.cut({ pixelError: 1, fovY: 1, viewportHeight: 500 });
      cut.update({ eye: [5, 5, 20] });
      cut.delete();
    }
    h.delete();
  }
  const t = new lod.Triangulation(big.positions, big.indices);
  t.round();
  t.delete();
  const before = lod.heapTopBytes();
  const counts = { ok: 0, threw: 0, cancelled: 0 };
  for (const [m, options, p, fault] of cases) {
    const mesh = breakMesh(makeMesh(m), m.broken, m.at);
    const { pinned, pinnedEdges } = pinsFor(mesh, p);
    const all = { ...options, stride: mesh.stride, pinned, pinnedEdges };
    if (p.badOption !== null) Object.assign(all, BAD_OPTIONS[p.badOption][0]);
    // Faults from the caller's side: a progress callback that throws, or an abort, mid-build.
    const controller = new AbortController();
    if (fault === 1)
      all.onProgress = (round) => {
        if (round === 2) throw new Error('callback failed');
      };
    if (fault === 2)
      all.onProgress = (round) => {
        if (round === 1) controller.abort();
      };
    if (fault === 2) all.signal = controller.signal;
    let h;
    try {
      h = lod.buildHierarchy(mesh.positions, mesh.indices, all);
    } catch (error) {
      expect(error).toBeTruthy();
      counts[error?.name === 'AbortError' || error?.message === 'callback failed' ? 'cancelled' : 'threw']++;
      continue;
    }
    counts.ok++;
    h.level(h.levelCount - 1);
    // (mode 'auto' builds some broken stride-3 meshes as surfaces: cuts and locate are planar only)
    if (fault === 3 && h.mode === 'planar' && mesh.stride === 3 && (all.priority ?? 'error') === 'error') {
      const cut = h.cut({ pixelError: 2, fovY: 1, viewportHeight: 400 });
      cut.update({ eye: [1, 1, 10] });
      cut.delete();
    }
    if (fault === 4 && h.mode === 'planar') h.locate(1, 1, 0);
    h.delete();
  }
  const after = lod.heapTopBytes();
  expect(counts.ok).toBeGreaterThan(200);
  expect(counts.threw).toBeGreaterThan(200);
  expect(counts.cancelled).toBeGreaterThan(5);
  // Slack: a little for the allocator's own bookkeeping and fragmentation, far below what 1,000
  // builds leaking even a few hundred bytes each would take.
  expect(after - before).toBeLessThanOrEqual(64 * 1024);
  expectModuleWorks();
});
