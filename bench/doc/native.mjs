// docs/benchmarks.md, native part: the Google Benchmark suites of bench/native/, as run by
// bench/native-run.mjs, one table per binary.

import { table } from './markdown.mjs';

const HOW = `The C++ core without wasm (\`build/native\`, CMake Release), each binary run with
\`--benchmark_min_time=0.2 --benchmark_repetitions=3\`: the median of the 3 repetitions of wall (time) and
CPU time per iteration, and the coefficient of variation of the wall times over them.

- \`hierarchy_bench\`: \`BM_BuildHierarchy/<side>\` builds the whole hierarchy of a smooth synthetic
  <side>² terrain grid (n = 10^4 .. 4·10^6 vertices) with the default options; ns per vertex (CPU
  time per input vertex: Google Benchmark's rate counters divide by CPU time) stays flat when the
  build is linear. Freed memory stays in glibc's heap, so that every size
  measures the build and not the kernel's first touch of fresh pages (\`RLOD_BENCH_COLD=1\` keeps glibc's
  default, for cold builds). \`BM_Contractibility/<degree>/<pinwheel>\` plans the contraction of a star's
  centre (a regular polygon, or a pinwheel of the paper's Figure 5 shape that needs k-step plans),
  \`BM_ContractGridVertex\` contracts the independent degree-6 stars of a 301² grid,
  \`BM_Contract/20/1\` a degree-20 pinwheel.
- \`predicates_bench\`: the exact \`orient2d\` against the plain determinant on random and on
  near-collinear triangles (\`slow_path_share\`: the share the floating-point filter leaves to the exact
  stages), and the simple-polygon check on 8192-vertex loops.`;

const sig = (x) => (Number.isInteger(x) || Math.abs(x) >= 1000 ? x.toFixed(0) : x.toPrecision(3));
const UNITS = { us: 'µs' };

function counterText(name, value) {
  if (!Number.isFinite(value)) return `${name} -`;
  const per = /^time_per_(.+)$/.exec(name);
  if (per) return `${sig(value * 1e9)} ns per ${per[1]}`;
  if (name === 'items_per_second') return `${sig(value / 1e6)} M items/s`;
  return `${name} ${sig(value)}`;
}

function binarySection(b) {
  if (b.missing) return `### ${b.name}\n\nNo figures: ${b.missing}.`;
  const c = b.context;
  const context =
    `${c.numCpus} CPUs at ${c.mhzPerCpu} MHz, load average ${c.loadAvg.map((x) => x.toFixed(2)).join(' / ')} when it started; ` +
    `the Google Benchmark library itself was built as ${c.libraryBuildType}${c.cpuScalingEnabled ? '; CPU frequency scaling was on' : ''}.`;
  const head = [
    'benchmark',
    'wall time per iteration',
    'CPU time per iteration',
    'wall-time cv',
    'ns per vertex',
    'counters',
  ];
  const rows = b.benchmarks.map((r) => {
    const { time_per_vertex: perVertex, ...others } = r.counters;
    return [
      r.name,
      `${sig(r.realTime)} ${UNITS[r.timeUnit] ?? r.timeUnit}`,
      `${sig(r.cpuTime)} ${UNITS[r.timeUnit] ?? r.timeUnit}`,
      Number.isFinite(r.cv) ? `${(100 * r.cv).toFixed(1)}%` : '-',
      Number.isFinite(perVertex) ? (perVertex * 1e9).toFixed(0) : '',
      Object.entries(others)
        .map(([k, v]) => counterText(k, v))
        .join(', '),
    ];
  });
  return `### ${b.name}\n\n${context}\n\n${table(head, rows)}`;
}

export function nativeSection(part) {
  const filter = part.filter ? `\n\nOnly the benchmarks matching \`${part.filter}\` were run.` : '';
  return [HOW + filter, ...part.binaries.map(binarySection)].join('\n\n');
}
