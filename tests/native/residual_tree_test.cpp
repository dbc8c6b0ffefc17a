// The residual tree (residual_tree.h): its branch-and-bound maximum and count over a triangle equal a
// brute-force scan of every sample, bit for bit, on random, near-collinear and adversarial samples
// (on edges and corners, steep slopes, spikes); and rounds whose carried error switches to the tree
// (CarriedError::switchToIndex) build the very levels, errors and prices the lists build.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "base/coordinates.h"
#include "errors/residual_tree.h"
#include "geometry/predicates.h"
#include "rounds/planar_mode.h"
#include "rounds/rounds.h"
#include "test_meshes.h"

using rlod::Coordinates;
using rlod::ResidualTree;

namespace {

// A closed triangle whose edges count their samples or not, measured against a plane.
struct TestRegion {
  const Coordinates& xyz;
  const ResidualTree& tree;
  double c[6];
  bool ownsEdge[3];
  ResidualTree::Plane plane;

  bool owns(double x, double y) const {
    double o[3];
    for (int k = 0; k < 3; ++k)
      o[k] = rlod::orient2d(c[2 * k], c[2 * k + 1], c[2 * ((k + 1) % 3)], c[2 * ((k + 1) % 3) + 1], x, y);
    if (o[0] < 0 || o[1] < 0 || o[2] < 0) return false;
    const int zeros = (o[0] == 0) + (o[1] == 0) + (o[2] == 0);
    if (zeros == 0) return true;
    if (zeros >= 2) return false;
    return ownsEdge[o[0] == 0 ? 0 : o[1] == 0 ? 1 : 2];
  }
  double measure(uint32_t v) const {
    return std::fabs(xyz.z(v) - plane.bz - plane.gx * (xyz.x(v) - plane.bx) - plane.gy * (xyz.y(v) - plane.by));
  }
  // The tree's side.
  bool meets(const ResidualTree::Node& n) const {
    return !(n.x1 < std::min(c[0], std::min(c[2], c[4])) || n.x0 > std::max(c[0], std::max(c[2], c[4])) ||
             n.y1 < std::min(c[1], std::min(c[3], c[5])) || n.y0 > std::max(c[1], std::max(c[3], c[5])));
  }
  int classify(const ResidualTree::Node& n) const {
    const double xs[4] = {n.x0, n.x1, n.x1, n.x0}, ys[4] = {n.y0, n.y0, n.y1, n.y1};
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
      int negative = 0, positive = 0;
      for (int i = 0; i < 4; ++i) {
        const double o =
            rlod::orient2d(c[2 * k], c[2 * k + 1], c[2 * ((k + 1) % 3)], c[2 * ((k + 1) % 3) + 1], xs[i], ys[i]);
        negative += o<0, positive += o> 0;
      }
      if (negative == 4) return ResidualTree::kOutside;
      if (positive != 4) inside = false;
    }
    return inside ? 0 : ResidualTree::kMixed;
  }
  double bound(const ResidualTree::Node& n, int, double known) const {
    return tree.planeBoundIn(n, plane, c, 0, known);
  }
  double error(uint32_t v, int part) const {
    if (part < 0 && !owns(xyz.x(v), xyz.y(v))) return -1;
    return measure(v);
  }
};

struct Samples {
  std::vector<double> xy, z;
};

