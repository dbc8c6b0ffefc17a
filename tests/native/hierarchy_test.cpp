// The hierarchy: every level valid (independent validator), depth and size bounds, pins kept,
// Kirkpatrick point location agreeing with brute force, boundary policies.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "build/build_hierarchy.h"
#include "level_validator.h"
#include "restricted_lod_internal.h"
#include "test_meshes.h"

using rlod::Hierarchy;
using rlod::Options;
using rlod::Triangulation;
using rlod::testing::Mesh;

namespace {

struct Built {
  Hierarchy h;
  std::vector<uint32_t> pins, pinEdges;
};

void build(const Mesh& m, const Options& o, Built& out, int pinEvery = 0, int pinEdgeEvery = 0) {
  if (pinEvery)
    for (uint32_t v = 0; v < m.vertexCount(); v += pinEvery) out.pins.push_back(v);
  if (pinEdgeEvery) {
    for (uint32_t tri = 0; tri < m.triangleCount(); tri += pinEdgeEvery) {
      out.pinEdges.push_back(m.indices[3 * tri]);
      out.pinEdges.push_back(m.indices[3 * tri + 1]);
    }
  }
  rlod::HierarchyInput input{rlod::Coordinates::fromDoubles(m.xy, m.z),
                             rlod::ReallocArray<uint32_t>::copyOf(m.indices.data(), m.indices.size()), out.pins,
                             out.pinEdges};
  const rlod::Status s = rlod::buildHierarchy(std::move(input), o, out.h);
  ASSERT_TRUE(s.ok) << s.message;
}

int boundaryCorners(const Mesh& m, bool all) {
  rlod::testing::LevelCheck c{&m.xy, &m.indices, {}, {}, false};
  std::string e;
  auto loop = rlod::testing::detail::boundaryLoop(m.indices, e);
  return all ? static_cast<int>(loop.size()) : static_cast<int>(rlod::testing::detail::corners(m.xy, loop).size());
}

// Validates every level; returns the number of levels.
void validateAll(const Mesh& m, const Built& b, bool keepBoundary) {
  rlod::testing::LevelCheck check{&m.xy, &m.indices, b.pins, b.pinEdges, keepBoundary};
  std::vector<uint32_t> previous, current;
  b.h.level(0, previous);
  ASSERT_EQ(previous.size(), m.indices.size());
  for (int i = 1; i < b.h.levelCount(); ++i) {
    b.h.level(i, current);
    ASSERT_EQ(current.size(), 3u * b.h.levelTriangleCount(i));
    const std::string error = rlod::testing::validateLevel(check, current, &previous);
    ASSERT_EQ(error, "") << "level " << i;
    previous.swap(current);
  }
}

void checkBounds(const Mesh& m, const Built& b, bool keepBoundary, double depthConstant) {
  const double n = m.vertexCount();
  const double mb = static_cast<double>(b.pins.size() + b.pinEdges.size()) + boundaryCorners(m, keepBoundary);
  const int levels = b.h.levelCount();
  EXPECT_LE(levels - 1, depthConstant * std::log2(n / mb) + 2) << "n " << n << " m+b " << mb;
  EXPECT_LE(b.h.nodeCount(), 6 * n);
  EXPECT_LE(b.h.edgeCount(), 24 * n);
  // The coarsest level is O(m + b): a small constant times it.
  EXPECT_LE(b.h.levelVertexCount(levels - 1), 8 * mb + 8);
  std::cout << "[ measured ] n=" << n << " m+b=" << mb << " levels=" << levels
            << " coarsest=" << b.h.levelVertexCount(levels - 1) << " nodes/n=" << b.h.nodeCount() / n
            << " edges/n=" << b.h.edgeCount() / n << "\n";
}

}  // namespace

TEST(Hierarchy, GridRunsToAHandfulOfTriangles) {
  const Mesh m = rlod::testing::grid(65, 65);
  Built b;
  build(m, Options{}, b);
  validateAll(m, b, false);
  checkBounds(m, b, false, 4);
  EXPECT_LE(b.h.levelTriangleCount(b.h.levelCount() - 1), 8u);
}

TEST(Hierarchy, KeepBoundaryKeepsEveryBoundaryVertex) {
  const Mesh m = rlod::testing::grid(40, 30);
  Options o;
  o.keepBoundary = true;
  Built b;
  build(m, o, b);
  validateAll(m, b, true);
  checkBounds(m, b, true, 4);
}

TEST(Hierarchy, RandomDelaunayWithPinsAndPinnedEdges) {
  for (uint32_t seed = 1; seed <= 3; ++seed) {
    const Mesh m = rlod::testing::randomDelaunay(60, 50, seed);
    Built b;
    build(m, Options{}, b, 100, 500);
    validateAll(m, b, false);
    checkBounds(m, b, false, 4);
  }
}

