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
    const double* heights = options.priority == Priority::kError ? heights_ : nullptr;
    ok = contractor_.plan(t_, v, rules(options), heights) == Immovable::kMovable;
    if (ok && heights)
      error_[v] = static_cast<float>(ContractionPlanner::verticalError(
          t_.coordinates(), heights, contractor_.star(), contractor_.plan().triangles));
  }
  state_[v] = ok ? kCandidate : kRejected;
  return ok;
}

void RoundRunner::blockNeighbours(uint32_t v) {
  t_.star(v, scratch_);
  for (uint32_t u : scratch_.link) blocked_[u] = stamp_;
}

void RoundRunner::select(const RoundOptions& options, std::vector<uint32_t>& chosen) {
  chosen.clear();
  const bool sameOptions = cacheValid_ && cachedFor_.maxDegree == options.maxDegree &&
                           cachedFor_.maxSteps == options.maxSteps &&
                           cachedFor_.keepBoundary == options.keepBoundary && cachedFor_.priority == options.priority;
  if (!sameOptions) std::fill(state_.begin(), state_.end(), kUnknown);
  cachedFor_ = options;
  cacheValid_ = true;
  ++stamp_;
  if (options.priority == Priority::kIndex) {
    for (uint32_t v : alive_) {
      if (blocked_[v] == stamp_ || !isCandidate(v, options)) continue;
      chosen.push_back(v);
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
    blocked_[v] = stamp_;
    blockNeighbours(v);
  }
}

void RoundRunner::contract(const std::vector<uint32_t>& chosen, const RoundOptions& options,
                           std::vector<Contraction>& done, StarListener* listener) {
  done.clear();
  const double* heights = options.priority == Priority::kError ? heights_ : nullptr;
  for (uint32_t v : chosen) {
    // Re-plan: the plan is cheap and deterministic, so it is the same one the selection saw.
    if (contractor_.plan(t_, v, rules(options), heights) != Immovable::kMovable) continue;
    const int k = contractor_.plan().k;
    const int flips = static_cast<int>(contractor_.plan().flipped.size());
    for (uint32_t u : contractor_.star().link) state_[u] = kUnknown;
    const uint32_t target = contractor_.apply(t_, listener);
    state_[v] = kRejected;
    done.push_back({v, target, k, flips});
  }
  alive_.erase(std::remove_if(alive_.begin(), alive_.end(), [&](uint32_t v) { return !t_.isAlive(v); }),
               alive_.end());
}

}  // namespace rlod
