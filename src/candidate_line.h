// A round's line of candidates, cheapest first (rounds.cpp, surface_rounds.cpp).
//
// An entry is (cost, vertex) as one 64-bit number, the cost's bits in the high half. Costs are never
// negative (nor -0), and such floats order as their bits do, so entries order as the pairs would.
//
// A round sorts all of its level's candidates; std::sort took a tenth of a terrain's build. The
// entries differ in few high bytes (a float's exponent and first mantissa bits, then the vertex),
// so a most-significant-digit radix sort -- a byte at a time, each byte's buckets permuted in place
// (the "American flag" sort) -- needs a few passes where a comparison sort needs about log2(n). It
// needs no buffer beside the entries (the rounds' memory peak stays where it is), and its order is
// std::sort's.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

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

namespace detail {

// Sorts keys that agree above byte `byte` (0 the lowest).
inline void radixSortKeys(uint64_t* first, uint64_t* last, int byte) {
  // Below this a pass's 256 buckets cost more than they save.
  constexpr ptrdiff_t kSmall = 48;
  while (true) {
    const ptrdiff_t n = last - first;
    if (n <= kSmall) {
      std::sort(first, last);
      return;
    }
    const int shift = 8 * byte;
    size_t count[256] = {};
    for (const uint64_t* p = first; p < last; ++p) ++count[(*p >> shift) & 0xFF];
    // All keys share this byte (common in the high bytes): nothing to move, go one byte down.
    if (count[(*first >> shift) & 0xFF] == static_cast<size_t>(n)) {
      if (byte == 0) return;
      --byte;
      continue;
    }
    uint64_t* start[256];
    uint64_t* fill[256];
    uint64_t* at = first;
    for (int b = 0; b < 256; ++b) start[b] = fill[b] = at, at += count[b];
    // Each key goes to its bucket's next unfilled place, swapping that place's key out in a cycle.
    for (int b = 0; b < 256; ++b) {
      uint64_t* const end = start[b] + count[b];
      while (fill[b] < end) {
        uint64_t key = *fill[b];
        int d = static_cast<int>((key >> shift) & 0xFF);
        while (d != b) {
          std::swap(key, *fill[d]++);
          d = static_cast<int>((key >> shift) & 0xFF);
        }
        *fill[b]++ = key;
      }
    }
    if (byte == 0) return;
    for (int b = 0; b < 256; ++b)
      if (count[b] > 1) radixSortKeys(start[b], start[b] + count[b], byte - 1);
    return;
  }
}

}  // namespace detail

// Sorts [first, last) ascending, as std::sort would.
inline void sortLine(uint64_t* first, uint64_t* last) {
  if (last - first > 1) detail::radixSortKeys(first, last, 7);
}

}  // namespace rlod
