#include "surface_rounds.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace rlod {

SurfaceRounds::SurfaceRounds(Triangulation& t, const Options& options)
    : t_(t), byError_(options.priority == Priority::kError), fraction_(options.roundFraction), error_(t) {
  const uint32_t n = t.inputVertexCount();
  state_.assign(n, kUnknown);
  blocked_.assign(n, 0);
  cost_.assign(n, -1.0f);
  if (byError_) deviation_.assign(n, 0.0f);  // read only when pricing
  target_.assign(n, kReplan);
  // The line of candidates holds at most every vertex: reserved once, it never grows by doubling
  // (which copied it on top of the heap in the first round, the build's peak).
  order_.reserve(n);
}

// Locked vertices (pins, pinned edges, cut edges, split and zero-area corners) never move. Unless
// keepBoundary, a boundary vertex may slide along the boundary onto a boundary neighbour when it is
// not a corner: when the boundary runs on straight through it, or turns there by no more than
// maxNormalTurn (the price then counts how far the boundary moves: boundaryTerm()).
bool SurfaceRounds::mayMove(uint32_t v, const Options& options) {
  if (!t_.isAlive(v) || t_.isLocked(v)) return false;
  t_.star(v, star_);
  if (star_.size() > options.maxDegree || star_.size() < 3) return false;
  if (!star_.closed) {
    if (options.keepBoundary) return false;
    const Coordinates& xyz = t_.coordinates();
    const uint32_t before = star_.link.back(), after = star_.link.front();
    const bool straight = collinear3(xyz, before, v, after) && strictlyBetween(xyz, before, v, after);
    if (!straight) {
      const Vec3 in = pointOf(xyz, v) - pointOf(xyz, before), out = pointOf(xyz, after) - pointOf(xyz, v);
      const double d = dot(in, out), c = std::cos(options.maxNormalTurn);
      if (!(d > 0 && d * d >= c * c * dot(in, in) * dot(out, out))) return false;
    }
  }
  if (!planner_.load(t_, star_, options.maxNormalTurn) || planner_.linkRepeatsCallerVertex(t_)) return false;
  return true;
}

// A changed vertex under kError keeps its stale price as a guess: only the cheap refusals are asked.
bool SurfaceRounds::guess(uint32_t v, const Options& options) {
  state_[v] = kRejected;
  if (!t_.isAlive(v) || t_.isLocked(v) || (options.keepBoundary && t_.isBoundary(v))) return false;
  int degree = 0;
  t_.forEachNeighbour(v, [&](uint32_t) { ++degree; });
  if (degree > options.maxDegree || degree < 3) return false;
  state_[v] = kGuessed;
  return true;
}

// For a boundary star: how far the centre lies from the edge that closes the new polygon (the
// stretch of boundary the contraction cuts off, or takes in).
double SurfaceRounds::boundaryTerm() const { return star_.closed ? 0 : planner_.centreToClosingEdge(); }

bool SurfaceRounds::priceOneStep(uint32_t v) {
  // Every target's price is at least the star's worst point plus the gap at the centre: targets
  // are priced in full (and validated) in that order, while that can beat the best valid one.
  const int L = star_.size();
  const double worst = error_.starWorst(star_), boundary = boundaryTerm();
  const bool fans = star_.closed;
  byPrice_.clear();
  fanCentres_.resize(L);
  for (int q = 0; q < L; ++q) {
    if (!star_.closed && q != 0 && q != L - 1) continue;
    double gap;
    if (fans) {
      fanCentres_[q] = planner_.fanCentre(q);
      gap = fanCentres_[q].gap;
    } else {
      ContractionPlanner::oneStepTriangles(star_, q, triangles_);
      gap = planner_.centreGap(triangles_);
    }
    byPrice_.emplace_back(std::max(boundary, worst + gap), q);
  }
  std::sort(byPrice_.begin(), byPrice_.end());
  double best = std::numeric_limits<double>::infinity();
  int bestTarget = -1;
  for (const auto& [least, q] : byPrice_) {
    if (least >= best) break;
    double d;
    if (fans) {
      d = planner_.fanDeviation(q, fanCentres_[q]);
    } else {
      ContractionPlanner::oneStepTriangles(star_, q, triangles_);
      d = planner_.deviation(triangles_);
    }
    const double price = std::max(boundary, worst + d);
    if (price < best && planner_.oneStepValid(t_, q)) best = price, bestTarget = q;
  }
  if (bestTarget < 0) return false;
  cost_[v] = static_cast<float>(best);
  deviation_[v] = static_cast<float>(best - worst);
  target_[v] = bestTarget < kReplan ? static_cast<uint8_t>(bestTarget) : kReplan;
  oneStepTarget_ = bestTarget;
  return true;
}

