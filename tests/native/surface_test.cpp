// Surface mode in the core: real meshes, random closed meshes and defects; every level passes the
// independent validator (surface_validator.h) and the error bound holds by brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "build/build_hierarchy.h"
#include "contraction/surface_planner.h"
#include "mesh/triangulation.h"
#include "obj_loader.h"
#include "rounds/rounds.h"
#include "rounds/surface_mode.h"
#include "surface_validator.h"

namespace rlod {
namespace {

using testing::ObjMesh;

std::string fixture(const std::string& name) {
  const std::string here = __FILE__;
  return here.substr(0, here.rfind('/')) + "/../../fixtures/" + name;
}

// A jittered UV sphere (poles as fans), radius about 1 round `centre`.
ObjMesh sphere(int rows, int columns, uint32_t seed, double cx = 0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.03, 0.03);
  ObjMesh m;
  m.positions = {cx, 0, 1};
  for (int r = 1; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const double theta = M_PI * r / rows, phi = 2 * M_PI * c / columns, radius = 1 + jitter(rng);
      m.positions.insert(m.positions.end(), {cx + radius * std::sin(theta) * std::cos(phi),
                                             radius * std::sin(theta) * std::sin(phi), radius * std::cos(theta)});
    }
  m.positions.insert(m.positions.end(), {cx, 0, -1});
  auto id = [&](int r, int c) { return static_cast<uint32_t>(1 + (r - 1) * columns + c % columns); };
  const uint32_t south = 1 + (rows - 1) * columns;
  for (int c = 0; c < columns; ++c) {
    m.indices.insert(m.indices.end(), {0, id(1, c), id(1, c + 1), south, id(rows - 1, c + 1), id(rows - 1, c)});
    for (int r = 1; r + 1 < rows; ++r)
      m.indices.insert(m.indices.end(),
                       {id(r, c), id(r + 1, c), id(r + 1, c + 1), id(r, c), id(r + 1, c + 1), id(r, c + 1)});
  }
  return m;
}

void build(const ObjMesh& m, Options o, Hierarchy& h, Status& status, std::vector<uint32_t> pinned = {},
           std::vector<uint32_t> pinnedEdges = {}) {
  HierarchyInput in = HierarchyInput::fromBuffers(m.positions.data(), m.vertexCount(), 3, m.indices.data(),
                                                  static_cast<uint32_t>(m.indices.size() / 3));
  in.pinned = pinned;
  in.pinnedEdges = pinnedEdges;
  status = buildHierarchy(std::move(in), o, h);
}

void expectAllLevelsValid(const ObjMesh& m, const Hierarchy& h, const std::vector<uint32_t>& pinned = {},
                          const std::vector<uint32_t>& pinnedEdges = {}) {
  const testing::SurfaceSummary input = testing::summarizeSurface(m.positions, m.indices);
  std::vector<uint32_t> level;
  for (int i = 1; i < h.levelCount(); ++i) {
    h.level(i, level);
    ASSERT_EQ(level.size(), 3u * h.levelTriangleCount(i));
    const std::string error = testing::checkSurfaceLevel(m.positions, input, level, pinned, pinnedEdges);
    ASSERT_EQ(error, "") << "level " << i;
  }
}

TEST(Surface, BunnyEveryLevelValidAndCoarse) {
  const ObjMesh bunny = testing::readObj(fixture("stanford-bunny.obj"));
  ASSERT_GT(bunny.indices.size(), 0u);
  Hierarchy h;
  Status s;
  build(bunny, Options{}, h, s);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_TRUE(h.isSurface());
  expectAllLevelsValid(bunny, h);
  EXPECT_LT(h.levelTriangleCount(h.levelCount() - 1), bunny.indices.size() / 3 / 50);
}

// A scan's noise crumples the coarse levels: stars with sectors that face away from their mean
// normal. Seen along a direction every sector faces, they still contract, and the
// hierarchy gets as coarse as the clean bunny's (seen only along the mean normal, it stopped at
// 1.4% of the triangles, its last levels at about twice meshoptimizer's error).
TEST(Surface, NoisyScanGetsAsCoarseAsACleanOne) {
  ObjMesh bunny = testing::readObj(fixture("stanford-bunny.obj"));
  ASSERT_GT(bunny.indices.size(), 0u);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-0.0004, 0.0004);  // 0.16% of the diagonal
  for (double& p : bunny.positions) p += noise(rng);
  Hierarchy h;
  Status s;
  build(bunny, Options{}, h, s);
  ASSERT_TRUE(s.ok) << s.message;
  expectAllLevelsValid(bunny, h);
  EXPECT_LT(h.levelTriangleCount(h.levelCount() - 1), bunny.indices.size() / 3 / 100);
}