TEST(Hierarchy, FlippedHighDegreeTriangulationsAndErrorPriority) {
  const Mesh m = rlod::testing::randomlyFlipped(rlod::testing::randomDelaunay(40, 40, 9), 30000, 9);
  for (auto priority : {rlod::Priority::kIndex, rlod::Priority::kError}) {
    Options o;
    o.priority = priority;
    o.stopFraction = 0;
    Built b;
    build(m, o, b, 50);
    validateAll(m, b, false);
    checkBounds(m, b, false, 6);
    const auto& errors = b.h.levelMaxErrors();
    ASSERT_EQ(static_cast<int>(errors.size()), b.h.levelCount());
    EXPECT_EQ(errors[0], 0.0);
    EXPECT_GT(errors.back(), 0.0);
  }
}

TEST(Hierarchy, LargeRandomDelaunayWithOnePercentPinned) {
  const Mesh m = rlod::testing::randomDelaunay(317, 317, 4);  // ~10^5 vertices
  Built b;
  build(m, Options{}, b, 100);
  validateAll(m, b, false);
  checkBounds(m, b, false, 4);
}

void checkLocate(const Mesh& m, const Built& b) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(-1, 30), uy(-1, 25);
  std::vector<uint32_t> level;
  for (int i = 0; i < b.h.levelCount(); ++i) {
    b.h.level(i, level);
    for (int q = 0; q < 300; ++q) {
      const double x = ux(rng), y = uy(rng);
      bool inside = false;
      for (size_t t = 0; t < level.size() && !inside; t += 3) {
        bool in = true;
        for (int e = 0; e < 3 && in; ++e) {
          const uint32_t a = level[t + e], c = level[t + (e + 1) % 3];
          in = rlod::orient2d(m.xy[2 * a], m.xy[2 * a + 1], m.xy[2 * c], m.xy[2 * c + 1], x, y) >= 0;
        }
        inside = in;
      }
      uint32_t c[3];
      const bool found = b.h.locate(x, y, i, c);
      ASSERT_EQ(found, inside) << "level " << i << " point " << x << "," << y;
      if (!found) continue;
      // The located triangle is one of level i's (up to rotation) and contains the point.
      bool inLevel = false;
      for (size_t t = 0; t < level.size() && !inLevel; t += 3)
        for (int r = 0; r < 3 && !inLevel; ++r)
          inLevel = level[t + r] == c[0] && level[t + (r + 1) % 3] == c[1] && level[t + (r + 2) % 3] == c[2];
      EXPECT_TRUE(inLevel) << "level " << i;
      for (int e = 0; e < 3; ++e)
        EXPECT_GE(rlod::orient2d(m.xy[2 * c[e]], m.xy[2 * c[e] + 1], m.xy[2 * c[(e + 1) % 3]],
                                 m.xy[2 * c[(e + 1) % 3] + 1], x, y),
                  0);
    }
  }
}

TEST(Hierarchy, LocateAgreesWithBruteForce) {
  const Mesh m = rlod::testing::randomDelaunay(30, 25, 3);
  Built b;
  build(m, Options{}, b);
  checkLocate(m, b);
}

TEST(Hierarchy, LocateStartsRightInALargeCoarsestLevel) {
  // A kept boundary, and an early stop, leave hundreds of coarsest triangles (long thin ones along
  // the boundary among them): locate() finds its start through a grid over them.
  const Mesh m = rlod::testing::randomDelaunay(30, 25, 5);
  Options kept;
  kept.keepBoundary = true;
  Built b;
  build(m, kept, b);
  ASSERT_GT(b.h.levelTriangleCount(b.h.levelCount() - 1), 100u);
  checkLocate(m, b);
  Options early;
  early.maxLevels = 2;
  Built c;
  build(m, early, c);
  checkLocate(m, c);
}

TEST(Hierarchy, StopsOnOptions) {
  const Mesh m = rlod::testing::grid(33, 33);
  Options o;
  o.maxLevels = 3;
  Built b;
  build(m, o, b);
  EXPECT_EQ(b.h.levelCount(), 3);
  Options p;
  p.minVertices = 200;
  Built c;
  build(m, p, c);
  EXPECT_LE(c.h.levelVertexCount(c.h.levelCount() - 2), 1089u);
  EXPECT_GT(c.h.levelVertexCount(c.h.levelCount() - 2), 200u);
}

TEST(Rounds, EveryRoundValidForBothPrioritiesOnANoisyTerrain) {
  // Regression: a plan kept between selection and contraction must be the chosen vertex's own (a
  // stale plan once cut holes in levels under priority 'error' on large terrains).
  Mesh m = rlod::testing::grid(400, 400);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> noise(0, 30);
  for (double& z : m.z) z += noise(rng);
  for (auto priority : {rlod::Priority::kIndex, rlod::Priority::kError}) {
    Triangulation t;
    ASSERT_TRUE(t.build(rlod::Coordinates::fromDoubles(m.xy, m.z), m.indices.data(), m.triangleCount()).ok);
    rlod::TriangulationRounds runner(t);
    Options o;
    o.priority = priority;
    std::vector<uint32_t> chosen;
    std::vector<rlod::Contraction> done;
    for (int round = 0; round < 200; ++round) {
      runner.select(o, &chosen);
      if (chosen.empty()) break;
      const uint32_t before = t.vertexCount();
      runner.contract(done);
      ASSERT_EQ(done.size(), chosen.size());
      ASSERT_EQ(t.vertexCount(), before - chosen.size());
      const rlod::Status s = t.validate();
      ASSERT_TRUE(s.ok) << "round " << round << ": " << s.message;
    }
    EXPECT_LE(t.vertexCount(), 8u);
  }
}