void checkAgainstScan(const Samples& s, std::mt19937& rng, int queries, const char* what) {
  const Coordinates xyz = Coordinates::fromDoubles(s.xy, s.z);
  std::vector<uint32_t> all(s.z.size());
  for (uint32_t v = 0; v < all.size(); ++v) all[v] = v;
  const ResidualTree tree(xyz, all);
  std::uniform_int_distribution<uint32_t> pick(0, static_cast<uint32_t>(all.size() - 1));
  std::uniform_real_distribution<double> slope(-3, 3), coin(0, 1);
  for (int q = 0; q < queries; ++q) {
    // Corners at samples (so that samples fall exactly on edges and corners), counter-clockwise.
    uint32_t a = pick(rng), b = pick(rng), c = pick(rng);
    double o = rlod::orient2d(xyz.x(a), xyz.y(a), xyz.x(b), xyz.y(b), xyz.x(c), xyz.y(c));
    if (o == 0) continue;
    if (o < 0) std::swap(b, c);
    TestRegion r{xyz,
                 tree,
                 {xyz.x(a), xyz.y(a), xyz.x(b), xyz.y(b), xyz.x(c), xyz.y(c)},
                 {coin(rng) < 0.5, coin(rng) < 0.5, coin(rng) < 0.5},
                 {}};
    r.plane = {xyz.x(a), xyz.y(a), xyz.z(a), slope(rng), slope(rng), false};
    double worst = -1;
    uint32_t count = 0, at = 0xFFFFFFFFu;
    for (uint32_t v : all) {
      if (!r.owns(xyz.x(v), xyz.y(v))) continue;
      ++count;
      worst = std::max(worst, r.measure(v));
    }
    const double found = tree.maxError(r, -1, std::numeric_limits<double>::infinity(), &at);
    EXPECT_EQ(found, worst) << what << " query " << q;
    if (count > 0) {
      EXPECT_EQ(r.measure(at), worst) << what << " query " << q;
    }
    EXPECT_EQ(tree.countUpTo(r, 2), std::min<uint32_t>(count, 2)) << what << " query " << q;
    EXPECT_EQ(tree.countUpTo(r, 255), std::min<uint32_t>(count, 255)) << what << " query " << q;
    // Stopping at a bound: some value at least the bound when the maximum reaches it, else the maximum.
    if (worst > 0) {
      const double stop = worst * 0.5;
      EXPECT_GE(tree.maxError(r, -1, stop), stop) << what;
      EXPECT_EQ(tree.maxError(r, -1, worst * 2), worst) << what;
    }
  }
}

}  // namespace

TEST(ResidualTree, MaximumAndCountEqualAScanOnRandomSamples) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 100), h(-50, 50);
  Samples s;
  for (int i = 0; i < 3000; ++i) s.xy.push_back(u(rng)), s.xy.push_back(u(rng)), s.z.push_back(h(rng));
  checkAgainstScan(s, rng, 400, "random");
}

TEST(ResidualTree, MaximumAndCountEqualAScanOnAGridWithSlopesAndSpikes) {
  // Grid samples lie exactly on many edges and at corners of triangles with grid corners.
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> noise(-0.5, 0.5), spike(0, 1);
  Samples s;
  const int n = 61;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      s.xy.push_back(15.0 * x), s.xy.push_back(15.0 * y);
      double z = 3.0 * x - 7.0 * y + noise(rng);  // a steep slope
      if (spike(rng) < 0.003) z += 400;           // and rare spikes
      s.z.push_back(z);
    }
  checkAgainstScan(s, rng, 600, "grid");
}

TEST(ResidualTree, MaximumAndCountEqualAScanOnNearCollinearSamples) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> t(0, 1000), wobble(-1e-9, 1e-9), h(0, 10);
  Samples s;
  for (int i = 0; i < 2000; ++i) {
    const double a = t(rng);
    s.xy.push_back(a), s.xy.push_back(0.5 * a + (i % 3 == 0 ? 0 : wobble(rng)));
    s.z.push_back(h(rng));
  }
  for (int i = 0; i < 200; ++i) s.xy.push_back(t(rng)), s.xy.push_back(t(rng) - 500), s.z.push_back(h(rng));
  checkAgainstScan(s, rng, 600, "near-collinear");
}

TEST(ResidualTree, FlatPlanesAreNeverPruned) {
  std::mt19937 rng(4);
  Samples s;
  for (int i = 0; i < 500; ++i) s.xy.push_back(i % 25), s.xy.push_back(i / 25), s.z.push_back(i % 7);
  const Coordinates xyz = Coordinates::fromDoubles(s.xy, s.z);
  std::vector<uint32_t> all(s.z.size());
  for (uint32_t v = 0; v < all.size(); ++v) all[v] = v;
  const ResidualTree tree(xyz, all);
  const ResidualTree::Plane flat{0, 0, 0, 0, 0, true};
  EXPECT_EQ(tree.planeBound(tree.node(0), flat), std::numeric_limits<double>::infinity());
}

