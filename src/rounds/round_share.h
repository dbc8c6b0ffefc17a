// How many contractions a round wants, and (under an early stop) the fewest it takes, at a level
// of `n` vertices, as shares of those that may move: the rounds ask it of their options, and the
// build's policy (build/build_policy.h) and the coordinator of a build in workers plan rounds with
// it.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "base/options.h"

namespace rlod {

// `shareBase`: the vertices of the level the shares are of (BuildPolicy::shareBase), at most `n`.
inline uint32_t roundWant(const Options& round, uint32_t n, uint32_t shareBase, bool byError) {
  uint32_t want = byError ? static_cast<uint32_t>(std::ceil(round.roundFraction * shareBase)) : n;
  if (round.minVertices < n) want = std::min(want, n - round.minVertices);
  return std::max(want, 1u);
}
inline size_t roundFewest(const Options& round, uint32_t shareBase) {
  return static_cast<size_t>(std::ceil(round.stopFraction * shareBase)) + 1;
}

}  // namespace rlod
