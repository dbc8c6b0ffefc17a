// docs/benchmarks.md, workers part: buildHierarchyAsync with 1 and 2 workers (bench/workers.mjs).

import { table } from './markdown.mjs';

const ms = (x) => (x >= 100 ? x.toFixed(0) : x.toFixed(1));
const mib = (bytes) => (Number.isFinite(bytes) ? `${(bytes / 2 ** 20).toFixed(0)} MiB` : '–');

function how(part) {
  return `\`buildHierarchyAsync\` with the default options, \`workers: 1\` (the single-instance build, in the
calling thread) and \`workers: ${part.workers}\` (regions in worker_threads), alternating in one process on a
machine with ${part.cores} cores: medians of the wall times. *serial* is the part of the ${part.workers}-worker
build in which the calling thread was not waiting for the regions (cutting, gathering their
records, the coarse rounds: \`stats.workers.serialMs\`), as a share of the build. *projected* is
(serial + regions · ${part.workers} / N) / single for N cores: the serial part stays, the regions'
part divides (more regions also lock more vertices and send more messages, so this is a floor).
*error ratio*: the ${part.workers}-worker build's max error (surfaces: its bound) over the
single-instance build's at equal triangle counts, over the levels holding 0.2–25% of the input's
triangles: the worst and the geometric mean. The coarsest levels are built in one instance either
way, but from a different mesh, and two builds that took different paths differ there by several
percent either way. *memory*: the largest wasm memory of a worker, and of the calling thread's
instance (which holds the input and the hierarchy; wasm memory only grows, so both are peaks over
the whole run).`;
}

export function workersSection(part) {
  const head = [
    'input',
    'triangles',
    '1 worker ms',
    `${part.workers} workers ms`,
    'ratio',
    'serial',
    ...part.projectedCores.map((n) => `projected ${n} cores`),
    'error ratio worst (mean)',
    'memory: worker / caller',
  ];
  const rows = part.rows.map((r) => [
    `${r.name} (${r.kind})`,
    r.triangles.toLocaleString('en-US'),
    ms(r.singleMs),
    ms(r.workersMs),
    `${r.ratio.toFixed(2)}×`,
    `${ms(r.serialMs)} ms (${(100 * r.serialShare).toFixed(0)}%)`,
    ...part.projectedCores.map((n) => `${r.projected[n].toFixed(2)}×`),
    `${r.errorRatio.worst.toFixed(3)} (${r.errorRatio.geoMean.toFixed(3)})`,
    `${mib(r.workerMemoryBytes)} / ${mib(r.mainMemoryBytes)}`,
  ]);
  return `${how(part)}\n\n${table(head, rows)}`;
}
