// Surface mode's part of the rounds (rounds.h): which vertex may move on a surface in space, its
// plan (surface_planner.h), and its price by the carried distance (surface_error.h).
//
// docs/DESIGN.md ("Surface mode") explains the price: the star's worst point plus the largest
// height difference between old and new star along the star's view direction, and for a boundary
// star at least how far the centre lies from the new boundary edge; the line orders a closed star
// by its price weighed by its area (kAreaFactorRange). A round stops early, once it
// has removed stopFraction of the level, before a contraction dearer than kEarlyStop times the
// level's error; levels of fewer than kCoarseVertices vertices allow degrees up to kCoarseDegree,
// and free contractions (nothing moves) are taken up to kFreeDegree.
// The link condition reads beyond the star, so a kept plan is checked again when carried out.
#pragma once
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "base/options.h"
#include "contraction/surface_planner.h"
#include "errors/surface_error.h"
#include "mesh/triangulation.h"
#include "rounds/round_mode.h"

namespace rlod {

class SurfaceMode {
 public:
  // Chosen by measurement on scans, CAD parts and messy meshes (docs/DESIGN.md, "Surface mode").
  static constexpr double kEarlyStop = 1.25;
  // Levels of fewer than kExactShare of the input's vertices price by exact distances; their prices
  // exceed the level's error by more, and they stop early before kExactEarlyStop times it.
  static constexpr double kExactShare = 0.05;
  static constexpr double kExactEarlyStop = 2.0;
  // A round pressed for depth stops before kPressedStop times the level's error.
  static constexpr double kPressedStop = 2.0;
  static constexpr uint32_t kCoarseVertices = 400;
  static constexpr int kCoarseDegree = 9;
  // A round that stops early takes few: its line is sorted in batches from twice the fewest it
  // may take, doubling, and at most this many times the contractions it still wants (plus 1024).
  static constexpr size_t kBatchPerWanted = 2;
  // Free contractions (a flat star, a straight border: nothing moves) are taken also at vertices
  // above the round's degree limit, up to this degree: a flat face of a CAD part otherwise stops
  // where its vertices have gathered more than maxDegree neighbours, far above the fewest
  // triangles that hold its shape.
  static constexpr int kFreeDegree = 128;
  // A price within this many float32 rounding steps of the star's largest coordinate is free:
  // float input cannot tell such a star from a flat one (SurfacePlanner::noise).
  static constexpr double kFreeUlps = 4;
  // A boundary vertex slides along the boundary where the boundary turns there by at most this
  // (radians): nearly any turn, as the price counts how far the boundary moves. A piece cut out of
  // a mesh along its triangles has a jagged border, nearly all of it corners sharper than
  // maxNormalTurn; held there, a mesh in 27 such pieces ended at 2.7% of its triangles at 4x
  // meshoptimizer's distance (docs/DESIGN.md, "Surface mode").
  static constexpr double kBoundaryTurn = 3.0;
  // The order weighs a closed star's price by its area: the price times sqrt(A / mean), the factor
  // held within [1 / kAreaFactorRange, kAreaFactorRange], where A is the star's area and mean the
  // level's mean star area. A contraction's part in the squared distance summed over the surface
  // (the RMS) grows as its height squared times its area, so of two equally high ones the smaller
  // goes first, and large stars wait. A discount (factor below 1) is given only to prices within
  // the round's early stop (kEarlyStop, or kExactEarlyStop, times the level's error: 1.25 there
  // left a spiky sphere at 1.44 times meshoptimizer's RMS distance, 1.38 now), contractions the
  // round would take anyway: so a small spike does not jump the level's distance ahead of its turn
  // (with discounts at any price a gear went to 2.16 times meshoptimizer's Hausdorff distance).
  // Boundary stars keep their price: their slides are priced by how far the border moves, not by
  // area (weighed too, a mesh in 27 pieces went to 1.58 times its Hausdorff distance).
  // docs/DESIGN.md, "Surface mode".
  static constexpr double kAreaFactorRange = 2.0;
  // A star above this degree asks whether a fan is counter-clockwise in its view (O(degree)) before
  // measuring its deviation (O(degree^2)): the fans of a flat face's centre round a toothed or
  // concave polygon mostly fold, and measuring all of them was a third of a gear's build. Below it
  // the check costs more than it saves: nearly every fan of a smooth mesh's star is valid.
  static constexpr int kFanPrecheckDegree = 8;

