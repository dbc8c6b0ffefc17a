#include "rounds/planar_mode.h"

#include <algorithm>

namespace rlod {

PlanarMode::PlanarMode(Triangulation& t, const Options& /*options*/) : t_(t), heights_(t.coordinates().hasHeights()) {}

void PlanarMode::startErrors() {
  if (!errors_) errors_ = std::make_unique<CarriedError>(t_);
}

bool PlanarMode::mayMove(uint32_t v, const Options& options) const {
  return !t_.isLocked(v) && (!t_.isBoundary(v) || !options.keepBoundary);
}

bool PlanarMode::evaluate(uint32_t v, const Options& options, bool byError, float& cost, uint8_t& target) {
  if (byError) return priceByError(v, options, cost, target);
  if (!mayMove(v, options) || contractor_.plan(t_, v, ContractionRules::of(options)) != Immovable::kMovable)
    return false;
  const ContractionPlan& plan = contractor_.plan();
  cost = 0;
  target =
      plan.k == 1 && plan.target < ChosenVertex::kReplan ? static_cast<uint8_t>(plan.target) : ChosenVertex::kReplan;
  return true;
}

bool PlanarMode::priceByError(uint32_t v, const Options& options, float& cost, uint8_t& target) {
  if (!mayMove(v, options) || contractor_.check(t_, v, ContractionRules::of(options)) != Immovable::kMovable)
    return false;
  const Star& star = contractor_.star();
  // 1-step targets, those whose centre alone errs least first: a target whose centre error cannot
  // beat the best cost so far is not even validated, and a measuring scan stops once it cannot beat
  // it. Targets are validated (exactly) only when they come up.
  errors_->load(star);
  ContractionPlanner& planner = contractor_.planner();
  planner.load(t_.coordinates(), star);
  byCentre_.clear();
  for (int p = 0; p < star.size(); ++p)
    if (star.closed || p == 0 || p == star.size() - 1) byCentre_.emplace_back(errors_->centreError(star, p), p);
  // A handful of targets: sorted by insertion, without std::sort's set-up (the order is the same,
  // as no two entries are equal).
  for (size_t i = 1; i < byCentre_.size(); ++i)
    for (size_t j = i; j > 0 && byCentre_[j] < byCentre_[j - 1]; --j) std::swap(byCentre_[j], byCentre_[j - 1]);
  double best = std::numeric_limits<double>::infinity();
  int bestTarget = -1;
  // A star that owns no points costs its centre's error: the first valid target is the best.
  const bool empty = errors_->ownsNothing();
  for (const auto& [centre, candidate] : byCentre_) {
    if (centre >= best) break;
    if (!planner.isOneStepTarget(candidate)) continue;
    const double c = empty ? centre : errors_->fanCost(star, candidate, best);
    if (c < best || bestTarget < 0) best = c, bestTarget = candidate;
    if (empty) break;
  }
  target = ChosenVertex::kReplan;
  if (bestTarget >= 0) {
    if (bestTarget < ChosenVertex::kReplan)
      target = static_cast<uint8_t>(bestTarget);
    else
      contractor_.setOneStepPlan(bestTarget);  // kept for carryOut()
  } else {
    // No 1-step target: the smallest-k plan, measured over its triangles.
    if (contractor_.plan(t_, v, ContractionRules::of(options)) != Immovable::kMovable) return false;
    best = errors_->cost(contractor_.star(), contractor_.plan().triangles);
  }
  cost = static_cast<float>(best);
  return true;
}

CarriedOut PlanarMode::carryOut(const ChosenVertex& chosen, const Star& star, const Options& options, bool byError,
                                bool /*targetChanged*/, std::vector<int32_t>& triangles) {
  if (chosen.target != ChosenVertex::kReplan) {
    ContractionPlanner::oneStepTriangles(star, chosen.target, triangles);
    return {true, chosen.target, 1, 0};
  }
  // A k-step plan (or a 1-step one at degree >= 255): planned again the same way, on the same star.
  float cost;
  uint8_t target;
  if (!evaluate(chosen.vertex, options, byError, cost, target)) return {false, 0, 0, 0};
  if (target != ChosenVertex::kReplan) {
    ContractionPlanner::oneStepTriangles(star, target, triangles);
    return {true, target, 1, 0};
  }
  const ContractionPlan& plan = contractor_.plan();
  triangles = plan.triangles;
  return {true, plan.target, plan.k, static_cast<int>(plan.flipped.size())};
}

PlanarMode::Dealt PlanarMode::deal(const Star& star, const std::vector<int32_t>& triangles,
                                   const std::vector<int32_t>& newSlots) {
  if (!errors_) return {nullptr, 0};
  // The star's triangles are about to give their points away: their errors first.
  starErrors_.resize(star.slots.size());
  for (size_t j = 0; j < star.slots.size(); ++j)
    starErrors_[j] = static_cast<float>(errors_->triangleError(star.slots[j]));
  contractionError_ = errors_->deal(star, triangles, newSlots);
  return {starErrors_.data(), contractionError_};
}

}  // namespace rlod
