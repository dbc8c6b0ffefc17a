// Builds in regions, natively and region after region (region_driver.h makes the calls
// wasm/async-build.js makes across workers): every level valid with pins and pinned edges kept,
// regions really used, the same hierarchy from two runs, and levels about as good as one
// instance's. Under the sanitizers this covers the region code that the wasm tests run in workers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "build/build_hierarchy.h"
#include "level_validator.h"
#include "obj_loader.h"
#include "region_driver.h"
#include "restricted_lod_internal.h"
#include "surface_validator.h"
#include "test_meshes.h"

using rlod::Hierarchy;
using rlod::Options;
using rlod::testing::Mesh;

namespace {

rlod::HierarchyInput inputOf(const Mesh& m, const std::vector<uint32_t>& pins, const std::vector<uint32_t>& pinEdges) {
  return {rlod::Coordinates::fromDoubles(m.xy, m.z),
          rlod::ReallocArray<uint32_t>::copyOf(m.indices.data(), m.indices.size()), pins, pinEdges};
}

std::vector<uint32_t> levelOf(const Hierarchy& h, int i) {
  std::vector<uint32_t> out;
  h.level(i, out);
  return out;
}

void expectValidLevels(const Mesh& m, const Hierarchy& h, const std::vector<uint32_t>& pins,
                       const std::vector<uint32_t>& pinEdges) {
  rlod::testing::LevelCheck check{&m.xy, &m.indices, pins, pinEdges, false};
  std::vector<uint32_t> previous = levelOf(h, 0);
  ASSERT_EQ(previous.size(), m.indices.size());
  for (int i = 1; i < h.levelCount(); ++i) {
    std::vector<uint32_t> current = levelOf(h, i);
    ASSERT_EQ(rlod::testing::validateLevel(check, current, &previous), "") << "level " << i;
    previous.swap(current);
  }
}

// The heights of a smooth terrain with some detail, so that prices differ across the mesh.
Mesh terrain(Mesh m) {
  for (size_t v = 0; v < m.z.size() || v < m.xy.size() / 2; ++v) {
    const double x = m.xy[2 * v], y = m.xy[2 * v + 1];
    const double z = 30 * std::sin(x / 17) * std::cos(y / 23) + 4 * std::sin(x / 3.1 + y / 4.3);
    if (v < m.z.size())
      m.z[v] = z;
    else
      m.z.push_back(z);
  }
  return m;
}

// Max error of `h` over `reference`'s at equal triangle counts (log-log between levels), over the
// levels holding 0.2-25% of the input: the worst and the geometric mean.
struct ErrorRatios {
  double worst = 0, geoMean = 0;
};
ErrorRatios errorRatios(const Hierarchy& h, const Hierarchy& reference) {
  auto errorAt = [&](double t) -> double {
    const auto& e = reference.levelMaxErrors();
    for (int i = 1; i < reference.levelCount(); ++i) {
      const double t0 = reference.levelTriangleCount(i - 1), t1 = reference.levelTriangleCount(i);
      if (t <= t0 && t >= t1) {
        const double e0 = std::max(e[i - 1], 1e-9), e1 = std::max(e[i], 1e-9);
        if (t0 == t1) return e1;
        const double f = std::log(t / t0) / std::log(t1 / t0);
        return std::exp(std::log(e0) + f * std::log(e1 / e0));
      }
    }
    return NAN;
  };
  const double input = h.levelTriangleCount(0);
  ErrorRatios out;
  double logSum = 0;
  int n = 0;
  for (int i = 1; i < h.levelCount(); ++i) {
    const double t = h.levelTriangleCount(i);
    if (t < 0.002 * input || t > 0.25 * input) continue;
    const double ratio = h.levelMaxErrors()[i] / errorAt(t);
    if (!std::isfinite(ratio)) continue;
    out.worst = std::max(out.worst, ratio);
    logSum += std::log(ratio);
    ++n;
  }
  out.geoMean = n ? std::exp(logSum / n) : NAN;
  return out;
}

}  // namespace

TEST(Regions, GridInTwoAndThreeRegionsValidWithPinsKept) {
  const Mesh m = terrain(rlod::testing::grid(160, 140));
  const std::vector<uint32_t> pins = {17, 5000, 12345, 160 * 139 + 159};
  const std::vector<uint32_t> pinEdges = {2000, 2001, 9000, 9160};
  for (int regions : {2, 3}) {
    Hierarchy h;
    rlod::testing::RegionTimes times;
    const rlod::Status s = rlod::testing::buildInRegions(inputOf(m, pins, pinEdges), Options(), regions, h, &times);
    ASSERT_TRUE(s.ok) << s.message;
    EXPECT_GE(times.phases, 1) << "the build never used regions";
    EXPECT_GT(times.regionsMs, 0);
    EXPECT_GT(h.levelCount(), 10);
    expectValidLevels(m, h, pins, pinEdges);
  }
}

