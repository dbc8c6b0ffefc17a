// The README's headline: one sentence and one table between its markers, from the terrain, quality
// and surface parts of docs/benchmarks.json. Everything outside the markers is left as it is.

import { table } from './markdown.mjs';
import { pct } from '../report.mjs';

export const HEADLINE_START = '<!-- bench:headline -->';
export const HEADLINE_END = '<!-- /bench:headline -->';
const DEFAULT_VARIANT = 'error'; // bench/bench.mjs's key for the default options

const x = (r) => (Number.isFinite(r) ? `${r.toFixed(2)}×` : '–');
const fixed = (r) => (Number.isFinite(r) ? r.toFixed(2) : '–');

function terrainRow(name, terrain, quality) {
  const t = terrain?.datasets.find((d) => d.name === name);
  const q = quality?.datasets.find((d) => d.name === name);
  const ours = t?.ours[DEFAULT_VARIANT];
  const s = q?.summary ?? {};
  return [
    `${name} terrain, ${(t ?? q).size}²`,
    x(ours && ours.buildMs / t.meshopt.chainMs),
    fixed(s.maxVsMartini?.worst),
    fixed(s.rmsVsMeshopt?.worst),
    fixed(s.maxVsDelatin?.worst),
    '–',
  ];
}

function surfaceRow({ meshes }) {
  const times = meshes.map((m) => m.time.ratio);
  const levels = meshes.flatMap((m) => m.levels);
  const worst = (pick) => Math.max(...levels.map(pick).filter(Number.isFinite));
  const [low, high] = [Math.min(...times).toFixed(1), Math.max(...times).toFixed(1)];
  const range = !times.length ? '–' : low === high ? `${low}×` : `${low}–${high}×`;
  const count = `${meshes.length} mesh${meshes.length === 1 ? '' : 'es'}`;
  return [
    `surface mode, ${count}`,
    range,
    '–',
    fixed(worst((l) => l.ratio.rms)),
    '–',
    fixed(worst((l) => l.ratio.hausdorff)),
  ];
}

/** The block's Markdown (without the markers). */
export function headlineMarkdown({ terrain, quality, surface }) {
  const names = [...new Set([...(terrain?.datasets ?? []), ...(quality?.datasets ?? [])].map((d) => d.name))];
  const rows = names.map((name) => terrainRow(name, terrain, quality));
  if (surface) rows.push(surfaceRow(surface));
  const bands = [
    quality && `${pct(quality.band.min)}–${pct(quality.band.max)} (terrains)`,
    surface && `${pct(surface.band.min)}–${pct(surface.band.max)} (surfaces)`,
  ]
    .filter(Boolean)
    .join(' or ');
  const sentence =
    `Default builds against the peers: build time against meshoptimizer's LOD chain in the same run, and ` +
    `the worst error ratio over the levels holding ${bands || 'a useful share'} of the input's triangles, below 1 where ours ` +
    `is closer ([every table, and how it is measured](docs/benchmarks.md)):`;
  if (!rows.length) return `${sentence.replace(/:$/, '.')} Nothing measured yet.`;
  const head = [
    'input',
    "our build / meshoptimizer's LOD chain",
    "max error / Martini's",
    "RMS / meshoptimizer's",
    "max error / Delatin's",
    "Hausdorff / meshoptimizer's",
  ];
  return `${sentence}\n\n${table(head, rows)}`;
}

/** `readme` with the text between the markers replaced by `block`, or null without both markers. */
export function replaceHeadline(readme, block) {
  const start = readme.indexOf(HEADLINE_START);
  const end = readme.indexOf(HEADLINE_END);
  if (start < 0 || end < start) return null;
  return `${readme.slice(0, start + HEADLINE_START.length)}\n${block}\n${readme.slice(end)}`;
}
