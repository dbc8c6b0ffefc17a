// The true vertical error of a shrinking triangulation against its input, carried along.
//
// Every removed input vertex lies in exactly one live triangle (docs/DESIGN.md, fact 5). Each triangle
// owns the removed vertices ("points") inside it, assigned with the exact predicate (a point on an
// edge shared by two new triangles goes to one of them), and knows the largest |z_point - z_surface|
// among them. A contraction only replaces its star, so only the star's points and the removed
// centre are dealt again, to the new triangles.
//
// The cost of a contraction is the error it would leave: the largest vertical distance, over the
// centre and every point of the star, to the triangles that would replace the star. Rounds choose
// targets and order candidates by it (rounds.h).
//
// Heights are measured in floating point: a point's error is |z - plane(x, y)| with the plane of its
// triangle. Errors are stored as floats rounded up, so a stored error is never below the true one.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "errors/point_lists.h"
#include "errors/residual_tree.h"
#include "mesh/star.h"
#include "mesh/triangulation.h"

namespace rlod {

class CarriedError {
 public:
  // `t` must have heights; it is read, never changed.
  explicit CarriedError(const Triangulation& t);

  // Reads the star's coordinates and the sizes of its lists: fanCost, centreError and ownsNothing
  // measure the star loaded last.
  void load(const Star& star) const;
  // The cost of the 1-step contraction of star.center onto link position `target` (a fan from it).
  // Once the cost reaches `bound` the scan stops and some value >= bound is returned.
  double fanCost(const Star& star, int target, double bound) const;
  // The centre's own error under that fan: a lower bound of fanCost, in O(degree), and equal to it
  // when the star owns no points.
  double centreError(const Star& star, int target) const;
  bool ownsNothing() const { return ownsNothing_; }
  // Reads the slot's list head and its first point (see Triangulation::touch); the value means nothing.
  int32_t touch(uint32_t slot) const { return listsDropped() ? 0 : lists_.touch(slot); }

  // From here on contractions are priced through a residual tree of the samples (residual_tree.h)
  // built now over the live vertices and the listed points, and per edge a flag says whether the
  // points on it are its triangle's (carried_error_indexed.cpp). With `dropLists` the lists go too:
  // dealing goes through the tree, and each live triangle keeps only its error, its worst point and
  // whether it owns none, one or more; otherwise the lists still deal. The measures are the same, bit
  // for bit. False (nothing changed) when the lists do not give each edge's points to one side.
  // Called again with dropLists once priced by the tree, it drops the lists.
  bool switchToIndex(bool dropLists);
  bool indexed() const { return tree_ != nullptr; }
  bool listsDropped() const { return dropped_; }
  // The cost of replacing the star by `triangles` (link positions, three per triangle), any plan.
  double cost(const Star& star, const std::vector<int32_t>& triangles) const;

  // After t.replaceStar(star, triangles): deals the star's points and its removed centre to the new
  // triangles in `newSlots`. Returns the largest error among the new triangles.
  double deal(const Star& star, const std::vector<int32_t>& triangles, const std::vector<int32_t>& newSlots);

  // The largest error of a live triangle: the level's maximum vertical error against the input.
  double maxError() const;
  // A live triangle's stored error and its points (for tests and the hierarchy's cuts; no points
  // once indexed).
  double triangleError(uint32_t slot) const { return slotError(static_cast<int32_t>(slot)); }
  template <typename Visit>
  void forEachPoint(uint32_t slot, Visit visit) const {
    lists_.forEachPoint(static_cast<int32_t>(slot), visit);
  }
  // Renumbers the per-triangle data as Triangulation::compact() will renumber its slots; call it
  // just before that.
  void compactAlongside();
  // The lists themselves, to hand a region's points over (region_session.h).
  PointLists& lists() { return lists_; }
  const PointLists& lists() const { return lists_; }

 private:
  // z = gx dx + gy dy relative to a base corner; flat when rounding left the triangle no area.
  struct Plane {
    double gx, gy;
    bool flat;
    double zMin, zMax;  // of the corners relative to the base, for the flat case
    static Plane through(double dx1, double dy1, double dz1, double dx2, double dy2, double dz2);
    // through(...).error(dx, dy, dz), the same value, without keeping the plane (inline: it runs
    // for every target of every candidate).
    static double errorThrough(double dx1, double dy1, double dz1, double dx2, double dy2, double dz2, double dx,
                               double dy, double dz) {
      const double inverse = 1.0 / (dx1 * dy2 - dx2 * dy1);
      const double gx = (dz1 * dy2 - dz2 * dy1) * inverse, gy = (dx1 * dz2 - dx2 * dz1) * inverse;
      if (std::isfinite(inverse) && std::isfinite(gx) && std::isfinite(gy)) return std::fabs(dz - gx * dx - gy * dy);
      return through(dx1, dy1, dz1, dx2, dy2, dz2).error(dx, dy, dz);
    }
    double value(double dx, double dy) const;
    double error(double dx, double dy, double dz) const;
  };
  // A fan vertex relative to the target, and its link position.
  struct FanVertex {
    double dx, dy, dz;
    int position;
  };
  // The fan from link position `target`: its other vertices w in counter-clockwise order (fan_),
  // relative to the target at (tx_, ty_, tz_); loadPlanes() adds the planes of its triangles
  // (target, w[i], w[i+1]).
  void loadFan(const Star& star, int target) const;
  void loadPlanes() const;
  // The fan triangle holding a point given relative to the target, in floating point (measuring).
  int coneOf(double dx, double dy) const;
  // The same with the exact predicate, for dealing.
  int coneOfExactly(double x, double y) const;
  // sectorLo_[j]..sectorHi_[j]: the fan cones that sector j of the star overlaps, given the cone of
  // the centre; and the cone among lo..hi that holds a point of the sector (floating point, exact).
  void sectorCones(const Star& star, int target, int centreCone) const;
  int coneBetween(int lo, int hi, double dx, double dy) const;
  int coneBetweenExactly(int lo, int hi, double x, double y) const;
  // spoke_[p]: the largest |old surface - new surface| on spoke centre -> link[p], for fanCost.
  void spokeBounds(const Star& star, int centreCone, double vx, double vy, double vz, double dv) const;
  // Plans other than fans: planes relative to each triangle's first corner (planeBase_), and the
  // triangle holding a point.
  void loadPlanPlanes(const Star& star, const std::vector<int32_t>& triangles) const;
  int triangleOf(const Star& star, const std::vector<int32_t>& triangles, double x, double y) const;

