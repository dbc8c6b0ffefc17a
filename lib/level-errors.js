// Two hierarchies of one input compared level by level at equal triangle counts, from the max error
// their builds measured against the input (stats.maxError): how a build in workers compares with the
// single-instance build, in the tests and in the benchmark.

const FLOOR = 1e-9; // errors of exactly 0 (level 0) stay finite on the log scale

/** `h`'s max error at `triangles`, read log-log between the two levels that bracket it (NaN outside). */
export function errorAtTriangles(stats, triangles) {
  const e = stats.maxError,
    t = stats.levelTriangleCounts;
  for (let i = 1; i < t.length; i++)
    if (triangles <= t[i - 1] && triangles >= t[i]) {
      if (t[i] === t[i - 1]) return e[i];
      const f = Math.log(triangles / t[i - 1]) / Math.log(t[i] / t[i - 1]);
      const [a, b] = [Math.max(e[i - 1], FLOOR), Math.max(e[i], FLOOR)];
      return Math.exp(Math.log(a) + f * Math.log(b / a));
    }
  return NaN;
}

/**
 * The ratios of `stats`' max error to `reference`'s at the same triangle counts over the levels of
 * `stats` holding a share of the input's triangles within [min, max]: { worst, geoMean }. The
 * coarsest levels of two builds that took different paths differ by several percent either way,
 * so the mean tells more than the worst.
 */
export function errorRatios(stats, reference, { min = 0.002, max = 0.25 } = {}) {
  const input = stats.levelTriangleCounts[0];
  let worst = 0,
    logSum = 0,
    n = 0;
  for (let i = 1; i < stats.levelTriangleCounts.length; i++) {
    const t = stats.levelTriangleCounts[i];
    if (t < min * input || t > max * input) continue;
    const ratio = stats.maxError[i] / errorAtTriangles(reference, t);
    if (!Number.isFinite(ratio)) continue;
    worst = Math.max(worst, ratio);
    logSum += Math.log(ratio);
    n++;
  }
  return { worst, geoMean: n ? Math.exp(logSum / n) : NaN };
}

/** The worst of errorRatios. */
export const worstErrorRatio = (stats, reference, band) => errorRatios(stats, reference, band).worst;
