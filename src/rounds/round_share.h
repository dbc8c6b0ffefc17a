// How many contractions a round wants, and (under an early stop) the fewest it takes, at a level
// of `n` vertices: the rounds ask it of their options, and the build's policy (build/build_policy.h)
// and the coordinator of a build in workers plan rounds with it.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "base/options.h"

namespace rlod {

inline uint32_t roundWant(const Options& round, uint32_t n, bool byError) {
  uint32_t want = byError ? static_cast<uint32_t>(std::ceil(round.roundFraction * n)) : n;
  if (round.minVertices < n) want = std::min(want, n - round.minVertices);
  return std::max(want, 1u);
}
inline size_t roundFewest(const Options& round, uint32_t n) {
  return static_cast<size_t>(std::ceil(round.stopFraction * n)) + 1;
}

}  // namespace rlod
