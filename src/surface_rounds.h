// Rounds of independent contractions on a surface (surface mode; rounds.h is planar mode's).
//
// As in planar mode, a round takes an independent set -- no two chosen vertices adjacent -- so the
// stars it replaces do not overlap. Each candidate is priced by the quadric error (quadric.h) of its
// cheapest valid target (surface_planner.h); under Priority::kError a round admits candidates
// cheapest first until Options::roundFraction of the level is removed, under kIndex it takes a
// maximal independent set by vertex id. Planning is most of the work, so under kError a changed
// vertex is first priced by its cheapest target, valid or not -- a lower bound -- and planned only
// when that bound comes up.
//
// Unlike the planar checks, the link condition reads beyond the star: two contractions in one round
// with disjoint stars could each make the same edge (their links can share two vertices). So each
// kept plan's link condition is checked again just before it is carried out, in order; one that
// fails waits for a later round.
//
// The error bound the levels report: every triangle carries a radius r such that each input vertex
// it has absorbed lies within r of it (an input triangle: 0). A contraction replaces its star by new
// triangles over the same polygon; seen along the star's mean normal both are height fields over
// it (the projection folds for neither: surface_planner.h), so each point of the old star lies
// within their largest height difference D of the new surface -- and D, which is linear on each
// cell of the two triangulations' overlay, is largest at a vertex of it: the centre, or a crossing
// of an old spoke with a new chord (SurfacePlanner::deviation). The new triangles carry the star's
// largest radius plus D. So a level's largest radius bounds the distance from every input vertex to
// the level's surface: a one-sided bound, computed in floating point, and loose by the sum along
// a chain of contractions; the bench measures the true distances both ways.
#pragma once
#include <cstdint>
#include <cstring>
#include <vector>

#include "options.h"
#include "quadric.h"
#include "surface_planner.h"
#include "triangulation.h"

namespace rlod {

class SurfaceRounds : private StarListener {
 public:
  SurfaceRounds(Triangulation& t, const Options& options);

  // Chooses the round's independent set (the options' maxDegree, maxSteps, keepBoundary, priority,
  // roundFraction and maxNormalTurn) without changing the surface; returns how many were chosen.
  uint32_t select(const Options& options);
  // Carries out the chosen contractions whose link condition still holds; `steps[k]` counts those
  // that took k steps.
  void contract(StarListener* listener, std::vector<uint32_t>& steps);

  // The bound above for the current level: the largest radius any of its triangles carries.
  bool carriesError() const { return true; }
  double levelMaxError() const { return maxError_; }
  // Triangulation::compact(), keeping the per-triangle radii in step.
  void compact();

 private:
  // kUnknown: the star changed since v was last looked at; kBounded: cost_ is a lower bound
  // (priority kError); kCandidate: planned, cost_ and target_ exact; kRejected: cannot move.
  enum State : uint8_t { kUnknown = 0, kCandidate = 1, kRejected = 2, kBounded = 3 };
  static constexpr uint8_t kReplan = 0xFF;  // a k >= 2 plan, made again when carried out

  bool bound(uint32_t v, const Options& options);
  bool evaluate(uint32_t v, const Options& options);
  bool mayMove(uint32_t v, const Options& options);
  void onStarReplaced(const Star& star, const std::vector<int32_t>& triangles,
                      const std::vector<int32_t>& newSlots) override;

  Triangulation& t_;
  const bool quadrics_;  // priority kError
  std::vector<Quadric> quadric_;  // per vertex, with quadrics_
  std::vector<float> cost_;       // per vertex: mean squared distance of its cheapest valid target (see State)
  std::vector<uint8_t> target_;   // per vertex: that target's link position, or kReplan
  std::vector<uint8_t> state_;
  std::vector<uint8_t> blocked_;  // == stamp_: chosen, or next to a chosen vertex, this round
  uint8_t stamp_ = 0;
  std::vector<float> radius_;     // per triangle slot
  double maxError_ = 0;
  Options cachedFor_;
  bool cacheValid_ = false;
  SurfacePlanner planner_;
  Star star_;
  ContractionPlan plan_;
  // The line of candidates: (cost, vertex) as one number, cost in the high half. Costs are never
  // negative (nor -0), and such floats order as their bits do, so the numbers order as the pairs
  // would, and sort faster.
  static uint64_t lineEntry(float cost, uint32_t v) {
    uint32_t bits;
    std::memcpy(&bits, &cost, sizeof bits);
    return uint64_t{bits} << 32 | v;
  }
  static float costOf(uint64_t entry) {
    const uint32_t bits = static_cast<uint32_t>(entry >> 32);
    float cost;
    std::memcpy(&cost, &bits, sizeof cost);
    return cost;
  }
  static uint32_t vertexOf(uint64_t entry) { return static_cast<uint32_t>(entry); }
  std::vector<uint64_t> order_, later_;
  std::vector<std::pair<double, int>> byCost_;
  struct Chosen {
    uint32_t vertex;
    uint8_t target;
    bool fresh;        // planned in this round's select()
    double deviation;  // a 1-step plan's SurfacePlanner::deviation()
  };
  std::vector<Chosen> chosen_;
  std::vector<int32_t> triangles_;
  int oneStepTarget_ = -1;  // evaluate()'s 1-step target (link position), -1 for a k-step plan in plan_
  int mergeTarget_ = 0;     // link position the contraction being carried out merges onto
  double deviation_ = 0;    // and its SurfacePlanner::deviation()
  static constexpr uint32_t kNone = 0xFFFFFFFFu;
  uint32_t loaded_ = kNone;  // the vertex whose star is in star_ and planner_
  StarListener* forward_ = nullptr;
};

}  // namespace rlod
