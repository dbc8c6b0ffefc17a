// Surface mode: 3D meshes, clean and messy. Every level of every hierarchy passes the independent
// validator (tests/js/surface-validator.js); the reported error bounds hold against the input; bad
// input fails with a message naming the item; UV seams survive the weld-build-unweld path.
import { readFileSync } from 'node:fs';
import * as THREE from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import { init, weldByPosition } from '../../wasm/node.js';
import { parseObj } from '../../lib/obj.js';
import { createRng } from '../../lib/random.js';
import { gridMesh } from '../../lib/terrain.js';
import { summarizeSurface, checkSurfaceLevel } from './surface-validator.js';

const fixture = (name) => readFileSync(new URL(`../../fixtures/${name}`, import.meta.url), 'utf8');

let lod, bunny, spot, fandisk;
beforeAll(async () => {
  lod = await init();
  bunny = parseObj(fixture('stanford-bunny.obj'));
  spot = parseObj(fixture('web-spot.obj'));
  fandisk = parseObj(fixture('fandisk.obj'));
});

function validateAll(mesh, h, pins = {}) {
  const input = summarizeSurface(mesh.positions, mesh.indices);
  for (let i = 1; i < h.levelCount; i++) {
    const level = h.level(i);
    expect(level.indices.length).toBe(3 * level.triangleCount);
    expect(new Set(level.indices).size).toBe(level.vertexCount);
    const error = checkSurfaceLevel(mesh.positions, input, level.indices, pins);
    if (error) throw new Error(`level ${i}: ${error}`);
  }
  return input;
}

// The largest distance from an input vertex (one that a triangle uses) to the level's surface: what
// stats.maxError bounds.
function vertexToLevelDistance(positions, inputIndices, levelIndices) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setIndex(new THREE.BufferAttribute(levelIndices, 1));
  const bvh = new MeshBVH(geometry);
  const p = new THREE.Vector3(),
    target = {};
  let worst = 0;
  for (const v of new Set(inputIndices)) {
    bvh.closestPointToPoint(p.fromArray(positions, 3 * v), target);
    worst = Math.max(worst, target.distance);
  }
  return worst;
}

describe.each([
  ['the Stanford bunny (holes in its base)', () => bunny, 0.05],
  ['spot (closed, genus 0)', () => spot, 0.1],
  ['fandisk (sharp CAD features)', () => fandisk, 0.1],
])('%s', (name, mesh, coarseFraction) => {
  test('auto mode takes it as a surface; every level valid, the depth logarithmic, the DAG linear', () => {
    const m = mesh();
    const n = m.positions.length / 3;
    const h = lod.buildHierarchy(m.positions, m.indices);
    try {
      expect(h.mode).toBe('surface');
      expect(h.stats.mode).toBe('surface');
      const input = validateAll(m, h);
      const counts = h.stats.levelTriangleCounts;
      expect(counts[0]).toBe(m.indices.length / 3);
      for (let i = 1; i < counts.length; i++) expect(counts[i]).toBeLessThan(counts[i - 1]);
      expect(counts.at(-1)).toBeLessThan(coarseFraction * counts[0]);
      expect(h.levelCount).toBeLessThanOrEqual(8 * Math.log2(n) + 8);
      expect(h.stats.dagNodes).toBeLessThan(12 * n);
      expect(input.euler).toBe(summarizeSurface(m.positions, h.level(h.levelCount - 1).indices).euler);
    } finally {
      h.delete();
    }
  });
});

