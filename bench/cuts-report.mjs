// The cut comparison (bench/cuts.mjs) as Markdown: one table per terrain, then the orbit. The same
// lines go to the console and to docs/benchmarks.md (bench/doc/cuts.mjs).

import { fmtErr, fmtInt, fmtMs, fmtRatio } from './util.mjs';
import { table } from './doc/markdown.mjs';

export function cutsTable(rows) {
  const head = [
    'maxError (m)',
    'cut triangles',
    'cut measured max',
    'coarsest level within',
    'Martini within',
    'cut / Martini',
    'cut / level',
    'extract ms',
    'Martini getMesh ms',
    'time ratio',
  ];
  return table(
    head,
    rows.map((r) => {
      const m = r.martini;
      return [
        r.bound,
        fmtInt(r.ours.triangles),
        fmtErr(r.ours.max),
        `${fmtInt(r.level.triangles)} (level ${r.level.level})`,
        m ? fmtInt(m.triangles) : '-',
        m ? fmtRatio(r.ours.triangles, m.triangles) : '-',
        fmtRatio(r.ours.triangles, r.level.triangles),
        fmtMs(r.ours.extractMs),
        m ? fmtMs(m.getMeshMs) : '-',
        m ? fmtRatio(r.ours.extractMs, m.getMeshMs) : '-',
      ];
    }),
  );
}

export function orbitLine(orbit) {
  return (
    `incremental view-dependent cut (pixelError 1, 1080 px, fov 45 deg), ${orbit.steps} camera steps of 1% of the view distance: ` +
    `cut.update median ${fmtMs(orbit.updateMedianMs)} ms, 95th percentile ${fmtMs(orbit.updateP95Ms)} ms, ` +
    `${fmtInt(orbit.changedMedian)} triangles changed per step (median), ${fmtInt(orbit.trianglesMedian)} in the cut; ` +
    `extract from scratch for the same view ${fmtMs(orbit.extractViewMs)} ms`
  );
}

export function printCuts(name, { rows, orbit }) {
  console.log(
    `\n${name}: extract({ maxError }) against the coarsest whole level within the bound and the smallest Martini mesh whose measured error is within it`,
  );
  console.log(cutsTable(rows));
  console.log(`${name}: ${orbitLine(orbit)}`);
}
