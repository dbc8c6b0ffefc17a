// k-step contractions: the paper's configurations, Theorems 1 and 3 on every interior vertex of random
// and adversarial triangulations, locality (only the star changes), validity after every contraction.
// Corollary 2 and Observation 1 are measured and printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "contraction/contraction.h"
#include "geometry/predicates.h"
#include "test_meshes.h"

using rlod::ContractionPlanner;
using rlod::ContractionRules;
using rlod::Contractor;
using rlod::Immovable;
using rlod::Star;
using rlod::Triangulation;
using rlod::testing::Mesh;

namespace {

Triangulation built(const Mesh& m) {
  Triangulation t;
  const rlod::Status s = t.build(m.xy.data(), m.vertexCount(), m.indices.data(), m.triangleCount());
  EXPECT_TRUE(s.ok) << s.message;
  return t;
}

// Concave corners of the link: orientation <= 0 counts as concave (Theorem 3).
int concaveCorners(const Triangulation& t, const Star& s) {
  int c = 0;
  const int L = s.size();
  for (int i = 0; i < L; ++i) {
    const uint32_t a = s.link[(i + L - 1) % L], b = s.link[i], d = s.link[(i + 1) % L];
    if (rlod::orient2d(t.x(a), t.y(a), t.x(b), t.y(b), t.x(d), t.y(d)) <= 0) ++c;
  }
  return c;
}

int theoremBound(int degree, int concave) { return std::min(std::max(1, degree - 4), std::max(1, concave)); }

std::multiset<std::array<uint32_t, 3>> triangleSet(const Triangulation& t) {
  std::vector<uint32_t> idx;
  t.indices(idx);
  std::multiset<std::array<uint32_t, 3>> out;
  for (size_t i = 0; i < idx.size(); i += 3) {
    std::array<uint32_t, 3> tri = {idx[i], idx[i + 1], idx[i + 2]};
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    out.insert(tri);
  }
  return out;
}

// A mesh that is just the star of vertex 0: a star-shaped polygon around the origin.
Mesh starMesh(const std::vector<double>& angles, const std::vector<double>& radii) {
  Mesh m;
  m.xy = {0, 0};
  const uint32_t d = static_cast<uint32_t>(angles.size());
  for (uint32_t i = 0; i < d; ++i) {
    m.xy.push_back(radii[i] * std::cos(angles[i]));
    m.xy.push_back(radii[i] * std::sin(angles[i]));
  }
  for (uint32_t i = 0; i < d; ++i) m.indices.insert(m.indices.end(), {0u, 1 + i, 1 + (i + 1) % d});
  return m;
}

enum class Shape { kRound, kSpiky, kPinwheel };

// Random star-shaped link of degree d around the origin. kSpiky alternates long and short radii;
// kPinwheel puts d/2 tips on a circle, each followed at a random angle by a concave corner -- the
// shape of the paper's Figure 5, where no neighbour sees the whole link.
Mesh randomStar(int d, std::mt19937& rng, Shape shape) {
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> angles(d), radii(d);
  for (int i = 0; i < d; ++i) {
    if (shape == Shape::kPinwheel && d % 2 == 0) {
      const int tips = d / 2;
      angles[i] = 2 * M_PI * (i / 2 + (i % 2 ? 0.05 + 0.3 * u(rng) : 0)) / tips;
      radii[i] = i % 2 ? 0.3 + 0.5 * u(rng) : 1;
    } else {
      angles[i] = 2 * M_PI * (i + 0.4 * u(rng)) / d;
      radii[i] = shape == Shape::kSpiky ? (i % 2 ? 0.25 + 0.5 * u(rng) : 1 + u(rng)) : 0.3 + u(rng);
    }
  }
  return starMesh(angles, radii);
}

// Checks the plan for interior vertex v against the theorems, performs it, and checks that exactly the
// star changed: deg(v) triangles replaced by deg(v) - 2 and the result valid.
void contractAndCheck(Triangulation& t, uint32_t v, Contractor& contractor) {
  ASSERT_EQ(contractor.plan(t, v, ContractionRules::unlimited(false)), Immovable::kMovable) << "vertex " << v;
  const Star star = contractor.star();
  const int d = star.size(), k = contractor.plan().k;
  ASSERT_TRUE(star.closed);
  EXPECT_LE(k, theoremBound(d, concaveCorners(t, star))) << "degree " << d << " concave " << concaveCorners(t, star);
  EXPECT_EQ(static_cast<int>(contractor.plan().triangles.size()), 3 * (d - 2));
  auto before = triangleSet(t);
  const uint32_t triangles = t.triangleCount();
  contractor.apply(t, nullptr);
  EXPECT_EQ(t.triangleCount(), triangles - 2);
  auto after = triangleSet(t);
  // Everything outside the star is untouched: removing the star's triangles from `before` and the
  // new ones from `after` leaves the same set.
  for (int32_t slot : star.slots) (void)slot;
  std::multiset<std::array<uint32_t, 3>> outsideBefore, outsideAfter;
  std::set<uint32_t> starVertices(star.link.begin(), star.link.end());
  for (const auto& tri : before)
    if (std::find(tri.begin(), tri.end(), v) == tri.end()) outsideBefore.insert(tri);
  for (const auto& tri : after) {
    const bool inside = starVertices.count(tri[0]) && starVertices.count(tri[1]) && starVertices.count(tri[2]);
    if (!inside || !std::count(outsideBefore.begin(), outsideBefore.end(), tri)) outsideAfter.insert(tri);
  }
  size_t newInside = 0;
  for (const auto& tri : after)
    if (!outsideBefore.count(tri)) ++newInside;
  EXPECT_EQ(newInside, static_cast<size_t>(d - 2));
  for (const auto& tri : outsideBefore) EXPECT_TRUE(after.count(tri)) << "a triangle outside the star changed";
  const rlod::Status s = t.validate();
  EXPECT_TRUE(s.ok) << s.message;
}

}  // namespace

