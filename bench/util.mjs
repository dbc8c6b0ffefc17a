// Small helpers for the benchmark: timing, medians and number formatting.

export function nowMs() {
  return performance.now();
}

export function median(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}

/** Runs fn `runs` times; returns { medianMs, timesMs, last } (last = fn's result of the last run). */
export function timeRuns(runs, fn) {
  const timesMs = [];
  let last;
  for (let i = 0; i < runs; i++) {
    if (globalThis.gc) globalThis.gc(); // with --expose-gc, keep one run's garbage out of the next
    const t0 = nowMs();
    last = fn(last);
    timesMs.push(nowMs() - t0);
  }
  return { medianMs: median(timesMs), timesMs, last };
}

export function fmtInt(n) {
  return n === undefined || n === null ? '-' : Math.round(n).toLocaleString('en-US');
}

export function fmtMs(ms) {
  if (ms === undefined || ms === null || !Number.isFinite(ms)) return '-';
  return ms >= 100 ? ms.toFixed(0) : ms.toFixed(1);
}

export function fmtErr(e) {
  if (e === undefined || e === null) return '-';
  if (e === Infinity) return 'inf';
  return e >= 100 ? e.toFixed(0) : e.toFixed(2);
}

export function fmtRatio(a, b) {
  return Number.isFinite(a) && Number.isFinite(b) && b > 0 ? (a / b).toFixed(2) : '-';
}

export function fmtBytes(bytes) {
  return Number.isFinite(bytes) ? `${(bytes / 1048576).toFixed(1)} MiB` : '-';
}
