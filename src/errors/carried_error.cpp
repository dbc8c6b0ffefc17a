#include "errors/carried_error.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "base/float_bound.h"
#include "geometry/predicates.h"

namespace rlod {

CarriedError::CarriedError(const Triangulation& t) : t_(t), xyz_(t.coordinates()), lists_(t) {}

double CarriedError::maxError() const {
  if (!dropped_) return lists_.maxError(t_);
  float worst = 0;
  for (uint32_t s = 0; s < t_.slotCount(); ++s)
    if (t_.slotAlive(s)) worst = std::max(worst, live_.error[s]);
  return worst;
}

void CarriedError::compactAlongside() {
  if (!dropped_) lists_.compactAlongside(t_);
  if (!indexed()) return;
  uint32_t to = 0;
  for (uint32_t s = 0; s < t_.slotCount(); ++s) {
    if (!t_.slotAlive(s)) continue;
    live_.error[to] = live_.error[s], live_.worst[to] = live_.worst[s], live_.count[to] = live_.count[s];
    for (int k = 0; k < 3; ++k) live_.owns[3 * to + k] = live_.owns[3 * s + k];
    ++to;
  }
  live_.error.resize(to), live_.worst.resize(to), live_.count.resize(to), live_.owns.resize(3 * size_t{to});
}

// ---- Planes ----

CarriedError::Plane CarriedError::Plane::through(double dx1, double dy1, double dz1, double dx2, double dy2,
                                                 double dz2) {
  Plane p;
  const double inverse = 1.0 / (dx1 * dy2 - dx2 * dy1);
  p.gx = (dz1 * dy2 - dz2 * dy1) * inverse;
  p.gy = (dx1 * dz2 - dx2 * dz1) * inverse;
  // Exactly valid but flat after rounding (extreme coordinates): measured against the corners' range.
  p.flat = !(std::isfinite(inverse) && std::isfinite(p.gx) && std::isfinite(p.gy));
  p.zMin = std::min(0.0, std::min(dz1, dz2));
  p.zMax = std::max(0.0, std::max(dz1, dz2));
  return p;
}

double CarriedError::Plane::value(double dx, double dy) const { return flat ? 0.5 * (zMin + zMax) : gx * dx + gy * dy; }

double CarriedError::Plane::error(double dx, double dy, double dz) const {
  if (flat) return std::max(0.0, std::max(dz - zMax, zMin - dz));
  return std::fabs(dz - gx * dx - gy * dy);
}

// ---- The fan from one target ----

void CarriedError::load(const Star& star) const {
  // Twice round (link_[p + L] == link_[p]): a closed star's fan from any target is then one run.
  const int L = star.size();
  link_.resize(2 * static_cast<size_t>(L));
  for (int p = 0; p < L; ++p) {
    const uint32_t u = star.link[p];
    link_[p] = link_[p + L] = {xyz_.x(u), xyz_.y(u), xyz_.z(u), p};
  }
  centre_ = {xyz_.x(star.center), xyz_.y(star.center), xyz_.z(star.center), -1};
  // Read once here, not per target: each head is a likely cache miss.
  ownsNothing_ = singles_ = true;
  if (dropped_) {
    for (int32_t slot : star.slots) {
      const uint8_t count = live_.count[slot];
      if (count) ownsNothing_ = false;
      if (count > 1) singles_ = false;
    }
    return;
  }
  for (int32_t slot : star.slots) {
    const uint32_t head = lists_.head(slot);
    if (head == kNone) continue;
    ownsNothing_ = false;
    if (lists_.next(head) != kNone) singles_ = false;
  }
}

void CarriedError::loadFan(const Star& star, int target) const {
  const int L = star.size();
  const FanVertex& T = link_[target];
  tx_ = T.dx, ty_ = T.dy, tz_ = T.dz;
  fan_.resize(L - 1);
  fanStart_ = fanStart(star, target);
  for (int i = 0; i < L - 1; ++i) {
    const FanVertex& w = link_[fanStart_ + i];
    fan_[i] = {w.dx - tx_, w.dy - ty_, w.dz - tz_, w.position};
  }
}

void CarriedError::loadPlanes() const {
  planes_.resize(fan_.size() - 1);
  for (size_t i = 0; i + 1 < fan_.size(); ++i) {
    const FanVertex &a = fan_[i], &b = fan_[i + 1];
    planes_[i] = Plane::through(a.dx, a.dy, a.dz, b.dx, b.dy, b.dz);
  }
}

int CarriedError::coneOf(double dx, double dy) const {
  // Triangle i lies between chords target -> w[i] and target -> w[i+1]; each is under 180 degrees
  // and together they span under 360, so "left of chord i, strictly right of chord i+1" picks one.
  // Measuring only: where rounding leaves no cone, the last is as good.
  const int last = static_cast<int>(fan_.size()) - 2;
  double left = fan_[0].dx * dy - fan_[0].dy * dx;
  for (int i = 0; i < last; ++i) {
    const double right = fan_[i + 1].dx * dy - fan_[i + 1].dy * dx;
    if (left >= 0 && right < 0) return i;
    left = right;
  }
  return last;
}

int CarriedError::coneBetween(int lo, int hi, double dx, double dy) const {
  for (int i = lo; i < hi; ++i)
    if (fan_[i + 1].dx * dy - fan_[i + 1].dy * dx < 0) return i;
  return hi;
}

inline int CarriedError::coneBetweenExactly(int lo, int hi, double x, double y) const {
  const FanVertex* fan = &link_[fanStart_];  // absolute coordinates
  for (int i = lo; i < hi; ++i)
    if (orient2d(tx_, ty_, fan[i + 1].dx, fan[i + 1].dy, x, y) < 0) return i;
  return hi;
}

int CarriedError::coneOfExactly(double x, double y) const {
  // The same test with the exact predicate; the last chord is the polygon's edge, so a point on it
  // belongs to the last triangle, and every point of the polygon gets exactly one triangle. The
  // floating-point answer is tried first: two exact tests confirm it almost always.
  const int last = static_cast<int>(fan_.size()) - 2;
  auto side = [&](int i) {
    const FanVertex& u = link_[fan_[i].position];
    return orient2d(tx_, ty_, u.dx, u.dy, x, y);
  };
  const int guess = coneOf(x - tx_, y - ty_);
  if (side(guess) >= 0 && (guess == last || side(guess + 1) < 0)) return guess;
  double left = side(0);
  for (int i = 0; i < last; ++i) {
    const double right = side(i + 1);
    if (left >= 0 && right < 0) return i;
    left = right;
  }
  return last;
}

void CarriedError::sectorCones(const Star& star, int target, int centreCone) const {
  // Seen from the target, sector j = (centre, link[j], link[j+1]) spans the cones between its
  // corners: link[j] and link[j+1] lie on consecutive chords, the centre inside centreCone, and the
  // target, when it is a corner, at the apex. (The fan is valid, so the angular order round the
  // target is the fan order.)
  const int L = star.size();
  const int lastCone = static_cast<int>(fan_.size()) - 2;
  fanIndex_.resize(L);
  for (size_t k = 0; k < fan_.size(); ++k) fanIndex_[fan_[k].position] = static_cast<int>(k);
  const int sectors = static_cast<int>(star.slots.size());
  sectorLo_.resize(sectors);
  sectorHi_.resize(sectors);
  for (int j = 0; j < sectors; ++j) {
    const int a = j, b = star.next(j);
    int lo, hi;
    if (a == target)
      lo = 0, hi = centreCone;
    else if (b == target)
      lo = centreCone, hi = lastCone;
    else
      lo = std::min(fanIndex_[a], centreCone), hi = std::max(fanIndex_[a], centreCone);
    sectorLo_[j] = lo;
    sectorHi_[j] = hi;
  }
}

double CarriedError::centreError(const Star& star, int target) const {
  // fanCost's first term without loading the fan: the chords are walked from the target round.
  const int L = star.size();
  const FanVertex& T = link_[target];
  const double vx = centre_.dx - T.dx, vy = centre_.dy - T.dy;
  const FanVertex* fan = &link_[fanStart(star, target)];
  const int last = L - 3;  // fan triangles 0..last
  int cone = last;
  double left = (fan[0].dx - T.dx) * vy - (fan[0].dy - T.dy) * vx;
  for (int i = 0; i < last; ++i) {
    const FanVertex& w = fan[i + 1];
    const double right = (w.dx - T.dx) * vy - (w.dy - T.dy) * vx;
    if (left >= 0 && right < 0) {
      cone = i;
      break;
    }
    left = right;
  }
  const FanVertex &a = fan[cone], &b = fan[cone + 1];
  return Plane::errorThrough(a.dx - T.dx, a.dy - T.dy, a.dz - T.dz, b.dx - T.dx, b.dy - T.dy, b.dz - T.dz, vx, vy,
                             centre_.dz - T.dz);
}

double CarriedError::fanCost(const Star& star, int target, double bound) const {
  if (indexed()) return indexedFanCost(star, target, bound);
  loadFan(star, target);
  loadPlanes();
  // The centre, then each triangle's worst point (first in its list): the likeliest maxima.
  const double vx = centre_.dx - tx_, vy = centre_.dy - ty_, vz = centre_.dz - tz_;
  const int centreCone = coneOf(vx, vy);
  const double dv = vz - planes_[centreCone].value(vx, vy);
  // Lists of at most one point (the fine levels) need neither sector cones nor spoke bounds.
  if (singles_) {
    double worst = std::fabs(dv);
    for (int32_t slot : star.slots) {
      const uint32_t p = lists_.head(slot);
      if (p == kNone) continue;
      const double dx = xyz_.x(p) - tx_, dy = xyz_.y(p) - ty_;
      worst = std::max(worst, planes_[coneOf(dx, dy)].error(dx, dy, xyz_.z(p) - tz_));
    }
    return worst;
  }
  sectorCones(star, target, centreCone);
  // A point of sector j lies in one of the sector's cones.
  auto errorAt = [&](int j, uint32_t p) {
    const double dx = xyz_.x(p) - tx_, dy = xyz_.y(p) - ty_;
    return planes_[coneBetween(sectorLo_[j], sectorHi_[j], dx, dy)].error(dx, dy, xyz_.z(p) - tz_);
  };
  double worst = std::fabs(dv);
  const int sectors = static_cast<int>(star.slots.size());
  for (int j = 0; j < sectors; ++j)
    if (lists_.head(star.slots[j]) != kNone) worst = std::max(worst, errorAt(j, lists_.head(star.slots[j])));
  if (worst >= bound) return worst;
  spokeBounds(star, centreCone, vx, vy, vz, dv);
  // A point lies within its error of its triangle's plane, and that plane within the spokes' bound
  // of the new surface; lists run in bands of decreasing error, so once the points from one on
  // cannot reach `worst`, the scan of that list stops.
  for (int j = 0; j < sectors; ++j) {
    const int32_t slot = star.slots[j];
    const uint32_t head = lists_.head(slot);
    if (head == kNone) continue;
    const double shift = std::max(spoke_[j], spoke_[star.next(j)]);
    const double top = lists_.error(head), last = PointLists::lastBand(top);
    for (uint32_t p = lists_.next(head);
         p != kNone && PointLists::scanBound(lists_.error(p), top, last) + shift > worst; p = lists_.next(p))
      worst = std::max(worst, errorAt(j, p));
    if (worst >= bound) return worst;
  }
  return worst;
}

void CarriedError::spokeBounds(const Star& star, int centreCone, double vx, double vy, double vz, double dv) const {
  // Along spoke v -> u the old surface and the new one are both linear between the points where the
  // spoke crosses the fan's chords (those its angle from the target sweeps over). Their difference
  // is dv at v, 0 at u, and largest at v or a crossing; over a sector (v, u_j, u_j+1) it is largest
  // on the sector's two spokes (along the link edge both surfaces agree).
  const int L = star.size();
  spoke_.assign(L, std::fabs(dv));
  const int triangles = static_cast<int>(fan_.size()) - 1;
  for (int k = 0; k <= triangles; ++k) {
    // Spoke to fan vertex k crosses chords centreCone+1 .. k-1, or k+1 .. centreCone.
    const int from = k > centreCone ? centreCone + 1 : k + 1, to = k > centreCone ? k - 1 : centreCone;
    if (from > to) continue;
    const FanVertex& u = fan_[k];
    double largest = spoke_[u.position];
    for (int m = from; m <= to; ++m) {
      const double a = fan_[m].dx * vy - fan_[m].dy * vx, b = fan_[m].dx * u.dy - fan_[m].dy * u.dx;
      const double t = a / (a - b);
      const double qx = vx + t * (u.dx - vx), qy = vy + t * (u.dy - vy);
      largest = std::max(largest, std::fabs((1 - t) * vz + t * u.dz - planes_[m].value(qx, qy)));
    }
    spoke_[u.position] = largest;
  }
}

// ---- Any plan ----

int CarriedError::triangleOf(const Star& star, const std::vector<int32_t>& triangles, double x, double y) const {
  // The first of the plan's triangles that contains the point (closed): exactly one owner.
  const size_t count = triangles.size() / 3;
  for (size_t i = 0; i + 1 < count; ++i) {
    const uint32_t a = star.link[triangles[3 * i]], b = star.link[triangles[3 * i + 1]],
                   c = star.link[triangles[3 * i + 2]];
    if (orient2d(xyz_.x(a), xyz_.y(a), xyz_.x(b), xyz_.y(b), x, y) >= 0 &&
        orient2d(xyz_.x(b), xyz_.y(b), xyz_.x(c), xyz_.y(c), x, y) >= 0 &&
        orient2d(xyz_.x(c), xyz_.y(c), xyz_.x(a), xyz_.y(a), x, y) >= 0)
      return static_cast<int>(i);
  }
  return static_cast<int>(count) - 1;
}

void CarriedError::loadPlanPlanes(const Star& star, const std::vector<int32_t>& triangles) const {
  // Each plane relative to its triangle's first corner, kept in planeBase_.
  planes_.clear();
  planeBase_.clear();
  for (size_t i = 0; 3 * i < triangles.size(); ++i) {
    const uint32_t a = star.link[triangles[3 * i]], b = star.link[triangles[3 * i + 1]],
                   c = star.link[triangles[3 * i + 2]];
    const double ax = xyz_.x(a), ay = xyz_.y(a), az = xyz_.z(a);
    planes_.push_back(
        Plane::through(xyz_.x(b) - ax, xyz_.y(b) - ay, xyz_.z(b) - az, xyz_.x(c) - ax, xyz_.y(c) - ay, xyz_.z(c) - az));
    planeBase_.push_back({ax, ay, az, 0});
  }
}

double CarriedError::cost(const Star& star, const std::vector<int32_t>& triangles) const {
  if (dropped_) return indexedCost(star, triangles);
  loadPlanPlanes(star, triangles);
  auto errorAt = [&](uint32_t p) {
    const double x = xyz_.x(p), y = xyz_.y(p);
    const int i = triangleOf(star, triangles, x, y);
    const FanVertex& base = planeBase_[i];
    return planes_[i].error(x - base.dx, y - base.dy, xyz_.z(p) - base.dz);
  };
  double worst = errorAt(star.center);
  for (int32_t slot : star.slots) lists_.forEachPoint(slot, [&](uint32_t p) { worst = std::max(worst, errorAt(p)); });
  return worst;
}

// ---- Dealing ----

double CarriedError::deal(const Star& star, const std::vector<int32_t>& triangles,
                          const std::vector<int32_t>& newSlots) {
  // A fan (every 1-step contraction) is located by its chords; other plans triangle by triangle.
  const size_t count = triangles.size() / 3;
  bool fan = true;
  for (size_t i = 0; fan && i < count; ++i) fan = triangles[3 * i] == triangles[0];
  // The fan path reads the fan as one run of the link (fanStart): an open star's target is an end.
  // (The planners only move boundary vertices onto an end; anything else goes by its triangles.)
  if (fan && !star.closed && triangles[0] != 0 && triangles[0] != star.size() - 1) fan = false;
  int centreCone = -1;
  if (fan) {
    load(star);
    loadFan(star, triangles[0]);
    loadPlanes();
    centreCone = coneOfExactly(centre_.dx, centre_.dy);
    sectorCones(star, triangles[0], centreCone);
  } else {
    loadPlanPlanes(star, triangles);
  }
  if (dropped_) return indexedDeal(star, triangles, newSlots, fan, centreCone);
  if (indexed()) setEdgeOwners(star, triangles, newSlots, fan);
  // Lists are moved, not copied (a star of a coarse level may own most of the points).
  lists_.beginDeal(count, t_.slotCount());
  auto forEachOf = [&](int32_t slot, auto visit) {
    lists_.takeList(slot, [&](uint32_t p) { visit(p, xyz_.x(p), xyz_.y(p), xyz_.z(p)); });
  };
  const int sectors = static_cast<int>(star.slots.size());
  if (fan) {
    // Exactly: the centre's cone by the exact predicate, and each sector's cones from it (see
    // sectorCones), with exact tests between them. Most sectors lie within one cone: no test.
    lists_.keep(star.center, centreCone,
                planes_[centreCone].error(centre_.dx - tx_, centre_.dy - ty_, centre_.dz - tz_));
    for (int j = 0; j < sectors; ++j) {
      const int lo = sectorLo_[j], hi = sectorHi_[j];
      if (lo == hi) {
        const Plane& plane = planes_[lo];
        forEachOf(star.slots[j], [&](uint32_t p, double x, double y, double z) {
          lists_.keep(p, lo, plane.error(x - tx_, y - ty_, z - tz_));
        });
      } else {
        forEachOf(star.slots[j], [&](uint32_t p, double x, double y, double z) {
          const int at = coneBetweenExactly(lo, hi, x, y);
          lists_.keep(p, at, planes_[at].error(x - tx_, y - ty_, z - tz_));
        });
      }
    }
  } else {
    auto place = [&](uint32_t p, double x, double y, double z) {
      const int at = triangleOf(star, triangles, x, y);
      const FanVertex& base = planeBase_[at];
      lists_.keep(p, at, planes_[at].error(x - base.dx, y - base.dy, z - base.dz));
    };
    place(star.center, xyz_.x(star.center), xyz_.y(star.center), xyz_.z(star.center));
    for (int j = 0; j < sectors; ++j) forEachOf(star.slots[j], place);
  }
  return lists_.endDeal(newSlots);
}

}  // namespace rlod