namespace {

// The largest |z - level surface| over the input vertices, by brute force over the level's triangles.
double bruteForceError(const Mesh& m, const std::vector<uint32_t>& level) {
  double worst = 0;
  for (uint32_t p = 0; p < m.vertexCount(); ++p) {
    const double x = m.xy[2 * p], y = m.xy[2 * p + 1];
    for (size_t t = 0; t < level.size(); t += 3) {
      const uint32_t a = level[t], b = level[t + 1], c = level[t + 2];
      auto o = [&](uint32_t u, uint32_t v) {
        return rlod::orient2d(m.xy[2 * u], m.xy[2 * u + 1], m.xy[2 * v], m.xy[2 * v + 1], x, y);
      };
      if (o(a, b) < 0 || o(b, c) < 0 || o(c, a) < 0) continue;
      const double area = o(a, b) + o(b, c) + o(c, a);
      const double z = (o(b, c) * m.z[a] + o(c, a) * m.z[b] + o(a, b) * m.z[c]) / area;
      worst = std::max(worst, std::fabs(z - m.z[p]));
      break;
    }
  }
  return worst;
}

}  // namespace

TEST(Hierarchy, ErrorPriorityMeasuresEveryLevelExactly) {
  Mesh m = rlod::testing::randomDelaunay(30, 30, 8);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-2, 2);
  for (uint32_t v = 0; v < m.vertexCount(); ++v)
    m.z[v] = 20 * std::sin(0.3 * m.xy[2 * v]) * std::cos(0.2 * m.xy[2 * v + 1]) + noise(rng);
  Built b;
  build(m, Options{}, b, 40);  // priority 'error' is the default
  validateAll(m, b, false);
  const std::vector<double>& errors = b.h.levelMaxErrors();
  ASSERT_EQ(static_cast<int>(errors.size()), b.h.levelCount());
  std::vector<uint32_t> level;
  for (int i = 0; i < b.h.levelCount(); ++i) {
    b.h.level(i, level);
    const double measured = bruteForceError(m, level);
    // Stored as floats rounded up: never below the true error, and within float precision of it.
    EXPECT_GE(errors[i], measured - 1e-9) << "level " << i;
    EXPECT_LE(errors[i], measured * (1 + 1e-6) + 1e-9) << "level " << i;
  }
  // Each round removes at most the round fraction of its level (rounded up).
  for (int i = 1; i < b.h.levelCount(); ++i)
    EXPECT_LE(b.h.levelVertexCount(i - 1) - b.h.levelVertexCount(i),
              static_cast<uint32_t>(std::ceil(Options{}.roundFraction * b.h.levelVertexCount(i - 1))));
  // Levels by error and by budget.
  const int last = b.h.levelCount() - 1;
  EXPECT_EQ(b.h.levelForError(-1), 0);
  EXPECT_EQ(b.h.levelForError(1e30), last);
  for (int i = 0; i <= last; ++i) {
    const int chosen = b.h.levelForError(errors[i]);
    EXPECT_GE(chosen, i);
    EXPECT_LE(errors[chosen], errors[i]);
    for (int j = chosen + 1; j <= last; ++j) EXPECT_GT(errors[j], errors[i]);
    const uint32_t budget = b.h.levelTriangleCount(i);
    EXPECT_EQ(b.h.levelForTriangles(budget), i);
    // One triangle fewer than the finer level holds: this level is the finest that fits.
    if (i > 0) {
      EXPECT_EQ(b.h.levelForTriangles(b.h.levelTriangleCount(i - 1) - 1), i);
    }
  }
  EXPECT_EQ(b.h.levelForTriangles(0), 0);  // none has so few: level 0
}

TEST(Hierarchy, DepthStaysWithinTheBudgetOnAMeshThatIsMostlyBoundary) {
  // A 300 x 3 strip: 600 of its 900 vertices are on the boundary, so the budget 8 log2(n / b) + 8
  // is about 12 levels, while rounds of a fifth would need about 30 to reach a handful of vertices.
  const Mesh m = rlod::testing::grid(300, 3);
  for (auto priority : {rlod::Priority::kError, rlod::Priority::kIndex}) {
    Options o;
    o.priority = priority;
    Built b;
    build(m, o, b);
    validateAll(m, b, false);
    const double budget = 8 * std::log2(900.0 / 600.0) + 8;
    EXPECT_LE(b.h.levelCount(), budget) << "priority " << static_cast<int>(priority);
    EXPECT_LT(b.h.levelVertexCount(b.h.levelCount() - 1), 900u);
  }
}