TEST(Regions, JitteredDelaunayValidAndAsGoodAsOneInstance) {
  const Mesh m = terrain(rlod::testing::randomDelaunay(130, 130, 11));
  Hierarchy regions, single;
  ASSERT_TRUE(rlod::testing::buildInRegions(inputOf(m, {}, {}), Options(), 2, regions).ok);
  ASSERT_TRUE(rlod::buildHierarchy(inputOf(m, {}, {}), Options(), single).ok);
  expectValidLevels(m, regions, {}, {});
  // The coarsest levels (a few hundred triangles, built in one instance after the regions) differ
  // by up to ~20% either way from one instance's: any change of path does that there. The mean
  // shows whether regions cost quality.
  const ErrorRatios ratio = errorRatios(regions, single);
  EXPECT_LT(ratio.geoMean, 1.03) << "levels in regions are worse than one instance's";
  EXPECT_LT(ratio.worst, 1.3);
}

TEST(Regions, SameInputSameHierarchy) {
  const Mesh m = terrain(rlod::testing::grid(120, 120, 1, 1, true));
  Hierarchy a, b;
  ASSERT_TRUE(rlod::testing::buildInRegions(inputOf(m, {}, {}), Options(), 2, a).ok);
  ASSERT_TRUE(rlod::testing::buildInRegions(inputOf(m, {}, {}), Options(), 2, b).ok);
  ASSERT_EQ(a.levelCount(), b.levelCount());
  for (int i = 0; i < a.levelCount(); ++i) EXPECT_EQ(levelOf(a, i), levelOf(b, i)) << "level " << i;
  EXPECT_EQ(a.levelMaxErrors(), b.levelMaxErrors());
}

namespace {

std::string fixture(const std::string& name) {
  const std::string here = __FILE__;
  return here.substr(0, here.rfind('/')) + "/../../fixtures/" + name;
}

// A torus of `rings` x `sides` vertices with jittered radii: a closed surface with no boundary,
// cut by the slabs into pieces whose seams run all round it.
rlod::testing::ObjMesh torus(int rings, int sides, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  rlod::testing::ObjMesh m;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < sides; ++j) {
      const double u = 2 * M_PI * i / rings, v = 2 * M_PI * j / sides, r = 0.35 + jitter(rng);
      m.positions.insert(m.positions.end(),
                         {(1 + r * std::cos(v)) * std::cos(u), (1 + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  auto id = [&](int i, int j) { return static_cast<uint32_t>((i % rings) * sides + j % sides); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < sides; ++j)
      m.indices.insert(m.indices.end(),
                       {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j), id(i + 1, j + 1), id(i, j + 1)});
  return m;
}

// A roof: a ridge along x at the middle row, its slopes falling on both sides, every other crest
// vertex raised a little. The alternate diagonals give the crest vertices of degree 4 whose two
// slope neighbours can both be contracted onto a crest neighbour, and the slabs cut along the
// ridge (the roof is wider across it), so each slope is a region of its own.
rlod::testing::ObjMesh roof(int length, int width, uint32_t seed) {
  const rlod::testing::Mesh g = rlod::testing::grid(length, width, 1.0, 1.5, true);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  rlod::testing::ObjMesh m;
  const int crest = width / 2;
  for (uint32_t v = 0; v < g.vertexCount(); ++v) {
    const int r = static_cast<int>(v) / length, c = static_cast<int>(v) % length;
    const double z =
        10.0 * (1.0 - std::abs(r - crest) / static_cast<double>(crest)) + (r == crest && c % 2 ? 0.8 : 0) + jitter(rng);
    m.positions.insert(m.positions.end(), {g.xy[2 * v], g.xy[2 * v + 1], z});
  }
  m.indices = g.indices;
  return m;
}

}  // namespace

// Two regions may each make the same edge between two of their shared vertices (a vertex on either
// side of a seam vertex of degree 4 contracted onto the same neighbour): on a surface nothing in
// the plane keeps them apart, so every level is checked for an added defect.
TEST(Regions, SurfacesInRegionsAddNoDefect) {
  Options o;
  o.mode = rlod::Mode::kSurface;
  std::vector<rlod::testing::ObjMesh> meshes = {roof(80, 121, 1), roof(61, 201, 2),
                                                rlod::testing::readObj(fixture("stanford-bunny.obj")),
                                                torus(180, 40, 3), torus(120, 90, 4)};
  for (size_t k = 0; k < meshes.size(); ++k) {
    const rlod::testing::ObjMesh& m = meshes[k];
    ASSERT_GT(m.indices.size(), 0u);
    const rlod::testing::SurfaceSummary input = rlod::testing::summarizeSurface(m.positions, m.indices);
    for (int regions : {2, 3}) {
      Hierarchy h;
      rlod::testing::RegionTimes times;
      rlod::HierarchyInput in = rlod::HierarchyInput::fromBuffers(
          m.positions.data(), m.vertexCount(), 3, m.indices.data(), static_cast<uint32_t>(m.indices.size() / 3));
      ASSERT_TRUE(rlod::testing::buildInRegions(std::move(in), o, regions, h, &times).ok);
      EXPECT_GE(times.phases, 1);
      for (int i = 1; i < h.levelCount(); ++i) {
        const std::string error = rlod::testing::checkSurfaceLevel(m.positions, input, levelOf(h, i));
        ASSERT_EQ(error, "") << "mesh " << k << ", " << regions << " regions, level " << i;
      }
    }
  }
}
