// The contraction log: records read back exactly, whatever their ids, degree or position in a block.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "hierarchy/contraction_log.h"

using rlod::ContractionLog;
using rlod::ContractionRecord;

namespace {

struct Written {
  uint32_t center;
  bool closed;
  std::vector<uint32_t> link, makers;
};

void expectSame(const ContractionLog& log, uint32_t number, const Written& w) {
  ContractionRecord r;
  log.read(number, r);
  EXPECT_EQ(r.center, w.center) << "record " << number;
  EXPECT_EQ(r.closed, w.closed) << "record " << number;
  EXPECT_EQ(r.link, w.link) << "record " << number;
  EXPECT_EQ(r.makers, w.makers) << "record " << number;
}

}  // namespace

TEST(ContractionLog, RoundTripsExtremeIdsAndHugeDegrees) {
  std::mt19937 rng(5);
  ContractionLog log;
  std::vector<Written> written;
  auto add = [&](uint32_t center, bool closed, std::vector<uint32_t> link) {
    Written w{center, closed, std::move(link), {}};
    const uint32_t number = log.size() + 1;
    const size_t sectors = closed ? w.link.size() : w.link.size() - 1;
    for (size_t j = 0; j < sectors; ++j) w.makers.push_back(j % 3 == 0 ? 0 : static_cast<uint32_t>(rng() % number));
    ASSERT_EQ(log.append(w.center, w.closed, w.link, w.makers.data()), number);
    written.push_back(std::move(w));
  };
  // Ids at both ends of the 32-bit range: differences from the centre of nearly +-2^32.
  add(0, true, {UINT32_MAX, 1, UINT32_MAX - 1});
  add(UINT32_MAX, false, {0, 7, UINT32_MAX - 5, 2});
  // Many small records fill several 1 MiB blocks (none may straddle two).
  for (int i = 0; i < 120000; ++i) {
    const uint32_t c = static_cast<uint32_t>(rng());
    std::vector<uint32_t> link;
    for (int j = 0; j < 3 + static_cast<int>(rng() % 6); ++j)
      link.push_back(c + static_cast<uint32_t>(rng() % 2001) - 1000);
    add(c, rng() % 5 != 0, link);
  }
  // A record larger than a block (degree 300k, about 3 MB) gets a block of its own, and small ones
  // follow it.
  std::vector<uint32_t> huge;
  for (int j = 0; j < 300000; ++j) huge.push_back(static_cast<uint32_t>(rng()));
  add(12345, true, huge);
  for (int i = 0; i < 1000; ++i) add(static_cast<uint32_t>(i), true, {1u + i, 2u + i, 3u + i});
  ASSERT_EQ(log.size(), written.size());
  for (uint32_t c = 1; c <= log.size(); ++c) expectSame(log, c, written[c - 1]);
  EXPECT_GT(log.memoryBytes(), 3u << 20);
}
