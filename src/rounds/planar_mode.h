// Planar mode's part of the rounds (rounds.h): which vertex may move, its plan, and its price by the
// carried vertical error (carried_error.h).
//
// A candidate is priced by the error its contraction would leave, minimised over its 1-step
// targets (docs/DESIGN.md, "Error-driven levels"); a vertex with none is priced by its smallest-k
// plan. Without heights, or under priority kIndex, there is no price: the plan is the planner's
// smallest-k one.
#pragma once
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "base/options.h"
#include "contraction/contraction.h"
#include "errors/carried_error.h"
#include "mesh/triangulation.h"
#include "rounds/round_mode.h"

namespace rlod {

class PlanarMode {
 public:
  // A round sorts its line in batches of this many times the contractions it still wants (plus
  // 1024): at the default roundFraction the whole line, sorted once.
  static constexpr size_t kBatchPerWanted = 8;

  PlanarMode(Triangulation& t, const Options& options);

  bool canCarryError() const { return heights_; }
  // Called before the first round under priority kError: from then on contractions deal the error.
  void startErrors();
  bool carriesError() const { return errors_ != nullptr; }
  Options adjust(const Options& options, uint32_t /*vertexCount*/) const { return options; }
  // Lets the carried error price through the residual tree once a level has at most 1/priceFrom of
  // the input's vertices, and drop its lists (dealing through the tree too) from 1/dropFrom
  // (CarriedError::switchToIndex; kNever: not at all): the rounds of one instance allow it
  // (round_loop.h); regions of a build in workers, which hand their points over, do not. The
  // measures are the same either way. 0 asks for the defaults: from n/16384 for inputs of at least
  // kIndexMinInput vertices, else never -- where the lists' coarse rounds cost what the whole input
  // holds and outgrow the caches, the tree's cost what the level holds; below it the tree's O(n)
  // build ate the gain (docs/DESIGN.md, "The residual tree").
  static constexpr uint32_t kNever = 0xFFFFFFFFu;
  static constexpr uint32_t kIndexFrom = 16384, kIndexMinInput = 1u << 20;
  void allowIndex(uint32_t priceFrom, uint32_t dropFrom) {
    const uint32_t byDefault = t_.inputVertexCount() >= kIndexMinInput ? kIndexFrom : kNever;
    priceFrom_ = priceFrom ? priceFrom : byDefault;
    dropFrom_ = dropFrom ? dropFrom : byDefault;
  }
  void startRound(uint32_t vertexCount) {
    if (!errors_) return;
    const uint64_t scaled = vertexCount, n = t_.inputVertexCount();
    const bool price = priceFrom_ != kNever && scaled * priceFrom_ <= n;
    const bool drop = dropFrom_ != kNever && scaled * dropFrom_ <= n;
    if ((price && !errors_->indexed()) || (drop && !errors_->listsDropped()))
      if (!errors_->switchToIndex(drop)) priceFrom_ = dropFrom_ = kNever;
  }
  // A vertex whose star changed keeps its stale price until it comes up.
  bool guess(uint32_t /*v*/, const Options& /*options*/) { return true; }
  // Plans v (and under byError prices it): false when it cannot move. The plan is left in the
  // contractor for carryOut().
  bool evaluate(uint32_t v, const Options& options, bool byError, float& cost, uint8_t& target);
  // Rounds never stop early: the whole share of the level is taken.
  double dearest(const Options& /*options*/, uint32_t /*vertexCount*/) {
    return std::numeric_limits<double>::infinity();
  }
  // No planar price counts as free (rounds take their whole share anyway).
  double freePrice() const { return -1; }
  bool mayStopShort(bool /*onlyFree*/) const { return false; }
  bool distrustsGuesses() const { return false; }  // rounds.h
  size_t firstBatch(size_t /*fewest*/) const { return std::numeric_limits<size_t>::max(); }

  void beginContract() {}
  // The chosen vertex's new triangles (link positions of `star`, three each) into `triangles`.
  CarriedOut carryOut(const ChosenVertex& chosen, const Star& star, const Options& options, bool byError,
                      bool targetChanged, std::vector<int32_t>& triangles);
  // After the star's triangles were replaced: deals the carried error.
  struct Dealt {
    const float* starErrors;
    double error;
  };
  Dealt deal(const Star& star, const std::vector<int32_t>& triangles, const std::vector<int32_t>& newSlots);
  // The link vertices' stars now hold the new triangles, whose points a contraction of theirs must
  // deal again: their stale prices rise to that error, a likelier guess of what a new measure gives.
  void raiseStale(const Star& star, std::vector<float>& cost) const {
    if (!errors_) return;
    for (uint32_t u : star.link) cost[u] = std::max(cost[u], static_cast<float>(contractionError_));
  }
  // Reads the carried error's list of a triangle the next candidate's star holds (rounds.h, touch).
  int32_t touch(uint32_t slot) const { return errors_ ? errors_->touch(slot) : 0; }
  // Planar boundaries never slide off the input (surface_mode.h has the reach of slid borders).
  float borderReach(uint32_t /*v*/) const { return 0; }
  void raiseBorderReach(uint32_t /*v*/, float /*reach*/) {}

  bool indexed() const { return errors_ && errors_->indexed(); }
  bool listsDropped() const { return errors_ && errors_->listsDropped(); }
  double levelMaxError() const { return errors_->maxError(); }
  double triangleError(uint32_t slot) const { return errors_->triangleError(slot); }
  void compactAlongside() {
    if (errors_) errors_->compactAlongside();
  }
  // The carried points, for a region's hand-over (null without carried errors).
  PointLists* pointLists() { return errors_ && !errors_->listsDropped() ? &errors_->lists() : nullptr; }

 private:
  bool mayMove(uint32_t v, const Options& options) const;
  bool priceByError(uint32_t v, const Options& options, float& cost, uint8_t& target);

  Triangulation& t_;
  const bool heights_;
  Contractor contractor_;
  std::unique_ptr<CarriedError> errors_;
  std::vector<std::pair<double, int32_t>> byCentre_;  // scratch of priceByError()
  std::vector<float> starErrors_;
  double contractionError_ = 0;
  uint32_t priceFrom_ = kNever, dropFrom_ = kNever;
};

}  // namespace rlod
