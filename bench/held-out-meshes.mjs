// Held-out meshes for the surface benchmark: generated, none of them the benchmark's own, for
//   node bench/held-out-meshes.mjs DIR && node bench/bench.mjs --surface-only --surface-dir DIR
// (a run with --surface-dir only prints). Deterministic: a welded surface of revolution, a noisy
// sphere with spikes, a subdivided CAD box, 12 separate spheres, a bumpy sphere with 3% of its
// triangles repeated with the opposite winding, a bent open sheet; flat-faced CAD parts turned off
// the axes in float32 (tests/js/flat-meshes.js, a coarse one too, a cone, and a gear: a prism
// over a toothed polygon with fan caps); the bunny cut into 27 open pieces; a bumpy sphere with
// fins on 3% of its triangles.
import fs from 'node:fs';
import { fanCappedCylinder, jitteredBox, turned } from '../tests/js/flat-meshes.js';
import { parseObj } from '../lib/obj.js';

const dir = process.argv[2];
if (!dir) throw new Error('usage: node bench/held-out-meshes.mjs DIR');
fs.mkdirSync(dir, { recursive: true });
let seed = 12345;
const rnd = () => {
  seed = (seed * 1103515245 + 12345) & 0x7fffffff;
  return seed / 0x7fffffff;
};
function write(name, V, F) {
  let s = '';
  for (const v of V) s += `v ${v[0]} ${v[1]} ${v[2]}\n`;
  for (const f of F) s += `f ${f[0] + 1} ${f[1] + 1} ${f[2] + 1}\n`;
  fs.writeFileSync(`${dir}/${name}.obj`, s);
}
// 1. teapot-like surface of revolution, welded, closed with poles
{
  const V = [],
    F = [];
  const nu = 96,
    nv = 80;
  const prof = (t) => {
    const r = 0.6 + 0.35 * Math.sin(Math.PI * t) + 0.08 * Math.sin(5 * Math.PI * t);
    return [r * Math.sin(Math.PI * t) + 0.02, -Math.cos(Math.PI * t)];
  };
  V.push([0, -1, 0]);
  for (let j = 1; j < nv; j++) {
    const [r, y] = prof(j / nv);
    for (let i = 0; i < nu; i++) {
      const a = (2 * Math.PI * i) / nu;
      V.push([r * Math.cos(a), y, r * Math.sin(a)]);
    }
  }
  V.push([0, 1, 0]);
  const top = V.length - 1,
    id = (j, i) => 1 + (j - 1) * nu + (i % nu);
  for (let i = 0; i < nu; i++) F.push([0, id(1, i), id(1, i + 1)]);
  for (let j = 1; j < nv - 1; j++)
    for (let i = 0; i < nu; i++) {
      F.push([id(j, i), id(j + 1, i), id(j + 1, i + 1)]);
      F.push([id(j, i), id(j + 1, i + 1), id(j, i + 1)]);
    }
  for (let i = 0; i < nu; i++) F.push([top, id(nv - 1, i + 1), id(nv - 1, i)]);
  write('revolution', V, F);
}
// icosphere helper
function icosphere(level) {
  const t = (1 + Math.sqrt(5)) / 2;
  let V = [
    [-1, t, 0],
    [1, t, 0],
    [-1, -t, 0],
    [1, -t, 0],
    [0, -1, t],
    [0, 1, t],
    [0, -1, -t],
    [0, 1, -t],
    [t, 0, -1],
    [t, 0, 1],
    [-t, 0, -1],
    [-t, 0, 1],
  ];
  let F = [
    [0, 11, 5],
    [0, 5, 1],
    [0, 1, 7],
    [0, 7, 10],
    [0, 10, 11],
    [1, 5, 9],
    [5, 11, 4],
    [11, 10, 2],
    [10, 7, 6],
    [7, 1, 8],
    [3, 9, 4],
    [3, 4, 2],
    [3, 2, 6],
    [3, 6, 8],
    [3, 8, 9],
    [4, 9, 5],
    [2, 4, 11],
    [6, 2, 10],
    [8, 6, 7],
    [9, 8, 1],
  ];
  V = V.map((v) => {
    const l = Math.hypot(...v);
    return v.map((c) => c / l);
  });
  for (let k = 0; k < level; k++) {
    const mid = new Map();
    const m = (a, b) => {
      const key = a < b ? a + ',' + b : b + ',' + a;
      if (!mid.has(key)) {
        const p = V[a].map((c, i) => (c + V[b][i]) / 2);
        const l = Math.hypot(...p);
        V.push(p.map((c) => c / l));
        mid.set(key, V.length - 1);
      }
      return mid.get(key);
    };
    const G = [];
    for (const [a, b, c] of F) {
      const ab = m(a, b),
        bc = m(b, c),
        ca = m(c, a);
      G.push([a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]);
    }
    F = G;
  }
  return [V, F];
}
// 2. noisy spiky scan-like sphere
{
  const [V, F] = icosphere(6); // 40962 v
  for (const v of V) {
    let s = 1 + 0.004 * (rnd() - 0.5) + 0.05 * Math.sin(7 * v[0]) * Math.cos(5 * v[1]);
    if (rnd() < 0.01) s += 0.03 + 0.08 * rnd();
    for (let i = 0; i < 3; i++) v[i] *= s;
  }
  write('spiky-sphere', V, F);
}
// 3. flat low-poly CAD-like box with subdivided coplanar faces + a step
{
  const V = [],
    F = [];
  const n = 14;
  const key = new Map();
  const vid = (p) => {
    const k = p.map((c) => c.toFixed(6)).join(',');
    if (!key.has(k)) {
      key.set(k, V.length);
      V.push(p);
    }
    return key.get(k);
  };
  const face = (o, u, w, sx, sy) => {
    for (let j = 0; j < sy; j++)
      for (let i = 0; i < sx; i++) {
        const P = (a, b) => o.map((c, d) => c + (u[d] * a) / sx + (w[d] * b) / sy);
        const a = vid(P(i, j)),
          b = vid(P(i + 1, j)),
          c = vid(P(i + 1, j + 1)),
          d = vid(P(i, j + 1));
        F.push([a, b, c], [a, c, d]);
      }
  };
  const L = 2,
    W = 1,
    H = 0.5;
  face([0, 0, 0], [0, W, 0], [L, 0, 0], n / 2, n); // bottom (normal -z)
  face([0, 0, H], [L, 0, 0], [0, W, 0], n, n / 2); // top
  face([0, 0, 0], [L, 0, 0], [0, 0, H], n, n / 4); // front y=0
  face([0, W, 0], [0, 0, H], [L, 0, 0], n / 4, n); // back
  face([0, 0, 0], [0, 0, H], [0, W, 0], n / 4, n / 2); // left x=0
  face([L, 0, 0], [0, W, 0], [0, 0, H], n / 2, n / 4); // right
  write('cad-box', V, F);
}
// 4. many pieces: 12 disjoint jittered low-res spheres of different sizes
{
  const V = [],
    F = [];
  for (let k = 0; k < 12; k++) {
    const [sv, sf] = icosphere((k % 3) + 2);
    const o = V.length;
    const s = 0.2 + 0.3 * rnd();
    const c = [(k % 4) * 1.2, Math.floor(k / 4) * 1.2, rnd()];
    for (const v of sv) V.push(v.map((x, i) => c[i] + s * x * (1 + 0.05 * Math.sin(9 * v[(i + 1) % 3]))));
    for (const f of sf) F.push(f.map((x) => x + o));
  }
  write('many-pieces', V, F);
}
// 5. bumpy sphere with 3% of triangles duplicated with opposite winding
{
  const [V, F] = icosphere(5);
  for (const v of V) {
    const s = 1 + 0.1 * Math.sin(4 * v[0] + 1) * Math.sin(3 * v[2]);
    for (let i = 0; i < 3; i++) v[i] *= s;
  }
  const G = F.slice();
  for (let i = 0; i < F.length; i++) if (rnd() < 0.03) G.push([F[i][0], F[i][2], F[i][1]]);
  write('opposite-dups', V, G);
}
// 6. open terrain-ish patch with a hole-free border and ridges (open surface, border matters)
{
  const V = [],
    F = [];
  const n = 90;
  for (let j = 0; j <= n; j++)
    for (let i = 0; i <= n; i++) {
      const x = i / n,
        y = j / n;
      V.push([x, y, 0.15 * Math.sin(6 * x) * Math.cos(4 * y) + 0.1 * Math.abs(Math.sin(9 * (x + y))) + 0.002 * rnd()]);
    }
  for (let j = 0; j < n; j++)
    for (let i = 0; i < n; i++) {
      const a = j * (n + 1) + i;
      F.push([a, a + 1, a + n + 2], [a, a + n + 2, a + n + 1]);
    }
  // bend into 3D so it is not planar-projectable as a terrain
  for (const v of V) {
    const a = v[0] * 2.5;
    const r = 1 + v[2];
    v[2] = r * Math.cos(a);
    v[0] = r * Math.sin(a);
  }
  write('open-sheet', V, F);
}

