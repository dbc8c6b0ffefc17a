// Contractions on a surface in space (surface mode): when may v move, and onto which neighbour.
//
// The star of v is projected onto the plane across its mean normal (or, for a crumpled star, across
// a direction every sector faces: viewDirection()) and planned there by the planar planner
// (contraction_planner.h), so k-step contractions carry over: the flips are flips inside the
// projected star. What makes the result valid on the surface is checked on its own, for any new
// triangulation of the link polygon:
//
//   - the link condition, on the caller's vertex ids: no edge the contraction makes (a chord of the
//     link polygon, or the edge that closes a boundary star's polygon) is already an edge, and a
//     three-vertex link is not already a triangle (in a region of a build in workers, also no new
//     edge or triangle between locked vertices only: another region may make it out of sight). Replacing a disk by a
//     disk with the same boundary and no new simplex equal to an old one keeps the mesh a simplicial 2-manifold with
//     the same topology: Euler characteristic, boundary loops and components stay as they are;
//   - no new triangle is zero-area, exactly (space_geometry.h);
//   - no new triangle's normal turns by more than Options::maxNormalTurn against the triangle it
//     replaces over the same link edge (the star's mean normal for one with no link edge). In a
//     1-step fan, the two sectors on the contracted edge vanish into it: over their link edges a
//     turn up to 150 degrees is allowed (kCosVanishingTurn), as long as the new triangle also lies
//     on a link edge of its own (checked as above). An ear of a flat cap at a crease (three neighbours: two on the
//     side, one chord of the cap) then goes into one side triangle; held to maxNormalTurn against
//     the cap, no such ear ever moved.
// The projection only guides the search; it decides nothing about validity. It must not fold,
// though: a star whose sectors are not all strictly counter-clockwise in it has no plan.
#pragma once
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "contraction/contraction_planner.h"
#include "geometry/space_geometry.h"
#include "mesh/star.h"
#include "mesh/triangulation.h"

namespace rlod {

class SurfacePlanner {
 public:
  // The float noise of a point: `ulps` float32 rounding steps at its largest coordinate (float32
  // input cannot tell a flat star from one off its plane by that).
  void setNoiseUlps(double ulps) { noiseUlps_ = ulps; }
  // The loaded star's noise: the largest over its centre and link.
  double noise() const;
  // Whether one of `triangles` (link positions of the loaded star, three per triangle) is a
  // sliver: no taller across its longest edge than its corners' noise. Its normal is noise then,
  // and the normal turn would refuse later contractions across it.
  bool makesSliver(const std::vector<int32_t>& triangles) const;

  // Reads the star's geometry and projects it; false when it has no area or folds in projection.
  bool load(const Triangulation& t, const Star& star, double maxNormalTurn);
  // A 1-step contraction onto link position `target` (a fan from it): valid in projection and by
  // every check above. The link condition marks the target's neighbours; see linkConditionHolds().
  bool oneStepValid(const Triangulation& t, int target);
  // Its first check alone: the fan is counter-clockwise in the projection (O(degree)).
  bool fansOutInView(int target) { return planar_.isOneStepTarget(target); }
  // The smallest-k plan (k <= maxSteps) the projected planner finds, if it passes the checks above.
  bool plan(const Triangulation& t, int maxSteps, ContractionPlan& out);
  // The checks for any new triangulation of the loaded star's link polygon (link positions, three
  // per triangle); the link condition is the only one that depends on more than the star, so a
  // plan kept while other stars change is checked again with linkConditionHolds() before it is
  // carried out.
  bool valid(const Triangulation& t, const std::vector<int32_t>& triangles);
  bool linkConditionHolds(const Triangulation& t, const std::vector<int32_t>& triangles);
  // The same for the 1-step fan from link position `target`; set() names the star when it has not
  // been load()ed since it was (its geometry checks stand while the star is unchanged).
  bool fanLinkConditionHolds(const Triangulation& t, int target);
  void set(const Star& star) { star_ = &star; }
  // Whether the loaded star folds in its view: some sector faces away from every direction tried
  // (then only 1-step fans that do not fold are valid, and deviation() bounds nothing).
  bool crumpled() const { return crumpled_; }
  // Whether the loaded star's link names one of the caller's vertices twice (two copies of a split
  // vertex): then no contraction of it is safe.
  bool linkRepeatsCallerVertex(const Triangulation& t) const;

