// Least-significant-digit radix sort on unsigned integer keys of up to 64 bits.
//
// Rounds sort every candidate of a level by cost once per round; a comparison sort spends a log
// factor there (about 11% of a terrain build). Sorting by the whole key gives exactly the order a
// comparison sort by that key would, so ties are broken the same way (the key includes them).
// 11-bit digits; a digit every item shares is skipped, so keys with unused high bits cost nothing.
#pragma once
#include <cstdint>
#include <cstring>
#include <vector>

namespace rlod {

// Sorts [first, last) by key(item) ascending, stable, with `scratch` as the second buffer.
template <typename T, typename Key>
void radixSort(T* first, T* last, std::vector<T>& scratch, Key key) {
  constexpr int kBits = 11, kBuckets = 1 << kBits, kDigits = (64 + kBits - 1) / kBits;
  const size_t n = static_cast<size_t>(last - first);
  if (n < 2) return;
  scratch.resize(n);
  std::vector<uint32_t> counts(static_cast<size_t>(kDigits) * kBuckets, 0);
  for (size_t i = 0; i < n; ++i) {
    const uint64_t k = key(first[i]);
    for (int d = 0; d < kDigits; ++d) ++counts[d * kBuckets + ((k >> (d * kBits)) & (kBuckets - 1))];
  }
  T* from = first;
  T* to = scratch.data();
  for (int d = 0; d < kDigits; ++d) {
    uint32_t* count = &counts[d * kBuckets];
    const uint64_t firstDigit = (key(from[0]) >> (d * kBits)) & (kBuckets - 1);
    if (count[firstDigit] == n) continue;  // every item has this digit: the order stands
    uint32_t at = 0;
    for (int b = 0; b < kBuckets; ++b) {
      const uint32_t c = count[b];
      count[b] = at;
      at += c;
    }
    for (size_t i = 0; i < n; ++i) to[count[(key(from[i]) >> (d * kBits)) & (kBuckets - 1)]++] = from[i];
    std::swap(from, to);
  }
  if (from != first) std::memcpy(static_cast<void*>(first), from, n * sizeof(T));
}

// A float's bits as an unsigned key in the float's order (negative values below positive ones; -0
// and +0 the same, as they compare equal).
inline uint32_t orderedBits(float f) {
  f += 0.0f;  // -0 becomes +0
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
}

}  // namespace rlod
