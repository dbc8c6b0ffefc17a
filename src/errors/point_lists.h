// The removed input vertices each live triangle owns, and their errors (docs/DESIGN.md, fact 5).
//
// Every removed input vertex (a "point") belongs to one live triangle. Per triangle slot there is a
// list of its points, and each point knows its error in that triangle: the vertical distance in
// planar mode (carried_error.h), the distance in space in surface mode (surface_error.h). A
// contraction takes the lists of its star's triangles and deals their points, and its centre, to
// the new triangles.
//
// A list starts with its worst point, which carries the triangle's error; the others follow in
// bands of halving error (orderInBands), so a scan of a list can stop once the points left cannot
// matter (scanBound). Errors are stored as floats rounded up: never below the true value.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "base/float_bound.h"
#include "base/realloc_array.h"
#include "mesh/triangulation.h"

namespace rlod {

class PointLists {
 public:
  static constexpr uint32_t kNone = 0xFFFFFFFFu;

  // Empty lists for every slot of `t`, room for every vertex of it.
  explicit PointLists(const Triangulation& t);

  uint32_t head(int32_t slot) const { return head_[slot]; }
  uint32_t next(uint32_t p) const { return points_[p].next; }
  float error(uint32_t p) const { return points_[p].error; }
  // A live triangle's error: its worst point's (0 when it owns none).
  float triangleError(int32_t slot) const { return head_[slot] == kNone ? 0.0f : points_[head_[slot]].error; }
  // The largest error of a live triangle of `t`.
  float maxError(const Triangulation& t) const;
  template <typename Visit>
  void forEachPoint(int32_t slot, Visit visit) const {
    for (uint32_t p = head_[slot]; p != kNone; p = points_[p].next) visit(p);
  }

  // Dealing, after t.replaceStar(star, ...): beginDeal(count) for the new triangles; takeList() of
  // each old slot visits its points (the list is emptied first thing: a new triangle may reuse the
  // slot); keep() each point, and the centre, with its triangle (0..count-1) and error; then
  // endDeal(newSlots) gives the new triangles their lists, in band order. Returns the largest error
  // kept since beginDeal().
  void beginDeal(size_t count, uint32_t slotCount);
  template <typename Visit>
  void takeList(int32_t slot, Visit visit) {
    uint32_t p = head_[slot];
    head_[slot] = kNone;
    while (p != kNone) {
      const uint32_t following = points_[p].next;  // visit() may link p anew
      visit(p);
      p = following;
    }
  }
  void keep(uint32_t p, int at, double error) {
    const float stored = roundedUp(error);
    points_[p].error = stored;
    dealtWorst_[at] = std::max(dealtWorst_[at], stored);
    dealtMax_ = std::max(dealtMax_, stored);
    points_[p].next = dealtHead_[at];
    dealtHead_[at] = p;
  }
  float endDeal(const std::vector<int32_t>& newSlots);

  // An upper bound of the errors of the points after one of error `e` in a list whose worst is
  // `top`; `last` is lastBand(top).
  static double scanBound(float e, double top, double last) { return e > last ? std::min(top, 2.0 * e) : last; }
  static double lastBand(double top) { return top * kLastBand; }

  // Reads the slot's list head and its first point, for a caller that will read the list soon (see
  // Triangulation::touch); the value means nothing.
  int32_t touch(uint32_t slot) const {
    const uint32_t head = head_[slot];
    return head == kNone ? 0 : static_cast<int32_t>(points_[head].next);
  }

  // Renumbers the per-slot lists as Triangulation::compact() will renumber its slots; call it just
  // before that.
  void compactAlongside(const Triangulation& t);

  // Lists handed over from elsewhere (a region of a build in workers): place() each point with its
  // triangle and stored error, then finishPlacing() puts every list in band order.
  void place(uint32_t p, int32_t slot, float error) {
    points_[p] = {head_[slot], error};
    head_[slot] = p;
  }
  void finishPlacing(const Triangulation& t);
  // Frees every list (CarriedError::switchToIndex); nothing may be read afterwards.
  void release() {
    head_ = ReallocArray<uint32_t>();
    std::vector<Point>().swap(points_);
    std::vector<uint32_t>().swap(dealtHead_);
    std::vector<float>().swap(dealtWorst_);
  }

 private:
  // Band b holds errors in (worst / 2^(b+1), worst / 2^b], the last band everything smaller.
  static constexpr int kBands = 12;
  static constexpr double kLastBand = 1.0 / (1 << (kBands - 1));
  void orderInBands(int32_t slot, uint32_t list, float worst);
  static int bandOf(float error, float worst);

  ReallocArray<uint32_t> head_;  // per slot: the first (worst) point, kNone when none
  // Per vertex, side by side (a list walk reads both): the next point of the same triangle, and
  // (removed vertices) its error in the triangle that owns it.
  struct Point {
    uint32_t next;
    float error;
  };
  std::vector<Point> points_;
  std::vector<uint32_t> dealtHead_;  // per new triangle while dealing
  std::vector<float> dealtWorst_;
  float dealtMax_ = 0;
};

}  // namespace rlod
