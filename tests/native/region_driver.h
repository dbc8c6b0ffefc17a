// A build in regions run in one process, region after region: it carries the core's coordinator
// (src/build/regions/coordinator.h) to RegionSessions through the wire format, as
// wasm/async-build.js carries it to workers, and decides nothing itself, so that native tests
// check what a build in workers produces (validity, pins, cuts, quality against one instance,
// determinism) from the same loop.
#pragma once
#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <string>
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
  Coordinator coordinator;
  Status status = coordinator.start(std::move(input), options, regionCount);
  if (!status.ok) return status;
  tm.mainMs += ms(t0);
  std::vector<std::unique_ptr<RegionSession>> regions;
  // Runs work(r) for every region, timed as if the regions ran at once.
  auto everyRegion = [&](const char* what, auto work) {
    double slowest = 0;
    for (int r = 0; r < static_cast<int>(regions.size()); ++r) {
      const auto s = Clock::now();
      work(r);
      const double took = ms(s);
      tm.regionsMs += took;
      tm.byStep[what] += took;
      slowest = std::max(slowest, took);
    }
    tm.slowestMs += slowest;
  };
  auto assignNumbers = [&](const RegionStep& step, int r) {
    if (step.firstNumbers[r]) regions[r]->assignNumbers(step.firstNumbers[r]);
  };
  for (;;) {
    t0 = Clock::now();
    RegionStep step = coordinator.next();
    tm.mainMs += ms(t0);
    using Kind = RegionStep::Kind;
    if (step.kind == Kind::kFinish) break;
    switch (step.kind) {
      case Kind::kBuild:
        ++tm.phases;
        regions.clear();
        regions.resize(step.meshes.size());
        everyRegion("build", [&](int r) {
          RegionMesh received;
          deserializeRegion(step.meshes[r].data(), step.meshes[r].size(), received);
          std::vector<uint8_t>().swap(step.meshes[r]);
          regions[r] = RegionSession::create(coordinator.isSurface(), options);
          regions[r]->build(std::move(received));
        });
        coordinator.tookBuilt();
        break;
      case Kind::kPrepare: {
        std::vector<std::vector<uint32_t>> histograms(regions.size());
        everyRegion("prepare", [&](int r) {
          assignNumbers(step, r);
          regions[r]->prepare(step.plan.options, step.plan.fewest, step.levelVertices, histograms[r]);
        });
        t0 = Clock::now();
        coordinator.tookHistograms(std::move(histograms));
        tm.mainMs += ms(t0);
        break;
      }
      case Kind::kAdmit: {
        std::vector<uint32_t> admitted(regions.size());
        everyRegion("admit", [&](int r) { admitted[r] = regions[r]->admit(step.bound, step.caps[r]); });
        coordinator.tookAdmitted(std::move(admitted));
        break;
      }
      case Kind::kContract: {
        std::vector<RegionRound> rounds(regions.size());
        everyRegion("contract", [&](int r) { regions[r]->contract(rounds[r]); });
        t0 = Clock::now();
        for (const RegionRound& round : rounds) {
          status = coordinator.tookRound(round.records.data(), round.records.size(), round.recordCount, round.removed,
                                         round.steps, round.triangles, round.maxError);
          if (!status.ok) return status;
        }
        status = coordinator.endRound({});
        if (!status.ok) return status;
        tm.mainMs += ms(t0);
        break;
      }
      case Kind::kExport:
        everyRegion("export", [&](int r) {
          assignNumbers(step, r);
          const std::vector<uint8_t> bytes = serializeParts(regions[r]->exportParts());
          MeshParts received;
          deserializeParts(bytes.data(), bytes.size(), received);
          coordinator.tookParts(std::move(received));
        });
        regions.clear();
        break;
      case Kind::kFinish:
        break;
    }
  }
  t0 = Clock::now();
  status = coordinator.finish({}, out);
  tm.mainMs += ms(t0);
  return status;
}

}  // namespace rlod::testing
