// docs/benchmarks.json keeps the data of every benchmark part under its own key, each with the
// record of the run that measured it. A run replaces the parts it measured and keeps the others;
// docs/benchmarks.md and the README's headline are then rendered again from the whole file, so a
// partial run (--surface-only, say) leaves every other part's figures as they were.

import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { renderDocument } from './doc/document.mjs';
import { headlineMarkdown, replaceHeadline } from './doc/headline.mjs';

const file = (relative) => fileURLToPath(new URL(relative, import.meta.url));
export const DEFAULT_PATHS = {
  json: file('../docs/benchmarks.json'),
  doc: file('../docs/benchmarks.md'),
  readme: file('../README.md'),
};

// Five significant digits are more than any table shows, and keep the file small and its diffs short.
const SIGNIFICANT = 5;
// Objects and arrays whose JSON fits on a line of this length are written on one line.
const LINE = 160;

/** The results after a run: `parts` ({ key: data }) replace their keys, each with the run's `meta`. */
export function mergeParts(previous, parts, meta) {
  const next = { ...previous };
  for (const [key, data] of Object.entries(parts)) next[key] = { meta, ...data };
  return next;
}

function round(value) {
  return JSON.parse(
    JSON.stringify(value, (_, v) =>
      typeof v === 'number' && !Number.isInteger(v) ? Number(v.toPrecision(SIGNIFICANT)) : v,
    ),
  );
}

// Like JSON.stringify(value, null, 1), but whatever fits on a line stays on one: a table row per line.
function format(value, indent) {
  const flat = JSON.stringify(value);
  if (value === null || typeof value !== 'object' || indent.length + flat.length <= LINE) return flat;
  const inner = `${indent} `;
  if (Array.isArray(value)) {
    if (value.every((v) => v === null || typeof v !== 'object')) return flat; // a list of numbers stays one line
    return `[\n${value.map((v) => inner + format(v, inner)).join(',\n')}\n${indent}]`;
  }
  const entries = Object.entries(value).map(([k, v]) => `${inner}${JSON.stringify(k)}: ${format(v, inner)}`);
  return `{\n${entries.join(',\n')}\n${indent}}`;
}

export function formatResults(results) {
  return `${format(round(results), '')}\n`;
}

export function readResults(path = DEFAULT_PATHS.json) {
  return existsSync(path) ? JSON.parse(readFileSync(path, 'utf8')) : {};
}

/**
 * Records a run's parts: merges them into the results file, then writes the document and the
 * README's headline block from the whole of it. Returns the merged results.
 */
export function recordParts(parts, meta, paths = DEFAULT_PATHS) {
  // Rounded before rendering, so that the document shows what the file holds.
  const results = round(mergeParts(readResults(paths.json), parts, meta));
  writeFileSync(paths.json, formatResults(results));
  writeFileSync(paths.doc, renderDocument(results));
  const readme = replaceHeadline(readFileSync(paths.readme, 'utf8'), headlineMarkdown(results));
  if (readme === null) console.warn(`${paths.readme} has no headline markers: left as it is`);
  else writeFileSync(paths.readme, readme);
  console.log(
    `\nwrote ${paths.json} (${Object.keys(parts).join(', ')}), ${paths.doc} and the headline of ${paths.readme}`,
  );
  return results;
}
