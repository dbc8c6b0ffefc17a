// The 3D meshes of the surface benchmark, smallest first, each with how many timing runs and how
// many area-weighted distance samples per surface it gets: the small ones more runs (a build takes
// milliseconds, and the shared machine's noise is larger than that), the big ones fewer (a build
// pair takes seconds). Samples are 100k everywhere: fewer made the big meshes' Hausdorff distances
// visibly noisier (see surface-distance.mjs).

import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseObj } from '../lib/obj.js';
import { loadFujiGrid } from '../lib/png-node.js';
import { gridMesh } from '../lib/terrain.js';
import { loopSubdivide } from './subdivide.mjs';
import { createRng } from '../lib/random.js';

// Uniform noise of ±amplitude on every coordinate, the same for every run (seeded).
function withNoise({ positions, indices }, amplitude, seed) {
  const random = createRng(seed);
  const noisy = Float32Array.from(positions, (p) => p + amplitude * (2 * random() - 1));
  return { positions: noisy, indices };
}

const fixture = (name) => parseObj(readFileSync(new URL(`../fixtures/${name}`, import.meta.url), 'utf8'));

// The Fuji tile as datasets.mjs builds it (about 15 m per pixel), taken as a 3D surface.
const FUJI_CELL_METRES = 15;
const SMALL = { runs: 15, samples: 100_000 };
const MEDIUM = { runs: 9, samples: 100_000 };
const BIG = { runs: 5, samples: 100_000 };

const MESHES = [
  { name: 'spot', note: 'closed, genus 0', load: () => fixture('web-spot.obj'), ...SMALL },
  { name: 'fandisk', note: 'CAD, sharp features', load: () => fixture('fandisk.obj'), ...SMALL },
  {
    name: 'bunny',
    note: 'Stanford bunny, holes in its base, unused vertices',
    load: () => fixture('stanford-bunny.obj'),
    ...MEDIUM,
  },
  {
    name: 'bunny-noisy',
    note: 'the bunny with uniform noise of up to 0.16% of its diagonal on every coordinate, like a raw scan',
    load: () => withNoise(fixture('stanford-bunny.obj'), 4e-4, 3),
    ...MEDIUM,
  },
  {
    name: 'bunny-loop',
    note: 'the bunny after one Loop subdivision step (midpoints, then Loop smoothing)',
    load: () => {
      const b = fixture('stanford-bunny.obj');
      return loopSubdivide(b.positions, b.indices);
    },
    ...BIG,
  },
  {
    name: 'fuji',
    note: `Fuji terrain tile as a 3D surface (${FUJI_CELL_METRES} m cells, heights in m)`,
    load: () => {
      const g = loadFujiGrid();
      return gridMesh(g.size, g.heights, { cellSize: FUJI_CELL_METRES });
    },
    ...BIG,
  },
];

export const SURFACE_MESH_NAMES = MESHES.map((m) => m.name);

// Meshes from a folder outside the repository (bench.mjs --surface-dir): every .obj file in it,
// named by its file name, so that surface mode can be measured on meshes it was not tuned on.
function folderMeshes(dir) {
  return readdirSync(dir)
    .filter((f) => f.endsWith('.obj'))
    .sort()
    .map((f) => ({
      name: f.slice(0, -4),
      note: `${f} from ${dir}`,
      load: () => parseObj(readFileSync(join(dir, f), 'utf8')),
      ...MEDIUM,
    }));
}

/**
 * The meshes named in `only` (all when empty), the benchmark's own and those of `dir` (when given),
 * loaded: { name, note, runs, samples, positions, indices }.
 */
export function* surfaceMeshes({ only = [], runs, samples, dir } = {}) {
  for (const m of [...MESHES, ...(dir ? folderMeshes(dir) : [])]) {
    if (only.length && !only.includes(m.name)) continue;
    const { positions, indices } = m.load();
    yield { name: m.name, note: m.note, runs: runs ?? m.runs, samples: samples ?? m.samples, positions, indices };
  }
}
