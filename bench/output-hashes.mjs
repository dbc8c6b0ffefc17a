// Prints one hash per mesh of everything a default build hands out: every level's index buffer,
// stats.maxError, and (planar) cuts by error bound and by view. Two commits whose hashes agree built
// identical hierarchies, so a change meant to leave the output alone can be checked with
//   node bench/output-hashes.mjs            (after npm run build)
// on either side of it.
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { init } from '../wasm/node.js';
import { loadFujiGrid } from '../lib/png-node.js';
import { gridMesh, syntheticTerrain } from '../lib/terrain.js';
import { parseObj } from '../lib/obj.js';
import { loopSubdivide } from './subdivide.mjs';

const bunny = () => parseObj(readFileSync(new URL('../fixtures/stanford-bunny.obj', import.meta.url), 'utf8'));
const MESHES = {
  fuji: () => {
    const g = loadFujiGrid();
    return gridMesh(g.size, g.heights, { cellSize: 15 });
  },
  'synthetic-1025': () => gridMesh(1025, syntheticTerrain(1025, 1), { cellSize: 20 }),
  bunny,
  'bunny-loop': () => {
    const b = bunny();
    return loopSubdivide(b.positions, b.indices);
  },
};

function bytesOf(typed) {
  return new Uint8Array(typed.buffer, typed.byteOffset, typed.byteLength);
}

/** The hash of a built hierarchy's levels, errors and cuts, and a few figures to read by eye. */
export function hashHierarchy(h, positions) {
  const hash = createHash('sha256');
  for (let i = 0; i < h.levelCount; i++) hash.update(bytesOf(h.level(i).indices));
  hash.update(bytesOf(Float64Array.from(h.stats.maxError)));
  let cuts = 0;
  if (h.mode === 'planar') {
    const errors = h.stats.maxError;
    const top = errors[errors.length - 1];
    for (const f of [0.01, 0.05, 0.2, 0.6]) {
      const cut = h.extract({ maxError: f * top });
      hash.update(bytesOf(cut.indices));
      hash.update(bytesOf(Float64Array.of(cut.maxError)));
      cuts++;
    }
    let lo = [Infinity, Infinity, Infinity],
      hi = [-Infinity, -Infinity, -Infinity];
    for (let v = 0; v < positions.length; v += 3)
      for (let a = 0; a < 3; a++)
        ((lo[a] = Math.min(lo[a], positions[v + a])), (hi[a] = Math.max(hi[a], positions[v + a])));
    const span = Math.max(hi[0] - lo[0], hi[1] - lo[1]);
    for (const [fx, fy, fz] of [
      [0.5, 0.5, 0.3],
      [0.1, 0.2, 0.05],
      [1.2, -0.3, 0.5],
    ]) {
      const eye = [lo[0] + fx * (hi[0] - lo[0]), lo[1] + fy * (hi[1] - lo[1]), hi[2] + fz * span];
      const cut = h.extract({ eye, fovY: 0.8, viewportHeight: 1080, pixelError: 1 });
      hash.update(bytesOf(cut.indices));
      cuts++;
    }
  }
  return {
    hash: hash.digest('hex').slice(0, 16),
    levels: h.levelCount,
    cuts,
    coarsestTriangles: h.level(h.levelCount - 1).triangleCount,
  };
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const lod = await init();
  const names = process.argv.slice(2).length ? process.argv.slice(2) : Object.keys(MESHES);
  for (const name of names) {
    const { positions, indices } = MESHES[name]();
    const h = lod.buildHierarchy(positions, indices, { stride: 3 });
    const r = hashHierarchy(h, positions);
    console.log(
      `${name.padEnd(15)} ${r.hash}  ${h.mode}, ${r.levels} levels, coarsest ${r.coarsestTriangles} triangles, ${r.cuts} cuts`,
    );
    h.delete();
  }
}