bool SurfaceRounds::evaluate(uint32_t v, const Options& options) {
  state_[v] = kRejected;
  if (!mayMove(v, options)) return false;
  if (byError_) {
    if (priceOneStep(v)) {
      state_[v] = kCandidate;
      return true;
    }
  } else {
    // Under kIndex the first valid 1-step target is the plan.
    for (int q = 0; q < star_.size(); ++q) {
      if (!star_.closed && q != 0 && q != star_.size() - 1) continue;
      if (!planner_.oneStepValid(t_, q)) continue;
      cost_[v] = 0;
      target_[v] = q < kReplan ? static_cast<uint8_t>(q) : kReplan;
      oneStepTarget_ = q;
      state_[v] = kCandidate;
      return true;
    }
  }
  oneStepTarget_ = -1;
  if (options.maxSteps < 2 || !planner_.plan(t_, options.maxSteps, plan_)) return false;
  if (byError_) {
    const double worst = error_.starWorst(star_), d = planner_.deviation(plan_.triangles);
    cost_[v] = static_cast<float>(std::max(boundaryTerm(), worst + d));
    deviation_[v] = static_cast<float>(cost_[v] - worst);
  }
  target_[v] = kReplan;
  state_[v] = kCandidate;
  return true;
}

uint32_t SurfaceRounds::select(const Options& given) {
  Options options = given;
  const uint32_t n = t_.vertexCount();
  if (byError_ && n < kCoarseVertices) options.maxDegree = std::max(options.maxDegree, kCoarseDegree);
  const bool sameOptions = cacheValid_ && cachedFor_.maxDegree == options.maxDegree &&
                           cachedFor_.maxSteps == options.maxSteps && cachedFor_.keepBoundary == options.keepBoundary &&
                           cachedFor_.maxNormalTurn == options.maxNormalTurn;
  if (!sameOptions) std::fill(state_.begin(), state_.end(), kUnknown);
  cachedFor_ = options;
  cacheValid_ = true;
  if (++stamp_ == 0) {
    std::fill(blocked_.begin(), blocked_.end(), 0);
    stamp_ = 1;
  }
  chosen_.clear();
  order_.clear();
  // Every candidate with its cost: changed ones (and under kIndex all of them) are planned now, in
  // id order, unless under kError they have a stale price to go by (guess()): those are planned
  // only when they come up.
  auto consider = [&](uint32_t v) {
    if (state_[v] == kRejected || !t_.isAlive(v)) return;  // removed vertices are kRejected: tested first
    if (state_[v] == kUnknown && !(byError_ && cost_[v] >= 0 ? guess(v, options) : evaluate(v, options))) return;
    order_.push_back(lineEntry(byError_ ? cost_[v] : 0.0f, v));
  };
  if (aliveListed_) {
    for (uint32_t v : alive_) consider(v);
  } else {
    for (uint32_t v = 0; v < t_.inputVertexCount(); ++v) consider(v);
  }
  uint32_t want = byError_ ? static_cast<uint32_t>(std::ceil(options.roundFraction * n)) : n;
  if (options.minVertices < n) want = std::min(want, n - options.minVertices);
  want = std::max(want, 1u);
  auto admit = [&](uint32_t v, bool fresh) {
    chosen_.push_back({v, target_[v], fresh});
    blocked_[v] = stamp_;
    t_.forEachNeighbour(v, [&](uint32_t u) { blocked_[u] = stamp_; });
  };
  if (!byError_) {
    for (const auto& entry : order_)
      if (chosen_.size() < want && blocked_[vertexOf(entry)] != stamp_) admit(vertexOf(entry), false);
    return static_cast<uint32_t>(chosen_.size());
  }
  // The early stop: past the fewest a round may remove, nothing dearer than kEarlyStop times the
  // level's error -- unless the builder has raised the fraction to keep within the depth budget.
  const size_t fewest = static_cast<size_t>(std::ceil(options.stopFraction * n)) + 1;
  const double dearest = options.roundFraction > fraction_ ? std::numeric_limits<double>::infinity()
                                                           : kEarlyStop * levelMaxError();
  // Cheapest first, lazily: a guessed vertex is planned when it comes up, and admitted only if its
  // cost is still no more than the next in line's (else it goes back in line). The line is order_
  // sorted a batch at a time (a round takes a fraction of it), merged with a heap of those sent
  // back.
  const auto cheapestFirst = std::greater<uint64_t>();
  later_.clear();
  size_t next = 0, batchEnd = 0;
  // A round that stops early takes few: batches start at twice the fewest and double.
  size_t batch = 2 * fewest;
  while (chosen_.size() < want) {
    if (next == batchEnd && next < order_.size()) {
      batchEnd = std::min(order_.size(), next + std::min(batch, 2 * static_cast<size_t>(want - chosen_.size())) + 1024);
      batch *= 2;
      const auto first = order_.begin() + static_cast<std::ptrdiff_t>(next);
      const auto last = order_.begin() + static_cast<std::ptrdiff_t>(batchEnd);
      if (batchEnd < order_.size()) std::nth_element(first, last, order_.end());
      sortLine(order_.data() + next, order_.data() + batchEnd);
    }
    const bool fromBatch = next < batchEnd && (later_.empty() || order_[next] <= later_.front());
    if (!fromBatch && later_.empty()) break;
    uint64_t entry;
    if (fromBatch) {
      entry = order_[next++];
      if (batchEnd - next > kAhead) touch(vertexOf(order_[next + kAhead]));
    } else {
      std::pop_heap(later_.begin(), later_.end(), cheapestFirst);
      entry = later_.back();
      later_.pop_back();
    }
    const uint32_t v = vertexOf(entry);
    if (blocked_[v] == stamp_ || state_[v] == kRejected) continue;
    bool fresh = false;
    if (state_[v] == kGuessed) {
      if (!evaluate(v, options)) continue;
      fresh = true;
      // Next in line: in the batch, or past it (nth_element left the least of the rest at batchEnd).
      const float inLine = next < order_.size() ? costOf(order_[next]) : std::numeric_limits<float>::infinity();
      const float ahead = std::min(inLine, later_.empty() ? std::numeric_limits<float>::infinity() : costOf(later_.front()));
      if (cost_[v] > ahead) {
        later_.push_back(lineEntry(cost_[v], v));
        std::push_heap(later_.begin(), later_.end(), cheapestFirst);
        continue;
      }
    }
    if (chosen_.size() >= fewest && cost_[v] > dearest) break;
    admit(v, fresh);
  }
  // Independent contractions commute: carried out in id order, they walk the mesh coherently.
  radixSort(chosen_.data(), chosen_.data() + chosen_.size(), [](const Chosen& c) { return c.vertex; }, 4);
  return static_cast<uint32_t>(chosen_.size());
}

