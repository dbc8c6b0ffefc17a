// Rounds of independent contractions on a surface (surface mode; rounds.h is planar mode's).
//
// As in planar mode, a round takes an independent set -- no two chosen vertices adjacent -- so the
// stars it replaces do not overlap. Under Priority::kIndex it takes a maximal independent set by
// vertex id, each vertex onto its first valid target (surface_planner.h). Under kError each
// candidate is priced by the error its contraction would leave, over its valid targets, and a
// round admits the cheapest first:
//
//   - the error is carried: every removed input vertex belongs to one triangle and knows its
//     distance to it (surface_error.h). A contraction replaces its star by new triangles over the
//     same polygon; seen along the star's view direction (its mean normal, or for a crumpled star
//     a direction every sector faces: surface_planner.h) both are height fields over it (the
//     projection folds for neither), so each point of the old star lies within their largest
//     height difference D of the new surface -- D is linear on each cell of the two
//     triangulations' overlay, so it is largest at a vertex of it: the centre, or a crossing of an
//     old spoke with a new chord (SurfacePlanner::deviation). The price of a target is the star's
//     worst point plus D (for a boundary star, at least how far the centre lies from the new
//     boundary edge). The points are then dealt to the new triangles, at their true distances,
//     so a price never adds up a chain of contractions;
//   - a round admits candidates until Options::roundFraction of the level is removed, but stops
//     early, once the next costs more than kEarlyStop times the level's error, when it has
//     removed stopFraction of the level (the fewest a round may remove); so the error grows
//     level by level, and the hierarchy gets more, finer levels where contractions get dear;
//   - levels of fewer than kCoarseVertices vertices allow degrees up to kCoarseDegree: there the
//     few candidates left are what limits quality, and planning a handful of stars is cheap.
//
// A changed vertex keeps its stale price, raised halfway to what the neighbouring contraction left,
// as a guess, and is priced again when it comes up (a dearer one goes back in line).
//
// Unlike the planar checks, the link condition reads beyond the star: two contractions in one round
// with disjoint stars could each make the same edge (their links can share two vertices). So each
// kept plan's link condition is checked again just before it is carried out, in order; one that
// fails waits for a later round.
//
// The levels' bound (stats.maxError): the largest distance any removed input vertex has to its
// triangle, under either priority (the builder keeps it from falling below the previous level's).
// It bounds the distance from every input vertex to the level's surface, one-sided and in floating
// point; the bench measures the true distances both ways.
#pragma once
#include <cstdint>
#include <vector>

#include "candidate_line.h"
#include "options.h"
#include "surface_error.h"
#include "surface_planner.h"
#include "triangulation.h"

namespace rlod {

class SurfaceRounds : private StarListener {
 public:
  SurfaceRounds(Triangulation& t, const Options& options);

  // Chooses the round's independent set (the options' maxDegree, maxSteps, keepBoundary, priority,
  // roundFraction and maxNormalTurn) without changing the surface; returns how many were chosen.
  uint32_t select(const Options& given);
  // Carries out the chosen contractions whose link condition still holds; `steps[k]` counts those
  // that took k steps.
  void contract(StarListener* listener, std::vector<uint32_t>& steps);

  // The bound above for the current level.
  bool carriesError() const { return true; }
  double levelMaxError() const {
    if (levelError_ < 0) levelError_ = error_.maxError();  // a scan of every triangle: once per level
    return levelError_;
  }
  // Triangulation::compact(), keeping the per-triangle data in step.
  void compact();

  // The early stop and the coarse levels' degree (see above), measured on eight meshes, scans,
  // CAD and messy ones among them.
  static constexpr double kEarlyStop = 1.25;
  static constexpr uint32_t kCoarseVertices = 400;
  static constexpr int kCoarseDegree = 9;

 private:
  // kUnknown: the star changed since v was last looked at; kGuessed: cost_ is a stale price, a
  // guess (priority kError); kCandidate: planned, cost_ and target_ exact; kRejected: cannot move.
  enum State : uint8_t { kUnknown = 0, kCandidate = 1, kRejected = 2, kGuessed = 3 };
  static constexpr uint8_t kReplan = 0xFF;  // a k >= 2 plan, made again when carried out

  bool guess(uint32_t v, const Options& options);
  bool evaluate(uint32_t v, const Options& options);
  // Under kError: v's cheapest valid 1-step target, priced; false when none is valid.
  bool priceOneStep(uint32_t v);
  double boundaryTerm() const;
  bool mayMove(uint32_t v, const Options& options);
  void onStarReplaced(const Star& star, const std::vector<int32_t>& triangles,
                      const std::vector<int32_t>& newSlots) override;

  Triangulation& t_;
  const bool byError_;      // priority kError
  const double fraction_;   // the caller's roundFraction: a round given more is pressed for depth
  SurfaceError error_;
  std::vector<float> cost_;       // per vertex: its price (see State), -1 before the first
  std::vector<float> deviation_;  // per vertex under kError: its price's D, for the guesses
  std::vector<uint8_t> target_;   // per vertex: that target's link position, or kReplan
  std::vector<uint8_t> state_;
  std::vector<uint8_t> blocked_;  // == stamp_: chosen, or next to a chosen vertex, this round
  uint8_t stamp_ = 0;
  // Vertices further along the line are touched (Triangulation::touch) this many entries ahead.
  static constexpr size_t kAhead = 4;
  void touch(uint32_t v) {
    touched_ ^= state_[v] ^ blocked_[v];
    t_.touch(v, touched_);
  }
  int32_t touched_ = 0;  // what touch() read, kept so that the reads are not optimised away
  float dealtWorst_ = 0;          // the largest distance the last contraction dealt
  mutable double levelError_ = -1;  // levelMaxError() of the current level, -1 until asked
  Options cachedFor_;
  bool cacheValid_ = false;
  SurfacePlanner planner_;
  Star star_;
  ContractionPlan plan_;
  std::vector<std::pair<double, int>> byPrice_;
  std::vector<SurfacePlanner::FanCentre> fanCentres_;
  // The line of candidates (candidate_line.h).
  std::vector<uint64_t> order_, later_;
  std::vector<uint32_t> alive_;  // live vertex ids in increasing order, after the first round
  bool aliveListed_ = false;
  struct Chosen {
    uint32_t vertex;
    uint8_t target;
    bool fresh;  // planned in this round's select()
  };
  std::vector<Chosen> chosen_;
  std::vector<int32_t> triangles_;
  int oneStepTarget_ = -1;  // evaluate()'s 1-step target (link position), -1 for a k-step plan in plan_
  StarListener* forward_ = nullptr;
};

}  // namespace rlod
