// A round's line of candidates, cheapest first (rounds.cpp).
//
// An entry is (cost, vertex) as one 64-bit number, the cost's bits in the high half. Costs are never
// negative (nor -0), and such floats order as their bits do, so entries order as the pairs would.
//
// A round sorts its level's candidates a batch at a time, by radix (radix_sort.h).
#pragma once
#include <cstdint>
#include <cstring>

#include "base/radix_sort.h"

namespace rlod {

inline uint64_t lineEntry(float cost, uint32_t v) {
  uint32_t bits;
  std::memcpy(&bits, &cost, sizeof bits);
  return uint64_t{bits} << 32 | v;
}
inline float costOf(uint64_t entry) {
  const uint32_t bits = static_cast<uint32_t>(entry >> 32);
  float cost;
  std::memcpy(&cost, &bits, sizeof cost);
  return cost;
}
inline uint32_t vertexOf(uint64_t entry) { return static_cast<uint32_t>(entry); }

// Sorts [first, last) ascending, in the order std::sort gives (entries are whole numbers: equal ones
// are the same).
inline void sortLine(uint64_t* first, uint64_t* last) {
  radixSort(
      first, last, [](uint64_t entry) { return entry; }, 8);
}

}  // namespace rlod
