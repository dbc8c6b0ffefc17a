// radixSort on records by a key of a few bytes: sorted by the key, and a permutation of the input
// (the rounds sort their chosen plans by vertex with it).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "base/radix_sort.h"

namespace {

struct Record {
  uint32_t key;
  uint32_t payload;  // the input position: tells a permutation from a copy
  bool operator<(const Record& o) const { return key < o.key || (key == o.key && payload < o.payload); }
};

TEST(RadixSort, SortsRecordsByTheirKey) {
  std::mt19937 rng(11);
  for (int size : {0, 1, 2, 48, 49, 300, 5000, 100000}) {
    for (uint32_t range : {1u, 7u, 1000u, 1u << 20, 0xFFFFFFFFu}) {
      std::vector<Record> records(size);
      for (int i = 0; i < size; ++i)
        records[i] = {range == 0xFFFFFFFFu ? static_cast<uint32_t>(rng()) : static_cast<uint32_t>(rng() % range),
                      static_cast<uint32_t>(i)};
      std::vector<Record> sorted = records;
      rlod::radixSort(
          sorted.data(), sorted.data() + sorted.size(), [](const Record& r) { return r.key; }, 4);
      EXPECT_TRUE(
          std::is_sorted(sorted.begin(), sorted.end(), [](const Record& a, const Record& b) { return a.key < b.key; }))
          << "size " << size << ", keys below " << range;
      // The same records: compared in full, after ordering both the same way.
      std::sort(records.begin(), records.end());
      std::sort(sorted.begin(), sorted.end());
      EXPECT_TRUE(std::equal(records.begin(), records.end(), sorted.begin(), sorted.end(),
                             [](const Record& a, const Record& b) { return a.key == b.key && a.payload == b.payload; }))
          << "size " << size;
    }
  }
}

TEST(RadixSort, ShortKeysLeaveTheHigherBytesAlone) {
  // A 2-byte key sorts by those bytes only: records equal in them may come in any order.
  std::vector<Record> records = {{0x10002, 0}, {0x00001, 1}, {0x20002, 2}, {0x00003, 3}};
  rlod::radixSort(
      records.data(), records.data() + records.size(), [](const Record& r) { return r.key & 0xFFFF; }, 2);
  EXPECT_EQ(records[0].key & 0xFFFF, 1u);
  EXPECT_EQ(records[1].key & 0xFFFF, 2u);
  EXPECT_EQ(records[2].key & 0xFFFF, 2u);
  EXPECT_EQ(records[3].key & 0xFFFF, 3u);
}

}  // namespace
