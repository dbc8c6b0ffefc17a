// Cuts through the hierarchy: every cut (by error bound, by view, incremental along a camera path)
// is a valid triangulation of the domain with the pins; its triangles' true errors respect the
// criterion; it is no finer than the coarsest whole level with that error; and an updated cut equals
// the cut computed from scratch for the same criterion.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "build/build_hierarchy.h"
#include "geometry/predicates.h"
#include "hierarchy/cuts.h"
#include "level_validator.h"
#include "test_meshes.h"

using rlod::Cut;
using rlod::CutCriterion;
using rlod::Hierarchy;
using rlod::testing::Mesh;

namespace {

Mesh terrain(uint32_t seed) {
  Mesh m = rlod::testing::randomDelaunay(45, 40, seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-1, 1);
  for (uint32_t v = 0; v < m.vertexCount(); ++v)
    m.z[v] = 12 * std::sin(0.25 * m.xy[2 * v]) * std::cos(0.3 * m.xy[2 * v + 1]) + 4 * std::sin(0.9 * m.xy[2 * v + 1]) +
             noise(rng);
  return m;
}

struct Built {
  Mesh m;
  std::vector<uint32_t> pins;
  Hierarchy h;
};

void build(Built& b, uint32_t seed) {
  b.m = terrain(seed);
  for (uint32_t v = 7; v < b.m.vertexCount(); v += 97) b.pins.push_back(v);
  rlod::HierarchyInput input{rlod::Coordinates::fromDoubles(b.m.xy, b.m.z),
                             rlod::ReallocArray<uint32_t>::copyOf(b.m.indices.data(), b.m.indices.size()),
                             b.pins,
                             {}};
  ASSERT_TRUE(rlod::buildHierarchy(std::move(input), rlod::Options{}, b.h).ok);
}

// The true error of each triangle of `cut`: the largest |z - plane| over the input vertices inside it.
std::vector<double> triangleErrors(const Mesh& m, const std::vector<uint32_t>& cut) {
  std::vector<double> errors(cut.size() / 3, 0);
  for (uint32_t p = 0; p < m.vertexCount(); ++p) {
    const double x = m.xy[2 * p], y = m.xy[2 * p + 1];
    for (size_t t = 0; t < cut.size(); t += 3) {
      const uint32_t a = cut[t], b = cut[t + 1], c = cut[t + 2];
      auto o = [&](uint32_t u, uint32_t v) {
        return rlod::orient2d(m.xy[2 * u], m.xy[2 * u + 1], m.xy[2 * v], m.xy[2 * v + 1], x, y);
      };
      const double wa = o(b, c), wb = o(c, a), wc = o(a, b);
      if (wa < 0 || wb < 0 || wc < 0) continue;
      const double z = (wa * m.z[a] + wb * m.z[b] + wc * m.z[c]) / (wa + wb + wc);
      errors[t / 3] = std::max(errors[t / 3], std::fabs(z - m.z[p]));
    }
  }
  return errors;
}

// Distance from a point to a triangle in 3D: at least the distance to any box holding it, so a
// triangle that passes with it passes with the box the criterion uses.
double distanceToTriangle(const Mesh& m, const std::vector<uint32_t>& cut, size_t t, const double eye[3]) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (int k = 0; k < 3; ++k) {
    const uint32_t v = cut[3 * t + k];
    const double p[3] = {m.xy[2 * v], m.xy[2 * v + 1], m.z[v]};
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  }
  double squared = 0;
  for (int i = 0; i < 3; ++i) {
    const double gap = std::max(0.0, std::max(lo[i] - eye[i], eye[i] - hi[i]));
    squared += gap * gap;
  }
  return std::sqrt(squared);
}

std::set<std::array<uint32_t, 3>> triangleSet(const std::vector<uint32_t>& cut) {
  std::set<std::array<uint32_t, 3>> out;
  for (size_t t = 0; t < cut.size(); t += 3) {
    std::array<uint32_t, 3> c = {cut[t], cut[t + 1], cut[t + 2]};
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());  // same triangle, same key
    out.insert(c);
  }
  return out;
}

void expectValid(const Built& b, const std::vector<uint32_t>& cut, const std::string& what) {
  const rlod::testing::LevelCheck check{&b.m.xy, &b.m.indices, b.pins, {}, false};
  EXPECT_EQ(rlod::testing::validateLevel(check, cut, nullptr), "") << what;
}

}  // namespace

