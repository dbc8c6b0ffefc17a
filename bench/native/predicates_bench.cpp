// Cost of the exact predicates: orient2d against the plain determinant on easy (random) and hard
// (near-collinear) inputs, and the simple-polygon check on a large grid boundary.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "restricted_lod_internal.h"

namespace {

constexpr size_t kTriangles = 4096;  // power of two; small enough to stay in cache

struct Triangles {
  std::vector<double> v;    // ax, ay, bx, by, cx, cy per triangle
  double slowFraction = 0;  // share of triangles the floating-point filter cannot decide
};

double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; }

double nudge(double x, int k) {
  for (; k > 0; --k) x = std::nextafter(x, INFINITY);
  for (; k < 0; ++k) x = std::nextafter(x, -INFINITY);
  return x;
}

// Whether the filter (same bound as in predicates.cpp) leaves this triangle to the exact stages.
bool filterFails(const double* t) {
  const double l = (t[0] - t[4]) * (t[3] - t[5]), r = (t[1] - t[5]) * (t[2] - t[4]);
  return std::fabs(l - r) <= (3.0 + 16.0 * 0x1p-53) * 0x1p-53 * (std::fabs(l) + std::fabs(r));
}

Triangles makeTriangles(bool nearDegenerate) {
  std::mt19937_64 rng(nearDegenerate ? 2 : 1);
  Triangles t;
  size_t slow = 0;
  for (size_t i = 0; i < kTriangles; ++i) {
    double p[6];
    for (double& x : p) x = uniform(rng);
    if (nearDegenerate) {  // b on segment ac, rounded, then moved by up to one ulp per coordinate
      const double s = uniform(rng);
      p[2] = nudge(p[0] + s * (p[4] - p[0]), static_cast<int>(rng() % 3) - 1);
      p[3] = nudge(p[1] + s * (p[5] - p[1]), static_cast<int>(rng() % 3) - 1);
    }
    t.v.insert(t.v.end(), p, p + 6);
    slow += filterFails(p);
  }
  t.slowFraction = static_cast<double>(slow) / kTriangles;
  return t;
}

template <double (*Orient)(double, double, double, double, double, double)>
void runOrient(benchmark::State& state, bool nearDegenerate) {
  const Triangles t = makeTriangles(nearDegenerate);
  size_t i = 0;
  for (auto _ : state) {
    const double* p = &t.v[6 * (i++ & (kTriangles - 1))];
    benchmark::DoNotOptimize(Orient(p[0], p[1], p[2], p[3], p[4], p[5]));
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["slow_path_share"] = t.slowFraction;
}

void BM_Orient2d_Random(benchmark::State& s) { runOrient<rlod::orient2d>(s, false); }
void BM_Orient2dNaive_Random(benchmark::State& s) { runOrient<rlod::orient2dNaive>(s, false); }
void BM_Orient2d_NearDegenerate(benchmark::State& s) { runOrient<rlod::orient2d>(s, true); }
void BM_Orient2dNaive_NearDegenerate(benchmark::State& s) { runOrient<rlod::orient2dNaive>(s, true); }
BENCHMARK(BM_Orient2d_Random);
BENCHMARK(BM_Orient2dNaive_Random);
BENCHMARK(BM_Orient2d_NearDegenerate);
BENCHMARK(BM_Orient2dNaive_NearDegenerate);

// Boundary of a 2048 x 2048 grid: 8192 vertices in four straight collinear runs.
void BM_SimplePolygon_GridBoundary8192(benchmark::State& state) {
  const int side = 2048;
  std::vector<double> xy;
  auto add = [&xy](double x, double y) {
    xy.push_back(x);
    xy.push_back(y);
  };
  for (int i = 0; i < side; ++i) add(i, 0);
  for (int i = 0; i < side; ++i) add(side, i);
  for (int i = side; i > 0; --i) add(i, side);
  for (int i = side; i > 0; --i) add(0, i);
  std::vector<uint32_t> loop(xy.size() / 2);
  for (uint32_t k = 0; k < loop.size(); ++k) loop[k] = k;
  for (auto _ : state) {
    const rlod::PolygonIntersection r = rlod::findSelfIntersection(xy.data(), loop.data(), loop.size());
    if (r.found) state.SkipWithError("grid boundary reported as not simple");
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(loop.size()));
}
BENCHMARK(BM_SimplePolygon_GridBoundary8192)->Unit(benchmark::kMicrosecond);

// A star-shaped polygon of 8192 vertices with random radii: edges in every direction.
void BM_SimplePolygon_Star8192(benchmark::State& state) {
  const size_t n = 8192;
  std::mt19937_64 rng(3);
  std::vector<double> xy;
  for (size_t k = 0; k < n; ++k) {
    const double a = 2 * M_PI * static_cast<double>(k) / n, r = 1.0 + uniform(rng);
    xy.push_back(r * std::cos(a));
    xy.push_back(r * std::sin(a));
  }
  std::vector<uint32_t> loop(n);
  for (uint32_t k = 0; k < n; ++k) loop[k] = k;
  for (auto _ : state) {
    const rlod::PolygonIntersection r = rlod::findSelfIntersection(xy.data(), loop.data(), n);
    if (r.found) state.SkipWithError("star polygon reported as not simple");
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(n));
}
BENCHMARK(BM_SimplePolygon_Star8192)->Unit(benchmark::kMicrosecond);

}  // namespace
