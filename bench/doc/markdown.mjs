// Markdown pieces shared by the renderers of docs/benchmarks.md.

/** A Markdown table: a header row, the separator, one line per row of cells. */
export function table(head, rows) {
  const line = (cells) => `| ${cells.join(' | ')} |`;
  return [line(head), line(head.map(() => '---')), ...rows.map(line)].join('\n');
}

/** An ISO date as the document shows it: minutes are enough to tell runs apart. */
export function dateText(iso) {
  return iso ? `${iso.slice(0, 10)} ${iso.slice(11, 16)} UTC` : 'unknown date';
}

export function gib(bytes) {
  return Number.isFinite(bytes) ? `${(bytes / 2 ** 30).toFixed(1)} GiB` : '?';
}

/** The machine in one line, to name it next to a part that ran elsewhere than the header's. */
export function machineText(m) {
  if (!m) return 'an unrecorded machine';
  return `${m.cpu} × ${m.cpus}, ${gib(m.memoryBytes)}, ${m.os}, Node ${m.node}, Emscripten ${m.emcc ?? 'not found'}`;
}

export function buildText({ commit, sourceModified }) {
  if (!commit) return 'an unknown commit';
  return `${commit}${sourceModified ? ' with uncommitted changes in src/ or wasm/' : ' (src/ and wasm/ as committed)'}`;
}

/** When and on what a part was measured; the machine only when it is not the header's. */
export function partMetaLine(meta, headerMachine) {
  const elsewhere = machineText(meta.machine) === machineText(headerMachine) ? '' : ` on ${machineText(meta.machine)}`;
  const command = meta.command ? ` by \`${meta.command}\`` : '';
  return `_Measured ${dateText(meta.date)} at ${buildText(meta)}${command}${elsewhere}._`;
}
