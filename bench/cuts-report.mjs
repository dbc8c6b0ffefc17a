// Console output of the cut comparison (bench/cuts.mjs): one table per terrain, then the orbit.

import { fmtErr, fmtInt, fmtMs, fmtRatio } from './util.mjs';

export function printCuts(name, { rows, orbit }) {
  console.log(`\n${name}: extract({ maxError }) against the coarsest whole level within the bound and the smallest Martini mesh whose measured error is within it`);
  console.log('| maxError (m) | cut triangles | cut measured max | coarsest level within | Martini within | cut / Martini | cut / level | extract ms | Martini getMesh ms | time ratio |');
  console.log('| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |');
  for (const r of rows) {
    const m = r.martini;
    console.log(`| ${r.bound} | ${fmtInt(r.ours.triangles)} | ${fmtErr(r.ours.max)} | ${fmtInt(r.level.triangles)} (level ${r.level.level}) | ` +
      `${m ? fmtInt(m.triangles) : '-'} | ${m ? fmtRatio(r.ours.triangles, m.triangles) : '-'} | ${fmtRatio(r.ours.triangles, r.level.triangles)} | ` +
      `${fmtMs(r.ours.extractMs)} | ${m ? fmtMs(m.getMeshMs) : '-'} | ${m ? fmtRatio(r.ours.extractMs, m.getMeshMs) : '-'} |`);
  }
  console.log(`${name}: incremental view-dependent cut (pixelError 1, 1080 px, fov 45 deg), ${orbit.steps} camera steps of 1% of the view distance: ` +
    `cut.update median ${fmtMs(orbit.updateMedianMs)} ms, 95th percentile ${fmtMs(orbit.updateP95Ms)} ms, ` +
    `${fmtInt(orbit.changedMedian)} triangles changed per step (median), ${fmtInt(orbit.trianglesMedian)} in the cut; ` +
    `extract from scratch for the same view ${fmtMs(orbit.extractViewMs)} ms`);
}