test('stats.maxError bounds the distance from every input vertex to the level, and grows with the level', () => {
  const h = lod.buildHierarchy(bunny.positions, bunny.indices, { mode: 'surface' });
  try {
    const errors = h.stats.maxError;
    expect(errors[0]).toBe(0);
    for (let i = 1; i < errors.length; i++) expect(errors[i]).toBeGreaterThanOrEqual(errors[i - 1]);
    for (const i of [1, Math.floor(h.levelCount / 2), h.levelCount - 1]) {
      const measured = vertexToLevelDistance(bunny.positions, bunny.indices, h.level(i).indices);
      expect(measured).toBeLessThanOrEqual(errors[i] * (1 + 1e-5) + 1e-7);
      expect(measured).toBeGreaterThan(0);
    }
    const level = h.levelForError(errors[5]);
    expect(errors[level]).toBeLessThanOrEqual(errors[5]);
    expect(level).toBeGreaterThanOrEqual(5);
    const byCount = h.levelForTriangles((0.1 * bunny.indices.length) / 3);
    expect(h.level(byCount).triangleCount).toBeLessThanOrEqual((0.1 * bunny.indices.length) / 3);
    expect(h.level(byCount - 1).triangleCount).toBeGreaterThan((0.1 * bunny.indices.length) / 3);
  } finally {
    h.delete();
  }
});

test('pins and pinned edges stay at every level; keepBoundary keeps every boundary vertex', () => {
  const rng = createRng(7);
  // The bunny's file lists some vertices that no triangle uses: pins name used ones.
  const pinned = Array.from({ length: 20 }, () => bunny.indices[Math.floor(rng() * bunny.indices.length)]);
  const pinnedEdges = [];
  for (let k = 0; k < 10; k++) {
    const t = Math.floor(rng() * (bunny.indices.length / 3));
    pinnedEdges.push(bunny.indices[3 * t], bunny.indices[3 * t + 1]);
  }
  const h = lod.buildHierarchy(bunny.positions, bunny.indices, {
    mode: 'surface',
    pinned,
    pinnedEdges,
    keepBoundary: true,
  });
  try {
    validateAll(bunny, h, { pinned, pinnedEdges });
    const counts = new Map();
    for (let t = 0; t < bunny.indices.length; t += 3)
      for (let i = 0; i < 3; i++) {
        const a = bunny.indices[t + i],
          b = bunny.indices[t + ((i + 1) % 3)];
        const key = a < b ? `${a},${b}` : `${b},${a}`;
        counts.set(key, (counts.get(key) ?? 0) + 1);
      }
    const boundary = new Set();
    for (const [key, c] of counts) if (c === 1) key.split(',').forEach((v) => boundary.add(+v));
    const coarsest = new Set(h.level(h.levelCount - 1).indices);
    for (const v of boundary) expect(coarsest.has(v)).toBe(true);
  } finally {
    h.delete();
  }
});

test("priority 'index' and k-step contractions work on a surface too", () => {
  const h = lod.buildHierarchy(spot.positions, spot.indices, { mode: 'surface', priority: 'index', maxSteps: 3 });
  try {
    validateAll(spot, h);
    expect(h.levelCount).toBeGreaterThan(5);
  } finally {
    h.delete();
  }
});

// --- Messy meshes: what real models contain ---------------------------------------------------

// A closed, jittered UV sphere: rows x columns quads, poles as fans (a high-degree vertex each).
function sphere(rows, columns, seed = 1, centre = [0, 0, 0]) {
  const rng = createRng(seed);
  const positions = [],
    indices = [];
  positions.push(centre[0], centre[1], centre[2] + 1);
  for (let r = 1; r < rows; r++)
    for (let c = 0; c < columns; c++) {
      const theta = (Math.PI * r) / rows,
        phi = (2 * Math.PI * c) / columns;
      const radius = 1 + 0.05 * (rng() - 0.5);
      positions.push(
        centre[0] + radius * Math.sin(theta) * Math.cos(phi),
        centre[1] + radius * Math.sin(theta) * Math.sin(phi),
        centre[2] + radius * Math.cos(theta),
      );
    }
  positions.push(centre[0], centre[1], centre[2] - 1);
  const id = (r, c) => 1 + (r - 1) * columns + (c % columns);
  const south = 1 + (rows - 1) * columns;
  for (let c = 0; c < columns; c++) {
    indices.push(0, id(1, c), id(1, c + 1));
    indices.push(south, id(rows - 1, c + 1), id(rows - 1, c));
    for (let r = 1; r + 1 < rows; r++)
      indices.push(id(r, c), id(r + 1, c), id(r + 1, c + 1), id(r, c), id(r + 1, c + 1), id(r, c + 1));
  }
  return { positions, indices };
}

