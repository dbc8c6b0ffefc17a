// Picking a level by an error bound, on the page. The hierarchy lives in the worker, so asking
// h.levelForError would be a round trip per keystroke; stats.maxError holds every level's exact
// maximum error, and this applies the library's own rule to it
// (Hierarchy::levelForError in src/hierarchy/hierarchy.cpp): the coarsest level i with maxError[i] <= e,
// else 0. Errors need not grow with the level, so every level is looked at, not a binary search.

/** The coarsest level whose max error is <= e; 0 (the input) when none is. */
export function levelForError(maxError, e) {
  let best = 0;
  for (let i = 0; i < maxError.length; i++) if (maxError[i] <= e) best = i;
  return best;
}
