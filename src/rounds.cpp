#include "rounds.h"

#include <algorithm>
#include <utility>

namespace rlod {

RoundRunner::RoundRunner(Triangulation& t) : t_(t), heights_(t.coordinates().hasHeights()) {
  const uint32_t n = t.inputVertexCount();
  state_.assign(n, kUnknown);
  blocked_.assign(n, 0);
}

template <typename Visit>
void RoundRunner::forEachAlive(Visit visit) {
  if (aliveListed_) {
    for (uint32_t v : alive_) visit(v);
    return;
  }
  const uint32_t n = t_.inputVertexCount();
  for (uint32_t v = 0; v < n; ++v)
    if (t_.isAlive(v)) visit(v);
}

bool RoundRunner::isCandidate(uint32_t v, const Options& options) {
  if (state_[v] != kUnknown) return state_[v] == kCandidate;
  bool ok = false;
  if (!t_.isLocked(v) && (!t_.isBoundary(v) || !options.keepBoundary)) {
    ok = contractor_.plan(t_, v, ContractionRules::of(options), heightsFor(options)) == Immovable::kMovable;
    if (ok && !error_.empty()) error_[v] = static_cast<float>(contractor_.plan().error);
  }
  state_[v] = ok ? kCandidate : kRejected;
  return ok;
}

void RoundRunner::blockNeighbours(uint32_t v) {
  t_.forEachNeighbour(v, [&](uint32_t u) { blocked_[u] = stamp_; });
}

void RoundRunner::keepPlan(uint32_t v, bool justPlanned) {
  // The contractor holds v's plan only when isCandidate(v) has just made it.
  if (!justPlanned) contractor_.plan(t_, v, ContractionRules::of(cachedFor_), heightsFor(cachedFor_));
  const ContractionPlan& plan = contractor_.plan();
  kept_.push_back({v, static_cast<uint32_t>(plan.target), static_cast<uint16_t>(plan.k),
                   static_cast<uint16_t>(plan.flipped.size())});
  if (plan.k != 1) keptTriangles_.insert(keptTriangles_.end(), plan.triangles.begin(), plan.triangles.end());
}

void RoundRunner::select(const Options& options, std::vector<uint32_t>& chosen) {
  select(options);
  chosen.clear();
  for (const KeptPlan& plan : kept_) chosen.push_back(plan.vertex);
}

uint32_t RoundRunner::select(const Options& options) {
  if (contracted_ && !aliveListed_) {
    alive_.reserve(t_.vertexCount());
    forEachAlive([&](uint32_t v) { alive_.push_back(v); });
    aliveListed_ = true;
  }
  kept_.clear();
  // Rounds choose about a quarter of the vertices; growing from there avoids most copies.
  if (kept_.capacity() == 0) kept_.reserve(t_.vertexCount() / 4);
  keptTriangles_.clear();
  const bool sameOptions = cacheValid_ && cachedFor_.maxDegree == options.maxDegree &&
                           cachedFor_.maxSteps == options.maxSteps &&
                           cachedFor_.keepBoundary == options.keepBoundary && cachedFor_.priority == options.priority;
  if (!sameOptions) std::fill(state_.begin(), state_.end(), kUnknown);
  if (options.priority == Priority::kError && error_.empty()) {
    error_.assign(state_.size(), 0.0f);
    std::fill(state_.begin(), state_.end(), kUnknown);  // their errors were not kept
  }
  cachedFor_ = options;
  cacheValid_ = true;
  if (++stamp_ == 0) {  // the 8-bit stamp wrapped: old marks could match again
    std::fill(blocked_.begin(), blocked_.end(), 0);
    stamp_ = 1;
  }
  if (options.priority == Priority::kIndex) {
    forEachAlive([&](uint32_t v) {
      if (blocked_[v] == stamp_) return;
      const bool planning = state_[v] == kUnknown;
      if (!isCandidate(v, options)) return;
      keepPlan(v, planning);
      blocked_[v] = stamp_;
      blockNeighbours(v);
    });
    return static_cast<uint32_t>(kept_.size());
  }
  std::vector<std::pair<float, uint32_t>> order;
  order.reserve(t_.vertexCount());  // at most one per vertex: growing by doubling would peak at 3x
  forEachAlive([&](uint32_t v) {
    if (isCandidate(v, options)) order.emplace_back(error_[v], v);
  });
  std::sort(order.begin(), order.end());
  for (const auto& entry : order) {
    const uint32_t v = entry.second;
    if (blocked_[v] == stamp_) continue;
    keepPlan(v, false);
    blocked_[v] = stamp_;
    blockNeighbours(v);
  }
  return static_cast<uint32_t>(kept_.size());
}

void RoundRunner::contract(std::vector<Contraction>& done, StarListener* listener) {
  done.clear();
  contractKept(listener, [&](const Contraction& c) { done.push_back(c); });
}

void RoundRunner::contract(StarListener* listener, std::vector<uint32_t>& steps) {
  steps.clear();
  contractKept(listener, [&](const Contraction& c) {
    if (steps.size() <= static_cast<size_t>(c.k)) steps.resize(c.k + 1, 0);
    ++steps[c.k];
  });
}

template <typename Report>
void RoundRunner::contractKept(StarListener* listener, Report report) {
  size_t nextTriangle = 0;
  for (const KeptPlan& plan : kept_) {
    // The star is read again for its outer half-edges, which neighbouring contractions may have
    // renewed; its link order is unchanged.
    t_.star(plan.vertex, star_);
    if (plan.k == 1) {
      ContractionPlanner::oneStepTriangles(star_, plan.target, triangles_);
    } else {
      // The link polygon of L vertices becomes L - 2 triangles.
      const size_t count = 3 * (star_.link.size() - 2);
      triangles_.assign(keptTriangles_.begin() + nextTriangle, keptTriangles_.begin() + nextTriangle + count);
      nextTriangle += count;
    }
    const uint32_t target = star_.link[plan.target];
    for (uint32_t u : star_.link) state_[u] = kUnknown;
    t_.replaceStar(star_, triangles_, listener);
    state_[plan.vertex] = kRejected;
    report(Contraction{plan.vertex, target, plan.k, plan.flips});
  }
  kept_.clear();
  if (aliveListed_)
    alive_.erase(std::remove_if(alive_.begin(), alive_.end(), [&](uint32_t v) { return !t_.isAlive(v); }),
                 alive_.end());
  contracted_ = true;
}

}  // namespace rlod
