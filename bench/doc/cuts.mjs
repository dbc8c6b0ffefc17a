// docs/benchmarks.md, cuts part: cuts by error bound against whole levels and Martini, and the
// incremental cut along an orbit (bench/cuts.mjs), in the tables the console shows.

import { cutsTable, orbitLine } from '../cuts-report.mjs';

const HOW = `On each terrain's default hierarchy, for each error bound: our \`extract({ maxError })\` (its
triangles, its error measured at every grid sample, its time), the coarsest whole level within the
bound, and the smallest Martini mesh whose *measured* max error is within it (Martini's own threshold
understates the error, so its thresholds from bound/4 up to the bound are tried and each mesh is
measured; the getMesh time is that of the mesh chosen). Times are medians of 5 calls; ratios are
ours / theirs. Then incremental cuts: a camera circling the terrain at a height and distance of one
domain width, each step moving it by 1% of its distance to the centre; \`cut.update\` per step (median
and 95th percentile) against \`extract\` from scratch for the same view.`;

export function cutsSection(part) {
  const sections = part.datasets.map((d) => `### ${d.name}\n\n${cutsTable(d.rows)}\n\nOrbit: ${orbitLine(d.orbit)}.`);
  return [HOW, ...sections].join('\n\n');
}
