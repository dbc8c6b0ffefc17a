// Building, rejecting and querying triangulations; flips.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "mesh/triangulation.h"
#include "test_meshes.h"

using rlod::Triangulation;
using rlod::testing::grid;
using rlod::testing::Mesh;

namespace {

std::string buildError(const std::vector<double>& xy, const std::vector<uint32_t>& indices) {
  Triangulation t;
  const rlod::Status s = t.build(xy.data(), static_cast<uint32_t>(xy.size() / 2), indices.data(),
                                 static_cast<uint32_t>(indices.size() / 3));
  return s.ok ? "" : s.message;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(Triangulation, BuildsAGridAndAnswersQueries) {
  const Mesh m = grid(5, 4);
  Triangulation t;
  ASSERT_TRUE(t.build(m.xy.data(), m.vertexCount(), m.indices.data(), m.triangleCount()).ok);
  EXPECT_EQ(t.vertexCount(), 20u);
  EXPECT_EQ(t.triangleCount(), 24u);
  EXPECT_TRUE(t.validate().ok) << t.validate().message;
  EXPECT_TRUE(t.isBoundary(0));
  EXPECT_FALSE(t.isBoundary(6));
  EXPECT_EQ(t.degree(6), 6);
  EXPECT_EQ(t.degree(0), 3);  // corner with the diagonal
  EXPECT_EQ(t.degree(4), 2);  // corner without
  rlod::Star s;
  t.star(6, s);
  ASSERT_TRUE(s.closed);
  ASSERT_EQ(s.size(), 6);
  // Counter-clockwise link: consecutive link vertices make positive triangles with the centre.
  for (int i = 0; i < 6; ++i) {
    const uint32_t a = s.link[i], b = s.link[(i + 1) % 6];
    EXPECT_GT(rlod::orient2d(t.x(6), t.y(6), t.x(a), t.y(a), t.x(b), t.y(b)), 0);
  }
  t.star(2, s);
  EXPECT_FALSE(s.closed);
  EXPECT_EQ(s.link.front(), 3u);  // boundary runs 1 -> 2 -> 3 with the domain on the left
  EXPECT_EQ(s.link.back(), 1u);
}

TEST(Triangulation, AcceptsClockwiseInputAndFlipsIt) {
  Mesh m = grid(3, 3);
  for (size_t t = 0; t < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
  Triangulation t;
  ASSERT_TRUE(t.build(m.xy.data(), m.vertexCount(), m.indices.data(), m.triangleCount()).ok);
  EXPECT_TRUE(t.flippedInput());
  EXPECT_TRUE(t.validate().ok);
}

TEST(Triangulation, IgnoresUnusedVertices) {
  Mesh m = grid(3, 3);
  m.xy.push_back(std::numeric_limits<double>::quiet_NaN());
  m.xy.push_back(0);
  Triangulation t;
  ASSERT_TRUE(t.build(m.xy.data(), m.vertexCount(), m.indices.data(), m.triangleCount()).ok);
  EXPECT_EQ(t.vertexCount(), 9u);
  EXPECT_FALSE(t.isAlive(9));
  EXPECT_EQ(t.degree(9), 0);
}

TEST(Triangulation, RejectsBadInputNamingTheItem) {
  const Mesh m = grid(3, 3);
  auto idx = m.indices;
  idx[4] = 99;
  EXPECT_TRUE(contains(buildError(m.xy, idx), "index 99")) << buildError(m.xy, idx);

  auto xy = m.xy;
  xy[2 * 4] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(contains(buildError(xy, m.indices), "vertex 4 has a non-finite")) << buildError(xy, m.indices);

  idx = m.indices;
  idx[1] = idx[0];
  EXPECT_TRUE(contains(buildError(m.xy, idx), "repeats vertex")) << buildError(m.xy, idx);

  // Zero area: three collinear points.
  EXPECT_TRUE(contains(buildError({0, 0, 1, 0, 2, 0}, {0, 1, 2}), "zero area"));

  idx = m.indices;
  std::swap(idx[4], idx[5]);  // triangle 1 clockwise
  EXPECT_TRUE(contains(buildError(m.xy, idx), "mixed orientation")) << buildError(m.xy, idx);

  // An edge in three triangles: a fan of three triangles on one edge (0, 1).
  EXPECT_TRUE(
      contains(buildError({0, 0, 1, 0, 0.5, 1, 0.5, 2, 0.5, -1}, {0, 1, 2, 0, 1, 3, 1, 0, 4}), "in 3 triangles"));

  // Overlap along an edge: both triangles on the same side of (0, 1).
  EXPECT_TRUE(contains(buildError({0, 0, 1, 0, 0.5, 1, 0.5, 2}, {0, 1, 2, 0, 1, 3}), "overlap"));

  // Two components.
  EXPECT_TRUE(
      contains(buildError({0, 0, 1, 0, 0, 1, 5, 5, 6, 5, 5, 6}, {0, 1, 2, 3, 4, 5}), "more than one component"));

  // Non-manifold vertex: two triangles touching at vertex 0 only (a bow tie).
  EXPECT_TRUE(contains(buildError({0, 0, 1, 0, 1, 1, -1, 0, -1, -1}, {0, 1, 2, 0, 3, 4}), "non-manifold"));

  // A hole: a ring of 8 triangles around a square hole.
  {
    std::vector<double> ring = {0, 0, 3, 0, 3, 3, 0, 3, 1, 1, 2, 1, 2, 2, 1, 2};
    std::vector<uint32_t> tris = {0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
    EXPECT_TRUE(contains(buildError(ring, tris), "hole")) << buildError(ring, tris);
  }
  // A fan winding twice round its centre: locally consistent, boundary not simple.
  {
    std::vector<double> xy2 = {0, 0};
    const int spokes = 7;
    for (int i = 0; i < spokes; ++i) {
      const double a = 4 * M_PI * i / spokes;
      xy2.push_back(std::cos(a) * (1 + 0.1 * i));
      xy2.push_back(std::sin(a) * (1 + 0.1 * i));
    }
    std::vector<uint32_t> tris;
    for (int i = 0; i + 1 < spokes; ++i) tris.insert(tris.end(), {0u, uint32_t(1 + i), uint32_t(2 + i)});
    const std::string e = buildError(xy2, tris);
    EXPECT_TRUE(contains(e, "not a simple polygon")) << e;
  }
  // Closed surface (a tetrahedron's faces projected are not all CCW, so use an octahedron-free case):
  // no boundary is reported for a closed mesh even before orientation when it is consistent: skip.
}

TEST(Triangulation, FlipNeedsAStrictlyConvexQuad) {
  // Square split by diagonal (0, 2): flipping gives (1, 3).
  std::vector<double> xy = {0, 0, 1, 0, 1, 1, 0, 1};
  std::vector<uint32_t> idx = {0, 1, 2, 0, 2, 3};
  Triangulation t;
  ASSERT_TRUE(t.build(xy.data(), 4, idx.data(), 2).ok);
  EXPECT_FALSE(t.flip(0, 1));  // boundary edge
  EXPECT_TRUE(t.flip(0, 2));
  EXPECT_TRUE(t.validate().ok) << t.validate().message;
  EXPECT_TRUE(t.findHalfEdge(1, 3) >= 0 || t.findHalfEdge(3, 1) >= 0);
  // A non-convex quad (dart): the diagonal cannot flip.
  std::vector<double> dart = {0, 0, 2, 0, 0.5, 0.5, 0, 2};
  std::vector<uint32_t> d = {0, 1, 2, 0, 2, 3};
  Triangulation u;
  ASSERT_TRUE(u.build(dart.data(), 4, d.data(), 2).ok);
  EXPECT_FALSE(u.flip(0, 2));
  EXPECT_TRUE(u.validate().ok);
}

TEST(Triangulation, PinsNameBadItems) {
  const Mesh m = grid(3, 3);
  Triangulation t;
  ASSERT_TRUE(t.build(m.xy.data(), m.vertexCount(), m.indices.data(), m.triangleCount()).ok);
  const uint32_t bad[] = {42};
  EXPECT_TRUE(contains(t.pin(bad, 1).message, "42"));
  const uint32_t notEdge[] = {0, 8};
  EXPECT_TRUE(contains(t.pinEdges(notEdge, 1).message, "not an edge"));
  const uint32_t edge[] = {0, 1};
  EXPECT_TRUE(t.pinEdges(edge, 1).ok);
  EXPECT_TRUE(t.isLocked(0) && t.isLocked(1));
}

TEST(Triangulation, RepeatedDownwardHalfEdgeIsAnOverlap) {
  // Both triangles hold 1 -> 0 (the "downward" direction, with no 0 -> 1 to pair with): they lie on
  // the same side of edge (0, 1).
  EXPECT_TRUE(contains(buildError({0, 0, 1, 0, 0.5, -1, 0.5, -2}, {1, 0, 2, 1, 0, 3}), "overlap along edge (0, 1)"));
}

TEST(Triangulation, RefusesANonFiniteHeightOfAUsedVertexOnly) {
  const std::vector<double> xy = {0, 0, 1, 0, 0, 1, 5, 5};
  const std::vector<uint32_t> tri = {0, 1, 2};
  rlod::Triangulation t;
  const rlod::Status bad = t.build(rlod::Coordinates::fromDoubles(xy, {0, NAN, 0, 0}), tri.data(), 1);
  EXPECT_FALSE(bad.ok);
  EXPECT_TRUE(contains(bad.message, "vertex 1 has a non-finite coordinate")) << bad.message;
  // Vertex 3 is used by no triangle: its height is ignored.
  EXPECT_TRUE(t.build(rlod::Coordinates::fromDoubles(xy, {0, 1, 2, INFINITY}), tri.data(), 1).ok);
}
