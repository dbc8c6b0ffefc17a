// docs/benchmarks.md from the whole of docs/benchmarks.json: a header naming the machine and the
// build of the latest part, then every part of bench/doc/parts.mjs with its own date and commit.

import { PARTS } from './parts.mjs';
import { buildText, dateText, gib, partMetaLine, table } from './markdown.mjs';

function latestMeta(results) {
  const metas = Object.values(results)
    .map((p) => p.meta)
    .filter(Boolean);
  return metas.sort((a, b) => (a.date < b.date ? 1 : -1))[0];
}

function header(results) {
  const latest = latestMeta(results);
  if (!latest) return 'Nothing measured yet: run `npm run bench`.';
  const updated = Object.entries(results)
    .filter(([, p]) => p.meta?.date === latest.date)
    .map(([key]) => key);
  const m = latest.machine ?? {};
  return table(
    ['', 'latest run'],
    [
      ['date', `${dateText(latest.date)} (${updated.join(', ')})`],
      ['CPU', `${m.cpu ?? '?'}, ${m.cpus ?? '?'} logical CPUs`],
      ['memory', gib(m.memoryBytes)],
      ['OS', m.os ?? '?'],
      ['Node', m.node ?? '?'],
      ['Emscripten', m.emcc ?? 'not found'],
      ['library', buildText(latest)],
      ...(latest.moduleBuilt ? [['wasm module built', dateText(latest.moduleBuilt)]] : []),
    ],
  );
}

function section({ key, title, command, render }, results, headerMachine) {
  const part = results[key];
  if (!part) return `## ${title}\n\n_Not measured yet: \`${command}\`._`;
  return `## ${title}\n\n${partMetaLine(part.meta, headerMachine)}\n\n${render(part)}`;
}

export function renderDocument(results) {
  const known = new Set(PARTS.map((p) => p.key));
  const unknown = Object.keys(results).filter((k) => !known.has(k));
  const headerMachine = latestMeta(results)?.machine;
  return (
    [
      '# Benchmarks',
      "Written by `npm run bench` from [benchmarks.json](benchmarks.json), which keeps every part's data: a run " +
        'that measures only some parts (`npm run bench -- --surface-only`, say) replaces those and keeps the ' +
        'others, so each part names its own date and commit. Do not edit by hand; ratios compare tools measured ' +
        'in the same run.',
      header(results),
      ...PARTS.map((p) => section(p, results, headerMachine)),
      ...unknown.map((k) => `## ${k}\n\n_No renderer for the part \`${k}\` in bench/doc/parts.mjs._`),
    ].join('\n\n') + '\n'
  );
}
