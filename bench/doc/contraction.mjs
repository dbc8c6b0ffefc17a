// docs/benchmarks.md, contraction part: single operations through the wasm module in Node
// (bench/contraction.mjs).

import { table } from './markdown.mjs';

const HOW = `\`contractibility()\` and \`contract()\` per vertex through the wasm module in Node, in ns per call
including the JS/embind call: interior degree-6 vertices of the fuji grid (7 apart, so that each is a
fresh star), and degree-20 pinwheel stars (the shape of the paper's Figure 5, which needs k-step
plans). \`contractibility\` is the median of several passes over all of them, \`contract\` one pass.`;

export function contractionSection(part) {
  const rows = part.rows.map((r) => [r.case, r.contractibilityNs.toFixed(0), r.contractNs.toFixed(0)]);
  return `${HOW}\n\n${table(['case', 'contractibility ns', 'contract ns'], rows)}`;
}