TEST(Surface, RandomClosedMeshesWithPinsAndKSteps) {
  for (uint32_t seed = 1; seed <= 6; ++seed) {
    const ObjMesh m = sphere(8 + seed, 9 + 2 * seed, seed);
    std::mt19937 rng(seed);
    std::vector<uint32_t> pinned = {static_cast<uint32_t>(rng() % m.vertexCount())};
    std::vector<uint32_t> edge = {m.indices[3 * seed], m.indices[3 * seed + 1]};
    Options o;
    o.maxSteps = 1 + seed % 3;
    o.priority = seed % 2 ? Priority::kError : Priority::kIndex;
    o.maxDegree = 6 + seed % 4;
    Hierarchy h;
    Status s;
    build(m, o, h, s, pinned, edge);
    ASSERT_TRUE(s.ok) << s.message;
    expectAllLevelsValid(m, h, pinned, edge);
    EXPECT_GT(h.levelCount(), 3) << "seed " << seed;
  }
}

// Exactly (up to rounding): the distance to the plane when the foot falls inside, else to the
// nearest edge.
double distanceToTriangle(const std::vector<double>& p, uint32_t v, uint32_t a, uint32_t b, uint32_t c) {
  using V = std::array<double, 3>;
  auto at = [&](uint32_t i) { return V{p[3 * i], p[3 * i + 1], p[3 * i + 2]}; };
  auto sub = [](V x, V y) { return V{x[0] - y[0], x[1] - y[1], x[2] - y[2]}; };
  auto dot = [](V x, V y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  auto cross = [](V x, V y) {
    return V{x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
  };
  auto segment = [&](V q, V s, V e) {
    const V d = sub(e, s);
    const double t = std::clamp(dot(sub(q, s), d) / dot(d, d), 0.0, 1.0);
    const V r = sub(q, V{s[0] + t * d[0], s[1] + t * d[1], s[2] + t * d[2]});
    return std::sqrt(dot(r, r));
  };
  const V q = at(v), A = at(a), B = at(b), C = at(c);
  const V n = cross(sub(B, A), sub(C, A));
  const bool inside = dot(cross(sub(B, A), sub(q, A)), n) >= 0 && dot(cross(sub(C, B), sub(q, B)), n) >= 0 &&
                      dot(cross(sub(A, C), sub(q, C)), n) >= 0;
  if (inside) return std::fabs(dot(sub(q, A), n)) / std::sqrt(dot(n, n));
  return std::min(segment(q, A, B), std::min(segment(q, B, C), segment(q, C, A)));
}

TEST(Surface, ErrorBoundHoldsByBruteForce) {
  const ObjMesh m = sphere(9, 12, 42);
  Hierarchy h;
  Status s;
  build(m, Options{}, h, s);
  ASSERT_TRUE(s.ok) << s.message;
  const std::vector<double>& bound = h.levelMaxErrors();
  std::vector<uint32_t> level;
  for (int i = 1; i < h.levelCount(); i += 2) {
    h.level(i, level);
    double worst = 0;
    for (uint32_t v = 0; v < m.vertexCount(); ++v) {
      double nearest = INFINITY;
      for (size_t t = 0; t < level.size(); t += 3)
        nearest = std::min(nearest, distanceToTriangle(m.positions, v, level[t], level[t + 1], level[t + 2]));
      worst = std::max(worst, nearest);
    }
    EXPECT_LE(worst, bound[i] * (1 + 1e-9) + 1e-12) << "level " << i;
    EXPECT_GT(worst, 0) << "level " << i;
    // The bound is each input vertex's distance to the triangle that holds it, not a sum along
    // chains of contractions: close to the true distance.
    EXPECT_GE(worst, 0.75 * bound[i]) << "level " << i;
  }
}

// The largest distance from any vertex of the input's triangles to a level, by brute force.
double measuredDistance(const ObjMesh& m, const std::vector<uint32_t>& level) {
  std::vector<bool> used(m.vertexCount());
  for (uint32_t v : m.indices) used[v] = true;
  double worst = 0;
  for (uint32_t v = 0; v < m.vertexCount(); ++v) {
    if (!used[v]) continue;
    double nearest = INFINITY;
    for (size_t t = 0; t < level.size(); t += 3)
      nearest = std::min(nearest, distanceToTriangle(m.positions, v, level[t], level[t + 1], level[t + 2]));
    worst = std::max(worst, nearest);
  }
  return worst;
}

// The sphere with the defects real files carry: a triangle repeated with the opposite winding, a
// second sphere glued at one vertex, a zero-area sliver on an edge, a separate small component.
ObjMesh messySphere(uint32_t seed) {
  ObjMesh m = sphere(12, 16, seed);
  m.indices.insert(m.indices.end(), {m.indices[90], m.indices[92], m.indices[91]});
  const ObjMesh glued = sphere(7, 8, seed + 1, 2.0);
  uint32_t offset = m.vertexCount();
  m.positions.insert(m.positions.end(), glued.positions.begin(), glued.positions.end());
  for (uint32_t v : glued.indices) m.indices.push_back(v == 0 ? 0 : v + offset);
  const uint32_t a = m.indices[300], b = m.indices[301];
  m.positions.insert(m.positions.end(), {m.positions[3 * a], m.positions[3 * a + 1], m.positions[3 * a + 2]});
  m.indices.insert(m.indices.end(), {b, a, m.vertexCount() - 1});
  const ObjMesh apart = sphere(6, 7, seed + 2, -3.0);
  offset = m.vertexCount();
  m.positions.insert(m.positions.end(), apart.positions.begin(), apart.positions.end());
  for (uint32_t v : apart.indices) m.indices.push_back(v + offset);
  return m;
}

// stats.maxError is a bound at every level, messy inputs and crumpled ones included, and near the
// truth: each vertex's distance to the triangle that holds it.
TEST(Surface, ErrorBoundHoldsOnMessyAndCrumpledMeshes) {
  ObjMesh spiky = sphere(14, 18, 5);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> spike(0.6, 1.5);
  for (uint32_t v = 3; v < spiky.vertexCount(); v += 7)
    for (int k = 0; k < 3; ++k) spiky.positions[3 * v + k] *= spike(rng);
  const ObjMesh messy = messySphere(9);
  for (const ObjMesh* mesh : std::vector<const ObjMesh*>{&messy, &spiky}) {
    const ObjMesh& m = *mesh;
    Hierarchy h;
    Status s;
    build(m, Options{}, h, s);
    ASSERT_TRUE(s.ok) << s.message;
    expectAllLevelsValid(m, h);
    const std::vector<double>& bound = h.levelMaxErrors();
    std::vector<uint32_t> level;
    for (int i = 1; i < h.levelCount(); ++i) {
      h.level(i, level);
      const double worst = measuredDistance(m, level);
      EXPECT_LE(worst, bound[i] * (1 + 1e-9) + 1e-12) << "level " << i;
      // Kept in order (a level's bound is never below the one before), it may trail a level whose
      // worst vertex came nearer the surface; an inward spike lies nearer another part of the
      // level than the triangle that holds it, so the spiky sphere's bound is looser.
      if (mesh == &messy) {
        EXPECT_GE(worst, 0.4 * bound[i]) << "level " << i;
      }
    }
  }
}

// A star that folds in every view (a spike of a raw scan) is contracted by a fan that does not
// fold: such a mesh gets as coarse as a smooth one, where refusing would keep every spike.
TEST(Surface, CrumpledStarsContract) {
  ObjMesh m = sphere(30, 40, 11);
  for (uint32_t v = 5; v < m.vertexCount(); v += 9)
    for (int k = 0; k < 3; ++k) m.positions[3 * v + k] *= (v % 2 ? 1.6 : 0.4);
  Hierarchy h;
  Status s;
  build(m, Options{}, h, s);
  ASSERT_TRUE(s.ok) << s.message;
  expectAllLevelsValid(m, h);
  EXPECT_LT(h.levelTriangleCount(h.levelCount() - 1), m.indices.size() / 3 / 50);
}

// A surface of revolution closed by two fans: rings of `sides` points, each at a (radius,
// height), bottom first; a centre below the first ring at height zBottom and one above the last at
// zTop (a cone's apex, or a cylinder's top cap), in that order after the rings.
ObjMesh capped(int sides, const std::vector<std::pair<double, double>>& rings, double zBottom, double zTop) {
  ObjMesh m;
  for (const auto& [r, z] : rings)
    for (int i = 0; i < sides; ++i) {
      const double a = 2 * M_PI * i / sides;
      m.positions.insert(m.positions.end(), {r * std::cos(a), r * std::sin(a), z});
    }
  m.positions.insert(m.positions.end(), {0, 0, zBottom, 0, 0, zTop});
  const int last = static_cast<int>(rings.size()) - 1;
  const uint32_t bottom = static_cast<uint32_t>(rings.size() * sides), top = bottom + 1;
  auto id = [&](int k, int i) { return static_cast<uint32_t>(k * sides + i % sides); };
  for (int k = 0; k < last; ++k)
    for (int i = 0; i < sides; ++i)
      m.indices.insert(m.indices.end(),
                       {id(k, i), id(k, i + 1), id(k + 1, i + 1), id(k, i), id(k + 1, i + 1), id(k + 1, i)});
  for (int i = 0; i < sides; ++i)
    m.indices.insert(m.indices.end(), {bottom, id(0, i + 1), id(0, i), top, id(last, i), id(last, i + 1)});
  return m;
}

// A cone of 40 sides and 4 rings up to its apex. Once the free contractions have flattened its
// side and cap, every rim vertex is a crease vertex, many of them ears of the cap (three
// neighbours).
ObjMesh cone() {
  std::vector<std::pair<double, double>> rings;
  for (int k = 0; k < 4; ++k) rings.emplace_back(1.0 - k / 4.0, 1.5 * k / 4);
  return capped(40, rings, 0, 1.5);
}

// A crease vertex of a coarse cone: two large sectors on the side, two small ones on the cap, their
// normals 124 degrees apart. A direction both face exists, and the view must find it: normalised
// after every step, the steps swung between the side and the cap for good, the star counted as
// folded, and no rim vertex next to such a cap fan ever moved (the cone ended at 15% of its
// diagonal where meshoptimizer is at 1.6%).
TEST(Surface, CreaseStarIsSeenFromADirectionEverySectorFaces) {
  const std::vector<double> xyz = {3.9690680503845215, -2.056845188140869,  1.0519274473190308,   // centre
                                   2.277550458908081,  -2.6663265228271484, 0.9203941822052002,   // apex
                                   4.007164001464844,  -2.1582789421081543, 0.938423216342926,    // rim
                                   4.030608177185059,  -2.325073480606079,  0.6747626662254333,   // rim
                                   3.9144973754882812, -1.946624755859375,  1.1493791341781616};  // rim
  const std::vector<uint32_t> indices = {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1};
  std::vector<double> xy, z;
  for (size_t i = 0; i < xyz.size(); i += 3) xy.insert(xy.end(), {xyz[i], xyz[i + 1]}), z.push_back(xyz[i + 2]);
  Triangulation t;
  SurfaceRepairs repairs;
  ASSERT_TRUE(t.buildSurface(Coordinates::fromDoubles(xy, z), indices.data(), 4, repairs).ok);
  Star star;
  t.star(0, star);
  ASSERT_TRUE(star.closed);
  SurfacePlanner planner;
  ASSERT_TRUE(planner.load(t, star, Options{}.maxNormalTurn));
  EXPECT_FALSE(planner.crumpled());
}

// A fan's deviation measured against a ceiling (as the rounds price targets) is the whole deviation
// where base plus it stays below the ceiling, and otherwise a part of it, no more than the whole,
// that already reaches the ceiling: enough to pass the fan over.
TEST(Surface, FanDeviationStopsOnlyPastItsCeiling) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> height(-0.3, 0.3), jitter(-0.2, 0.2);
  const int L = 12;
  for (int round = 0; round < 20; ++round) {
    std::vector<double> xy = {0, 0}, z = {height(random)};
    std::vector<uint32_t> indices;
    for (int i = 0; i < L; ++i) {
      const double a = 2 * M_PI * (i + jitter(random)) / L;
      xy.insert(xy.end(), {std::cos(a), std::sin(a)});
      z.push_back(height(random));
      indices.insert(indices.end(), {0u, static_cast<uint32_t>(1 + i), static_cast<uint32_t>(1 + (i + 1) % L)});
    }
    Triangulation t;
    SurfaceRepairs repairs;
    ASSERT_TRUE(t.buildSurface(Coordinates::fromDoubles(xy, z), indices.data(), L, repairs).ok);
    Star star;
    t.star(0, star);
    SurfacePlanner planner;
    ASSERT_TRUE(planner.load(t, star, Options{}.maxNormalTurn));
    int measured = 0;
    for (int q = 0; q < star.size(); ++q) {
      if (!planner.fansOutInView(q)) continue;
      const SurfacePlanner::FanCentre centre = planner.fanCentre(q);
      const double whole = planner.fanDeviation(q, centre);
      const double base = 0.05 * round;
      for (double ceiling : {base + 0.5 * whole, base + whole, base + 2 * whole}) {
        const double part = planner.fanDeviation(q, centre, base, ceiling);
        if (base + whole < ceiling) {
          EXPECT_EQ(part, whole);
        } else {
          EXPECT_GE(base + part, ceiling);
          EXPECT_LE(part, whole);
        }
      }
      ++measured;
    }
    EXPECT_GT(measured, 0);
  }
}

// Rim vertices of a cone leave one by one at the price of the rim they cut off: an ear of the cap
// goes with its two side triangles into one, though the cap triangle it replaces turns by more than
// maxNormalTurn (it vanishes into the chord). Before, ears never moved, and the first level of at
// most 24 triangles lay 0.84 from the input, 68 times the sagitta of one rim vertex (0.0123); now
// about 4 times.
TEST(Surface, ConeRimCoarsensAtTheRimsPrice) {
  const ObjMesh m = cone();
  Hierarchy h;
  Status s;
  build(m, Options{}, h, s);
  ASSERT_TRUE(s.ok) << s.message;
  expectAllLevelsValid(m, h);
  const int level = h.levelForTriangles(24);
  ASSERT_LE(h.levelTriangleCount(level), 24u);
  EXPECT_LT(h.levelMaxErrors()[level], 0.1) << h.levelTriangleCount(level) << " triangles";
}

// A cylinder of 48 sides and 12 rings with fan caps.
ObjMesh cylinder() {
  std::vector<std::pair<double, double>> rings;
  for (int k = 0; k <= 12; ++k) rings.emplace_back(1.0, 2.0 * k / 12);
  return capped(48, rings, 0, 2);
}

// On a coarse level a round prices the guesses left in line before it takes a dear contraction: a
// rim vertex priced while the cap's centre was in its star kept that price (3.4 times its own) as
// a guess, and a round short of its fewest took rim vertices next to removed ones (twice the
// sagitta) while lone ones waited.
// Before, the first level of at most 120 triangles lay two sagittas (0.0171) from the input; half
// of the rim can go at one sagitta (0.0086), as meshoptimizer's levels show.
TEST(Surface, CylinderRimCoarsensAtOneSagitta) {
  const ObjMesh m = cylinder();
  Hierarchy h;
  Status s;
  build(m, Options{}, h, s);
  ASSERT_TRUE(s.ok) << s.message;
  expectAllLevelsValid(m, h);
  const double sagitta = 1 - std::cos(2 * M_PI / 48);
  const int level = h.levelForTriangles(120);
  ASSERT_LE(h.levelTriangleCount(level), 120u);
  EXPECT_LT(h.levelMaxErrors()[level], 1.5 * sagitta) << h.levelTriangleCount(level) << " triangles";
}

// A flat sheet in the plane z = 0 on a grid whose columns are 1 apart for x in [0, 10] and 0.2 apart
// beyond, to x = 12 (rows 1 apart, y in [0, 10]), with two vertices raised by `height`: one in the
// coarse part (its id in `coarse`) and one in the fine part (`fine`).
ObjMesh sheetWithTwoBumps(double height, uint32_t& coarse, uint32_t& fine) {
  std::vector<double> xs;
  for (int i = 0; i <= 10; ++i) xs.push_back(i);
  for (int i = 1; i <= 10; ++i) xs.push_back(10 + 0.2 * i);
  const int columns = static_cast<int>(xs.size()), rows = 11;
  auto id = [&](int r, int c) { return static_cast<uint32_t>(r * columns + c); };
  coarse = id(5, 4), fine = id(5, 16);
  ObjMesh m;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const bool raised = id(r, c) == coarse || id(r, c) == fine;
      m.positions.insert(m.positions.end(), {xs[c], static_cast<double>(r), raised ? height : 0.0});
    }
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c + 1 < columns; ++c)
      m.indices.insert(m.indices.end(),
                       {id(r, c), id(r, c + 1), id(r + 1, c + 1), id(r, c), id(r + 1, c + 1), id(r + 1, c)});
  return m;
}

