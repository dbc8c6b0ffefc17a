// An in-place radix sort by an unsigned key: most significant byte first, each byte's buckets
// permuted in place by swaps (the "American flag" sort), small buckets left to std::sort.
//
// The rounds sort hundreds of thousands of candidates, and then their chosen plans by vertex, every
// round. Keys that differ in few high bytes (a float's exponent and first mantissa bits, vertex ids
// of one mesh) need a few passes where a comparison sort needs about log2(n) and mispredicts at
// each. No buffer beside the data: the rounds' memory
// peak stays where it is. Elements with equal keys come out in no particular order.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace rlod {

namespace detail {

// Sorts elements whose keys agree above byte `byte` (0 the lowest).
template <typename T, typename Key>
void radixSortFrom(T* first, T* last, Key key, int byte) {
  // Below this a pass's 256 buckets cost more than they save.
  constexpr ptrdiff_t kSmall = 48;
  while (true) {
    const ptrdiff_t n = last - first;
    if (n <= kSmall) {
      std::sort(first, last, [&](const T& a, const T& b) { return key(a) < key(b); });
      return;
    }
    const int shift = 8 * byte;
    auto digit = [&](const T& e) { return static_cast<int>((key(e) >> shift) & 0xFF); };
    uint32_t count[256] = {};  // n < 2^32: ids are 32-bit
    for (const T* p = first; p < last; ++p) ++count[digit(*p)];
    // All keys share this byte (common in the high bytes): nothing to move, go one byte down.
    if (count[digit(*first)] == static_cast<uint32_t>(n)) {
      if (byte == 0) return;
      --byte;
      continue;
    }
    // Each element goes to its bucket's next unfilled place, swapping that place's element out in
    // a cycle that ends with one belonging where the cycle started. (Two arrays of 256 per level
    // of recursion, at most one level per key byte: the stack stays small.)
    T* fill[256];
    T* at = first;
    for (int b = 0; b < 256; ++b) fill[b] = at, at += count[b];
    T* bucket = first;
    for (int b = 0; b < 256; ++b) {
      T* const end = bucket + count[b];
      while (fill[b] < end) {
        T e = std::move(*fill[b]);
        for (int d = digit(e); d != b; d = digit(e)) std::swap(e, *fill[d]++);
        *fill[b]++ = std::move(e);
      }
      bucket = end;
    }
    if (byte == 0) return;
    bucket = first;
    for (int b = 0; b < 256; ++b) {
      if (count[b] > 1) radixSortFrom(bucket, bucket + count[b], key, byte - 1);
      bucket += count[b];
    }
    return;
  }
}

}  // namespace detail

// Sorts [first, last), fewer than 2^32 elements, by key(element), an unsigned integer of `bytes`
// bytes (8 for uint64_t).
template <typename T, typename Key>
void radixSort(T* first, T* last, Key key, int bytes) {
  if (last - first > 1) detail::radixSortFrom(first, last, key, bytes - 1);
}

}  // namespace rlod