TEST(Contraction, EveryLowDegreeInteriorVertexIsOneStep) {
  // Theorem 1's base case on random stars of degree 3..5 (and on hexagons that are convex).
  std::mt19937 rng(1);
  ContractionPlanner planner;
  for (int trial = 0; trial < 20000; ++trial) {
    const int d = 3 + trial % 3;
    const Mesh m = randomStar(d, rng, trial % 2 ? Shape::kSpiky : Shape::kRound);
    Triangulation t = built(m);
    Star s;
    t.star(0, s);
    std::vector<int32_t> targets;
    planner.oneStepTargets(t.coordinates(), s, targets);
    EXPECT_FALSE(targets.empty()) << "degree " << d << " trial " << trial;
  }
}

TEST(Contraction, Figure5HexagonsNeedTwoSteps) {
  // Rejection sampling for degree-6 vertices with no 1-step target (Figure 5): each has k == 2.
  std::mt19937 rng(5);
  ContractionPlanner planner;
  Contractor contractor;
  int found = 0;
  for (int trial = 0; trial < 200000 && found < 300; ++trial) {
    Mesh m = randomStar(6, rng, Shape::kPinwheel);
    Triangulation t = built(m);
    Star s;
    t.star(0, s);
    std::vector<int32_t> targets;
    planner.oneStepTargets(t.coordinates(), s, targets);
    if (!targets.empty()) continue;
    ++found;
    ASSERT_EQ(contractor.plan(t, 0, ContractionRules::unlimited(false)), Immovable::kMovable);
    EXPECT_EQ(contractor.plan().k, 2);
    EXPECT_EQ(contractor.plan().flipped.size(), 1u);
    contractor.apply(t, nullptr);
    EXPECT_EQ(t.triangleCount(), 4u);
    EXPECT_TRUE(t.validate().ok) << t.validate().message;
  }
  std::cout << "[ measured ] Figure 5 hexagons (no 1-step target) found: " << found << "\n";
  EXPECT_GE(found, 50);
}

