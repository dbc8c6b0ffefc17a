// What the browser test (tests/web/demo.test.js) reads from the page, kept apart so that the app's
// code holds no test logic: how many builds have been shown, where their time went, the CPU
// time of each level switch, and the error figures the page works from. Published as
// window.__demo only when the page's URL has ?test (the test opens it so; it is handy in the
// console too).
const enabled = new URLSearchParams(location.search).has('test');
const hooks = { builds: 0, lastBuild: null, switchTimes: [], maxError: null, martini: null };
if (enabled) window.__demo = hooks;

export const testHooks = {
  /** A build is shown; `timing` says where its time went (build, extraction, hand-over, drawing). */
  buildShown(timing) {
    hooks.builds++;
    hooks.lastBuild = timing;
  },
  /** The build's stats arrived: the per-level max errors the page shows and picks levels by. */
  statsShown(stats) {
    hooks.maxError = stats.maxError ? [...stats.maxError] : null;
  },
  /** Martini's measured points arrived (null: not shown for this mesh). */
  martiniShown(points) {
    hooks.martini = points ? points.map((p) => ({ ...p })) : null;
  },
  /** A level switch took `ms` of CPU time. */
  levelSwitched(ms) {
    if (enabled) hooks.switchTimes.push(ms);
  },
};
