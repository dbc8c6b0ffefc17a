// ChunkedArray: values read back across the growing first block and the full blocks after it, and a
// small array holds a small block.
#include <gtest/gtest.h>

#include <cstdint>

#include "base/chunked_array.h"

using rlod::ChunkedArray;

TEST(ChunkedArray, ReadsBackAcrossGrowingAndFullBlocks) {
  ChunkedArray<uint64_t> a;
  const size_t n = 3 * ChunkedArray<uint64_t>::kBlock + 77;
  for (size_t i = 0; i < n; ++i) {
    a.push_back(i * 2654435761u);
    // Every doubling of the first block copies what it held: spot-check the oldest and newest.
    ASSERT_EQ(a[0], 0u);
    ASSERT_EQ(a[i], i * 2654435761u);
  }
  ASSERT_EQ(a.size(), n);
  for (size_t i = 0; i < n; ++i) ASSERT_EQ(a[i], i * 2654435761u);
  EXPECT_GE(a.memoryBytes(), n * sizeof(uint64_t));
  a.clear();
  EXPECT_TRUE(a.empty());
  a.push_back(5);
  EXPECT_EQ(a[0], 5u);
}

TEST(ChunkedArray, SmallArrayHoldsLittle) {
  ChunkedArray<float> a;
  for (int i = 0; i < 1000; ++i) a.push_back(static_cast<float>(i));
  EXPECT_EQ(a[999], 999.0f);
  // 1000 floats in a first block of 1024, not a full block of 16384.
  EXPECT_LT(a.memoryBytes(), 8192u);
}