function concat(...meshes) {
  const positions = [],
    indices = [];
  for (const m of meshes) {
    const offset = positions.length / 3;
    positions.push(...m.positions);
    indices.push(...m.indices.map((v) => v + offset));
  }
  return { positions: new Float32Array(positions), indices: new Uint32Array(indices) };
}

const messy = {
  'two spheres touching at one vertex (a non-manifold vertex)': () => {
    const a = sphere(12, 16, 1),
      b = sphere(12, 16, 2, [0, 0, 2]);
    const m = concat(a, b);
    // b's north pole (its vertex 0) becomes a's south pole.
    const south = a.positions.length / 3 - 1,
      offset = a.positions.length / 3;
    m.indices = m.indices.map((v) => (v === offset ? south : v));
    return m;
  },
  'three fins on one edge (a non-manifold edge)': () => {
    const s = sphere(10, 12, 3);
    const m = concat(s);
    const positions = Array.from(m.positions),
      indices = Array.from(m.indices);
    // A fin triangle on an existing edge of the sphere.
    const a = indices[30],
      b = indices[31];
    positions.push(3, 3, 3);
    indices.push(a, b, positions.length / 3 - 1);
    return { positions: new Float32Array(positions), indices: new Uint32Array(indices) };
  },
  'duplicate triangles with opposite winding, zero-area and repeated-vertex triangles': () => {
    const s = sphere(10, 14, 4);
    const positions = [...s.positions],
      indices = [...s.indices];
    indices.push(indices[60], indices[62], indices[61]); // opposite duplicate
    indices.push(indices[90], indices[91], indices[92]); // same-winding duplicate
    indices.push(5, 5, 9); // names a vertex twice
    // Zero-area triangles: a second vertex at a's very position, fanned into a's triangle.
    const [a, b, c] = [indices[120], indices[121], indices[122]];
    positions.push(s.positions[3 * a], s.positions[3 * a + 1], s.positions[3 * a + 2]);
    const twin = positions.length / 3 - 1;
    indices.splice(120, 3, a, twin, c, twin, b, c);
    indices.push(a, b, twin);
    return { positions: new Float32Array(positions), indices: new Uint32Array(indices) };
  },
  'forty components, one of them flipped': () => {
    const parts = Array.from({ length: 40 }, (_, k) => sphere(6, 8, 10 + k, [3 * (k % 8), 3 * Math.floor(k / 8), 0]));
    const m = concat(...parts);
    for (let t = 0; t < parts[0].indices.length; t += 3)
      [m.indices[t + 1], m.indices[t + 2]] = [m.indices[t + 2], m.indices[t + 1]];
    return m;
  },
  'one triangle wound the wrong way (inconsistent orientation)': () => {
    const m = concat(sphere(12, 12, 5));
    [m.indices[151], m.indices[152]] = [m.indices[152], m.indices[151]];
    return m;
  },
  "a raw scan's spikes: stars that fold in every view": () => {
    const m = concat(sphere(24, 32, 6));
    for (let v = 5; v < m.positions.length / 3; v += 9)
      for (let k = 0; k < 3; k++) m.positions[3 * v + k] *= v % 2 ? 1.6 : 0.4;
    return m;
  },
  'open patches sharing positions, not vertices (a teapot as published)': () => {
    const side = 6,
      patches = 16,
      positions = [],
      indices = [];
    for (let p = 0; p < patches; p++) {
      const base = positions.length / 3;
      for (let r = 0; r < side; r++)
        for (let c = 0; c < side; c++) {
          const phi = (2 * Math.PI * (p + c / (side - 1))) / patches,
            z = (2 * r) / (side - 1);
          const radius = 1 + 0.3 * Math.sin(1.5 * z);
          positions.push(radius * Math.cos(phi), radius * Math.sin(phi), z);
        }
      for (let r = 0; r + 1 < side; r++)
        for (let c = 0; c + 1 < side; c++) {
          const a = base + r * side + c;
          indices.push(a, a + 1, a + side + 1, a, a + side + 1, a + side);
        }
    }
    return { positions: new Float32Array(positions), indices: new Uint32Array(indices) };
  },
  'an open sheet rolled past a half turn, its rows nearly straight': () => {
    const size = 24;
    const rng = createRng(11);
    const heights = Float32Array.from({ length: size * size }, () => rng() * 1e-9);
    const g = gridMesh(size, heights);
    // Roll it three quarters round a cylinder: no longer a height field over x, y.
    const p = g.positions;
    for (let v = 0; v < p.length / 3; v++) {
      const angle = (p[3 * v] / (size - 1)) * 1.5 * Math.PI;
      p[3 * v] = Math.cos(angle) * 10;
      p[3 * v + 2] = Math.sin(angle) * 10 + p[3 * v + 2];
    }
    return { positions: p, indices: g.indices };
  },
};