// The order weighs a closed star's price by its area (SurfaceMode::kAreaFactorRange): two bumps of
// the same height cost the same distance, and the one whose star is larger waits in line. Its part
// in the squared distance summed over the surface is the larger; ordered by distance alone the two
// tied.
TEST(Surface, LargerStarsOfTheSamePriceWait) {
  const double height = 0.1;
  uint32_t coarse, fine;
  const ObjMesh m = sheetWithTwoBumps(height, coarse, fine);
  Triangulation t;
  SurfaceRepairs repairs;
  const std::vector<uint32_t>& indices = m.indices;
  ASSERT_TRUE(t.buildSurface(Coordinates::fromInterleaved(m.positions.data(), m.vertexCount(), 3), indices.data(),
                             static_cast<uint32_t>(indices.size() / 3), repairs)
                  .ok);
  Options o;
  o.mode = Mode::kSurface;
  Rounds<SurfaceMode> rounds(t, o);
  rounds.select(o);
  // The fine bump's star is smaller than the mean (no discount on level 0, whose error is 0), the
  // coarse one's larger: sqrt(3 / 1.56) times the distance.
  EXPECT_FLOAT_EQ(rounds.price(fine), static_cast<float>(height));
  EXPECT_GT(rounds.price(coarse), 1.3 * height);
  EXPECT_LE(rounds.price(coarse), SurfaceMode::kAreaFactorRange * height);
}