  // The largest distance, along the direction the star is seen along, between the star and the new
  // triangles (link positions, three per triangle, ccw in the projection) over the same polygon: the
  // bound surface_mode.h prices by. Floating point.
  double deviation(const std::vector<int32_t>& triangles) const;
  // Its first term: the gap at the centre (0 when a boundary star's new polygon cuts the centre
  // off), no more than deviation().
  double centreGap(const std::vector<int32_t>& triangles) const;
  // The same two for the 1-step fan from link position `target` of a closed star, in O(degree)
  // and O(crossings): the fan triangle holding the centre, and the gap there.
  struct FanCentre {
    int cone;
    double gap;
  };
  FanCentre fanCentre(int target) const;
  // Given `base` and `ceiling`, it may stop early, once base plus the gap so far reaches the
  // ceiling, and return that gap: a caller pricing the fan at base plus its deviation against a
  // ceiling then knows all it asks (floating-point addition is monotonic), and sectorDeviation()
  // is then unknown.
  double fanDeviation(int target, FanCentre centre, double base = 0,
                      double ceiling = std::numeric_limits<double>::infinity()) const;
  // After fanDeviation(): the largest gap over sector j alone. Both surfaces are linear between the
  // crossings on the sector's two spokes and agree on its link edge, so it is the larger of the
  // spokes' largest gaps.
  double sectorDeviation(int j) const { return std::max(spokes_[j], spokes_[star_->next(j)]); }
  // A boundary star's centre's distance in space from the edge (link[L - 1], link[0]) that closes
  // its new polygon.
  double centreToClosingEdge() const;
  // The largest height of a link point above or below the centre along the view: 0 for a flat star
  // (its points in one plane), up to rounding.
  double largestHeight() const;
  // The loaded star's area in space.
  double starArea() const;

 private:
  static constexpr int kViewSteps = 8;
  Vec3 viewDirection(Vec3 mean, int sectors) const;
  // `fanTarget`: the link position of a 1-step fan's target (its two sectors vanish), or -1.
  bool geometryValid(const Triangulation& t, const std::vector<int32_t>& triangles, int fanTarget = -1) const;
  std::pair<double, double> heightAtCentre(int a, int b, int c) const;
  // A boundary star whose closing edge passes through or beyond the centre in projection.
  bool closingEdgeCutsCentre() const;
  // In a region of a build in workers (Triangulation::isRegion), whether every vertex of a
  // three-vertex link is locked: another region may make the same triangle.
  static bool allLockedInRegion(const Triangulation& t, const std::vector<uint32_t>& link);
  bool turnsWithinBound(Vec3 normal, Vec3 reference, double cosTurn) const;
  // cos(kVanishingTurn), 150 degrees: a cap's ear at any crease but a knife edge. Without a limit
  // (180 degrees) the held-out meshes measured the same or worse (spiky-sphere RMS 1.58 against
  // 1.52 times meshoptimizer's).
  static constexpr double kCosVanishingTurn = -0.866;
  bool fanWindsOnce(int target) const;
  void markNeighbours(const Triangulation& t, uint32_t v);
  bool marked(const Triangulation& t, uint32_t v) const { return stamp_[t.callerId(v)] == mark_; }
  bool triangleExists(const Triangulation& t, uint32_t a, uint32_t b, uint32_t c) const;

  const Star* star_ = nullptr;
  Vec3 centre_, meanNormal_, view_;
  bool crumpled_ = false;
  std::vector<Vec3> points_;         // the link's points, in link order
  std::vector<Vec3> sectorNormals_;  // per sector: area normal of (centre, link[j], link[j + 1])
  double noiseOf(Vec3 p) const;
  double noiseUlps_ = 0;
  double cosMaxTurn_ = 0;
  double turnOfCos_ = std::numeric_limits<double>::quiet_NaN();  // the maxNormalTurn cosMaxTurn_ is of
  std::vector<double> px_, py_;                                  // the projection (the centre at 0, 0)
  std::vector<double> height_;  // per link point: its height above the centre along the mean normal
  ContractionPlanner planar_;
  std::vector<uint32_t> stamp_;  // per caller vertex: == mark_ when a neighbour of the marked vertex
  uint32_t mark_ = 0;
  // Scratch, kept to avoid allocations.
  std::vector<int32_t> fan_;
  std::vector<std::pair<int, int>> edges_;
  mutable std::vector<uint32_t> callers_;
  mutable std::vector<double> spokes_;  // fanDeviation(): per link position, the largest gap on its spoke
  mutable Star around_;
};

}  // namespace rlod