describe('messy meshes build by default and no level adds a defect', () => {
  test.each(Object.keys(messy))('%s', (name) => {
    const m = messy[name]();
    const before = summarizeSurface(m.positions, m.indices);
    const h = lod.buildHierarchy(m.positions, m.indices);
    try {
      expect(h.mode).toBe('surface');
      validateAll(m, h);
      expect(h.levelCount).toBeGreaterThan(2);
      expect(h.level(h.levelCount - 1).triangleCount).toBeLessThan(0.6 * (m.indices.length / 3));
      const repairs = h.stats.repairs;
      // A repeated triangle is kept once, which can leave its edges clean.
      if (before.nonManifoldEdges) expect(repairs.cutEdges + repairs.repeatedTriangles).toBeGreaterThan(0);
      expect(repairs.repeatedTriangles).toBe(before.duplicateTriangles);
      if (before.nonManifoldVertices)
        expect(repairs.cutEdges + repairs.splitVertices + repairs.repeatedTriangles).toBeGreaterThan(0);
      if (before.zeroAreaTriangles) expect(repairs.zeroAreaTriangles).toBe(before.zeroAreaTriangles);
      const last = h.levelCount - 1;
      const measured = vertexToLevelDistance(m.positions, m.indices, h.level(last).indices);
      expect(measured).toBeLessThanOrEqual(h.stats.maxError[last] * (1 + 1e-5) + 1e-7);
    } finally {
      h.delete();
    }
  });

  test('a pinned vertex that the build split keeps all its fans', () => {
    const m = messy['two spheres touching at one vertex (a non-manifold vertex)']();
    const south = 1 + 11 * 16;
    const h = lod.buildHierarchy(m.positions, m.indices, { pinned: [south, 3] });
    try {
      expect(h.stats.repairs.splitVertices).toBe(1);
      validateAll(m, h, { pinned: [south, 3] });
    } finally {
      h.delete();
    }
  });
});

// Spikes whose stars fold in every view still contract, and the boundary of open patches does not
// count as fixed for the depth budget: both get coarse.
test.each([
  ["a raw scan's spikes: stars that fold in every view", 0.05],
  ['open patches sharing positions, not vertices (a teapot as published)', 0.2],
])('%s get coarse', (name, share) => {
  const m = messy[name]();
  const h = lod.buildHierarchy(m.positions, m.indices);
  try {
    expect(h.level(h.levelCount - 1).triangleCount).toBeLessThan(share * (m.indices.length / 3));
  } finally {
    h.delete();
  }
});

