// The distance from the input to a shrinking surface, carried along (surface mode; planar mode's is
// carried_error.h).
//
// Every removed input vertex ("point") belongs to one live triangle and knows its distance to it in
// space. A contraction only replaces its star, so only the star's points and its removed centre
// are dealt again: each to the nearest of the new triangles. Each triangle's list starts with its
// worst point, which carries the triangle's error.
//
// Every point lies within its stored distance of its triangle, so the largest stored distance
// bounds the distance from every input vertex to the level (a one-sided bound, computed in floating
// point; distances are stored rounded up).
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "errors/point_lists.h"
#include "geometry/space_geometry.h"
#include "mesh/star.h"
#include "mesh/triangulation.h"

namespace rlod {

class SurfaceError {
 public:
  // `t` is read, never changed.
  explicit SurfaceError(const Triangulation& t);

  // A live triangle's error: the distance of its worst point (0 when it holds none).
  float triangleError(int32_t slot) const { return lists_.triangleError(slot); }
  // The largest error among the star's triangles.
  float starWorst(const Star& star) const;
  // The largest distance from the star's centre and from each point of its lists to the nearest of
  // `triangles` (link positions, three per triangle): the distance deal() would store, where that
  // exceeds `floor` (else `floor`). `shift` must bound how far any point of the old star lies from
  // the new triangles (or infinity; each sector gets a bound of its own as well): a point then lies
  // within its error plus shift of them, so the scan of a list stops once the points left (in
  // bands, PointLists::scanBound) cannot exceed the largest so far.
  // Once the largest reaches `bound` the scan stops, returning some value >= bound.
  // `sectorShift`, when given, bounds how far sector j's points can move, by sector.
  double cost(const Star& star, const std::vector<int32_t>& triangles, double shift, const double* sectorShift,
              double floor, double bound);

  // The largest error of a live triangle: the level's bound.
  float maxError() const { return lists_.maxError(t_); }

  // Called from StarListener::onStarReplaced (the old slots' lists not yet overwritten): deals the
  // star's points and its centre to the new triangles (`triangles`, link positions, three per
  // triangle, whose slots are `newSlots`). Returns the largest distance dealt.
  float deal(const Star& star, const std::vector<int32_t>& triangles, const std::vector<int32_t>& newSlots);

  // Renumbers the per-triangle data as Triangulation::compact() will renumber its slots; call it
  // just before that.
  void compactAlongside() { lists_.compactAlongside(t_); }
  // The lists themselves, to hand a region's points over (region_session.h).
  PointLists& lists() { return lists_; }
  const PointLists& lists() const { return lists_; }

 private:
  struct Corners {
    Vec3 a, b, c, unitNormal;
  };
  void loadTriangles(const Star& star, const std::vector<int32_t>& triangles);
  // The nearest new triangle to q, and the squared distance to it; `first` is tried first.
  std::pair<double, int> nearest(Vec3 q, int first) const;

  const Triangulation& t_;
  PointLists lists_;  // errors: distances to the owning triangle
  // Scratch of deal().
  std::vector<Corners> triangles_;
  std::vector<int> onLinkEdge_;  // per link position j: the new triangle on link edge (j, j + 1)
  std::vector<double> shifts_;   // cost(): per sector, how far its points can move
};

}  // namespace rlod
