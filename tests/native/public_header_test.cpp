// The public header alone is enough to build a hierarchy, read its levels and errors, and cut it:
// this file includes nothing else of the library.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "restricted_lod.h"

namespace {

TEST(PublicHeader, BuildsReadsAndCutsWithTheContractAlone) {
  const uint32_t n = 33;
  std::vector<float> xyz;
  for (uint32_t r = 0; r < n; ++r)
    for (uint32_t c = 0; c < n; ++c)
      xyz.insert(xyz.end(), {float(c), float(r), float(std::sin(0.3 * c) * std::cos(0.2 * r) * 4)});
  std::vector<uint32_t> indices;
  for (uint32_t r = 0; r + 1 < n; ++r)
    for (uint32_t c = 0; c + 1 < n; ++c) {
      const uint32_t a = r * n + c;
      indices.insert(indices.end(), {a, a + 1, a + n + 1, a, a + n + 1, a + n});
    }
  const uint32_t pin = 16 * n + 16;
  rlod::Hierarchy h;
  const rlod::Status s = rlod::buildHierarchy(
      rlod::HierarchyInput::fromBuffers(xyz.data(), n * n, 3, indices.data(), uint32_t(indices.size() / 3), &pin, 1),
      rlod::Options{}, h);
  ASSERT_TRUE(s.ok) << s.message;
  ASSERT_GT(h.levelCount(), 3);
  EXPECT_FALSE(h.isSurface());
  EXPECT_EQ(h.levelMaxErrors().size(), size_t(h.levelCount()));
  EXPECT_EQ(h.levelMaxErrors()[0], 0.0);
  std::vector<uint32_t> coarsest;
  h.level(h.levelCount() - 1, coarsest);
  EXPECT_EQ(coarsest.size(), 3 * size_t(h.levelTriangleCount(h.levelCount() - 1)));
  bool pinKept = false;
  for (uint32_t v : coarsest) pinKept |= v == pin;
  EXPECT_TRUE(pinKept);

  ASSERT_TRUE(h.supportsCuts());
  rlod::Cut cut;
  rlod::extractCut(h, rlod::CutCriterion::byError(0.5), cut);
  EXPECT_GT(cut.indices.size(), coarsest.size());
  EXPECT_LT(cut.indices.size(), indices.size());

  // Bad input is an error value naming what is wrong, never a crash.
  rlod::Hierarchy bad;
  const uint32_t wrong[3] = {0, 1, n * n};
  const rlod::Status e =
      rlod::buildHierarchy(rlod::HierarchyInput::fromBuffers(xyz.data(), n * n, 3, wrong, 1), rlod::Options{}, bad);
  EXPECT_FALSE(e.ok);
  EXPECT_NE(e.message.find("out of range"), std::string::npos) << e.message;
  EXPECT_STREQ(rlod::kVersion, "0.1.0");
}

}  // namespace
