// docs/benchmarks.md, surface part: how it is measured, then the tables of bench/surface-report.mjs.

import { surfaceTables } from '../surface-report.mjs';

const percent = (share) => `${+(100 * share).toFixed(1)}%`;

export function surfaceSection(part) {
  const { band } = part;
  return `Every mesh is built with the default options in mode \`'surface'\` (\`bench/surface.mjs\`), and
compared with [meshoptimizer](https://github.com/zeux/meshoptimizer) 1.3's \`MeshoptSimplifier.simplify\` (no flags):

- **Time**: \`buildHierarchy\` (wall time of the call) against meshoptimizer's halving LOD chain (each
  level simplifies the previous one to half its triangles, down to our coarsest level's count), in the
  same process, runs interleaved with the order swapped every run after an untimed warm-up pair;
  medians. Reading the levels out (\`h.level(i)\`) is not included.
- **Quality**: each of our levels holding ${percent(band.min)}–${percent(band.max)} of the input's triangles, against
  \`simplify\` of the full input to the same triangle count (target error 1, so only the count
  stops it; its own count is shown). Both are measured the same way: points sampled uniformly by area
  on both surfaces (seeded, as many on each) plus every input vertex, each point's distance to the
  other surface (\`bench/closest-point.mjs\`). **H** = symmetric Hausdorff distance: the largest of
  them, after the farthest samples of each direction (one per triangle, 64) have climbed to the local
  maximum within their triangle. It is an estimate from below: a narrow spot where a level bridges a
  crevice of the input can be missed or found depending on the samples (one Fuji level gave 0.17%,
  0.27%, 0.27%, 0.20% at 20k, 50k, 100k, 200k samples), so single H ratios carry that noise.
  **RMS** = root mean square over the area samples of both directions. Both as a percentage of the
  input's bounding-box diagonal. Ratios are ours / meshoptimizer (below 1: ours is closer), each
  distance counted as at least the float32 noise of the positions (4 rounding steps at the largest
  coordinate), so that two levels at noise compare as 1. The summary names the level (and share)
  where each worst ratio is reached. **share**: the level's triangles as a share of the input's.
- **maxError bound / measured**: our \`stats.maxError\` for the level next to the measured largest
  distance from an input vertex to the level (the quantity it bounds); VIOLATED when the measured
  value is above it.
- **Defects** that a level adds to its input, counted by the tests' independent validator
  (\`tests/js/surface-validator.js\`): E non-manifold edges, V non-manifold vertices, D duplicate
  triangles, Z zero-area triangles, R triangles naming a vertex twice, each beyond the input's own;
  χ, loops, comp: change of the Euler characteristic, of the number of boundary loops, of the number
  of components. 0 = none.
- **Memory**: growth of the wasm heap top during one build in a fresh module instance, minus the
  input arrays, per input vertex.

${surfaceTables(part)}`;
}
