#include "build/regions/coordinator.h"

#include <algorithm>
#include <utility>

#include "build/regions/region_wire.h"

namespace rlod {

Status Coordinator::start(HierarchyInput input, const Options& options, int workers) {
  workers_ = std::max(1, workers);
  state_ = State::kBetweenPhases;
  regionsDone_ = false;
  parity_ = 0;
  return build_.start(std::move(input), options);
}

RegionStep Coordinator::next() {
  RegionStep step;
  switch (state_) {
    case State::kBetweenPhases: {
      if (regionsDone_ || !build_.regionsPay()) return step;  // kFinish
      // A new phase: the mesh cut across the previous cuts (parity alternates the extent).
      std::vector<RegionMesh> meshes = build_.partition(workers_, parity_, locked_);
      parity_ ^= 1;
      regionCount_ = static_cast<int>(meshes.size());
      step.kind = RegionStep::Kind::kBuild;
      for (RegionMesh& m : meshes) {
        step.meshes.push_back(serializeRegion(m));
        m = RegionMesh();  // each region's memory goes back before the next is written out
      }
      state_ = State::kBuilding;
      return step;
    }
    case State::kInPhase:
      if (!build_.nextRound(plan_)) {
        regionsDone_ = true;
        return exportStep();
      }
      if (!build_.regionsPay()) return exportStep();
      step.kind = RegionStep::Kind::kPrepare;
      step.plan = plan_;
      step.levelVertices = build_.vertexCount();
      step.firstNumbers = std::exchange(firstNumbers_, std::vector<uint32_t>(regionCount_, 0));
      state_ = State::kPreparing;
      return step;
    case State::kChoosing: {
      if (build_.nextBound(admitted_, step.bound, step.caps)) {
        step.kind = RegionStep::Kind::kAdmit;
        return step;
      }
      uint32_t total = 0;
      for (uint32_t a : admitted_) total += a;
      if (build_.tooFew(total)) {
        // Locked vertices hold the candidates back: a new cut, unless this one was new too.
        if (roundsInPhase_ == 0) regionsDone_ = true;
        return exportStep();
      }
      step.kind = RegionStep::Kind::kContract;
      roundsTaken_ = 0;
      removed_ = triangles_ = 0;
      maxError_ = 0;
      steps_.clear();
      state_ = State::kContracting;
      return step;
    }
    case State::kEndingPhase:
      return exportStep();
    default:
      return step;  // a step not yet answered: nothing more to do
  }
}

RegionStep Coordinator::exportStep() {
  RegionStep step;
  step.kind = RegionStep::Kind::kExport;
  step.firstNumbers = firstNumbers_;
  partsTaken_ = 0;
  state_ = State::kExporting;
  return step;
}

void Coordinator::tookBuilt() {
  firstNumbers_.assign(regionCount_, 0);
  roundsInPhase_ = 0;
  state_ = State::kInPhase;
}

void Coordinator::tookHistograms(std::vector<std::vector<uint32_t>> histograms) {
  build_.beginChoice(plan_, std::move(histograms));
  admitted_.assign(regionCount_, 0);
  state_ = State::kChoosing;
}

void Coordinator::tookAdmitted(std::vector<uint32_t> admitted) { admitted_ = std::move(admitted); }

Status Coordinator::tookRound(const uint32_t* records, size_t wordCount, uint32_t recordCount, uint32_t removed,
                              const std::vector<uint32_t>& steps, uint32_t triangles, double maxError) {
  const uint32_t first = build_.appendRecords(records, wordCount, recordCount);
  if (first == 0) return Status::error("the hierarchy outgrew its 4 GiB log");
  firstNumbers_[roundsTaken_++] = first;
  removed_ += removed;
  triangles_ += triangles;
  maxError_ = std::max(maxError_, maxError);
  if (steps_.size() < steps.size()) steps_.resize(steps.size(), 0);
  for (size_t k = 0; k < steps.size(); ++k) steps_[k] += steps[k];
  return Status::success();
}

Status Coordinator::endRound(const Progress& progress) {
  bool cancelled = false;
  const bool goOn = build_.endRound(removed_, steps_, triangles_, maxError_, progress, cancelled);
  ++roundsInPhase_;
  if (cancelled) return Status::cancel();
  if (!goOn) regionsDone_ = true;
  state_ = !goOn || build_.phaseOver(locked_) ? State::kEndingPhase : State::kInPhase;
  return Status::success();
}

void Coordinator::tookParts(MeshParts parts) {
  build_.addParts(std::move(parts));
  if (++partsTaken_ == regionCount_) state_ = State::kBetweenPhases;
}

}  // namespace rlod