// Under Options::maxError the weighed prices never let a contraction past the cap, and never keep
// one below it out: every level is within the cap, and the build still gets near it.
TEST(Surface, MaxErrorCapsWeighedPrices) {
  const ObjMesh m = testing::readObj(fixture("stanford-bunny.obj"));
  Options o;
  o.mode = Mode::kSurface;
  Hierarchy free;
  Status s;
  build(m, o, free, s);
  ASSERT_TRUE(s.ok) << s.message;
  const double cap = free.levelMaxErrors()[free.levelCount() / 2];
  o.maxError = cap;
  Hierarchy capped;
  build(m, o, capped, s);
  ASSERT_TRUE(s.ok) << s.message;
  expectAllLevelsValid(m, capped);
  for (double e : capped.levelMaxErrors()) EXPECT_LE(e, cap);
  EXPECT_GT(capped.levelMaxErrors().back(), 0.5 * cap);
}

// A model made of open patches (the Utah teapot as published: its patches share positions, not
// vertices) is mostly boundary, and boundary vertices slide: the depth budget must not count them
// as fixed, or the build ends far from coarse.
TEST(Surface, OpenPatchesGetCoarse) {
  ObjMesh m;
  const int side = 6, patches = 24;
  for (int p = 0; p < patches; ++p) {
    const uint32_t base = m.vertexCount();
    const double phi0 = 2 * M_PI * p / patches;
    for (int r = 0; r < side; ++r)
      for (int c = 0; c < side; ++c) {
        const double phi = phi0 + 2 * M_PI / patches * c / (side - 1), z = 2.0 * r / (side - 1);
        const double radius = 1 + 0.3 * std::sin(1.5 * z);
        m.positions.insert(m.positions.end(), {radius * std::cos(phi), radius * std::sin(phi), z});
      }
    for (int r = 0; r + 1 < side; ++r)
      for (int c = 0; c + 1 < side; ++c) {
        const uint32_t a = base + r * side + c, b = a + 1, d = a + side, e = d + 1;
        m.indices.insert(m.indices.end(), {a, b, e, a, e, d});
      }
  }
  Hierarchy h;
  Status s;
  build(m, Options{}, h, s);
  ASSERT_TRUE(s.ok) << s.message;
  expectAllLevelsValid(m, h);
  EXPECT_LT(h.levelTriangleCount(h.levelCount() - 1), m.indices.size() / 3 / 5);
}