describe('what surface mode refuses, with the item named, and the module keeps working', () => {
  test.each([
    [
      'an index out of range',
      (m) => m.indices.map((v, i) => (i === 7 ? 99999 : v)),
      /index 99999 in triangle 2 is out of range/,
    ],
    ['a non-finite coordinate', null, /vertex 4 has a non-finite coordinate/],
  ])('%s', (name, editIndices, message) => {
    const m = concat(sphere(6, 6));
    if (editIndices) m.indices = new Uint32Array(editIndices(m));
    else m.positions[13] = NaN;
    expect(() => lod.buildHierarchy(m.positions, m.indices, { mode: 'surface' })).toThrow(message);
    const h = lod.buildHierarchy(spot.positions, spot.indices);
    expect(h.levelCount).toBeGreaterThan(2);
    h.delete();
  });

  test('surface mode needs x, y, z; planar mode refuses a closed mesh', () => {
    const m = concat(sphere(6, 6));
    const xy = m.positions.filter((_, i) => i % 3 !== 2);
    expect(() => lod.buildHierarchy(xy, m.indices, { stride: 2, mode: 'surface' })).toThrow(/stride 3/);
    expect(() => lod.buildHierarchy(m.positions, m.indices, { mode: 'planar' })).toThrow(/buildHierarchy: /);
    expect(() => lod.buildHierarchy(m.positions, m.indices, { mode: 'sideways' })).toThrow(
      /'auto' or 'planar' or 'surface'/,
    );
    expect(() => lod.buildHierarchy(m.positions, m.indices, { maxNormalTurn: 0 })).toThrow(/maxNormalTurn/);
  });

  test('locate and cuts are planar only', () => {
    const h = lod.buildHierarchy(spot.positions, spot.indices);
    try {
      expect(() => h.locate(0, 0, 0)).toThrow(/planar only/);
      expect(() => h.extract({ maxError: 1 })).toThrow(/planar only/);
      expect(() => h.cut({ pixelError: 1, fovY: 1, viewportHeight: 100 })).toThrow(/planar only/);
    } finally {
      h.delete();
    }
  });

  test('auto mode still takes a terrain grid as planar', () => {
    const size = 17;
    const g = gridMesh(
      size,
      Float32Array.from({ length: size * size }, (_, i) => Math.sin(i)),
    );
    const h = lod.buildHierarchy(g.positions, g.indices);
    expect(h.mode).toBe('planar');
    h.delete();
  });
});

