#include "surface_rounds.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "float_bound.h"

namespace rlod {

SurfaceRounds::SurfaceRounds(Triangulation& t, const Options& options)
    : t_(t), quadrics_(options.priority == Priority::kError) {
  const uint32_t n = t.inputVertexCount();
  state_.assign(n, kUnknown);
  blocked_.assign(n, 0);
  cost_.assign(n, 0.0f);
  target_.assign(n, kReplan);
  radius_.assign(t.slotCount(), 0);
  // The line of candidates holds at most every vertex: reserved once, it never grows by doubling
  // (which copied it on top of the heap in the first round, the build's peak).
  order_.reserve(n);
  if (!quadrics_) return;
  // Every input triangle's plane, weighted by its area, at each of its corners; and at the ends of
  // each boundary edge, the plane through it square to its triangle, weighted by twice its length
  // squared, which prices sliding the boundary off its line.
  quadric_.assign(n, Quadric());
  const Coordinates& xyz = t.coordinates();
  for (uint32_t s = 0; s < t.slotCount(); ++s) {
    if (!t.slotAlive(s)) continue;
    const uint32_t a = t.corner(3 * s), b = t.corner(3 * s + 1), c = t.corner(3 * s + 2);
    const Vec3 normal = areaNormal(pointOf(xyz, a), pointOf(xyz, b), pointOf(xyz, c));
    const Quadric plane = Quadric::planeThroughVertex(normal, length(normal) / 2);
    for (uint32_t v : {a, b, c}) quadric_[v].addPlane(plane);
    for (int i = 0; i < 3; ++i) {
      if (t.twin(3 * s + i) >= 0) continue;
      const uint32_t from = t.corner(3 * s + i), to = t.corner(Triangulation::next(3 * s + i));
      const Vec3 edge = pointOf(xyz, to) - pointOf(xyz, from);
      const Quadric side = Quadric::planeThroughVertex(cross(edge, normal), 2 * dot(edge, edge));
      quadric_[from].addPlane(side);
      quadric_[to].addPlane(side);
    }
  }
}

// Locked vertices (pins, pinned edges, cut edges, split and zero-area corners) never move. Unless
// keepBoundary, a boundary vertex may slide along the boundary onto a boundary neighbour when it is
// not a corner: when the boundary runs on straight through it, or turns there by no more than
// maxNormalTurn (the boundary quadrics price how far the boundary then moves).
bool SurfaceRounds::mayMove(uint32_t v, const Options& options) {
  if (!t_.isAlive(v) || t_.isLocked(v)) return false;
  loaded_ = kNone;  // star_ is overwritten now; it and the planner are v's only when this returns true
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
  loaded_ = v;
  return true;
}

// The cost of v's cheapest target, valid or not: no more than what evaluate() finds, and cheap (no
// star, no projection). False when v certainly cannot move.
bool SurfaceRounds::bound(uint32_t v, const Options& options) {
  state_[v] = kRejected;
  if (!t_.isAlive(v) || t_.isLocked(v) || (options.keepBoundary && t_.isBoundary(v))) return false;
  const Coordinates& xyz = t_.coordinates();
  const Vec3 p = pointOf(xyz, v);
  const Quadric::Wide q = quadric_[v].wide();
  double least = std::numeric_limits<double>::infinity();
  int degree = 0;
  t_.forEachNeighbour(v, [&](uint32_t u) {
    // Past maxDegree the vertex is rejected whatever its neighbours cost.
    if (++degree <= options.maxDegree) least = std::min(least, q.at(pointOf(xyz, u) - p));
  });
  if (degree > options.maxDegree || degree < 3) return false;
  cost_[v] = static_cast<float>(q.mean(least));
  state_[v] = kBounded;
  return true;
}

bool SurfaceRounds::evaluate(uint32_t v, const Options& options) {
  state_[v] = kRejected;
  if (!mayMove(v, options)) return false;
  const Coordinates& xyz = t_.coordinates();
  const Vec3 p = pointOf(xyz, v);
  // 1-step targets, cheapest first (by id order under kIndex): the first valid one is the plan.
  byCost_.clear();
  const int L = star_.size();
  const Quadric::Wide quadric = quadrics_ ? quadric_[v].wide() : Quadric::Wide();
  for (int q = 0; q < L; ++q) {
    if (!star_.closed && q != 0 && q != L - 1) continue;
    const double cost = quadrics_ ? quadric.mean(quadric.at(pointOf(xyz, star_.link[q]) - p)) : 0.0;
    byCost_.emplace_back(cost, q);
  }
  // The cheapest is nearly always valid: the rest are sorted only when it is not.
  std::iter_swap(byCost_.begin(), std::min_element(byCost_.begin(), byCost_.end()));
  for (size_t i = 0; i < byCost_.size(); ++i) {
    if (i == 1 && quadrics_) std::sort(byCost_.begin() + 1, byCost_.end());
    const auto [cost, q] = byCost_[i];
    if (!planner_.oneStepValid(t_, q)) continue;
    cost_[v] = static_cast<float>(cost);
    target_[v] = q < kReplan ? static_cast<uint8_t>(q) : kReplan;
    oneStepTarget_ = q;
    state_[v] = kCandidate;
    return true;
  }
  oneStepTarget_ = -1;
  if (options.maxSteps < 2 || !planner_.plan(t_, options.maxSteps, plan_)) return false;
  cost_[v] = quadrics_ ? static_cast<float>(quadric_[v].meanSquaredAt(pointOf(xyz, star_.link[plan_.target]) - p)) : 0.0f;
  target_[v] = kReplan;
  state_[v] = kCandidate;
  return true;
}

uint32_t SurfaceRounds::select(const Options& options) {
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
  // id order; under kError they get a cheap lower bound instead (bound()), and are planned only when
  // they come up.
  const uint32_t ids = t_.inputVertexCount();
  for (uint32_t v = 0; v < ids; ++v) {
    if (state_[v] == kRejected || !t_.isAlive(v)) continue;  // removed vertices are kRejected: tested first
    if (state_[v] == kUnknown && !(quadrics_ ? bound(v, options) : evaluate(v, options))) continue;
    order_.push_back(lineEntry(quadrics_ ? cost_[v] : 0.0f, v));
  }
  const uint32_t n = t_.vertexCount();
  uint32_t want = quadrics_ ? static_cast<uint32_t>(std::ceil(options.roundFraction * n)) : n;
  if (options.minVertices < n) want = std::min(want, n - options.minVertices);
  want = std::max(want, 1u);
  auto admit = [&](uint32_t v, bool fresh) {
    // A 1-step plan's error bound is measured now, while its star is loaded (or loaded again, for a
    // plan made in an earlier round): contract() then needs no projection.
    double deviation = 0;
    if (target_[v] != kReplan) {
      if (loaded_ != v) mayMove(v, options);
      ContractionPlanner::oneStepTriangles(star_, target_[v], triangles_);
      deviation = planner_.deviation(triangles_);
    }
    chosen_.push_back({v, target_[v], fresh, deviation});
    blocked_[v] = stamp_;
    t_.forEachNeighbour(v, [&](uint32_t u) { blocked_[u] = stamp_; });
  };
  if (!quadrics_) {
    for (const auto& entry : order_)
      if (chosen_.size() < want && blocked_[vertexOf(entry)] != stamp_) admit(vertexOf(entry), false);
    return static_cast<uint32_t>(chosen_.size());
  }
  // Cheapest first, lazily: a bounded vertex is planned when it comes up, and admitted only if its
  // cost is still no more than the next in line's (else it goes back in line). The line is order_
  // sorted a batch at a time (a round takes a fraction of it), merged with a heap of those sent
  // back.
  const auto cheapestFirst = std::greater<uint64_t>();
  later_.clear();
  size_t next = 0, batchEnd = 0;
  while (chosen_.size() < want) {
    if (next == batchEnd && next < order_.size()) {
      batchEnd = std::min(order_.size(), next + 2 * static_cast<size_t>(want - chosen_.size()) + 1024);
      const auto first = order_.begin() + static_cast<std::ptrdiff_t>(next);
      const auto last = order_.begin() + static_cast<std::ptrdiff_t>(batchEnd);
      if (batchEnd < order_.size()) std::nth_element(first, last, order_.end());
      std::sort(first, last);
    }
    const bool fromBatch = next < batchEnd && (later_.empty() || order_[next] <= later_.front());
    if (!fromBatch && later_.empty()) break;
    uint64_t entry;
    if (fromBatch) {
      entry = order_[next++];
    } else {
      std::pop_heap(later_.begin(), later_.end(), cheapestFirst);
      entry = later_.back();
      later_.pop_back();
    }
    const uint32_t v = vertexOf(entry);
    if (blocked_[v] == stamp_ || state_[v] == kRejected) continue;
    bool fresh = false;
    if (state_[v] == kBounded) {
      if (!evaluate(v, options)) continue;
      fresh = true;
      const float ahead = std::min(next < batchEnd ? costOf(order_[next]) : std::numeric_limits<float>::infinity(),
                                   later_.empty() ? std::numeric_limits<float>::infinity() : costOf(later_.front()));
      if (cost_[v] > ahead) {
        later_.push_back(lineEntry(cost_[v], v));
        std::push_heap(later_.begin(), later_.end(), cheapestFirst);
        continue;
      }
    }
    admit(v, fresh);
  }
  // Independent contractions commute: carried out in id order, they walk the mesh coherently.
  std::sort(chosen_.begin(), chosen_.end(), [](const Chosen& a, const Chosen& b) { return a.vertex < b.vertex; });
  return static_cast<uint32_t>(chosen_.size());
}

void SurfaceRounds::contract(StarListener* listener, std::vector<uint32_t>& steps) {
  steps.assign(2, 0);
  forward_ = listener;
  for (const Chosen& c : chosen_) {
    // The star is as it was when chosen (no neighbour of it moved), so its geometry checks stand;
    // only the link condition, which reads the link's neighbours, is asked again.
    t_.star(c.vertex, star_);
    loaded_ = kNone;
    int k = 1;
    if (c.target != kReplan) {
      ContractionPlanner::oneStepTriangles(star_, c.target, triangles_);
      mergeTarget_ = c.target;
      deviation_ = c.deviation;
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
        mergeTarget_ = oneStepTarget_;
        ContractionPlanner::oneStepTriangles(star_, mergeTarget_, triangles_);
      } else {
        mergeTarget_ = plan_.target;
        triangles_ = plan_.triangles;
        k = plan_.k;
      }
      deviation_ = planner_.deviation(triangles_);
    }
    for (uint32_t u : star_.link) state_[u] = kUnknown;
    state_[c.vertex] = kRejected;
    t_.replaceStar(star_, triangles_, this);
    if (steps.size() <= static_cast<size_t>(k)) steps.resize(k + 1, 0);
    ++steps[k];
  }
  chosen_.clear();
  forward_ = nullptr;
}