function writeBuffers(name, { positions, indices }) {
  const V = [],
    F = [];
  for (let i = 0; i < positions.length; i += 3) V.push([positions[i], positions[i + 1], positions[i + 2]]);
  for (let i = 0; i < indices.length; i += 3) F.push([indices[i], indices[i + 1], indices[i + 2]]);
  write(name, V, F);
}
writeBuffers('cylinder', fanCappedCylinder(48, 12));
writeBuffers('cylinder-fine', fanCappedCylinder(96, 40));
writeBuffers('jitter-box', jitteredBox(12, 7));
writeBuffers('jitter-box-6', jitteredBox(6, 3));
// A cone: 40 sides, 4 rings, its apex and base centre fans (degree 40).
{
  const V = [],
    F = [];
  const n = 40,
    rings = 4,
    id = (k, i) => k * n + (i % n);
  for (let k = 0; k < rings; k++)
    for (let i = 0; i < n; i++) {
      const a = (2 * Math.PI * i) / n,
        r = 1 - k / rings;
      V.push([r * Math.cos(a), r * Math.sin(a), (1.5 * k) / rings]);
    }
  const apex = V.push([0, 0, 1.5]) - 1,
    base = V.push([0, 0, 0]) - 1;
  for (let k = 0; k + 1 < rings; k++)
    for (let i = 0; i < n; i++)
      F.push([id(k, i), id(k, i + 1), id(k + 1, i + 1)], [id(k, i), id(k + 1, i + 1), id(k + 1, i)]);
  for (let i = 0; i < n; i++) F.push([id(rings - 1, i), id(rings - 1, i + 1), apex], [base, id(0, i + 1), id(0, i)]);
  writeBuffers('cone', { positions: turned(V), indices: F.flat() });
}
// A gear: a prism over a polygon of 12 teeth (48 corners), its caps fans round a centre.
{
  const V = [],
    F = [],
    P = [];
  for (let i = 0; i < 48; i++) {
    const a = (2 * Math.PI * i) / 48,
      r = i % 4 < 2 ? 1 : 0.8;
    P.push([r * Math.cos(a), r * Math.sin(a)]);
  }
  const rows = 6,
    id = (k, i) => k * 48 + (i % 48);
  for (let k = 0; k <= rows; k++) for (const [x, y] of P) V.push([x, y, (0.5 * k) / rows]);
  for (let k = 0; k < rows; k++)
    for (let i = 0; i < 48; i++)
      F.push([id(k, i), id(k, i + 1), id(k + 1, i + 1)], [id(k, i), id(k + 1, i + 1), id(k + 1, i)]);
  const bottom = V.push([0, 0, 0]) - 1,
    top = V.push([0, 0, 0.5]) - 1;
  for (let i = 0; i < 48; i++) F.push([bottom, id(0, i + 1), id(0, i)], [top, id(rows, i), id(rows, i + 1)]);
  writeBuffers('gear', { positions: turned(V), indices: F.flat() });
}
// The bunny in 27 open pieces: each triangle goes to the 3 x 3 x 3 cell of its centroid, and each
// cell has copies of its own of the vertices it uses.
{
  const { positions: P, indices: I } = parseObj(
    fs.readFileSync(new URL('../fixtures/stanford-bunny.obj', import.meta.url), 'utf8'),
  );
  const low = [0, 1, 2].map((d) => Math.min(...P.filter((_, i) => i % 3 === d)));
  const high = [0, 1, 2].map((d) => Math.max(...P.filter((_, i) => i % 3 === d)));
  const V = [],
    F = [],
    ids = new Map();
  for (let t = 0; t < I.length; t += 3) {
    const centroid = [0, 1, 2].map((d) => (P[3 * I[t] + d] + P[3 * I[t + 1] + d] + P[3 * I[t + 2] + d]) / 3);
    const cell = centroid.map((x, d) => Math.min(2, Math.floor((3 * (x - low[d])) / (high[d] - low[d])))).join();
    F.push(
      [0, 1, 2].map((k) => {
        const key = `${cell}:${I[t + k]}`;
        if (!ids.has(key)) ids.set(key, V.push([P[3 * I[t + k]], P[3 * I[t + k] + 1], P[3 * I[t + k] + 2]]) - 1);
        return ids.get(key);
      }),
    );
  }
  write('bunny-27', V, F);
}
// A bumpy sphere with fins: 3% of its triangles carry a thin triangle standing on one of their
// edges, which makes that edge non-manifold and locks its ends (defects that are not repeats).
{
  const [V, F] = icosphere(5);
  for (const v of V) {
    const s = 1 + 0.1 * Math.sin(4 * v[0] + 2) * Math.sin(3 * v[1]);
    for (let i = 0; i < 3; i++) v[i] *= s;
  }
  const G = F.slice();
  for (const [a, b] of F) {
    if (rnd() >= 0.03) continue;
    const tip = [0, 1, 2].map((i) => (1.03 * (V[a][i] + V[b][i])) / 2);
    G.push([a, b, V.push(tip) - 1]);
  }
  write('finned-sphere', V, G);
}