// A height field taken as a surface is mostly boundary (b = 252 of 4,096 vertices here). Its rounds
// stop early where contractions get dear, and the depth budget (8 log2(n / b) + 8 levels) must
// not press them into taking a full roundFraction while the level is still far above b: pressing
// towards a handful of vertices did, and fuji as a surface then reached 2.2x meshoptimizer's
// Hausdorff distance at 1% of its triangles.
TEST(Surface, BoundaryHeavySurfaceKeepsItsEarlyStops) {
  ObjMesh m;
  const int side = 64;
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c)
      m.positions.insert(
          m.positions.end(),
          {c * 1.0, r * 1.0, 4 * std::sin(c * 0.21) * std::cos(r * 0.17) + 0.3 * std::sin(c * r * 0.05)});
  for (int r = 0; r + 1 < side; ++r)
    for (int c = 0; c + 1 < side; ++c) {
      const uint32_t a = r * side + c, b = a + 1, d = a + side, e = d + 1;
      m.indices.insert(m.indices.end(), {a, b, e, a, e, d});
    }
  Options o;
  o.mode = Mode::kSurface;
  Hierarchy h;
  Status s;
  build(m, o, h, s);
  ASSERT_TRUE(s.ok) << s.message;
  expectAllLevelsValid(m, h);
  const uint32_t boundary = 4 * (side - 1);
  int early = 0;
  for (size_t i = 0; i < h.rounds().size(); ++i) {
    const uint32_t before = h.levelVertexCount(static_cast<int>(i));
    if (before <= 2 * boundary) break;
    EXPECT_LE(h.rounds()[i].removed, std::ceil(o.roundFraction * before))
        << "round " << i << " of a level of " << before;
    if (h.rounds()[i].removed < o.roundFraction * before / 2) ++early;
  }
  EXPECT_GT(early, 0);  // the early stops are there to keep
}

