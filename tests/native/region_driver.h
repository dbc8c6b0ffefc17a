// A build in regions run in one process, region after region: the same calls, in the same order, as
// wasm/async-build.js makes across workers, so that native tests can check what a build in workers
// produces (validity, pins, cuts, quality against one instance, determinism).
#pragma once
#include <chrono>
#include <map>
#include <string>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "restricted_lod_internal.h"

namespace rlod::testing {

struct RegionTimes {
  double mainMs = 0;     // the coordinator's own work (partitions, records, the last rounds)
  double regionsMs = 0;  // every region's work, summed
  double slowestMs = 0;  // the slowest region of each step, summed: the time of a parallel run
  int phases = 0;
  std::map<std::string, double> byStep;
};

inline Status buildInRegions(HierarchyInput input, const Options& options, int regionCount, Hierarchy& out,
                             RegionTimes* times = nullptr) {
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point a) { return std::chrono::duration<double, std::milli>(Clock::now() - a).count(); };
  RegionTimes local;
  RegionTimes& tm = times ? *times : local;
  auto t0 = Clock::now();
  AsyncBuild build;
  Status status = build.start(std::move(input), options);
  if (!status.ok) return status;
  tm.mainMs += ms(t0);
  const bool trace = std::getenv("RLOD_TRACE") != nullptr;
  if (trace) std::fprintf(stderr, "start %.0f ms\n", ms(t0));
  int parity = 0;
  bool regionsDone = false;
  while (!regionsDone && build.regionsPay()) {
    t0 = Clock::now();
    uint32_t locked = 0;
    std::vector<RegionMesh> meshes = build.partition(regionCount, parity, locked);
    parity ^= 1;
    tm.mainMs += ms(t0);
    if (trace) std::fprintf(stderr, "partition %.0f ms\n", ms(t0));
    ++tm.phases;
    const int R = static_cast<int>(meshes.size());
    std::vector<std::unique_ptr<RegionSession>> regions(R);
    std::vector<double> stepMs(R, 0);
    auto step = [&](auto work, const char* what = "") {
      double slowest = 0;
      for (int r = 0; r < R; ++r) {
        const auto s = Clock::now();
        work(r);
        const double took = ms(s);
        tm.regionsMs += took;
        tm.byStep[what] += took;
        slowest = std::max(slowest, took);
      }
      tm.slowestMs += slowest;
    };
    // Through the wire format, as between instances.
    step([&](int r) {
      const std::vector<uint8_t> bytes = serializeRegion(meshes[r]);
      meshes[r] = RegionMesh();
      RegionMesh received;
      deserializeRegion(bytes.data(), bytes.size(), received);
      regions[r] = RegionSession::create(build.isSurface(), options);
      regions[r]->build(std::move(received));
    }, "build");
    int roundsInPhase = 0;
    while (true) {
      RoundPlan plan;
      if (!build.nextRound(plan)) {
        regionsDone = true;
        break;
      }
      if (!build.regionsPay()) break;
      std::vector<std::vector<uint32_t>> histograms(R);
      step([&](int r) { regions[r]->prepare(plan.options, plan.fewest, build.vertexCount(), histograms[r]); }, "prepare");
      t0 = Clock::now();
      build.beginChoice(plan, std::move(histograms));
      tm.mainMs += ms(t0);
      std::vector<uint32_t> admitted(R, 0);
      double bound;
      if (std::getenv("RLOD_COUNT") && R == 1) admitted[0] = regions[0]->admit(1e300, plan.want);
      else {
        std::vector<uint32_t> caps;
        while (build.nextBound(admitted, bound, caps)) step([&](int r) { admitted[r] = regions[r]->admit(bound, caps[r]); }, "admit");
      }
      uint32_t total = 0;
      for (uint32_t a : admitted) total += a;
      if (std::getenv("RLOD_TRACE"))
        std::fprintf(stderr, "phase %d round %d: vertices %u want %u fewest %zu admitted %u bound %g locked %u\n", tm.phases,
                     roundsInPhase, build.vertexCount(), plan.want, plan.fewest, total, bound, locked);
      if (build.tooFew(total)) {
        // Locked vertices hold the candidates back: a new cut, unless this one was new too.
        if (roundsInPhase == 0) regionsDone = true;
        break;
      }
      std::vector<RegionRound> rounds(R);
      step([&](int r) { regions[r]->contract(rounds[r]); }, "contract");
      t0 = Clock::now();
      uint32_t removed = 0, triangles = 0;
      double maxError = 0;
      std::vector<uint32_t> steps;
      for (int r = 0; r < R; ++r) {
        const uint32_t first = build.appendRecords(rounds[r].records.data(), rounds[r].records.size(), rounds[r].recordCount);
        if (first == 0) return Status::error("the hierarchy outgrew its 4 GiB log");
        regions[r]->assignNumbers(first);
        removed += rounds[r].removed;
        triangles += rounds[r].triangles;
        maxError = std::max(maxError, rounds[r].maxError);
        if (steps.size() < rounds[r].steps.size()) steps.resize(rounds[r].steps.size(), 0);
        for (size_t k = 0; k < rounds[r].steps.size(); ++k) steps[k] += rounds[r].steps[k];
      }
      bool cancelled = false;
      const bool goOn = build.endRound(removed, steps, triangles, maxError, {}, cancelled);
      tm.mainMs += ms(t0);
      ++roundsInPhase;
      if (!goOn) {
        regionsDone = true;
        break;
      }
      if (build.phaseOver(locked)) break;
    }
    t0 = Clock::now();
    step([&](int r) {
      const std::vector<uint8_t> bytes = serializeParts(regions[r]->exportParts());
      MeshParts received;
      deserializeParts(bytes.data(), bytes.size(), received);
      build.addParts(std::move(received));
    }, "export");
    tm.mainMs += ms(t0);
  }
  t0 = Clock::now();
  status = build.finish({}, out);
  tm.mainMs += ms(t0);
  if (trace) std::fprintf(stderr, "finish %.0f ms\n", ms(t0));
  return status;
}

}  // namespace rlod::testing
