// The Triangulation API on the fuji terrain and on generated, randomly flipped triangulations:
// queries, k-step contractions within both theorems' bounds, rounds, validation.
import { init } from '../../wasm/node.js';
import { loadFujiGrid } from '../../lib/png-node.js';
import { gridMesh } from '../../lib/terrain.js';
import { createRng } from '../../lib/random.js';
import { orient, validateLevel } from './validator.js';

let lod;
beforeAll(async () => {
  lod = await init();
});

function grid(w, h) {
  return gridMesh({ width: w, height: h }, new Float32Array(w * h));
}

// Random valid flips create high-degree vertices and concave links.
function flipped(w, h, flips, seed) {
  const mesh = grid(w, h);
  const t = new lod.Triangulation(mesh.positions, mesh.indices);
  const rng = createRng(seed);
  const n = w * h;
  for (let i = 0; i < flips; i++) {
    const a = Math.floor(rng() * n);
    const link = t.link(a);
    if (link.length) t.flip(a, link[Math.floor(rng() * link.length)]);
  }
  const indices = t.indices();
  t.delete();
  return { positions: mesh.positions, indices };
}

function concaveCorners(positions, link) {
  let c = 0;
  for (let i = 0; i < link.length; i++) {
    const a = link[(i + link.length - 1) % link.length],
      b = link[i],
      d = link[(i + 1) % link.length];
    if (
      orient(
        positions[3 * a],
        positions[3 * a + 1],
        positions[3 * b],
        positions[3 * b + 1],
        positions[3 * d],
        positions[3 * d + 1],
      ) <= 0
    )
      c++;
  }
  return c;
}

test('fuji: queries and a contraction on the real terrain', () => {
  const g = loadFujiGrid();
  const { positions, indices } = gridMesh(g.size, g.heights);
  const t = new lod.Triangulation(positions, indices, { stride: 3 });
  try {
    expect(t.vertexCount).toBe(513 * 513);
    expect(t.triangleCount).toBe(2 * 512 * 512);
    const v = 100 * 513 + 100;
    expect(t.degree(v)).toBe(6);
    expect(t.isBoundary(v)).toBe(false);
    expect(t.isBoundary(5)).toBe(true);
    expect(t.degree(0)).toBeGreaterThan(0);
    expect(t.contractibility(0)).toBeNull(); // a corner
    const targets = t.oneStepTargets(v);
    expect(targets.length).toBe(6); // a convex hexagon: every neighbour is a target
    const link = Array.from(t.link(v));
    expect(targets.every((u) => link.includes(u))).toBe(true);
    const plan = t.contractibility(v);
    expect(plan.k).toBe(1);
    const done = t.contract(v);
    expect(done.k).toBe(1);
    expect(link).toContain(done.target);
    expect(t.vertexCount).toBe(513 * 513 - 1);
    expect(t.triangleCount).toBe(2 * 512 * 512 - 2);
    expect(t.degree(v)).toBe(0);
    expect(t.oneStepTargets(v).length).toBe(0);
    expect(t.contractibility(v)).toBeNull();
    expect(() => t.contract(v)).toThrow(/not in the triangulation/);
    expect(t.validate()).toEqual({ ok: true, message: 'valid' });
  } finally {
    t.delete();
  }
});

test('randomly flipped triangulations: every interior vertex contracts within both theorems', () => {
  let highest = 0;
  for (const seed of [1, 2, 3]) {
    const mesh = flipped(16, 14, 3000, seed);
    const probe = new lod.Triangulation(mesh.positions, mesh.indices);
    const n = 16 * 14;
    try {
      for (let v = 0; v < n; v++) {
        if (probe.isBoundary(v)) continue;
        const d = probe.degree(v);
        highest = Math.max(highest, d);
        const c = concaveCorners(mesh.positions, probe.link(v));
        const plan = probe.contractibility(v);
        expect(plan).not.toBeNull();
        expect(plan.k).toBeLessThanOrEqual(Math.min(Math.max(1, d - 4), Math.max(1, c)));
        const t = new lod.Triangulation(mesh.positions, mesh.indices);
        const before = t.triangleCount;
        const done = t.contract(v);
        expect(done.k).toBe(plan.k);
        expect(t.triangleCount).toBe(before - 2);
        expect(t.validate().ok).toBe(true);
        t.delete();
      }
    } finally {
      probe.delete();
    }
  }
  expect(highest).toBeGreaterThanOrEqual(10);
});

test('rounds: independent sets, each round valid, until only the corners are left', () => {
  const mesh = flipped(30, 24, 2000, 9);
  const t = new lod.Triangulation(mesh.positions, mesh.indices);
  try {
    let previous = t.indices();
    let rounds = 0;
    while (true) {
      const { contracted, targets, steps } = t.round({ maxDegree: 64, maxSteps: 64 });
      if (contracted.length === 0) break;
      rounds++;
      expect(targets.length).toBe(contracted.length);
      expect(steps.length).toBe(contracted.length);
      // Independent: no contracted vertex was a neighbour of another in the level before.
      const set = new Set(contracted);
      for (let i = 0; i < previous.length; i += 3)
        for (let e = 0; e < 3; e++)
          expect(set.has(previous[i + e]) && set.has(previous[i + ((e + 1) % 3)])).toBe(false);
      const current = t.indices();
      const error = validateLevel({ positions: mesh.positions, stride: 3, indices: mesh.indices }, current, previous);
      expect(error).toBe('');
      expect(t.validate().ok).toBe(true);
      previous = current;
    }
    expect(rounds).toBeGreaterThan(3);
    expect(t.vertexCount).toBe(4);
  } finally {
    t.delete();
  }
});

test('keepBoundary keeps every boundary vertex', () => {
  const mesh = grid(12, 10);
  const t = new lod.Triangulation(mesh.positions, mesh.indices, { keepBoundary: true });
  try {
    // Every interior vertex is k-step contractible for some k (Theorem 1), so with no caps only the
    // boundary is left.
    while (t.round({ maxDegree: 64, maxSteps: 64 }).contracted.length > 0);
    expect(t.vertexCount).toBe(2 * 12 + 2 * 10 - 4);
    expect(t.contractibility(3)).toBeNull();
  } finally {
    t.delete();
  }
  const free = new lod.Triangulation(mesh.positions, mesh.indices);
  try {
    expect(free.contractibility(3)).not.toBeNull(); // on the straight bottom edge
    while (free.round().contracted.length > 0);
    expect(free.vertexCount).toBe(4);
  } finally {
    free.delete();
  }
});

test('pins survive rounds; pinned edges are kept', () => {
  const mesh = grid(20, 20);
  const t = new lod.Triangulation(mesh.positions, mesh.indices);
  try {
    t.pin(new Uint32Array([45, 210]));
    t.pinEdges(new Uint32Array([mesh.indices[600], mesh.indices[601]]));
    while (t.round().contracted.length > 0);
    const left = new Set(t.indices());
    for (const v of [45, 210, mesh.indices[600], mesh.indices[601]]) expect(left.has(v)).toBe(true);
    expect(t.contractibility(45)).toBeNull();
    expect(() => t.contract(45)).toThrow(/pinned/);
    expect(t.validate().ok).toBe(true);
  } finally {
    t.delete();
  }
});