void SurfaceRounds::contract(StarListener* listener, std::vector<uint32_t>& steps) {
  steps.assign(2, 0);
  levelError_ = -1;
  forward_ = listener;
  for (const Chosen& c : chosen_) {
    // The star is as it was when chosen (no neighbour of it moved), so its geometry checks stand;
    // only the link condition, which reads the link's neighbours, is asked again.
    t_.star(c.vertex, star_);
    int k = 1;
    if (c.target != kReplan) {
      ContractionPlanner::oneStepTriangles(star_, c.target, triangles_);
      // A plan made in this round's select() saw the surface as it is now round its target unless
      // an earlier contraction of the round gave the target (or a copy of it) new edges: that
      // contraction had it in its link and made its state kUnknown (after select() no live
      // vertex's is). Otherwise the link condition is asked again.
      const uint32_t target = star_.link[c.target];
      const bool recheck = !c.fresh || t_.hasCopies(target) || state_[target] == kUnknown;
      planner_.set(star_);
      if (recheck && !planner_.fanLinkConditionHolds(t_, c.target)) {
        state_[c.vertex] = kUnknown;
        continue;
      }
    } else {
      // Planned again the same way (which checks the link condition again).
      if (!evaluate(c.vertex, cachedFor_)) {
        state_[c.vertex] = kUnknown;
        continue;
      }
      if (oneStepTarget_ >= 0) {
        ContractionPlanner::oneStepTriangles(star_, oneStepTarget_, triangles_);
      } else {
        triangles_ = plan_.triangles;
        k = plan_.k;
      }
    }
    for (uint32_t u : star_.link) state_[u] = kUnknown;
    state_[c.vertex] = kRejected;
    t_.replaceStar(star_, triangles_, this);
    // The link vertices' stars now hold some of the new triangles and their points: a stale price
    // rises halfway to the worst of those plus the old price's D, a likelier guess of what pricing
    // again gives. (The full rise overestimates -- the worst point may lie in another link
    // vertex's part of the new star -- and an overestimated guess waits past the early stop while
    // its true price is cheap: over ten meshes the worst RMS ratio per mesh fell from 1.12 to 1.06
    // and the worst Hausdorff ratio from 0.95 to 0.90, geometric means, for 11% more instructions.)
    if (byError_)
      for (uint32_t u : star_.link) cost_[u] = std::max(cost_[u], 0.5f * (dealtWorst_ + deviation_[u]));
    if (steps.size() <= static_cast<size_t>(k)) steps.resize(k + 1, 0);
    ++steps[k];
  }
  chosen_.clear();
  forward_ = nullptr;
  // The live vertices, listed from the second round on (when the first has given memory back), so
  // that later rounds do not walk the removed ones.
  if (!aliveListed_) {
    for (uint32_t v = 0; v < t_.inputVertexCount(); ++v)
      if (t_.isAlive(v)) alive_.push_back(v);
    aliveListed_ = true;
  } else {
    alive_.erase(std::remove_if(alive_.begin(), alive_.end(), [&](uint32_t v) { return !t_.isAlive(v); }), alive_.end());
  }
}

void SurfaceRounds::onStarReplaced(const Star& star, const std::vector<int32_t>& triangles,
                                   const std::vector<int32_t>& newSlots) {
  dealtWorst_ = error_.deal(star, triangles, newSlots);
  if (forward_) forward_->onStarReplaced(star, triangles, newSlots);
}

void SurfaceRounds::compact() {
  error_.compactAlongside();
  t_.compact();
}

}  // namespace rlod
