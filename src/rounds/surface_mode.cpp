#include "rounds/surface_mode.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rounds/rounds.h"

namespace rlod {

SurfaceMode::SurfaceMode(Triangulation& t, const Options& options)
    : t_(t),
      byError_(options.priority == Priority::kError),
      fraction_(options.roundFraction),
      error_(t),
      inputVertices_(t.vertexCount()),
      area_(byError_ ? surfaceArea(t) : 0),  // read only when pricing
      noiseBound_(inputNoise(t)) {
  if (byError_) {  // read only when pricing
    deviation_.assign(t.inputVertexCount(), 0.0f);
    reach_.assign(t.inputVertexCount(), 0.0f);
  }
  planner_.setNoiseUlps(kFreeUlps);
}

Options SurfaceMode::adjust(const Options& given, uint32_t vertexCount) {
  Options options = given;
  exact_ = byError_ && vertexCount < kExactShare * inputVertices_;
  coarse_ = byError_ && vertexCount < kCoarseVertices;
  // The mean of this instance's stars (a region of a build in workers has only some of the level).
  meanStarArea_ = t_.vertexCount() > 0 ? 3 * area_ / t_.vertexCount() : 0;
  priceCap_ = priceCap(options.maxError);
  // Read now, while the level is whole: a plan made again while the round contracts is weighed too,
  // and asked then, the error of a level half contracted would be kept as the level's.
  discountBelow_ = byError_ ? earlyStop() * levelMaxError() : 0;
  if (coarse_) options.maxDegree = std::max(options.maxDegree, kCoarseDegree);
  return options;
}

double SurfaceMode::dearest(const Options& options, uint32_t /*vertexCount*/) {
  const double stop = options.roundFraction > fraction_ ? kPressedStop : earlyStop();
  // Free contractions are never stopped: at float noise the level's error is noise too.
  return std::max(stop * levelMaxError(), noiseBound_);
}

// Locked vertices (pins, pinned edges, cut edges, split and zero-area corners) never move. Unless
// keepBoundary, a boundary vertex may slide along the boundary onto a boundary neighbour when the
// boundary runs on straight through it, or turns there by no more than kBoundaryTurn (the price
// then counts how far the boundary moves: boundaryTerm()); under priority kIndex, which prices
// nothing, by no more than maxNormalTurn.
bool SurfaceMode::mayMove(uint32_t v, const Options& options) {
  if (!t_.isAlive(v) || t_.isLocked(v)) return false;
  t_.star(v, star_);
  overDegree_ = star_.size() > options.maxDegree;
  if (star_.size() > maxDegreeOf(options) || star_.size() < 3) return false;
  const double worst = overDegree_ ? error_.starWorst(star_) : 0;  // read only above maxDegree
  if (overDegree_ && (worst > noiseBound_ || !nearlyFlat(v))) return false;
  if (!star_.closed) {
    if (options.keepBoundary) return false;
    const Coordinates& xyz = t_.coordinates();
    const uint32_t before = star_.link.back(), after = star_.link.front();
    const bool straight = collinear3(xyz, before, v, after) && strictlyBetween(xyz, before, v, after);
    if (!straight) {
      const Vec3 in = pointOf(xyz, v) - pointOf(xyz, before), out = pointOf(xyz, after) - pointOf(xyz, v);
      const double c = std::cos(byError_ ? kBoundaryTurn : options.maxNormalTurn);
      if (!(dot(in, out) >= c * std::sqrt(dot(in, in) * dot(out, out)))) return false;
    }
  }
  if (!planner_.load(t_, star_, options.maxNormalTurn) || planner_.linkRepeatsCallerVertex(t_)) return false;
  return !overDegree_ || mayBeFree(worst);
}

// A cheap refusal before the planner's: v's neighbours all lie within a few times the input's noise
// of the plane through v and its first two neighbours, in link order (a flat star's do, whichever
// sector). Reads no star.
bool SurfaceMode::nearlyFlat(uint32_t v) const {
  const Coordinates& xyz = t_.coordinates();
  const Vec3 c = pointOf(xyz, v);
  Vec3 first, n;
  double reach2 = -1;  // squared, as the heights along n are compared
  int seen = 0;
  bool flat = true;
  t_.forEachNeighbour(v, [&](uint32_t u) {
    if (!flat) return;
    const Vec3 p = pointOf(xyz, u) - c;
    if (seen++ == 0) first = p;
    if (seen == 2) n = cross(first, p), reach2 = 16 * noiseBound_ * noiseBound_ * dot(n, n);
    if (reach2 > 0) flat = dot(p, n) * dot(p, n) <= reach2;
  });
  return flat;  // also when the first sector has no area: the planner decides
}

double SurfaceMode::surfaceArea(const Triangulation& t) {
  const Coordinates& xyz = t.coordinates();
  double area = 0;
  for (uint32_t slot = 0; slot < t.slotCount(); ++slot) {
    if (!t.slotAlive(slot)) continue;
    const Vec3 a = pointOf(xyz, t.corner(3 * slot)), b = pointOf(xyz, t.corner(3 * slot + 1)),
               c = pointOf(xyz, t.corner(3 * slot + 2));
    area += 0.5 * length(areaNormal(a, b, c));
  }
  return area;
}

float SurfaceMode::areaWeighed(double price) const {
  const float exact = static_cast<float>(price);
  if (!star_.closed || isFree(price) || !(meanStarArea_ > 0) || exact > priceCap_) return exact;
  double factor = std::clamp(std::sqrt(planner_.starArea() / meanStarArea_), 1 / kAreaFactorRange, kAreaFactorRange);
  if (price > discountBelow_) factor = std::max(factor, 1.0);
  // Under Options::maxError the weighed price stays within the cap when the price is: the cap
  // decides what may be taken, by distance alone.
  return std::min(static_cast<float>(price * factor), priceCap_);
}

double SurfaceMode::inputNoise(const Triangulation& t) {
  const Coordinates& xyz = t.coordinates();
  double largest = 0;
  for (uint32_t v = 0; v < t.vertexCount(); ++v) largest = std::max(largest, largestCoordinate(pointOf(xyz, v)));
  return kFreeUlps * std::numeric_limits<float>::epsilon() * largest;
}

bool SurfaceMode::mayBeFree(double worst) const {
  const double noise = planner_.noise();
  return !planner_.crumpled() && worst <= noise && planner_.largestHeight() <= noise && boundaryTerm() <= noise;
}

bool SurfaceMode::guess(uint32_t v, const Options& options) {
  if (!t_.isAlive(v) || t_.isLocked(v) || (options.keepBoundary && t_.isBoundary(v))) return false;
  int degree = 0;
  t_.forEachNeighbour(v, [&](uint32_t) { ++degree; });
  if (degree <= options.maxDegree) return degree >= 3;
  // Above maxDegree only a free contraction will do: the star's cheap refusals now, not in line.
  if (degree > maxDegreeOf(options) || !nearlyFlat(v)) return false;
  t_.star(v, star_);
  return error_.starWorst(star_) <= noiseBound_;
}

// For a boundary star: how far the centre lies from the edge that closes the new polygon (the
// stretch of boundary the contraction cuts off, or takes in), plus the reach of its boundary edges.
double SurfaceMode::boundaryTerm() const {
  if (star_.closed) return 0;
  return planner_.centreToClosingEdge() + reach_[star_.center];
}

void SurfaceMode::noteSlide(const Star& star) {
  if (star.closed || reach_.empty()) return;
  const Coordinates& xyz = t_.coordinates();
  const double moved =
      distanceToSegment(pointOf(xyz, star.center), pointOf(xyz, star.link.back()), pointOf(xyz, star.link.front()));
  const float reach = static_cast<float>(reach_[star.center] + moved);
  for (uint32_t u : {star.link.back(), star.link.front()}) reach_[u] = std::max(reach_[u], reach);
}

bool SurfaceMode::priceOneStep(float& cost, uint8_t& target) {
  // Every target's price is at least the star's worst point plus the gap at the centre, and at
  // least that plus its deviation: targets are taken in the first order, and validated and priced
  // in full while the second can beat the best valid one.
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
  double best = std::numeric_limits<double>::infinity(), bestDeviation = 0;
  int bestTarget = -1;
  struct {
    double price;
    int target;
    double deviation;
  } sliver = {std::numeric_limits<double>::infinity(), -1, 0};
  for (const auto& [least, q] : byPrice_) {
    if (least >= best) break;
    if (fans && L > kFanPrecheckDegree && !planner_.fansOutInView(q)) continue;
    if (exact_ || !fans) ContractionPlanner::oneStepTriangles(star_, q, triangles_);
    const double d = fans ? planner_.fanDeviation(q, fanCentres_[q], worst, best) : planner_.deviation(triangles_);
    // Validated before an exact price (the dearer of the two), after a bound.
    double price = std::max(boundary, worst + d);
    if (price >= best || (exact_ && !planner_.oneStepValid(t_, q))) continue;
    if (exact_) price = priceOf(worst, d, boundary, best, fans);
    if (!(price < best) || !(exact_ || planner_.oneStepValid(t_, q))) continue;
    // A free fan that leaves a sliver (SurfacePlanner::makesSliver) changes nothing but the shape
    // of the triangles, and their noisy normals would then refuse contractions: any other target
    // first, and such a fan is not free.
    if (isFree(price) && sliverFan(q)) {
      if (price < sliver.price) sliver = {price, q, d};
      continue;
    }
    best = price, bestTarget = q, bestDeviation = d;
  }
  slivers_ = bestTarget < 0 && sliver.target >= 0;
  if (slivers_) best = sliver.price, bestTarget = sliver.target, bestDeviation = sliver.deviation;
  if (bestTarget < 0) return false;
  cost = static_cast<float>(best);
  deviation_[star_.center] = static_cast<float>(bestDeviation);
  target = bestTarget < ChosenVertex::kReplan ? static_cast<uint8_t>(bestTarget) : ChosenVertex::kReplan;
  oneStepTarget_ = bestTarget;
  return true;
}

bool SurfaceMode::sliverFan(int target) {
  ContractionPlanner::oneStepTriangles(star_, target, triangles_);
  return planner_.makesSliver(triangles_);
}

// The price of replacing the star by triangles_: the largest distance a point of the star (or its
// centre) would have to the new triangles, measured exactly, or the star's worst point if that is
// more, plus the deviation. Only points that could end beyond the star's worst are measured.
double SurfaceMode::priceOf(double worst, double deviation, double boundary, double bound, bool fanShifts) {
  if (!exact_) return std::max(boundary, worst + deviation);
  // A crumpled star is no graph over its view: its deviation bounds nothing. A fan's bounds by
  // sector are tighter than its deviation.
  const bool crumpled = planner_.crumpled();
  const double shift = crumpled ? std::numeric_limits<double>::infinity() : deviation;
  const double* sectorShift = nullptr;
  if (!crumpled && fanShifts) {
    sectorShifts_.resize(star_.slots.size());
    for (size_t j = 0; j < star_.slots.size(); ++j) sectorShifts_[j] = planner_.sectorDeviation(static_cast<int>(j));
    sectorShift = sectorShifts_.data();
  }
  const double reach = error_.cost(star_, triangles_, shift, sectorShift, worst, bound - deviation);
  return std::max(boundary, reach + deviation);
}

bool SurfaceMode::evaluate(uint32_t v, const Options& options, bool byError, float& cost, uint8_t& target) {
  if (!mayMove(v, options)) return false;
  if (byError) {
    if (priceOneStep(cost, target)) {
      if (!overDegree_ || (isFree(cost) && !slivers_)) {
        cost = areaWeighed(cost);
        return true;
      }
    }
    if (overDegree_) {
      oneStepTarget_ = -1;
      return false;
    }
  } else {
    // Under kIndex the first valid 1-step target is the plan.
    for (int q = 0; q < star_.size(); ++q) {
      if (!star_.closed && q != 0 && q != star_.size() - 1) continue;
      if (!planner_.oneStepValid(t_, q)) continue;
      cost = 0;
      target = q < ChosenVertex::kReplan ? static_cast<uint8_t>(q) : ChosenVertex::kReplan;
      oneStepTarget_ = q;
      return true;
    }
  }
  oneStepTarget_ = -1;
  if (options.maxSteps < 2 || !planner_.plan(t_, options.maxSteps, plan_)) return false;
  cost = 0;
  if (byError) {
    const double worst = error_.starWorst(star_), d = planner_.deviation(plan_.triangles);
    triangles_ = plan_.triangles;
    cost = areaWeighed(priceOf(worst, d, boundaryTerm(), std::numeric_limits<double>::infinity(), false));
    deviation_[v] = static_cast<float>(d);
  }
  target = ChosenVertex::kReplan;
  return true;
}

CarriedOut SurfaceMode::carryOut(const ChosenVertex& chosen, const Star& star, const Options& options, bool byError,
                                 bool targetChanged, std::vector<int32_t>& triangles) {
  // The star is as it was when chosen (no neighbour of it moved), so its geometry checks stand;
  // only the link condition, which reads the link's neighbours, is asked again.
  if (chosen.target != ChosenVertex::kReplan) {
    ContractionPlanner::oneStepTriangles(star, chosen.target, triangles);
    // A plan made in this round's selection saw the surface as it is now round its target unless
    // an earlier contraction of the round gave the target (or a copy of it) new edges: that
    // contraction had it in its link, which changed its star.
    const bool recheck = !chosen.fresh || t_.hasCopies(star.link[chosen.target]) || targetChanged;
    planner_.set(star);
    if (recheck && !planner_.fanLinkConditionHolds(t_, chosen.target)) return {false, 0, 0, 0};
    noteSlide(star);
    return {true, chosen.target, 1, 0};
  }
  // Planned again the same way (which checks the link condition again).
  float cost;
  uint8_t target;
  if (!evaluate(chosen.vertex, options, byError, cost, target)) return {false, 0, 0, 0};
  noteSlide(star);
  if (oneStepTarget_ >= 0) {
    ContractionPlanner::oneStepTriangles(star, oneStepTarget_, triangles);
    return {true, oneStepTarget_, 1, 0};
  }
  triangles = plan_.triangles;
  return {true, plan_.target, plan_.k, static_cast<int>(plan_.flipped.size())};
}

}  // namespace rlod
