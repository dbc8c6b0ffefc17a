// Cost of single operations through the wasm module in Node: contractibility() and contract() per
// vertex, for degree-6 vertices of the fuji terrain and for degree-20 pinwheel stars (the shape of
// the paper's Figure 5, which needs k-step plans). Medians of several passes. Run as a script, it
// prints the rows and records them as the `contraction` part of docs/benchmarks.json.
import { init } from '../wasm/node.js';
import { loadFujiGrid } from '../lib/png-node.js';
import { gridMesh } from '../lib/terrain.js';
import { createRng } from '../lib/random.js';
import { runInfo } from './run-info.mjs';
import { recordParts } from './results-file.mjs';

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

function pinwheel(d, rng) {
  const positions = new Float64Array(3 * (d + 1));
  for (let i = 0; i < d; i++) {
    const a = (2 * Math.PI * (Math.floor(i / 2) + (i % 2 ? 0.05 + 0.3 * rng() : 0))) / (d / 2);
    const r = i % 2 ? 0.3 + 0.5 * rng() : 1;
    positions[3 * (i + 1)] = r * Math.cos(a);
    positions[3 * (i + 1) + 1] = r * Math.sin(a);
  }
  const indices = new Uint32Array(3 * d);
  for (let i = 0; i < d; i++) indices.set([0, 1 + i, 1 + ((i + 1) % d)], 3 * i);
  return { positions, indices };
}

/** Returns [{ case, contractibilityNs, contractNs }], ns per call. */
export async function benchContractions() {
  const lod = await init();
  const g = loadFujiGrid();
  const fuji = gridMesh(g.size, g.heights);
  const rows = [];

  // Degree 6: interior vertices of the fuji grid.
  const t = new lod.Triangulation(fuji.positions, fuji.indices);
  const vertices = [];
  for (let r = 10; r < 500; r += 7) for (let c = 10; c < 500; c += 7) vertices.push(r * g.size + c);
  const plan = [];
  for (let pass = 0; pass < 7; pass++) {
    const t0 = performance.now();
    for (const v of vertices) t.contractibility(v);
    plan.push(((performance.now() - t0) * 1e6) / vertices.length);
  }
  const t1 = performance.now();
  for (const v of vertices) t.contract(v); // independent (7 apart), so each is a fresh degree-6 star
  const contract = ((performance.now() - t1) * 1e6) / vertices.length;
  t.delete();
  rows.push({ case: 'degree 6 (fuji grid), k = 1', contractibilityNs: median(plan), contractNs: contract });

  // Degree 20 pinwheels: k-step plans.
  const rng = createRng(20);
  const stars = Array.from({ length: 200 }, () => pinwheel(20, rng));
  const handles = stars.map((s) => new lod.Triangulation(s.positions, s.indices));
  const ks = handles.map((h) => h.contractibility(0).k);
  const plan20 = [];
  for (let pass = 0; pass < 5; pass++) {
    const t0 = performance.now();
    for (const h of handles) h.contractibility(0);
    plan20.push(((performance.now() - t0) * 1e6) / handles.length);
  }
  const t2 = performance.now();
  for (const h of handles) h.contract(0);
  const contract20 = ((performance.now() - t2) * 1e6) / handles.length;
  for (const h of handles) h.delete();
  rows.push({
    case: `degree 20 pinwheel, k = ${Math.min(...ks)}..${Math.max(...ks)}`,
    contractibilityNs: median(plan20),
    contractNs: contract20,
  });
  return rows;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const meta = runInfo();
  const rows = await benchContractions();
  console.log('\nSingle operations through wasm in Node (ns per call, includes the JS/embind call):');
  for (const r of rows)
    console.log(
      `  ${r.case.padEnd(36)} contractibility ${r.contractibilityNs.toFixed(0).padStart(7)} ns   contract ${r.contractNs.toFixed(0).padStart(7)} ns`,
    );
  recordParts({ contraction: { rows } }, meta);
}
