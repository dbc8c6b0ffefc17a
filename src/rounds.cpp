#include "rounds.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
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

bool RoundRunner::mayMove(uint32_t v, const Options& options) const {
  return !t_.isLocked(v) && (!t_.isBoundary(v) || !options.keepBoundary);
}

bool RoundRunner::isCandidate(uint32_t v, const Options& options) {
  if (state_[v] != kUnknown) return state_[v] == kCandidate;
  const bool ok = mayMove(v, options) && contractor_.plan(t_, v, ContractionRules::of(options)) == Immovable::kMovable;
  state_[v] = ok ? kCandidate : kRejected;
  return ok;
}

bool RoundRunner::evaluate(uint32_t v, const Options& options) {
  state_[v] = kRejected;
  if (!mayMove(v, options) || contractor_.check(t_, v, ContractionRules::of(options)) != Immovable::kMovable) return false;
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
  uint8_t target = kReplan;
  if (bestTarget >= 0) {
    target = bestTarget < kReplan ? static_cast<uint8_t>(bestTarget) : kReplan;
    if (target == kReplan) contractor_.setOneStepPlan(bestTarget);  // kept by keepPlan()
  } else {
    // No 1-step target: the smallest-k plan, measured over its triangles.
    if (contractor_.plan(t_, v, ContractionRules::of(options)) != Immovable::kMovable) return false;
    best = errors_->cost(contractor_.star(), contractor_.plan().triangles);
  }
  cost_[v] = static_cast<float>(best);
  target_[v] = target;
  state_[v] = kCandidate;
  return true;
}

void RoundRunner::blockNeighbours(uint32_t v) {
  t_.forEachNeighbour(v, [&](uint32_t u) { blocked_[u] = stamp_; });
}

void RoundRunner::keepPlan(uint32_t v, bool justPlanned) {
  // The contractor holds v's plan only when isCandidate(v) has just made it.
  if (!justPlanned) contractor_.plan(t_, v, ContractionRules::of(cachedFor_));
  const ContractionPlan& plan = contractor_.plan();
  kept_.push_back({v, static_cast<uint32_t>(plan.target), static_cast<uint16_t>(plan.k),
                   static_cast<uint16_t>(plan.flipped.size()), static_cast<uint32_t>(keptTriangles_.size())});
  if (plan.k != 1) keptTriangles_.insert(keptTriangles_.end(), plan.triangles.begin(), plan.triangles.end());
}

void RoundRunner::keepChosenTarget(uint32_t v) {
  // A measured 1-step plan needs only its target: v's star has not changed since (it would be
  // kUnknown otherwise), so the fan is valid and the same.
  if (target_[v] != kReplan) {
    kept_.push_back({v, target_[v], 1, 0, 0});
    return;
  }
  // A k-step plan (or a 1-step one at degree >= 255): plan again, the same way, and keep it.
  evaluate(v, cachedFor_);
  if (target_[v] != kReplan) {
    kept_.push_back({v, target_[v], 1, 0, 0});
    return;
  }
  keepPlan(v, true);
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
  keptTriangles_.clear();
  const bool sameOptions = cacheValid_ && cachedFor_.maxDegree == options.maxDegree &&
                           cachedFor_.maxSteps == options.maxSteps &&
                           cachedFor_.keepBoundary == options.keepBoundary && cachedFor_.priority == options.priority;
  if (!sameOptions) std::fill(state_.begin(), state_.end(), kUnknown);
  const bool byError = options.priority == Priority::kError && heights_;
  if (byError && !errors_) {
    errors_ = std::make_unique<CarriedError>(t_);
    cost_.assign(state_.size(), -1.0f);
    target_.assign(state_.size(), kReplan);
    std::fill(state_.begin(), state_.end(), kUnknown);  // their costs were never measured
  }
  cachedFor_ = options;
  cacheValid_ = true;
  if (++stamp_ == 0) {  // the 8-bit stamp wrapped: old marks could match again
    std::fill(blocked_.begin(), blocked_.end(), 0);
    stamp_ = 1;
  }
  return byError ? selectByError(options) : selectByIndex(options);
}