TEST(Surface, DefectsAreKeptNotAdded) {
  ObjMesh m = sphere(10, 12, 7);
  // A fin on an existing edge, a duplicate of a triangle with opposite winding, a repeated-vertex
  // triangle, and a second sphere sharing the first one's north pole.
  m.positions.insert(m.positions.end(), {3, 3, 3});
  const uint32_t fin = m.vertexCount() - 1;
  m.indices.insert(m.indices.end(), {m.indices[30], m.indices[31], fin});
  m.indices.insert(m.indices.end(), {m.indices[60], m.indices[62], m.indices[61]});
  m.indices.insert(m.indices.end(), {4, 4, 9});
  const ObjMesh other = sphere(8, 10, 8, 2);
  const uint32_t offset = m.vertexCount();
  m.positions.insert(m.positions.end(), other.positions.begin(), other.positions.end());
  for (uint32_t v : other.indices) m.indices.push_back(v == 0 ? 0 : v + offset);
  Hierarchy h;
  Status s;
  build(m, Options{}, h, s);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_EQ(h.repairs().droppedTriangles, 1u);
  EXPECT_EQ(h.repairs().repeatedTriangles, 1u);  // the flipped duplicate, kept once
  EXPECT_GT(h.repairs().cutEdges, 0u);
  EXPECT_GT(h.repairs().splitVertices, 0u);
  expectAllLevelsValid(m, h);
  EXPECT_GT(h.levelCount(), 3);
}

TEST(Surface, RefusesWhatIsNotAMesh) {
  ObjMesh m = sphere(6, 6, 1);
  Options o;
  o.mode = Mode::kSurface;
  m.indices[5] = 1000;
  Hierarchy h;
  Status s;
  build(m, o, h, s);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.message.find("index 1000 in triangle 1 is out of range"), std::string::npos) << s.message;
  m = sphere(6, 6, 1);
  m.positions[7] = NAN;
  build(m, o, h, s);
  EXPECT_NE(s.message.find("vertex 2 has a non-finite coordinate"), std::string::npos) << s.message;
  EXPECT_EQ(h.levelCount(), 0);
}

}  // namespace
}  // namespace rlod