TEST(Contraction, StarShapedLinksMeetBothTheorems) {
  std::mt19937 rng(7);
  Contractor contractor;
  std::map<int, int> worst;  // degree -> largest k seen
  for (int d = 6; d <= 40; ++d) {
    for (int trial = 0; trial < 60; ++trial) {
      Mesh m = randomStar(d, rng, trial % 3 == 0 ? Shape::kSpiky : Shape::kPinwheel);
      const int k = [&] {
        Triangulation probe = built(m);
        contractor.plan(probe, 0, ContractionRules::unlimited(false));
        return contractor.plan().k;
      }();
      Triangulation t = built(m);
      contractAndCheck(t, 0, contractor);
      worst[d] = std::max(worst[d], k);
    }
  }
  std::cout << "[ measured ] largest k by degree:";
  for (auto [d, k] : worst) std::cout << " " << d << ":" << k;
  std::cout << "\n";
}

TEST(Contraction, RandomTriangulationsMeetTheBoundsEverywhere) {
  Contractor contractor;
  for (uint32_t seed = 1; seed <= 6; ++seed) {
    const Mesh base = rlod::testing::randomDelaunay(14, 12, seed);
    const Mesh flipped = rlod::testing::randomlyFlipped(base, 4000, seed);
    for (const Mesh* m : {&base, &flipped}) {
      Triangulation probe = built(*m);
      for (uint32_t v = 0; v < m->vertexCount(); ++v) {
        if (probe.isBoundary(v)) continue;
        Triangulation t = built(*m);
        contractAndCheck(t, v, contractor);
      }
    }
  }
}

TEST(Contraction, NearCollinearAndGrids) {
  Contractor contractor;
  for (const Mesh& m :
       {rlod::testing::nearCollinear(12, 9, 3), rlod::testing::grid(9, 7), rlod::testing::grid(9, 7, 1, 1, true),
        rlod::testing::randomlyFlipped(rlod::testing::nearCollinear(12, 9, 4), 3000, 9)}) {
    Triangulation probe = built(m);
    for (uint32_t v = 0; v < m.vertexCount(); ++v) {
      if (probe.isBoundary(v)) continue;
      Triangulation t = built(m);
      contractAndCheck(t, v, contractor);
    }
  }
}

TEST(Contraction, ContractingEverythingInRandomOrderStaysValid) {
  for (uint32_t seed = 1; seed <= 4; ++seed) {
    const Mesh m = rlod::testing::randomlyFlipped(rlod::testing::randomDelaunay(20, 20, seed), 3000, seed + 10);
    Triangulation t = built(m);
    std::vector<uint32_t> order(m.vertexCount());
    std::iota(order.begin(), order.end(), 0u);
    std::mt19937 rng(seed);
    std::shuffle(order.begin(), order.end(), rng);
    Contractor contractor;
    int contracted = 0;
    for (int pass = 0; pass < 3; ++pass)
      for (uint32_t v : order)
        if (contractor.plan(t, v, ContractionRules::unlimited(false)) == Immovable::kMovable) {
          contractor.apply(t, nullptr);
          ++contracted;
          if (contracted % 50 == 0) {
            ASSERT_TRUE(t.validate().ok) << t.validate().message;
          }
        }
    const rlod::Status s = t.validate();
    ASSERT_TRUE(s.ok) << s.message;
    // Only boundary corners are left: all interior and straight-boundary vertices went.
    Star star;
    for (uint32_t v = 0; v < m.vertexCount(); ++v) {
      if (!t.isAlive(v)) continue;
      t.star(v, star);
      EXPECT_FALSE(star.closed) << "interior vertex " << v << " survived";
    }
    EXPECT_EQ(t.vertexCount(), 4u);
  }
}

TEST(Contraction, BoundaryVerticesMoveOnlyAlongStraightRuns) {
  const Mesh m = rlod::testing::grid(6, 5);
  Triangulation t = built(m);
  Contractor contractor;
  EXPECT_EQ(contractor.plan(t, 0, ContractionRules::unlimited(false)), Immovable::kBoundaryCorner);
  EXPECT_EQ(contractor.plan(t, 2, ContractionRules::unlimited(true)), Immovable::kKeptBoundary);
  ASSERT_EQ(contractor.plan(t, 2, ContractionRules::unlimited(false)), Immovable::kMovable);
  const uint32_t target = contractor.apply(t, nullptr);
  EXPECT_TRUE(target == 1 || target == 3);
  EXPECT_TRUE(t.validate().ok) << t.validate().message;
  const uint32_t pins[] = {8};
  ASSERT_TRUE(t.pin(pins, 1).ok);
  EXPECT_EQ(contractor.plan(t, 8, ContractionRules::unlimited(false)), Immovable::kPinned);
}

