// The line of candidates: entries order as (cost, vertex) pairs, and sortLine orders them as
// std::sort does, on the key spreads rounds meet (few distinct high bytes, ties, equal runs).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "rounds/candidate_line.h"

namespace {

using rlod::costOf;
using rlod::lineEntry;
using rlod::sortLine;
using rlod::vertexOf;

std::vector<uint64_t> sortedByStd(std::vector<uint64_t> keys) {
  std::sort(keys.begin(), keys.end());
  return keys;
}

TEST(CandidateLine, EntriesOrderAsCostVertexPairs) {
  const std::vector<std::pair<float, uint32_t>> pairs = {{0.0f, 7}, {0.0f, 3}, {1e-30f, 0}, {0.5f, 9},
                                                         {0.5f, 2}, {1.0f, 0}, {3e30f, 1},  {INFINITY, 0}};
  for (const auto& a : pairs) {
    EXPECT_EQ(costOf(lineEntry(a.first, a.second)), a.first);
    EXPECT_EQ(vertexOf(lineEntry(a.first, a.second)), a.second);
    for (const auto& b : pairs) EXPECT_EQ(a < b, lineEntry(a.first, a.second) < lineEntry(b.first, b.second));
  }
}

TEST(CandidateLine, SortsAsStdSortDoes) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> exponent(-6, 6);
  for (int size : {0, 1, 2, 3, 47, 48, 49, 255, 256, 1000, 20000, 200000}) {
    for (int spread = 0; spread < 4; ++spread) {
      std::vector<uint64_t> keys(size);
      for (int i = 0; i < size; ++i) {
        float cost;
        switch (spread) {
          case 0:
            cost = static_cast<float>(std::pow(10.0, exponent(rng)));
            break;  // wide
          case 1:
            cost = static_cast<float>(rng() % 5);  // many ties
            break;
          case 2:
            cost = 0.0f;
            break;  // all equal costs
          default:
            cost = 1.0f + static_cast<float>(rng() % 1000) * 1e-7f;  // one exponent
        }
        // Vertex ids in a scrambled order, some repeated (whole entries equal).
        const uint32_t v = spread == 2 && i % 3 == 0 ? 42u : static_cast<uint32_t>(rng() % (4u * size + 1));
        keys[i] = lineEntry(cost, v);
      }
      const std::vector<uint64_t> expected = sortedByStd(keys);
      sortLine(keys.data(), keys.data() + keys.size());
      EXPECT_EQ(keys, expected) << "size " << size << ", spread " << spread;
    }
  }
}

}  // namespace
