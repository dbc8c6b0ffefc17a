#include "rounds.h"

#include <algorithm>
#include <utility>

namespace rlod {

RoundRunner::RoundRunner(Triangulation& t, const double* heights) : t_(t), heights_(heights) {
  const uint32_t n = t.inputVertexCount();
  for (uint32_t v = 0; v < n; ++v)
    if (t.isAlive(v)) alive_.push_back(v);
  state_.assign(n, kUnknown);
  error_.assign(n, 0.0f);
  blocked_.assign(n, 0);
}

bool RoundRunner::isCandidate(uint32_t v, const RoundOptions& options) {
  if (state_[v] != kUnknown) return state_[v] == kCandidate;
  bool ok = false;
  if (!t_.isLocked(v) && (!t_.isBoundary(v) || !options.keepBoundary)) {
    ok = contractor_.plan(t_, v, rules(options), heightsFor(options)) == Immovable::kMovable;
    if (ok) error_[v] = static_cast<float>(contractor_.plan().error);
  }
  state_[v] = ok ? kCandidate : kRejected;
  return ok;
}

void RoundRunner::blockNeighbours(uint32_t v) {
  t_.forEachNeighbour(v, [&](uint32_t u) { blocked_[u] = stamp_; });
}

void RoundRunner::keepPlan(uint32_t v, bool justPlanned) {
  // The contractor holds v's plan only when isCandidate(v) has just made it.
  if (!justPlanned) contractor_.plan(t_, v, rules(cachedFor_), heightsFor(cachedFor_));
  const ContractionPlan& plan = contractor_.plan();
  kept_.push_back({v, contractor_.star().link[plan.target], plan.k, static_cast<int>(plan.flipped.size()),
                   static_cast<uint32_t>(keptTriangles_.size()), static_cast<uint32_t>(plan.triangles.size())});
  keptTriangles_.insert(keptTriangles_.end(), plan.triangles.begin(), plan.triangles.end());
}

void RoundRunner::select(const RoundOptions& options, std::vector<uint32_t>& chosen) {
  chosen.clear();
  kept_.clear();
  keptTriangles_.clear();
  const bool sameOptions = cacheValid_ && cachedFor_.maxDegree == options.maxDegree &&
                           cachedFor_.maxSteps == options.maxSteps &&
                           cachedFor_.keepBoundary == options.keepBoundary && cachedFor_.priority == options.priority;
  if (!sameOptions) std::fill(state_.begin(), state_.end(), kUnknown);
  cachedFor_ = options;
  cacheValid_ = true;
  ++stamp_;
  if (options.priority == Priority::kIndex) {
    for (uint32_t v : alive_) {
      if (blocked_[v] == stamp_) continue;
      const bool planning = state_[v] == kUnknown;
      if (!isCandidate(v, options)) continue;
      chosen.push_back(v);
      keepPlan(v, planning);
      blocked_[v] = stamp_;
      blockNeighbours(v);
    }
    return;
  }
  std::vector<std::pair<float, uint32_t>> order;
  for (uint32_t v : alive_)
    if (isCandidate(v, options)) order.emplace_back(error_[v], v);
  std::sort(order.begin(), order.end());
  for (const auto& entry : order) {
    const uint32_t v = entry.second;
    if (blocked_[v] == stamp_) continue;
    chosen.push_back(v);
    keepPlan(v, false);
    blocked_[v] = stamp_;
    blockNeighbours(v);
  }
}

void RoundRunner::contract(std::vector<Contraction>& done, StarListener* listener) {
  done.clear();
  for (const KeptPlan& plan : kept_) {
    // The star is read again for its outer half-edges, which neighbouring contractions may have
    // renewed; its link order is unchanged.
    t_.star(plan.vertex, star_);
    triangles_.assign(keptTriangles_.begin() + plan.firstTriangle,
                      keptTriangles_.begin() + plan.firstTriangle + plan.triangleCount);
    for (uint32_t u : star_.link) state_[u] = kUnknown;
    t_.replaceStar(star_, triangles_, listener);
    state_[plan.vertex] = kRejected;
    done.push_back({plan.vertex, plan.target, plan.k, plan.flips});
  }
  kept_.clear();
  alive_.erase(std::remove_if(alive_.begin(), alive_.end(), [&](uint32_t v) { return !t_.isAlive(v); }),
               alive_.end());
}

}  // namespace rlod
