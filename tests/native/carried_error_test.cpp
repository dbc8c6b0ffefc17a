// The carried error: the cost of a fan equals the cost of its listed triangles and predicts the
// error the contraction leaves; after contractions and rounds, every
// removed vertex is owned by exactly one live triangle that contains it, each triangle's stored
// error is the largest true error of its points (never below it), and the level's error is the
// largest over the removed vertices, all checked by brute force against the live triangles.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "contraction/contraction_planner.h"
#include "errors/carried_error.h"
#include "geometry/predicates.h"
#include "rounds/planar_mode.h"
#include "rounds/rounds.h"
#include "test_meshes.h"

using rlod::CarriedError;
using rlod::Options;
using rlod::Star;
using rlod::Triangulation;
using rlod::testing::Mesh;

namespace {

Mesh noisyTerrain(uint32_t seed) {
  Mesh m = rlod::testing::randomlyFlipped(rlod::testing::randomDelaunay(40, 40, seed), 3000, seed + 7);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-5, 5);
  for (uint32_t v = 0; v < m.vertexCount(); ++v) m.z[v] = 30 * std::sin(m.xy[2 * v] * 0.2) + noise(rng);
  return m;
}

// |z - plane| of point p in triangle (a, b, c), by barycentric weights (an independent measure).
double trueError(const Mesh& m, uint32_t a, uint32_t b, uint32_t c, uint32_t p) {
  auto X = [&](uint32_t v) { return m.xy[2 * v]; };
  auto Y = [&](uint32_t v) { return m.xy[2 * v + 1]; };
  const double area = (X(b) - X(a)) * (Y(c) - Y(a)) - (Y(b) - Y(a)) * (X(c) - X(a));
  const double wa = ((X(b) - X(p)) * (Y(c) - Y(p)) - (Y(b) - Y(p)) * (X(c) - X(p))) / area;
  const double wb = ((X(c) - X(p)) * (Y(a) - Y(p)) - (Y(c) - Y(p)) * (X(a) - X(p))) / area;
  const double wc = 1 - wa - wb;
  return std::fabs(m.z[p] - (wa * m.z[a] + wb * m.z[b] + wc * m.z[c]));
}

bool contains(const Mesh& m, uint32_t a, uint32_t b, uint32_t c, uint32_t p) {
  auto o = [&](uint32_t u, uint32_t v) {
    return rlod::orient2d(m.xy[2 * u], m.xy[2 * u + 1], m.xy[2 * v], m.xy[2 * v + 1], m.xy[2 * p], m.xy[2 * p + 1]);
  };
  return o(a, b) >= 0 && o(b, c) >= 0 && o(c, a) >= 0;
}

// Rounds under priority 'error' that hand each contraction to a check before the next one.
struct Checked : rlod::ContractionRecorder {
  int contractions = 0;
  void recordContraction(const rlod::ContractionReport&) override { ++contractions; }
};

void checkOwnership(const Mesh& m, const Triangulation& t, const CarriedError& errors) {
  std::vector<int> owners(m.vertexCount(), 0);
  double worst = 0;
  for (uint32_t s = 0; s < t.slotCount(); ++s) {
    if (!t.slotAlive(s)) continue;
    const uint32_t a = t.corner(3 * s), b = t.corner(3 * s + 1), c = t.corner(3 * s + 2);
    double largest = 0;
    errors.forEachPoint(s, [&](uint32_t p) {
      ++owners[p];
      ASSERT_FALSE(t.isAlive(p)) << "point " << p << " is a live vertex";
      ASSERT_TRUE(contains(m, a, b, c, p)) << "point " << p << " outside its triangle";
      largest = std::max(largest, trueError(m, a, b, c, p));
    });
    const double stored = errors.triangleError(s);
    EXPECT_GE(stored, largest - 1e-9 * (1 + largest)) << "slot " << s;
    EXPECT_LE(stored, largest * (1 + 1e-6) + 1e-9) << "slot " << s;
    worst = std::max(worst, largest);
  }
  for (uint32_t v = 0; v < m.vertexCount(); ++v) EXPECT_EQ(owners[v], t.isAlive(v) ? 0 : 1) << "vertex " << v;
  EXPECT_NEAR(errors.maxError(), worst, 1e-6 * (1 + worst));
}

}  // namespace

