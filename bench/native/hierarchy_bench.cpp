// Native benchmarks of the core: contractibility and contract per degree, whole hierarchies over
// n = 10^4 .. 4*10^6 (time per vertex should stay flat: the build is O(n)).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "../../tests/native/test_meshes.h"
#include "restricted_lod_internal.h"

using rlod::testing::Mesh;

namespace {

#ifdef __GLIBC__
// glibc serves blocks above 32 MB with fresh mmaps and unmaps them on free, so at n >= 10^6 every
// iteration would first-touch (page-fault) all its memory again while smaller sizes reuse theirs.
// Keeping freed memory in the heap measures every size the same way: the build, not the kernel.
// RLOD_BENCH_COLD=1 keeps glibc's default, for the cold-build figures.
const bool kReuseMemory = [] {
  if (std::getenv("RLOD_BENCH_COLD")) return false;
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  return true;
}();
#endif

// A size x size terrain grid with a smooth synthetic height field.
Mesh terrain(int size) {
  Mesh m = rlod::testing::grid(size, size);
  for (int r = 0; r < size; ++r)
    for (int c = 0; c < size; ++c)
      m.z[r * size + c] = 100 * std::sin(c * 0.05) * std::cos(r * 0.031) + 20 * std::sin((r + c) * 0.21);
  return m;
}

void BM_BuildHierarchy(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const Mesh m = terrain(size);
  for (auto _ : state) {
    rlod::Hierarchy h;
    rlod::buildHierarchy({rlod::Coordinates::fromDoubles(m.xy, m.z),
                          rlod::ReallocArray<uint32_t>::copyOf(m.indices.data(), m.indices.size()),
                          {},
                          {}},
                         rlod::Options{}, h);
    benchmark::DoNotOptimize(h.levelCount());
  }
  // Time per input vertex (printed with an SI prefix, e.g. 900n = 900 ns): flat across sizes when
  // the build is linear.
  state.counters["time_per_vertex"] = benchmark::Counter(static_cast<double>(m.vertexCount()) * state.iterations(),
                                                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BuildHierarchy)->Arg(101)->Arg(317)->Arg(1001)->Arg(2001)->Unit(benchmark::kMillisecond);

// Stars of a given degree: a regular polygon (degree <= 6 has a 1-step target) or a pinwheel
// (Figure 5 shape) for degree 20, contracted over and over on fresh copies.
Mesh starOfDegree(int d, bool pinwheel) {
  Mesh m;
  m.xy = {0, 0};
  std::mt19937 rng(d);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < d; ++i) {
    double a, r;
    if (pinwheel) {
      a = 2 * M_PI * (i / 2 + (i % 2 ? 0.05 + 0.3 * u(rng) : 0)) / (d / 2);
      r = i % 2 ? 0.3 + 0.5 * u(rng) : 1;
    } else {
      a = 2 * M_PI * i / d;
      r = 1;
    }
    m.xy.push_back(r * std::cos(a));
    m.xy.push_back(r * std::sin(a));
  }
  for (int i = 0; i < d; ++i) m.indices.insert(m.indices.end(), {0u, uint32_t(1 + i), uint32_t(1 + (i + 1) % d)});
  return m;
}

void BM_Contractibility(benchmark::State& state) {
  const int d = static_cast<int>(state.range(0));
  const Mesh m = starOfDegree(d, state.range(1) != 0);
  rlod::Triangulation t;
  t.build(m.xy.data(), m.vertexCount(), m.indices.data(), m.triangleCount());
  rlod::Contractor contractor;
  int k = 0;
  for (auto _ : state) {
    contractor.plan(t, 0, rlod::ContractionRules::unlimited(false));
    k = contractor.plan().k;
    benchmark::DoNotOptimize(k);
  }
  state.counters["k"] = k;
}
BENCHMARK(BM_Contractibility)->Args({4, 0})->Args({5, 0})->Args({6, 0})->Args({6, 1})->Args({20, 1})->Args({40, 1});

// contract() per vertex: on a fresh 301 x 301 grid, every vertex with row and column = 1 (mod 3)
// is contracted (they are independent degree-6 stars), so rebuilding the grid, untimed, is
// amortised over ten thousand contractions.
void BM_ContractGridVertex(benchmark::State& state) {
  const Mesh m = rlod::testing::grid(301, 301);
  rlod::Contractor contractor;
  size_t contractions = 0;
  for (auto _ : state) {
    state.PauseTiming();
    rlod::Triangulation t;
    t.build(m.xy.data(), m.vertexCount(), m.indices.data(), m.triangleCount());
    state.ResumeTiming();
    for (uint32_t r = 1; r < 300; r += 3)
      for (uint32_t c = 1; c < 300; c += 3) {
        contractor.plan(t, r * 301 + c, rlod::ContractionRules::of(rlod::Options{}));
        contractor.apply(t, nullptr);
        ++contractions;
      }
  }
  state.counters["time_per_contract"] =
      benchmark::Counter(static_cast<double>(contractions), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ContractGridVertex)->Unit(benchmark::kMillisecond);

// contract() of a degree-20 pinwheel star (a k-step plan), on fresh copies.
void BM_Contract(benchmark::State& state) {
  const int d = static_cast<int>(state.range(0));
  const Mesh m = starOfDegree(d, state.range(1) != 0);
  rlod::Triangulation base;
  base.build(m.xy.data(), m.vertexCount(), m.indices.data(), m.triangleCount());
  rlod::Contractor contractor;
  for (auto _ : state) {
    state.PauseTiming();
    rlod::Triangulation t = base;
    state.ResumeTiming();
    contractor.plan(t, 0, rlod::ContractionRules::unlimited(false));
    contractor.apply(t, nullptr);
    benchmark::DoNotOptimize(t.triangleCount());
  }
}
BENCHMARK(BM_Contract)->Args({20, 1});

}  // namespace
