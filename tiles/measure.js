// The exact vertical error of a tile against every valid DEM sample of its window: each triangle is
// rasterised over the integer sample grid (which samples it covers is decided exactly: the bounds of
// a row's span are ratios of small integers, see rowSpan) and each sample is compared with the
// triangle's plane. The window is read in strips of rows, so a large window is never held whole.

// Columns [lo, hi] of the samples on row y inside the triangle (x, y integers), in span (reused), or
// null.
const span = [0, 0];
function rowSpan(xs, ys, y) {
  let lo = Infinity;
  let hi = -Infinity;
  for (let e = 0; e < 3; e++) {
    const x0 = xs[e],
      y0 = ys[e];
    const x1 = xs[(e + 1) % 3],
      y1 = ys[(e + 1) % 3];
    if (y0 === y1) {
      if (y0 === y) {
        lo = Math.min(lo, x0, x1);
        hi = Math.max(hi, x0, x1);
      }
      continue;
    }
    if (y < Math.min(y0, y1) || y > Math.max(y0, y1)) continue;
    // x = x0 + (y - y0)(x1 - x0)/(y1 - y0): an exact quotient of integers below 2^53, so ceil and
    // floor of the rounded division are those of the exact ratio (a non-integer ratio is at least
    // 1/|y1 - y0| away from an integer, far above the rounding).
    let num = x0 * (y1 - y0) + (y - y0) * (x1 - x0);
    let den = y1 - y0;
    if (den < 0) ((num = -num), (den = -den));
    const q = num / den;
    lo = Math.min(lo, q);
    hi = Math.max(hi, q);
  }
  if (lo > hi) return null;
  span[0] = Math.ceil(lo);
  span[1] = Math.floor(hi);
  return span[0] <= span[1] ? span : null;
}

/**
 * Max |z - surface| over the valid samples of the window. cols, rows: each vertex's grid position;
 * z: each vertex's height; indices: triangles; read(row0, row1) -> Promise<Float64Array> of the
 * window's rows row0..row1 (all its columns); isValid(v). Returns { error, measured (the number of
 * sample visits; samples on shared edges count more than once), worst: [col, row] of the max, and
 * with perTriangle each triangle's max (triError) and where it is (triWorst: col, row, height triples) }.
 */
export async function measureError({
  cols,
  rows,
  z,
  indices,
  win,
  read,
  isValid,
  perTriangle = false,
  stripSamples = 1 << 21,
}) {
  const w = win.col1 - win.col0 + 1;
  const stripRows = Math.max(1, Math.floor(stripSamples / w));
  const triangleCount = indices.length / 3;
  // Triangles bucketed by the strip where they start, kept while the strips reach them.
  const byStart = new Map();
  const top = new Int32Array(triangleCount);
  const bottom = new Int32Array(triangleCount);
  for (let t = 0; t < triangleCount; t++) {
    const a = indices[3 * t],
      b = indices[3 * t + 1],
      c = indices[3 * t + 2];
    top[t] = Math.min(rows[a], rows[b], rows[c]);
    bottom[t] = Math.max(rows[a], rows[b], rows[c]);
    const s = Math.floor((top[t] - win.row0) / stripRows);
    if (!byStart.has(s)) byStart.set(s, []);
    byStart.get(s).push(t);
  }
  const triError = perTriangle ? new Float64Array(triangleCount) : null;
  const triWorst = perTriangle ? new Float64Array(triangleCount * 3) : null;
  let active = [];
  let error = 0;
  let measured = 0;
  let worst = null;
  const xs = [0, 0, 0];
  const ys = [0, 0, 0];
  for (let s = 0, r0 = win.row0; r0 <= win.row1; s++, r0 += stripRows) {
    const r1 = Math.min(win.row1, r0 + stripRows - 1);
    active = active.filter((t) => bottom[t] >= r0).concat(byStart.get(s) ?? []);
    if (!active.length) continue; // no triangle here (a measure of some triangles only)
    // Only the rows the triangles reach (a measure of a few triangles reads a few rows).
    let ra = r1,
      rb = r0;
    for (const t of active) {
      if (top[t] < ra) ra = top[t];
      if (bottom[t] > rb) rb = bottom[t];
    }
    ra = Math.max(ra, r0);
    rb = Math.min(rb, r1);
    const strip = await read(ra, rb);
    for (const t of active) {
      const a = indices[3 * t],
        b = indices[3 * t + 1],
        c = indices[3 * t + 2];
      ((xs[0] = cols[a]), (xs[1] = cols[b]), (xs[2] = cols[c]));
      ((ys[0] = rows[a]), (ys[1] = rows[b]), (ys[2] = rows[c]));
      const za = z[a];
      const ux = xs[1] - xs[0],
        uy = ys[1] - ys[0],
        uz = z[b] - za;
      const vx = xs[2] - xs[0],
        vy = ys[2] - ys[0],
        vz = z[c] - za;
      const den = ux * vy - vx * uy;
      const gx = (uz * vy - vz * uy) / den;
      const gy = (ux * vz - vx * uz) / den;
      const from = Math.max(top[t], ra);
      const to = Math.min(bottom[t], rb);
      for (let y = from; y <= to; y++) {
        if (!rowSpan(xs, ys, y)) continue;
        const base = (y - ra) * w - win.col0;
        const zy = za + gy * (y - ys[0]);
        for (let x = span[0], end = span[1]; x <= end; x++) {
          const v = strip[base + x];
          if (!isValid(v)) continue;
          const d = Math.abs(v - (zy + gx * (x - xs[0])));
          if (triError && d > triError[t]) {
            triError[t] = d;
            triWorst[3 * t] = x;
            triWorst[3 * t + 1] = y;
            triWorst[3 * t + 2] = v;
          }
          if (d > error) {
            error = d;
            worst = [x, y];
          }
        }
        measured += span[1] - span[0] + 1;
      }
    }
  }
  return { error, measured, worst, triError, triWorst };
}

/** The smallest float32 at or above e, a little above it, so that a stored error is never below the truth. */
export function roundErrorUp(e) {
  const padded = e + e * 2 ** -40 + 2 ** -40;
  let f = Math.fround(padded);
  if (f < padded) {
    const buf = new Float32Array([f]);
    new Int32Array(buf.buffer)[0] += f >= 0 ? 1 : -1;
    f = buf[0];
  }
  return f;
}
