// The terrains the benchmark runs on, each as a square height grid plus its full triangulation.
//
// cellSize only matters to meshoptimizer (its error is a 3D distance, so the x,y spacing against the
// heights in metres changes its choices); ours and Martini look at heights only. Realistic spacings
// in metres are used so meshoptimizer sees the terrain as it would in an application.

import { loadFujiGrid } from '../lib/png-node.js';
import { gridMesh, syntheticTerrain } from '../lib/terrain.js';

// The Fuji tile is a zoom-12 terrain-RGB tile: about 15 m per pixel at that latitude.
const FUJI_CELL_METRES = 15;
const SYNTHETIC_CELL_METRES = 20;
const SYNTHETIC_SEED = 1;

function withMesh(name, size, heights, cellSize, runs) {
  const { positions, indices } = gridMesh(size, heights, { cellSize });
  return { name, size, cellSize, runs, grid: { width: size, height: size, heights, cellSize }, positions, indices };
}

/** Datasets in benchmark order; `large` adds the 2049x2049 synthetic terrain. */
export function* datasets({ large = false, runs } = {}) {
  const fuji = loadFujiGrid();
  yield withMesh('fuji', fuji.size, fuji.heights, FUJI_CELL_METRES, runs ?? 5);
  yield withMesh('synthetic-1025', 1025, syntheticTerrain(1025, SYNTHETIC_SEED), SYNTHETIC_CELL_METRES, runs ?? 3);
  if (large) {
    yield withMesh('synthetic-2049', 2049, syntheticTerrain(2049, SYNTHETIC_SEED), SYNTHETIC_CELL_METRES, runs ?? 3);
  }
}
