// The defects a simplified level adds to its input, one count for every tool: the tests' independent
// validator (tests/js/surface-validator.js, no code shared with the library) summarises the input
// and the level on the caller's vertex ids, and a level is charged only what goes beyond the input
// (the bunny's holes, say, are the input's, not the simplifier's).

import { summarizeSurface } from '../tests/js/surface-validator.js';

// Defects counted per kind, with the short names of the tables.
export const DEFECT_KINDS = {
  nonManifoldEdges: 'E',
  nonManifoldVertices: 'V',
  duplicateTriangles: 'D',
  zeroAreaTriangles: 'Z',
  repeatedVertexTriangles: 'R',
};
// Invariants a valid level keeps: any change is reported as a defect of its own.
export const INVARIANTS = { euler: 'χ', boundaryLoops: 'loops', components: 'comp' };

/** The validator's summary plus triangles that name a vertex twice (the validator skips those). */
export function surfaceSummary(positions, indices) {
  let repeated = 0;
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t],
      b = indices[t + 1],
      c = indices[t + 2];
    if (a === b || b === c || a === c) repeated++;
  }
  return { ...summarizeSurface(positions, indices), repeatedVertexTriangles: repeated };
}

/**
 * What `levelIndices` adds to the input summarised in `input` (surfaceSummary): { added: { kind:
 * count beyond the input }, changed: { invariant: level value - input value }, total } (total:
 * added defects plus changed invariants, 0 for a clean level).
 */
export function levelDefects(positions, input, levelIndices) {
  const s = surfaceSummary(positions, levelIndices);
  const added = {},
    changed = {};
  let total = 0;
  for (const kind of Object.keys(DEFECT_KINDS)) {
    const extra = Math.max(0, s[kind] - input[kind]);
    if (extra) total += added[kind] = extra;
  }
  for (const kind of Object.keys(INVARIANTS)) {
    if (s[kind] !== input[kind]) {
      changed[kind] = s[kind] - input[kind];
      total++;
    }
  }
  return { added, changed, total };
}

/** "0", or e.g. "3E 1D χ-2": counts by kind (E, V, D, Z, R) and changed invariants with their change. */
export function defectsCell(d) {
  if (!d.total) return '0';
  const parts = Object.entries(d.added).map(([k, n]) => `${n}${DEFECT_KINDS[k]}`);
  for (const [k, delta] of Object.entries(d.changed)) parts.push(`${INVARIANTS[k]}${delta > 0 ? '+' : ''}${delta}`);
  return parts.join(' ');
}