describe("UV seams: weld by position, pin the seams, unweld into the caller's vertex buffer", () => {
  test('spot with its UVs: every level is valid welded, and unwelded each triangle stays in one chart', () => {
    const split = parseObj(fixture('web-spot.obj'), { split: 'attributes' });
    const n = split.positions.length / 3;
    expect(n).toBeGreaterThan(spot.positions.length / 3); // the seams split vertices
    const weld = weldByPosition(split.positions, split.indices);
    expect(weld.positions.length).toBe(spot.positions.length);
    expect(weld.seamEdges.length).toBeGreaterThan(0);
    const h = lod.buildHierarchy(weld.positions, weld.indices, { pinnedEdges: weld.seamEdges });
    try {
      validateAll({ positions: weld.positions, indices: weld.indices }, h, { pinnedEdges: weld.seamEdges });
      // Charts of the split mesh, computed here independently: triangles joined across shared edges.
      const triangles = split.indices.length / 3;
      const parent = Int32Array.from({ length: triangles }, (_, t) => t);
      const find = (v) => (parent[v] === v ? v : (parent[v] = find(parent[v])));
      const byEdge = new Map();
      for (let t = 0; t < triangles; t++)
        for (let i = 0; i < 3; i++) {
          const a = split.indices[3 * t + i],
            b = split.indices[3 * t + ((i + 1) % 3)];
          const key = a < b ? `${a},${b}` : `${b},${a}`;
          if (byEdge.has(key)) parent[find(t)] = find(byEdge.get(key));
          else byEdge.set(key, t);
        }
      const chartsOf = Array.from({ length: n }, () => new Set());
      for (let t = 0; t < triangles; t++) for (let i = 0; i < 3; i++) chartsOf[split.indices[3 * t + i]].add(find(t));
      for (let i = 0; i < h.levelCount; i++) {
        const welded = h.level(i).indices;
        const original = weld.unweld(welded);
        expect(original.length).toBe(welded.length);
        for (let c = 0; c < original.length; c++) {
          expect(original[c]).toBeLessThan(n);
          expect(weld.welded[original[c]]).toBe(welded[c]); // same position
        }
        for (let t = 0; t < original.length; t += 3) {
          const [a, b, c] = [original[t], original[t + 1], original[t + 2]];
          const common = [...chartsOf[a]].filter((x) => chartsOf[b].has(x) && chartsOf[c].has(x));
          if (common.length === 0) throw new Error(`level ${i}: triangle (${a}, ${b}, ${c}) spans charts`);
        }
      }
    } finally {
      h.delete();
    }
  });

  // A latitude-longitude sphere as glTF exporters write it: the meridian at u = 0 and u = 1 is one
  // seam inside one chart, and each pole triangle has its own copy of the pole (its own u). Each
  // level's triangles, unwelded, must stay on their side of the seam: no triangle may span the
  // texture (u from near 0 to near 1).
  test("a chart that meets itself along a seam (a UV sphere): every triangle keeps its side's copies", () => {
    const rings = 24,
      segments = 48;
    const data = [],
      tris = [];
    const id = (r, s) => r * (segments + 1) + s;
    for (let r = 0; r <= rings; r++)
      for (let s = 0; s <= segments; s++) {
        const theta = (Math.PI * r) / rings,
          phi = (2 * Math.PI * (s % segments)) / segments;
        // The poles' positions exactly equal, whatever the segment (sin(pi) is not exactly 0).
        const ring = r === 0 || r === rings ? 0 : Math.sin(theta);
        data.push(
          ring * Math.cos(phi),
          ring * Math.sin(phi),
          r === 0 ? 1 : r === rings ? -1 : Math.cos(theta),
          s / segments,
          r / rings,
        );
      }
    for (let r = 0; r < rings; r++)
      for (let s = 0; s < segments; s++) {
        if (r > 0) tris.push(id(r, s), id(r + 1, s), id(r, s + 1));
        if (r < rings - 1) tris.push(id(r, s + 1), id(r + 1, s), id(r + 1, s + 1));
      }
    const positions = new Float64Array(data),
      indices = new Uint32Array(tris);
    const weld = weldByPosition(positions, indices, { stride: 5 });
    expect(weld.positions.length / 3).toBe((rings - 1) * segments + 2);
    const key = (t) => [...t].sort((x, y) => x - y).join(',');
    const asSet = (ix) => {
      const out = [];
      for (let t = 0; t < ix.length; t += 3) out.push(key(ix.subarray(t, t + 3)));
      return out.sort();
    };
    expect(asSet(weld.unweld(weld.indices))).toEqual(asSet(indices)); // level 0 is the input exactly
    const h = lod.buildHierarchy(weld.positions, weld.indices, { mode: 'surface', pinnedEdges: weld.seamEdges });
    try {
      expect(h.levelCount).toBeGreaterThan(3);
      for (let i = 0; i < h.levelCount; i++) {
        const welded = h.level(i).indices;
        const original = weld.unweld(welded);
        for (let c = 0; c < original.length; c++) expect(weld.welded[original[c]]).toBe(welded[c]);
        for (let t = 0; t < original.length; t += 3) {
          const u = [0, 1, 2].map((k) => data[5 * original[t + k] + 3]);
          if (Math.max(...u) - Math.min(...u) >= 0.5)
            throw new Error(`level ${i}: triangle ${t / 3} spans u ${Math.min(...u)} to ${Math.max(...u)}`);
        }
      }
    } finally {
      h.delete();
    }
  });

  test('weldByPosition checks its input', () => {
    expect(() => weldByPosition([0, 0, 0], new Uint32Array(3))).toThrow(TypeError);
    expect(() => weldByPosition(new Float32Array(9), new Uint32Array([0, 1, 5]))).toThrow(
      /index 5 in triangle 0 is out of range/,
    );
  });
});