TEST(Cuts, ByErrorBoundValidWithinTheBoundAndNoFinerThanLevels) {
  Built b;
  build(b, 2);
  const std::vector<double>& levelErrors = b.h.levelMaxErrors();
  for (double bound : {0.0, 0.5, 1.0, 2.0, 3.0, 5.0, 8.0, 1e9}) {
    Cut cut;
    rlod::extractCut(b.h, CutCriterion::byError(bound), cut);
    const std::string what = "bound " + std::to_string(bound);
    expectValid(b, cut.indices, what);
    const std::vector<double> errors = triangleErrors(b.m, cut.indices);
    const double measured = *std::max_element(errors.begin(), errors.end());
    EXPECT_LE(measured, bound + 1e-9) << what;
    // The reported error is the cut's own: its triangles' errors as floats rounded up.
    EXPECT_GE(cut.maxError, measured - 1e-9) << what;
    EXPECT_LE(cut.maxError, measured * (1 + 1e-6) + 1e-9) << what;
    // No finer than the coarsest whole level that meets the bound.
    int level = 0;
    for (int i = 0; i < b.h.levelCount(); ++i)
      if (levelErrors[i] <= bound) level = i;
    EXPECT_LE(cut.indices.size() / 3, b.h.levelTriangleCount(level)) << what;
    if (bound == 0) {
      EXPECT_EQ(cut.indices.size(), b.m.indices.size());
    }
    if (bound == 1e9) {
      EXPECT_EQ(cut.indices.size() / 3, b.h.levelTriangleCount(b.h.levelCount() - 1));
    }
  }
}

TEST(Cuts, ByViewEveryTriangleWithinThePixelBound) {
  Built b;
  build(b, 3);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-20, 70), height(5, 60);
  const double fovY = 0.8, viewport = 600;
  const double pixelsPerUnit = viewport / (2 * std::tan(fovY / 2));
  for (int camera = 0; camera < 12; ++camera) {
    const double eye[3] = {u(rng), u(rng), height(rng)};
    const double pixelError = camera % 3 == 0 ? 0.5 : camera % 3 == 1 ? 2 : 8;
    Cut cut;
    rlod::extractCut(b.h, CutCriterion::byView(eye, fovY, viewport, pixelError), cut);
    const std::string what = "camera " + std::to_string(camera);
    expectValid(b, cut.indices, what);
    const std::vector<double> errors = triangleErrors(b.m, cut.indices);
    for (size_t t = 0; t < errors.size(); ++t)
      EXPECT_LE(errors[t] * pixelsPerUnit,
                pixelError * distanceToTriangle(b.m, cut.indices, t, eye) * (1 + 1e-6) + 1e-9)
          << what << " triangle " << t;
  }
}

TEST(Cuts, IncrementalEqualsFromScratchAlongACameraPathAndForBounds) {
  Built b;
  build(b, 4);
  rlod::IncrementalCut incremental(b.h);
  // A path that orbits, closes in and leaves again.
  for (int step = 0; step < 40; ++step) {
    const double angle = 0.15 * step, radius = 60 - std::abs(step - 20) * 2.4;
    const double eye[3] = {22 + radius * std::cos(angle), 20 + radius * std::sin(angle), 6 + radius * 0.4};
    const CutCriterion view = CutCriterion::byView(eye, 0.9, 500, 1.5);
    incremental.update(view);
    Cut scratch;
    rlod::extractCut(b.h, view, scratch);
    ASSERT_EQ(triangleSet(incremental.indices()), triangleSet(scratch.indices)) << "step " << step;
    EXPECT_EQ(incremental.maxError(), scratch.maxError);
    if (step % 8 == 0) expectValid(b, incremental.indices(), "step " + std::to_string(step));
  }
  for (double bound : {4.0, 0.3, 9.0, 1.0, 1e9, 0.0, 2.5}) {
    const uint64_t changed = incremental.update(CutCriterion::byError(bound));
    Cut scratch;
    rlod::extractCut(b.h, CutCriterion::byError(bound), scratch);
    ASSERT_EQ(triangleSet(incremental.indices()), triangleSet(scratch.indices)) << "bound " << bound;
    EXPECT_EQ(incremental.triangleCount(), scratch.indices.size() / 3);
    EXPECT_GT(changed, 0u);
  }
  // The same criterion again changes nothing.
  EXPECT_EQ(incremental.update(CutCriterion::byError(2.5)), 0u);
}