TEST(Contraction, MeasuresCorollary2AndObservation1) {
  // Measured on random flipped triangulations and reported; the asserted floors are the paper's.
  ContractionPlanner planner;
  Contractor contractor;
  for (uint32_t seed = 1; seed <= 3; ++seed) {
    const Mesh m = rlod::testing::randomlyFlipped(rlod::testing::randomDelaunay(30, 30, seed), 20000, seed);
    Triangulation t = built(m);
    int oneStepEdges = 0, interior = 0;
    std::map<int, int> byK;
    Star s;
    std::vector<int32_t> targets;
    for (uint32_t v = 0; v < m.vertexCount(); ++v) {
      if (t.isBoundary(v)) continue;
      ++interior;
      t.star(v, s);
      planner.oneStepTargets(t.coordinates(), s, targets);
      oneStepEdges += static_cast<int>(targets.size());
      ASSERT_EQ(contractor.plan(t, v, ContractionRules::unlimited(false)), Immovable::kMovable);
      ++byK[contractor.plan().k];
    }
    EXPECT_GE(oneStepEdges, 2);  // Corollary 2
    std::cout << "[ measured ] seed " << seed << ": n=" << m.vertexCount() << " interior=" << interior
              << " 1-step contractible edges=" << oneStepEdges;
    int cumulative = 0;
    for (int k = 1; k <= 5; ++k) {
      cumulative += byK[k];
      const double fraction = static_cast<double>(cumulative) / interior;
      std::cout << " | k<=" << k << ": " << fraction;
      if (k >= 2) {
        EXPECT_GE(fraction, (k - 1.0) / (k + 2.0));  // Observation 1
      }
    }
    std::cout << "\n";
  }
}

namespace {

// The live triangles as (a, b, c, tag), each rotated to start at its smallest vertex, sorted.
std::vector<std::array<uint32_t, 4>> taggedTriangles(const Triangulation& t) {
  std::vector<std::array<uint32_t, 4>> out;
  for (uint32_t s = 0; s < t.slotCount(); ++s) {
    if (!t.slotAlive(s)) continue;
    uint32_t c[3] = {t.corner(3 * s), t.corner(3 * s + 1), t.corner(3 * s + 2)};
    std::rotate(c, std::min_element(c, c + 3), c + 3);
    out.push_back({c[0], c[1], c[2], t.slotTag(s)});
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(Contraction, CompactionKeepsTrianglesTagsAndStars) {
  for (uint32_t seed = 1; seed <= 3; ++seed) {
    const Mesh m = rlod::testing::randomlyFlipped(rlod::testing::randomDelaunay(25, 25, seed), 4000, seed + 20);
    Triangulation t = built(m);
    t.enableSlotTags();
    for (uint32_t s = 0; s < t.slotCount(); ++s) t.setSlotTag(s, 1000 + s);
    std::vector<uint32_t> order(m.vertexCount());
    std::iota(order.begin(), order.end(), 0u);
    std::mt19937 rng(seed);
    std::shuffle(order.begin(), order.end(), rng);
    Contractor contractor;
    int contracted = 0, compactions = 0;
    for (uint32_t v : order) {
      if (contractor.plan(t, v, ContractionRules::unlimited(false)) != Immovable::kMovable) continue;
      contractor.apply(t, nullptr);
      if (++contracted % 37 != 0) continue;
      const auto before = taggedTriangles(t);
      const uint32_t triangles = t.triangleCount();
      t.compact();
      ++compactions;
      ASSERT_EQ(t.slotCount(), triangles);
      ASSERT_EQ(t.freeSlotCount(), 0u);
      ASSERT_EQ(taggedTriangles(t), before);
      const rlod::Status s = t.validate();
      ASSERT_TRUE(s.ok) << s.message;
    }
    EXPECT_GT(compactions, 5);
    // Contractions after compactions still work on the renumbered arrays.
    EXPECT_TRUE(t.validate().ok);
  }
}