  SurfaceMode(Triangulation& t, const Options& options);
  // kFreeUlps float32 rounding steps at the input's largest coordinate: no star's noise is more.
  static double inputNoise(const Triangulation& t);
  // The sum of the live triangles' areas.
  static double surfaceArea(const Triangulation& t);

  // The distance is carried under either priority: it bounds every level (stats.maxError).
  bool canCarryError() const { return true; }
  void startErrors() {}
  bool carriesError() const { return true; }
  Options adjust(const Options& options, uint32_t vertexCount);
  // Under kError a changed vertex keeps its stale price as a guess: only the cheap refusals are asked.
  bool guess(uint32_t v, const Options& options);
  bool evaluate(uint32_t v, const Options& options, bool byError, float& cost, uint8_t& target);
  // The early stop: nothing dearer than kEarlyStop times the level's error (or than the input's
  // float noise, inputNoise()), unless the builder has raised the fraction to keep within the
  // depth budget.
  double dearest(const Options& options, uint32_t vertexCount);
  // Prices up to this move nothing that float input can tell (a free contraction's).
  double freePrice() const { return noiseBound_; }
  // Whether a round that chose only free contractions so far (`onlyFree`) may stop before its
  // fewest, at one dearer than dearest(): on coarse levels, where a forced dear contraction is a
  // jump (below them a round's fewest are many, and stopping short only added levels: the
  // bunny's worst Hausdorff ratio went from 0.80 to 0.87). Stopping short at any price, not only
  // after free ones, crawled: twice the levels on small meshes and no better distances.
  bool mayStopShort(bool onlyFree) const { return coarse_ && onlyFree; }
  // Whether a round prices every guess left in line before it takes a dear contraction short of
  // its fewest, or stops before one: on coarse levels, where guesses can be far off. A rim vertex
  // of a capped cylinder, priced while the cap's centre was in its star, kept that price (3.4
  // times its own) as its guess; a round short of its fewest then took whichever guess it priced
  // next, dear ones included, while vertices whose true price was a third of that waited behind
  // their guesses. Pricing every guess of those levels when lining up measured about the same and
  // cost small meshes 11% more time; pricing them only before a forced dear contraction, not
  // before a stop, left a 6 x 6 jittered box at 1.39 times meshoptimizer's RMS (1.00 now).
  bool distrustsGuesses() const { return coarse_; }
  size_t firstBatch(size_t fewest) const { return 2 * fewest; }

  void beginContract() { levelError_ = -1; }
  CarriedOut carryOut(const ChosenVertex& chosen, const Star& star, const Options& options, bool byError,
                      bool targetChanged, std::vector<int32_t>& triangles);
  struct Dealt {
    const float* starErrors;
    double error;
  };
  Dealt deal(const Star& star, const std::vector<int32_t>& triangles, const std::vector<int32_t>& newSlots) {
    dealtWorst_ = error_.deal(star, triangles, newSlots);
    return {nullptr, dealtWorst_};
  }
  // The link vertices' stars now hold some of the new triangles and their points: a stale price
  // rises halfway to the worst of those plus the old price's deviation, a likelier guess of what
  // pricing again gives (docs/DESIGN.md).
  // A free vertex's guess stays as it was: it comes up among the first and is priced then (raised,
  // it waited behind dear contractions of its round while it was still free).
  void raiseStale(const Star& star, std::vector<float>& cost) const {
    if (!byError_) return;
    for (uint32_t u : star.link)
      if (cost[u] > noiseBound_) cost[u] = std::max(cost[u], 0.5f * (dealtWorst_ + deviation_[u]));
  }
  int32_t touch(uint32_t /*slot*/) const { return 0; }
  // The reach of v's boundary edges (reach_), handed between the instances of a build in workers.
  float borderReach(uint32_t v) const { return reach_.empty() ? 0 : reach_[v]; }
  void raiseBorderReach(uint32_t v, float reach) {
    if (!reach_.empty()) reach_[v] = std::max(reach_[v], reach);
  }