void SurfaceRounds::onStarReplaced(const Star& star, const std::vector<int32_t>& triangles,
                                   const std::vector<int32_t>& newSlots) {
  // The radius first, while the old triangles' slots still hold theirs (the new ones may reuse them).
  double carried = 0;
  for (int32_t slot : star.slots) carried = std::max<double>(carried, radius_[slot]);
  const float r = roundedUp(carried + deviation_);
  for (int32_t slot : newSlots) radius_[slot] = r;
  maxError_ = std::max<double>(maxError_, r);
  // The centre's quadric joins its target's.
  if (quadrics_) {
    const uint32_t target = star.link[mergeTarget_];
    const Coordinates& xyz = t_.coordinates();
    quadric_[target].addCentredAt(quadric_[star.center], pointOf(xyz, star.center) - pointOf(xyz, target));
  }
  if (forward_) forward_->onStarReplaced(star, triangles, newSlots);
}

void SurfaceRounds::compact() {
  // Triangulation::compact() keeps the live slots in order: the radii follow the same way.
  uint32_t to = 0;
  for (uint32_t s = 0; s < t_.slotCount(); ++s)
    if (t_.slotAlive(s)) radius_[to++] = radius_[s];
  radius_.resize(to);
  radius_.shrink_to_fit();
  t_.compact();
}

}  // namespace rlod
