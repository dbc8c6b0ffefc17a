// Regression tests for what the fuzzers (tests/fuzz) found, one test per finding, each the
// minimised input in plain code. Some findings are undefined behaviour that a plain build survives
// by luck: those tests fail under `npm run test:sanitize` (UBSan), which is where they are meant
// to be run; their assertions also hold in a plain build.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "build_hierarchy.h"
#include "test_meshes.h"
#include "triangulation.h"

using rlod::Hierarchy;
using rlod::testing::Mesh;

namespace {

void build(const Mesh& m, Hierarchy& h) {
  rlod::HierarchyInput input{rlod::Coordinates::fromDoubles(m.xy, m.z),
                             rlod::ReallocArray<uint32_t>::copyOf(m.indices.data(), m.indices.size()), {}, {}};
  const rlod::Status s = rlod::buildHierarchy(std::move(input), rlod::Options{}, h);
  ASSERT_TRUE(s.ok) << s.message;
}

}  // namespace

// Finding 1 (triangulation_build, hierarchy_adversarial): locate() of a point far outside the
// domain -- far compared with the cells of the coarsest level's grid -- converts its cell
// coordinate to int out of range in TriangleGrid::clampCell (static_cast<int>(t) with
// t = (x - minX) / cellW): undefined behaviour, reported by UBSan as "1e+30 is outside the range of
// representable values of type 'int'". The JS API reached it with h.locate(1e30, 0, level). Fixed:
// clampCell clamps in double first (src/triangle_grid.h).
// Non-finite coordinates failed even in a plain build: locate(INFINITY, 1) and locate(NAN, 1)
// returned true with some triangle, because Hierarchy::contains rejected a point only when
// orient2d(...) < 0, and orient2d of a NaN or infinite point is NaN. Fixed: locate() of a
// non-finite point is false (src/hierarchy.cpp).
TEST(FuzzRegressions, LocateFarOutsideTheDomainIsNull) {
  const Mesh m = rlod::testing::grid(5, 5);
  Hierarchy h;
  build(m, h);
  uint32_t corners[3];
  for (int level : {0, h.levelCount() - 1}) {
    EXPECT_FALSE(h.locate(1e30, 2, level, corners));
    EXPECT_FALSE(h.locate(2, -1e30, level, corners));
    EXPECT_FALSE(h.locate(-3e9, 1, level, corners));  // just past INT_MAX cells of width 1
    EXPECT_FALSE(h.locate(INFINITY, 1, level, corners));
    EXPECT_FALSE(h.locate(NAN, 1, level, corners));
    EXPECT_TRUE(h.locate(2.5, 1.5, level, corners));
  }
}

// Finding 1, second form (hierarchy_adversarial): coordinates near the top of the double range
// (x in [-2^1023, 2^1023], valid: every orientation is exact) make the grid's extent maxX - minX
// overflow to infinity, so cellW is infinite, (x - minX) / cellW is NaN for the far corner, and
// TriangleGrid's constructor (forEachCell -> cellOf -> clampCell, src/triangle_grid.h:56) converts
// NaN to int on the first locate().
TEST(FuzzRegressions, LocateOnADomainWhoseExtentOverflows) {
  Mesh m = rlod::testing::grid(3, 3);
  for (double& v : m.xy) v = std::ldexp(v - 1, 1023);  // -2^1023, 0, 2^1023
  Hierarchy h;
  build(m, h);
  uint32_t corners[3];
  for (int level : {0, h.levelCount() - 1}) {
    EXPECT_TRUE(h.locate(std::ldexp(0.5, 1023), std::ldexp(-0.25, 1023), level, corners));
    EXPECT_TRUE(h.locate(0, 0, level, corners));
  }
}

// Finding 2 (contract_sequence): Triangulation::flip() flipped a pinned edge away (it checked only
// that the edge is interior and its quadrilateral strictly convex), after which
// Triangulation::validate() itself failed with "pinned edge (0, 4) is missing". In JS:
// t.pinEdges([0, 4]); t.flip(0, 4) returned true. Fixed: flip() refuses a pinned edge.
TEST(FuzzRegressions, FlipRefusesAPinnedEdge) {
  const Mesh m = rlod::testing::grid(3, 3);  // cell 0 is triangles (0, 1, 4) and (0, 4, 3)
  rlod::Triangulation t;
  ASSERT_TRUE(t.build(m.xy.data(), m.vertexCount(), m.indices.data(), m.triangleCount()).ok);
  const uint32_t edge[2] = {0, 4};
  ASSERT_TRUE(t.pinEdges(edge, 1).ok);
  EXPECT_FALSE(t.flip(0, 4));
  EXPECT_FALSE(t.flip(4, 0));
  const rlod::Status s = t.validate();
  EXPECT_TRUE(s.ok) << s.message;
  EXPECT_TRUE(t.flip(1, 5));  // the diagonal of cell 1, not pinned, still flips
}