  // The bound of the current level: a scan of every triangle, once per level.
  double levelMaxError() const {
    if (levelError_ < 0) levelError_ = error_.maxError();
    return levelError_;
  }
  double triangleError(uint32_t slot) const { return error_.triangleError(static_cast<int32_t>(slot)); }
  void compactAlongside() { error_.compactAlongside(); }
  PointLists* pointLists() { return &error_.lists(); }
  // Surface errors keep their lists (planar_mode.h's residual tree is for heights over a plane).
  void allowIndex(uint32_t /*priceFrom*/, uint32_t /*dropFrom*/) {}
  void startRound(uint32_t /*vertexCount*/) {}

 private:
  bool mayMove(uint32_t v, const Options& options);
  // The early stop's multiple of the level's error, for a round not pressed for depth.
  double earlyStop() const { return exact_ ? kExactEarlyStop : kEarlyStop; }
  // The loaded closed star's price weighed by its area (kAreaFactorRange): what orders the line.
  float areaWeighed(double price) const;
  // The largest degree a candidate may have: above maxDegree only free contractions (under kError).
  int maxDegreeOf(const Options& options) const {
    return byError_ ? std::max(options.maxDegree, kFreeDegree) : options.maxDegree;
  }
  // A loaded star above maxDegree whose worst point is `worst`: a free contraction may still be
  // found (its points and the star's shape within the star's float noise, SurfacePlanner::noise).
  bool mayBeFree(double worst) const;
  bool nearlyFlat(uint32_t v) const;
  // Whether the fan from link position `target` leaves a sliver.
  bool sliverFan(int target);
  // A price within the loaded star's float noise (noiseBound_ first, which reads no coordinates).
  bool isFree(double price) const { return price <= noiseBound_ && price <= planner_.noise(); }
  // Under kError: v's cheapest valid 1-step target, priced; false when none is valid.
  bool priceOneStep(float& cost, uint8_t& target);
  double boundaryTerm() const;
  // After a boundary star's contraction: its closing edge's reach (reach_).
  void noteSlide(const Star& star);
  // `fanShifts`: the planner's last fanDeviation() was of triangles_ (sector bounds are known).
  double priceOf(double worst, double deviation, double boundary, double bound, bool fanShifts);

  Triangulation& t_;
  const bool byError_;     // priority kError
  const double fraction_;  // the caller's roundFraction: a round given more is pressed for depth
  SurfaceError error_;
  // Per vertex under kError: how far its boundary edges may lie from the input (0 for the input's
  // own). A slide replaces two boundary edges by their closing edge, each point of which lies
  // within the centre's distance from that edge of the two it replaces; so the closing edge's reach
  // is that distance plus the centre's reach, and a slide is priced at least that. The carried
  // distances bound only the input's distance to the level: without the reach, borders that slid
  // many times lay twice the level's bound from the input.
  std::vector<float> reach_;
  std::vector<float> deviation_;  // per vertex under kError: its price's deviation, for the guesses
  float dealtWorst_ = 0;          // the largest distance the last contraction dealt
  const uint32_t inputVertices_;
  const double area_;               // the surface's area at the start (its triangles' sum; 0 under kIndex)
  double meanStarArea_ = 0;         // of the current level: 3 area_ / its vertices
  float priceCap_ = 0;              // priceCap(Options::maxError) of the current round
  double discountBelow_ = 0;        // earlyStop() times the current level's error
  const double noiseBound_;         // inputNoise()
  bool exact_ = false;              // the current level prices by exact distances
  bool coarse_ = false;             // the current level has fewer than kCoarseVertices
  mutable double levelError_ = -1;  // levelMaxError() of the current level, -1 until asked
  SurfacePlanner planner_;
  Star star_;
  ContractionPlan plan_;
  std::vector<std::pair<double, int>> byPrice_;
  std::vector<SurfacePlanner::FanCentre> fanCentres_;
  std::vector<double> sectorShifts_;
  std::vector<int32_t> triangles_;
  bool slivers_ = false;     // priceOneStep(): its target is a free fan that leaves a sliver
  bool overDegree_ = false;  // mayMove(): the star is above maxDegree, so only a free plan will do
  int oneStepTarget_ = -1;   // evaluate()'s 1-step target (link position), -1 for a k-step plan in plan_
};

}  // namespace rlod