  // ---- Indexed (carried_error_indexed.cpp) ----
  struct StarRegion;
  struct TriangleRegion;
  double indexedFanCost(const Star& star, int target, double bound) const;
  double indexedCost(const Star& star, const std::vector<int32_t>& triangles) const;
  double indexedDeal(const Star& star, const std::vector<int32_t>& triangles, const std::vector<int32_t>& newSlots,
                     bool fan, int centreCone);
  // Whether the points on the edge of half-edge h belong to its triangle, and the same for the
  // star's sectors: link edge j, and spoke centre -> link[j] as an edge of sector j.
  bool ownsEdge(int32_t h) const { return live_.owns[h] != 0; }
  bool starOwnsLinkEdge(const Star& star, int j) const { return star.outer[j] < 0 || !ownsEdge(star.outer[j]); }
  // Per live slot once indexed: its error (as lists_ gave it: rounded up), its worst point
  // (kNone when none), how many points it owns (0, 1, 2: more), and per half-edge owns.
  struct Live {
    std::vector<float> error;
    std::vector<uint32_t> worst;
    std::vector<uint8_t> count;
    std::vector<uint8_t> owns;
    void resize(size_t slots) {
      if (slots <= error.size()) return;
      error.resize(slots, 0), worst.resize(slots, PointLists::kNone), count.resize(slots, 0), owns.resize(3 * slots, 0);
    }
  };
  Live live_;
  bool dropped_ = false;
  // A slot's error, worst point (kNone: none) and points (0, 1, 2: more), from the lists or live_.
  float slotError(int32_t slot) const { return dropped_ ? live_.error[slot] : lists_.triangleError(slot); }
  uint32_t slotWorst(int32_t slot) const { return dropped_ ? live_.worst[slot] : lists_.head(slot); }
  uint8_t slotCount(int32_t slot) const {
    if (dropped_) return live_.count[slot];
    const uint32_t head = lists_.head(slot);
    return head == kNone ? 0 : lists_.next(head) == kNone ? 1 : 2;
  }
  // After t.replaceStar(): the edge flags of the new triangles (see carried_error_indexed.cpp).
  void setEdgeOwners(const Star& star, const std::vector<int32_t>& triangles, const std::vector<int32_t>& newSlots,
                     bool fan);
  std::unique_ptr<ResidualTree> tree_;
  mutable std::vector<int32_t> sectorEdge_;  // per sector: its half-edge centre -> link[j]
  mutable std::vector<double> sectorCap_;    // per sector: a bound of its points' new errors
  mutable std::vector<ResidualTree::Plane> boundPlanes_;
  mutable std::vector<double> coneCorners_;  // 6 per plane: its triangle's x, y three times
  mutable double coneReach_ = 0;             // how far outside its triangle a plane may measure

  const Triangulation& t_;
  const Coordinates& xyz_;
  static constexpr uint32_t kNone = PointLists::kNone;
  PointLists lists_;
  // Scratch.
  mutable std::vector<FanVertex> link_, fan_, planeBase_;
  mutable FanVertex centre_{0, 0, 0, -1};
  mutable std::vector<Plane> planes_;
  mutable std::vector<double> spoke_;
  mutable std::vector<int> fanIndex_, sectorLo_, sectorHi_;
  mutable double tx_ = 0, ty_ = 0, tz_ = 0;
  // Where the fan from `target` starts in link_ (kept twice round): closed, the link from the
  // target on; open (target 0 or L - 1), the link without the target. Either way one run of L - 1.
  static int fanStart(const Star& star, int target) { return star.closed ? target + 1 : target == 0 ? 1 : 0; }
  mutable int fanStart_ = 0;  // fan_[i] is link_[fanStart_ + i] relative to the target
  // Of the star loaded last: no list has a point; no list has more than one.
  mutable bool ownsNothing_ = true, singles_ = true;
};

}  // namespace rlod