TEST(CarriedError, EveryRemovedVertexOwnedOnceAndErrorsExactAfterRounds) {
  for (uint32_t seed = 1; seed <= 2; ++seed) {
    const Mesh m = noisyTerrain(seed);
    Triangulation t;
    ASSERT_TRUE(t.build(rlod::Coordinates::fromDoubles(m.xy, m.z), m.indices.data(), m.triangleCount()).ok);
    CarriedError errors(t);
    // Contract by hand, one vertex at a time with its cheapest 1-step target, dealing after each.
    rlod::Contractor contractor;
    Star star;
    std::vector<int32_t> triangles;
    int contracted = 0;
    for (int pass = 0; pass < 4; ++pass) {
      for (uint32_t v = 0; v < m.vertexCount(); v += 3) {
        if (contractor.plan(t, v, rlod::ContractionRules{false, 4, 12}) != rlod::Immovable::kMovable) continue;
        const rlod::ContractionPlan& plan = contractor.plan();
        star = contractor.star();
        int best = plan.target;
        if (plan.k == 1) {
          errors.load(star);
          double bestCost = INFINITY;
          for (int target : plan.oneStepTargets) {
            // The fan's cost, found without listing it, is the cost of its listed triangles.
            rlod::ContractionPlanner::oneStepTriangles(star, target, triangles);
            const double listed = errors.cost(star, triangles);
            EXPECT_NEAR(errors.fanCost(star, target, INFINITY), listed, 1e-9 * (1 + listed)) << "vertex " << v;
            EXPECT_LE(errors.centreError(star, target), listed * (1 + 1e-9) + 1e-12) << "vertex " << v;
            const double c = errors.fanCost(star, target, bestCost);
            if (c < bestCost) bestCost = c, best = target;
          }
          rlod::ContractionPlanner::oneStepTriangles(star, best, triangles);
        } else {
          triangles = plan.triangles;
        }
        const double predicted = errors.cost(star, triangles);
        struct Dealer : rlod::StarListener {
          CarriedError* errors;
          double dealt = 0;
          void onStarReplaced(const Star& s, const std::vector<int32_t>& tr,
                              const std::vector<int32_t>& slots) override {
            dealt = errors->deal(s, tr, slots);
          }
        } dealer;
        dealer.errors = &errors;
        t.replaceStar(star, triangles, &dealer);
        // The cost predicted the error the new triangles carry.
        EXPECT_NEAR(dealer.dealt, predicted, 1e-6 * (1 + predicted)) << "vertex " << v;
        ++contracted;
      }
      checkOwnership(m, t, errors);
      errors.compactAlongside();
      t.compact();
      checkOwnership(m, t, errors);
    }
    EXPECT_GT(contracted, 450);
    ASSERT_TRUE(t.validate().ok);
  }
}

TEST(CarriedError, RoundsByErrorKeepEveryLevelValidAndItsErrorExact) {
  const Mesh m = noisyTerrain(5);
  Triangulation t;
  ASSERT_TRUE(t.build(rlod::Coordinates::fromDoubles(m.xy, m.z), m.indices.data(), m.triangleCount()).ok);
  Options o;
  o.priority = rlod::Priority::kError;
  rlod::Rounds<rlod::PlanarMode> runner(t, o);
  std::vector<uint32_t> steps;
  Checked listener;
  for (int round = 0; round < 200; ++round) {
    const uint32_t before = t.vertexCount();
    const uint32_t chosen = runner.select(o);
    if (chosen == 0) break;
    EXPECT_LE(chosen, static_cast<uint32_t>(std::ceil(o.roundFraction * before)));
    runner.contract(&listener, steps);
    ASSERT_EQ(t.vertexCount(), before - chosen);
    const rlod::Status s = t.validate();
    ASSERT_TRUE(s.ok) << "round " << round << ": " << s.message;
    // The runner's level error is the brute-force maximum over the removed vertices.
    double worst = 0;
    std::vector<uint32_t> level;
    t.indices(level);
    for (uint32_t p = 0; p < m.vertexCount(); ++p) {
      if (t.isAlive(p)) continue;
      for (size_t k = 0; k < level.size(); k += 3)
        if (contains(m, level[k], level[k + 1], level[k + 2], p)) {
          worst = std::max(worst, trueError(m, level[k], level[k + 1], level[k + 2], p));
          break;
        }
    }
    EXPECT_NEAR(runner.levelMaxError(), worst, 1e-6 * (1 + worst)) << "round " << round;
    if (round % 5 == 4) runner.compact();
  }
  EXPECT_LE(t.vertexCount(), 40u);
  EXPECT_GT(listener.contractions, 1000);
}
