// The loop of a build in workers as a step machine (docs/DESIGN.md "Builds in workers"): next()
// says what every region is to do, and the regions' answers come back through the took...() calls.
// Whoever carries the messages -- wasm/async-build.js across workers, tests/native/region_driver.h
// region after region in one process -- takes no decision of its own: phases, rounds, the price
// bounds, when a phase ends and when the regions stop paying are all decided here (with
// AsyncBuild's policy and choice).
//
//   start -> { build -> (prepare -> admit* -> contract)* -> export }* -> finish
#pragma once
#include <cstdint>
#include <vector>

#include "base/status.h"
#include "build/build_hierarchy.h"
#include "build/regions/async_build.h"
#include "build/regions/region.h"

namespace rlod {

// One step for every region of the current phase.
struct RegionStep {
  enum class Kind {
    kBuild,     // each region starts a session from its mesh: `meshes` (serializeRegion's bytes)
    kPrepare,   // each region lines up its candidates for `plan` (levelVertices: the whole level's)
    kAdmit,     // each region admits the cheapest up to `bound`, at most caps[r] in all this round
    kContract,  // each region contracts what it admitted and hands its round back
    kExport,    // each region hands its parts back: the phase is over
    kFinish,    // no region: the rounds left run in the caller's instance (finish())
  };
  Kind kind = Kind::kFinish;
  std::vector<std::vector<uint8_t>> meshes;
  RoundPlan plan;
  uint32_t levelVertices = 0;
  double bound = 0;
  std::vector<uint32_t> caps;
  // kPrepare and kExport: the number of each region's first record of the last round in the whole
  // build (0: it made none), for RegionSession::assignNumbers before the step.
  std::vector<uint32_t> firstNumbers;
};

class Coordinator {
 public:
  // Checks the input and options as buildHierarchy does; `workers`: the regions a phase is cut into.
  Status start(HierarchyInput input, const Options& options, int workers);
  bool isSurface() const { return build_.isSurface(); }
  int regionCount() const { return regionCount_; }

  // The next step; each is answered (but kFinish) before next() is called again.
  RegionStep next();
  // kBuild's answer: every region has its session.
  void tookBuilt();
  // kPrepare's answer: each region's histogram of prices, in region order.
  void tookHistograms(std::vector<std::vector<uint32_t>> histograms);
  // kAdmit's answer: how many each region has admitted this round so far.
  void tookAdmitted(std::vector<uint32_t> admitted);
  // kContract's answer, a region at a time in region order: its round's records (RegionRound's
  // format) and counts. Then endRound() once for the round (progress(level, vertices) may cancel).
  Status tookRound(const uint32_t* records, size_t wordCount, uint32_t recordCount, uint32_t removed,
                   const std::vector<uint32_t>& steps, uint32_t triangles, double maxError);
  Status endRound(const Progress& progress);
  // kExport's answer, a region at a time: its parts.
  void tookParts(MeshParts parts);

  // After kFinish: the rounds left, in this instance, and the hierarchy.
  Status finish(const Progress& progress, Hierarchy& out) { return build_.finish(progress, out); }

 private:
  enum class State {
    kBetweenPhases,
    kBuilding,
    kInPhase,
    kPreparing,
    kChoosing,
    kContracting,
    kEndingPhase,
    kExporting
  };
  RegionStep exportStep();

  AsyncBuild build_;
  State state_ = State::kBetweenPhases;
  int workers_ = 1, regionCount_ = 0, parity_ = 0, roundsInPhase_ = 0, partsTaken_ = 0, roundsTaken_ = 0;
  bool regionsDone_ = false;
  uint32_t locked_ = 0;
  RoundPlan plan_;
  std::vector<uint32_t> admitted_, firstNumbers_, steps_;
  uint32_t removed_ = 0, triangles_ = 0;
  double maxError_ = 0;
};

}  // namespace rlod