namespace {

// Rounds by error on `m`, with the carried error's lists, or priced through the tree from the first
// round on (and dealing through it from 1/dropFrom of the vertices): every level's triangles,
// error and the chosen vertices' prices must agree bit for bit.
void expectSameRounds(const rlod::testing::Mesh& m, bool keepBoundary, uint32_t dropFrom) {
  rlod::Triangulation a, b;
  ASSERT_TRUE(a.build(Coordinates::fromDoubles(m.xy, m.z), m.indices.data(), m.triangleCount()).ok);
  ASSERT_TRUE(b.build(Coordinates::fromDoubles(m.xy, m.z), m.indices.data(), m.triangleCount()).ok);
  rlod::Options o;
  o.priority = rlod::Priority::kError;
  o.keepBoundary = keepBoundary;
  rlod::Rounds<rlod::PlanarMode> lists(a, o), indexed(b, o);
  indexed.allowIndex(1, dropFrom);
  std::vector<uint32_t> steps, la, lb;
  bool switched = false;
  for (int round = 0; round < 300; ++round) {
    const uint32_t ca = lists.select(o), cb = indexed.select(o);
    ASSERT_EQ(ca, cb) << "round " << round;
    if (ca == 0) break;
    for (size_t i = 0; i < ca; ++i) {
      ASSERT_EQ(lists.chosen()[i].vertex, indexed.chosen()[i].vertex) << "round " << round;
      ASSERT_EQ(lists.price(lists.chosen()[i].vertex), indexed.price(indexed.chosen()[i].vertex)) << "round " << round;
    }
    lists.contract(nullptr, steps);
    indexed.contract(nullptr, steps);
    switched |= indexed.mode().indexed();
    ASSERT_TRUE(b.validate().ok) << "round " << round;
    a.indices(la);
    b.indices(lb);
    ASSERT_EQ(la, lb) << "round " << round;
    ASSERT_EQ(lists.levelMaxError(), indexed.levelMaxError()) << "round " << round;
    if (round % 3 == 2) lists.compact(), indexed.compact();
  }
  EXPECT_TRUE(switched);
  if (dropFrom == 1) {
    EXPECT_TRUE(indexed.mode().listsDropped());
  }
  EXPECT_FALSE(lists.mode().indexed());
}

rlod::testing::Mesh noisy(rlod::testing::Mesh m, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-5, 5);
  m.z.resize(m.vertexCount());
  for (uint32_t v = 0; v < m.vertexCount(); ++v)
    m.z[v] = 30 * std::sin(m.xy[2 * v] * 0.2) + 0.3 * m.xy[2 * v + 1] + noise(rng);
  return m;
}

}  // namespace

TEST(ResidualTree, IndexedRoundsBuildTheListsLevelsOnAGrid) {
  for (uint32_t dropFrom : {1u, 4u, rlod::PlanarMode::kNever}) {
    expectSameRounds(noisy(rlod::testing::grid(41, 37), 11), true, dropFrom);
    expectSameRounds(noisy(rlod::testing::grid(33, 33, 1, 1, true), 12), false, dropFrom);
  }
}

TEST(ResidualTree, IndexedRoundsBuildTheListsLevelsOnDelaunayTerrains) {
  for (uint32_t dropFrom : {1u, 4u, rlod::PlanarMode::kNever}) {
    expectSameRounds(noisy(rlod::testing::randomDelaunay(35, 35, 13), 14), true, dropFrom);
    expectSameRounds(noisy(rlod::testing::randomlyFlipped(rlod::testing::randomDelaunay(30, 30, 15), 2000, 16), 17),
                     false, dropFrom);
  }
}

TEST(ResidualTree, IndexedRoundsBuildTheListsLevelsOnQuantizedHeights) {
  // Integer heights on a grid: many ties, and samples exactly on the planes.
  rlod::testing::Mesh m = rlod::testing::grid(40, 40);
  std::mt19937 rng(18);
  std::uniform_int_distribution<int> step(0, 3);
  m.z.resize(m.vertexCount());
  for (uint32_t v = 0; v < m.vertexCount(); ++v) m.z[v] = std::floor(m.xy[2 * v] / 4) + step(rng);
  expectSameRounds(m, false, 1);
  expectSameRounds(m, false, 8);
}
