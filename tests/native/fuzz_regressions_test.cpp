// Regression tests for what the fuzzers (tests/fuzz) found, one test per finding, each the
// minimised input in plain code. Some findings are undefined behaviour that a plain build survives
// by luck: those tests fail under `npm run test:sanitize` (UBSan), which is where they are meant
// to be run; their assertions also hold in a plain build.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "build/build_hierarchy.h"
#include "mesh/triangulation.h"
#include "test_meshes.h"

using rlod::Hierarchy;
using rlod::testing::Mesh;

namespace {

void build(const Mesh& m, Hierarchy& h) {
  rlod::HierarchyInput input{rlod::Coordinates::fromDoubles(m.xy, m.z),
                             rlod::ReallocArray<uint32_t>::copyOf(m.indices.data(), m.indices.size()),
                             {},
                             {}};
  const rlod::Status s = rlod::buildHierarchy(std::move(input), rlod::Options{}, h);
  ASSERT_TRUE(s.ok) << s.message;
}

}  // namespace

// Finding 1 (triangulation_build, hierarchy_adversarial): locate() of a point far outside the
// domain -- far compared with the cells of the coarsest level's grid -- converts its cell
// coordinate to int out of range in TriangleGrid::clampCell (static_cast<int>(t) with
// t = (x - minX) / cellW): undefined behaviour, reported by UBSan as "1e+30 is outside the range of
// representable values of type 'int'". The JS API reached it with h.locate(1e30, 0, level). Fixed:
// clampCell clamps in double first (src/geometry/triangle_grid.h).
// Non-finite coordinates failed even in a plain build: locate(INFINITY, 1) and locate(NAN, 1)
// returned true with some triangle, because Hierarchy::contains rejected a point only when
// orient2d(...) < 0, and orient2d of a NaN or infinite point is NaN. Fixed: locate() of a
// non-finite point is false (src/hierarchy/hierarchy.cpp).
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
// TriangleGrid's constructor (forEachCell -> cellOf -> clampCell, src/geometry/triangle_grid.h:56) converts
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

// Finding 4 (triangulation_build): a 4 x 4 grid whose x, y are not a planar triangulation (so mode
// 'auto' builds a surface), one corner at z = -6.4e106 and another at 1.9e39. The products of
// four coordinates in a point-triangle distance overflowed, inf - inf made the distance NaN, and
// SurfaceError::deal, whose comparisons NaN fails, linked the point behind the head of a list that
// did not exist: a crash in a plain build too. Fixed: such a distance is infinite
// (src/errors/surface_error.cpp), still a bound.
TEST(FuzzRegressions, SurfaceDistancesThatOverflowAreInfiniteNotNaN) {
  Mesh m;
  const double p[16][3] = {{0, 9.2008411248884854e-315, 0},
                           {1, 0, -6.4217961247722002e+106},
                           {2.0000000000000009, 0, 3},
                           {3, 0, 10},
                           {0, 1, 6},
                           {1, 1.52587890625e-05, 3},
                           {3.0000038146972656, 2, 3},
                           {10.000000007450581, 3, 3},
                           {1.8715530180651615e+39, 2.1219957909652723e-314, 2.4703282292062327e-323},
                           {8.4879831663314175e-314, 4.2439915824246103e-314, 2.1219957939296662e-314},
                           {1.0609978957790755e-313, 6.3659873738839482e-314, 4},
                           {3, 2.0000015199184418, 0},
                           {0, 2.0732733610572066e-317, 7},
                           {1, 3, 3.0000038146972656},
                           {2, 3, 10.000000007450581},
                           {3, 3, 1.8715530180651615e+39}};
  for (const auto& v : p) m.xy.insert(m.xy.end(), {v[0], v[1]}), m.z.push_back(v[2]);
  // The grid's cells, rows of 4, two triangles each.
  for (uint32_t row = 0; row < 3; ++row)
    for (uint32_t col = 0; col < 3; ++col) {
      const uint32_t a = 4 * row + col;
      m.indices.insert(m.indices.end(), {a, a + 1, a + 5, a, a + 5, a + 4});
    }
  Hierarchy h;
  build(m, h);
  EXPECT_TRUE(h.isSurface());
  ASSERT_GT(h.levelCount(), 1);
  for (double e : h.levelMaxErrors()) EXPECT_FALSE(std::isnan(e));
}