uint32_t RoundRunner::selectByIndex(const Options& options) {
  // Rounds choose about a quarter of the vertices; growing from there avoids most copies.
  if (kept_.capacity() == 0) kept_.reserve(t_.vertexCount() / 4);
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

uint32_t RoundRunner::selectByError(const Options& options) {
  const uint32_t n = t_.vertexCount();
  uint32_t want = static_cast<uint32_t>(std::ceil(options.roundFraction * n));
  if (options.minVertices < n) want = std::min(want, n - options.minVertices);
  want = std::max(want, 1u);
  if (kept_.capacity() < want) kept_.reserve(want);
  // Every candidate with its cost; never measured vertices are measured now, in id order (the
  // triangulation is walked coherently). Changed ones keep their stale cost for the moment.
  // At most one entry per vertex: reserved (growing by doubling would peak at 3x), and given back as
  // the levels shrink, so that it does not hold the first level's size to the end.
  heap_.clear();
  if (heap_.capacity() > 2 * static_cast<size_t>(n)) heap_.shrink_to_fit();
  heap_.reserve(n);
  forEachAlive([&](uint32_t v) {
    if (state_[v] == kRejected) return;
    if (state_[v] == kUnknown && cost_[v] < 0 && !evaluate(v, options)) return;
    heap_.push_back(lineEntry(cost_[v], v));
  });
  // Batches of the cheapest, each a lazy priority queue: a changed member is measured again when it
  // comes up, and admitted only when its cost is still the cheapest in the batch and no more than
  // every cost outside it; a dearer one goes back in line, or back to the pool beyond the batch.
  // Members next to an admitted vertex are passed over unmeasured. A batch is sorted once and read
  // in order (cheaper than a heap); only the members measured again wait in a heap, kept in the
  // batch's already read part (one goes in only after one came out, so it never runs into the unread).
  const auto cheapestFirst = std::greater<uint64_t>();
  uint32_t admitted = 0;
  size_t pool = 0;  // heap_[pool..] is still to be considered
  while (admitted < want && pool < heap_.size()) {
    const size_t end = std::min(heap_.size(), pool + 8 * static_cast<size_t>(want - admitted) + 1024);
    uint64_t* const first = heap_.data() + pool;
    uint64_t* const last = heap_.data() + end;
    if (end < heap_.size()) std::nth_element(first, last, heap_.data() + heap_.size());
    const float outside = end < heap_.size() ? costOf(*last) : std::numeric_limits<float>::infinity();
    sortLine(first, last);
    uint64_t* next = first;         // [next, last): sorted, unread
    uint64_t* requeuedEnd = first;  // [first, requeuedEnd): the heap of members measured again
    auto cheapestLeft = [&]() -> uint64_t* {
      if (requeuedEnd != first && (next == last || *first < *next)) return first;
      return next;  // last when nothing is left
    };
    deferred_.clear();
    while (admitted < want) {
      uint64_t* const top = cheapestLeft();
      if (top == last) break;
      const uint32_t v = vertexOf(*top);
      if (top == next) {
        ++next;
        if (last - next > kAhead) touch(vertexOf(next[kAhead]));
      } else {
        std::pop_heap(first, requeuedEnd, cheapestFirst);
        --requeuedEnd;
      }
      if (blocked_[v] == stamp_ || state_[v] == kRejected) continue;
      if (state_[v] == kUnknown) {
        if (!evaluate(v, options)) continue;
        if (cost_[v] > outside) {
          deferred_.push_back(lineEntry(cost_[v], v));
          continue;
        }
        const uint64_t* const rest = cheapestLeft();
        if (rest != last && cost_[v] > costOf(*rest)) {
          *requeuedEnd++ = lineEntry(cost_[v], v);
          std::push_heap(first, requeuedEnd, cheapestFirst);
          continue;
        }
      }
      keepChosenTarget(v);
      blocked_[v] = stamp_;
      blockNeighbours(v);
      ++admitted;
    }
    // The members measured dearer than the pool go back to it, in the places of finished ones.
    pool = end - deferred_.size();
    std::copy(deferred_.begin(), deferred_.end(), heap_.begin() + static_cast<std::ptrdiff_t>(pool));
  }
  // Independent contractions commute: carried out in id order, they walk the mesh coherently.
  radixSort(kept_.data(), kept_.data() + kept_.size(), [](const KeptPlan& k) { return k.vertex; }, 4);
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

void RoundRunner::onStarReplaced(const Star& star, const std::vector<int32_t>& triangles,
                                 const std::vector<int32_t>& newSlots) {
  // The star's triangles are about to give their points away: their errors first.
  starErrors_.resize(star.slots.size());
  for (size_t j = 0; j < star.slots.size(); ++j) starErrors_[j] = static_cast<float>(errors_->triangleError(star.slots[j]));
  contractionError_ = errors_->deal(star, triangles, newSlots);
  if (forward_) forward_->onStarReplaced(star, triangles, newSlots);
}

template <typename Report>
void RoundRunner::contractKept(StarListener* listener, Report report) {
  forward_ = listener;
  StarListener* told = errors_ ? this : listener;
  for (const KeptPlan& plan : kept_) {
    // The star is read again for its outer half-edges, which neighbouring contractions may have
    // renewed; its link order is unchanged.
    t_.star(plan.vertex, star_);
    if (plan.k == 1) {
      ContractionPlanner::oneStepTriangles(star_, plan.target, triangles_);
    } else {
      // The link polygon of L vertices becomes L - 2 triangles.
      const size_t count = 3 * (star_.link.size() - 2);
      triangles_.assign(keptTriangles_.begin() + plan.triangles, keptTriangles_.begin() + plan.triangles + count);
    }
    const uint32_t target = star_.link[plan.target];
    for (uint32_t u : star_.link) state_[u] = kUnknown;
    t_.replaceStar(star_, triangles_, told);
    state_[plan.vertex] = kRejected;
    // The link vertices' stars now hold the new triangles, whose points a contraction of theirs must
    // deal again: their stale costs rise to that error, a likelier guess of what a new measure gives.
    if (errors_)
      for (uint32_t u : star_.link) cost_[u] = std::max(cost_[u], static_cast<float>(contractionError_));
    report(Contraction{plan.vertex, target, plan.k, plan.flips});
  }
  kept_.clear();
  forward_ = nullptr;
  if (aliveListed_)
    alive_.erase(std::remove_if(alive_.begin(), alive_.end(), [&](uint32_t v) { return !t_.isAlive(v); }),
                 alive_.end());
  contracted_ = true;
}

void RoundRunner::compact() {
  if (errors_) errors_->compactAlongside();
  t_.compact();
}

}  // namespace rlod
