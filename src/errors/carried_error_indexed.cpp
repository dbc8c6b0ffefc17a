// CarriedError once indexed (carried_error.h, switchToIndex): the same measures as the lists give,
// taken from the residual tree of the samples (residual_tree.h) instead of the points a triangle
// carries.
//
// Which points a triangle owns is geometry, but for the points on its edges: a point strictly
// inside belongs to it, one on an edge to one of the edge's two triangles. That side is settled when
// the edge is made -- a fan gives a chord's points to the later of its two cones, any other plan to
// the first of its triangles that holds them (as dealing does, carried_error.cpp) -- and a kept edge
// keeps it (a link edge's points are the star's exactly when they are not the outer triangle's). So
// one flag per half-edge says it, and a query counts exactly the points the lists would hold.
//
// The measure of each counted point is the very expression the lists' scan would evaluate: its
// owner sector's cones (or the whole fan's, for stars of single points), the same plane. So the
// maxima are the same doubles.
#include <algorithm>
#include <cmath>
#include <limits>

#include "base/float_bound.h"
#include "errors/carried_error.h"
#include "geometry/predicates.h"

namespace rlod {

namespace {

using Node = ResidualTree::Node;

struct Corners {
  double ax, ay, bx, by, cx, cy;
  bool boxApart(const Node& n) const {
    return n.x1 < std::min(ax, std::min(bx, cx)) || n.x0 > std::max(ax, std::max(bx, cx)) ||
           n.y1 < std::min(ay, std::min(by, cy)) || n.y0 > std::max(ay, std::max(by, cy));
  }
  // 1: the box lies strictly inside the (counter-clockwise) triangle; -1: strictly outside it (the
  // whole box strictly beyond one edge line); 0: neither is sure. Each edge's signed distance is
  // linear, so its extremes over the box are at the corners it points to; a margin far above their
  // rounding keeps every answer certain.
  int box(const Node& n) const {
    if (boxApart(n)) return -1;
    bool inside = true;
    auto beyond = [&](double px, double py, double qx, double qy) {
      const double ex = qx - px, ey = qy - py;  // v(x, y) = ex (y - py) - ey (x - px)
      const double hiY = (ex > 0 ? n.y1 : n.y0) - py, loY = (ex > 0 ? n.y0 : n.y1) - py;
      const double hiX = (ey < 0 ? n.x1 : n.x0) - px, loX = (ey < 0 ? n.x0 : n.x1) - px;
      const double hi = ex * hiY - ey * hiX, lo = ex * loY - ey * loX;
      const double margin = 1e-12 * (std::fabs(ex) * (std::fabs(hiY) + std::fabs(loY)) +
                                     std::fabs(ey) * (std::fabs(hiX) + std::fabs(loX)));
      if (!(lo > margin)) inside = false;
      return hi < -margin;
    };
    if (beyond(ax, ay, bx, by) || beyond(bx, by, cx, cy) || beyond(cx, cy, ax, ay)) return -1;
    return inside ? 1 : 0;
  }
};

}  // namespace

// ---- A star: which of its sectors owns a sample ----

struct CarriedError::StarRegion {
  enum Measure { kSectorCones, kAnyCone, kPlan };
  const CarriedError& e;
  const Star& star;
  Measure measure;
  const std::vector<int32_t>* triangles;  // kPlan
  std::vector<Corners> sectors;
  double x0, y0, x1, y1;         // the star's box
  const double* caps = nullptr;  // per sector, when known: no point of it errs more
  mutable uint64_t touched = 0;  // the sectors the last classified box may meet (the first 64)

  StarRegion(const CarriedError& owner, const Star& s, Measure m, const std::vector<int32_t>* plan)
      : e(owner), star(s), measure(m), triangles(plan) {
    const int count = static_cast<int>(star.slots.size());
    sectors.resize(count);
    e.sectorEdge_.resize(count);
    x0 = y0 = std::numeric_limits<double>::infinity(), x1 = y1 = -x0;
    const double cx = e.centre_.dx, cy = e.centre_.dy;
    for (int j = 0; j < count; ++j) {
      const FanVertex &a = e.link_[j], &b = e.link_[star.next(j)];
      sectors[j] = {cx, cy, a.dx, a.dy, b.dx, b.dy};
      x0 = std::min(x0, a.dx), x1 = std::max(x1, a.dx), y0 = std::min(y0, a.dy), y1 = std::max(y1, a.dy);
      const uint32_t slot = static_cast<uint32_t>(star.slots[j]);
      int k = 0;
      while (k < 2 && e.t_.corner(3 * slot + k) != star.center) ++k;
      e.sectorEdge_[j] = static_cast<int32_t>(3 * slot + k);
    }
    if (!star.closed) {
      const FanVertex& last = e.link_[star.size() - 1];
      x0 = std::min(x0, last.dx), x1 = std::max(x1, last.dx), y0 = std::min(y0, last.dy), y1 = std::max(y1, last.dy);
    }
    x0 = std::min(x0, cx), x1 = std::max(x1, cx), y0 = std::min(y0, cy), y1 = std::max(y1, cy);
  }

  bool meets(const Node& n) const { return !(n.x1 < x0 || n.x0 > x1 || n.y1 < y0 || n.y0 > y1); }
  int classify(const Node& n) const {
    if (!meets(n)) return ResidualTree::kOutside;
    touched = 0;
    bool apart = true;
    for (size_t j = 0; j < sectors.size(); ++j) {
      const int r = sectors[j].box(n);
      if (r > 0) return static_cast<int>(j);
      if (r == 0) apart = false, touched |= j < 64 ? uint64_t{1} << j : ~uint64_t{0};
    }
    return apart ? ResidualTree::kOutside : ResidualTree::kMixed;
  }

  double bound(const Node& n, int part, double known) const {
    // The sectors' caps: a box inside one sector, or meeting a few, errs no more than they allow.
    double cap = std::numeric_limits<double>::infinity();
    if (caps) {
      if (part >= 0) {
        cap = caps[part];
      } else if (~touched != 0) {
        cap = -std::numeric_limits<double>::infinity();
        for (uint64_t m = touched; m; m &= m - 1) cap = std::max(cap, caps[__builtin_ctzll(m)]);
      }
    }
    if (cap <= known) return cap;
    return std::min(cap, geometric(n, part, known));
  }
  double geometric(const Node& n, int part, double known) const {
    // The planes a sample of the box may be measured against: its sector's cones, or any whose box
    // meets the node's.
    size_t lo = 0, hi = e.boundPlanes_.size();
    if (part >= 0 && measure == kSectorCones) lo = e.sectorLo_[part], hi = e.sectorHi_[part] + 1;
    double worst = -std::numeric_limits<double>::infinity();
    for (size_t i = lo; i < hi; ++i)
      worst = std::max(worst, e.tree_->planeBoundIn(n, e.boundPlanes_[i], &e.coneCorners_[6 * i], e.coneReach_,
                                                    std::max(worst, known)));
    return worst;
  }

  // The sector that owns sample (x, y), or -1 (outside the star, on a link edge the outer triangle
  // owns, or a corner).
  int locate(double x, double y) const {
    const int count = static_cast<int>(sectors.size());
    for (int j = 0; j < count; ++j) {
      const Corners& s = sectors[j];
      const double o1 = orient2d(s.ax, s.ay, s.bx, s.by, x, y);  // spoke centre -> link[j]
      if (o1 < 0) continue;
      const double o3 = orient2d(s.cx, s.cy, s.ax, s.ay, x, y);  // spoke link[j + 1] -> centre
      if (o3 < 0) continue;
      const double o2 = orient2d(s.bx, s.by, s.cx, s.cy, x, y);  // link edge j
      if (o2 < 0) return -1;  // the ray from the centre leaves the star through edge j
      const int zeros = (o1 == 0) + (o2 == 0) + (o3 == 0);
      if (zeros >= 2) return -1;
      const int32_t h = e.sectorEdge_[j];
      const uint32_t slot = static_cast<uint32_t>(h) / 3, k = static_cast<uint32_t>(h) % 3;
      if (o2 == 0) return e.starOwnsLinkEdge(star, j) ? j : -1;
      if (o1 == 0) {
        if (e.ownsEdge(h) || (!star.closed && j == 0)) return j;
        return j == 0 ? count - 1 : j - 1;
      }
      if (o3 == 0) {
        if (e.ownsEdge(static_cast<int32_t>(3 * slot + (k + 2) % 3)) || (!star.closed && j == count - 1)) return j;
        return j + 1 == count ? 0 : j + 1;
      }
      return j;
    }
    return -1;
  }

  double measureAt(int j, uint32_t v) const {
    const double x = e.xyz_.x(v), y = e.xyz_.y(v), z = e.xyz_.z(v);
    if (measure == kPlan) {
      const int i = e.triangleOf(star, *triangles, x, y);
      const FanVertex& base = e.planeBase_[i];
      return e.planes_[i].error(x - base.dx, y - base.dy, z - base.dz);
    }
    const double dx = x - e.tx_, dy = y - e.ty_;
    const int cone = measure == kAnyCone ? e.coneOf(dx, dy) : e.coneBetween(e.sectorLo_[j], e.sectorHi_[j], dx, dy);
    return e.planes_[cone].error(dx, dy, z - e.tz_);
  }

  double error(uint32_t v, int part) const {
    if (v == star.center) return -1;  // measured by the caller
    const int j = part >= 0 ? part : locate(e.xyz_.x(v), e.xyz_.y(v));
    return j < 0 ? -1 : measureAt(j, v);
  }
};

// ---- One new triangle: the points it owns ----

struct CarriedError::TriangleRegion {
  const CarriedError& e;
  Corners c;
  int32_t firstEdge;  // 3 * slot
  ResidualTree::Plane plane;
  const Plane* measured;

  bool meets(const Node& n) const { return !c.boxApart(n); }
  int classify(const Node& n) const {
    const int r = c.box(n);
    return r > 0 ? 0 : r < 0 ? ResidualTree::kOutside : ResidualTree::kMixed;
  }
  double bound(const Node& n, int /*part*/, double known) const {
    const double corners[6] = {c.ax, c.ay, c.bx, c.by, c.cx, c.cy};
    return e.tree_->planeBoundIn(n, plane, corners, 0, known);
  }
  bool owns(double x, double y) const {
    const double o0 = orient2d(c.ax, c.ay, c.bx, c.by, x, y);
    if (o0 < 0) return false;
    const double o1 = orient2d(c.bx, c.by, c.cx, c.cy, x, y);
    if (o1 < 0) return false;
    const double o2 = orient2d(c.cx, c.cy, c.ax, c.ay, x, y);
    if (o2 < 0) return false;
    const int zeros = (o0 == 0) + (o1 == 0) + (o2 == 0);
    if (zeros == 0) return true;
    if (zeros >= 2) return false;  // a corner
    return e.ownsEdge(firstEdge + (o0 == 0 ? 0 : o1 == 0 ? 1 : 2));
  }
  double error(uint32_t v, int part) const {
    const double x = e.xyz_.x(v), y = e.xyz_.y(v);
    if (part < 0 && !owns(x, y)) return -1;
    return measured->error(x - plane.bx, y - plane.by, e.xyz_.z(v) - plane.bz);
  }
};

// ---- Switching ----

bool CarriedError::switchToIndex(bool dropLists) {
  if (indexed()) {
    if (dropLists && !dropped_) {
      // The flags are kept up to date already: the rest of live_ from the lists.
      live_.resize(t_.slotCount());
      for (uint32_t s = 0; s < t_.slotCount(); ++s) {
        if (!t_.slotAlive(s)) continue;
        const int32_t slot = static_cast<int32_t>(s);
        live_.error[s] = lists_.triangleError(slot), live_.worst[s] = lists_.head(slot),
        live_.count[s] = slotCount(slot);
      }
      dropped_ = true;
      lists_.release();
    }
    return true;
  }
  const uint32_t slots = t_.slotCount();
  Live live;
  live.resize(slots);
  std::vector<uint32_t> samples;
  samples.reserve(t_.inputVertexCount());
  for (uint32_t s = 0; s < slots; ++s) {
    if (!t_.slotAlive(s)) continue;
    double cx[3], cy[3];
    for (int k = 0; k < 3; ++k) cx[k] = xyz_.x(t_.corner(3 * s + k)), cy[k] = xyz_.y(t_.corner(3 * s + k));
    uint32_t count = 0;
    lists_.forEachPoint(static_cast<int32_t>(s), [&](uint32_t p) {
      ++count;
      samples.push_back(p);
      const double x = xyz_.x(p), y = xyz_.y(p);
      for (int k = 0; k < 3; ++k)
        if (orient2d(cx[k], cy[k], cx[(k + 1) % 3], cy[(k + 1) % 3], x, y) == 0) live.owns[3 * s + k] = 1;
    });
    live.count[s] = static_cast<uint8_t>(std::min<uint32_t>(count, 2));
    live.error[s] = lists_.triangleError(static_cast<int32_t>(s));
    live.worst[s] = lists_.head(static_cast<int32_t>(s));
  }
  // Each edge's points on one side, or the flags could not say whose they are.
  for (uint32_t h = 0; h < 3 * slots; ++h)
    if (live.owns[h] && t_.twin(h) >= 0 && live.owns[static_cast<uint32_t>(t_.twin(h))]) return false;
  for (uint32_t v = 0; v < t_.inputVertexCount(); ++v)
    if (t_.isAlive(v)) samples.push_back(v);
  // The lists first, when they go: the tree's build then reuses their memory.
  if (dropLists) {
    dropped_ = true;
    lists_.release();
  }
  tree_ = std::make_unique<ResidualTree>(xyz_, samples);
  live_ = std::move(live);
  return true;
}

// ---- Measures ----

double CarriedError::indexedFanCost(const Star& star, int target, double bound) const {
  loadFan(star, target);
  loadPlanes();
  const double vx = centre_.dx - tx_, vy = centre_.dy - ty_, vz = centre_.dz - tz_;
  const int centreCone = coneOf(vx, vy);
  const double dv = vz - planes_[centreCone].value(vx, vy);
  double worst = std::fabs(dv);
  if (ownsNothing_) return worst;
  if (!singles_) sectorCones(star, target, centreCone);
  StarRegion region(*this, star, singles_ ? StarRegion::kAnyCone : StarRegion::kSectorCones, nullptr);
  // The likeliest maxima first, as the lists' scan takes them: each sector's worst point.
  for (size_t j = 0; j < star.slots.size(); ++j) {
    const uint32_t w = slotWorst(star.slots[j]);
    if (w != kNone) worst = std::max(worst, region.measureAt(static_cast<int>(j), w));
  }
  if (singles_ || worst >= bound) return worst;  // a single point per sector: all measured
  // As the lists' scan bounds its points (fanCost): a point of sector j errs at most the sector's
  // error plus the largest change of the surface along its spokes. Sectors that cannot beat the
  // worst so far are not walked at all.
  spokeBounds(star, centreCone, vx, vy, vz, dv);
  double slopes = 0;
  for (const Plane& p : planes_) slopes = std::max(slopes, std::fabs(p.gx) + std::fabs(p.gy));
  const double margin = tree_->slack(slopes + 1);
  const size_t sectorCount = star.slots.size();
  sectorCap_.resize(sectorCount);
  bool any = false;
  for (size_t j = 0; j < sectorCount; ++j) {
    const int32_t slot = star.slots[j];
    const double shift = std::max(spoke_[j], spoke_[star.next(static_cast<int>(j))]);
    sectorCap_[j] = slotCount(slot) > 1 ? slotError(slot) + shift + margin : -std::numeric_limits<double>::infinity();
    any |= sectorCap_[j] > worst;
  }
  if (!any) return worst;
  region.caps = sectorCap_.data();
  // The cones' planes (relative to the target) and triangles; a point's cone is chosen in floating
  // point, so a plane may measure points a rounding away from its cone.
  const size_t cones = planes_.size();
  boundPlanes_.resize(cones);
  coneCorners_.resize(6 * cones);
  coneReach_ = 1e-9 * (std::fabs(region.x1 - region.x0) + std::fabs(region.y1 - region.y0));
  for (size_t i = 0; i < cones; ++i) {
    boundPlanes_[i] = {tx_, ty_, tz_, planes_[i].gx, planes_[i].gy, planes_[i].flat};
    const FanVertex &a = link_[fan_[i].position], &b = link_[fan_[i + 1].position];
    const double corners[6] = {tx_, ty_, a.dx, a.dy, b.dx, b.dy};
    std::copy(corners, corners + 6, &coneCorners_[6 * i]);
  }
  return tree_->maxError(region, worst, bound);
}

double CarriedError::indexedCost(const Star& star, const std::vector<int32_t>& triangles) const {
  load(star);
  loadPlanPlanes(star, triangles);
  StarRegion region(*this, star, StarRegion::kPlan, &triangles);
  double worst;
  {
    const double x = centre_.dx, y = centre_.dy;
    const int i = triangleOf(star, triangles, x, y);
    const FanVertex& base = planeBase_[i];
    worst = planes_[i].error(x - base.dx, y - base.dy, centre_.dz - base.dz);
  }
  if (ownsNothing_) return worst;
  for (size_t j = 0; j < star.slots.size(); ++j) {
    const uint32_t w = slotWorst(star.slots[j]);
    if (w != kNone) worst = std::max(worst, region.measureAt(static_cast<int>(j), w));
  }
  // triangleOf() locates exactly: each plane measures the points of its own triangle.
  const size_t count = planes_.size();
  boundPlanes_.resize(count);
  coneCorners_.resize(6 * count);
  coneReach_ = 0;
  for (size_t i = 0; i < count; ++i) {
    const FanVertex& base = planeBase_[i];
    boundPlanes_[i] = {base.dx, base.dy, base.dz, planes_[i].gx, planes_[i].gy, planes_[i].flat};
    for (int k = 0; k < 3; ++k) {
      const uint32_t u = star.link[triangles[3 * i + k]];
      coneCorners_[6 * i + 2 * k] = xyz_.x(u), coneCorners_[6 * i + 2 * k + 1] = xyz_.y(u);
    }
  }
  return tree_->maxError(region, worst, std::numeric_limits<double>::infinity());
}

void CarriedError::setEdgeOwners(const Star& star, const std::vector<int32_t>& triangles,
                                 const std::vector<int32_t>& newSlots, bool fan) {
  const size_t count = triangles.size() / 3;
  live_.resize(t_.slotCount());
  const int L = star.size();
  // Whose are the points on each new edge (see the top of this file).
  for (size_t i = 0; i < count; ++i) {
    for (int k = 0; k < 3; ++k) {
      const int pa = triangles[3 * i + k], pb = triangles[3 * i + (k + 1) % 3];
      const uint32_t h = 3 * static_cast<uint32_t>(newSlots[i]) + k;
      bool own = true;
      if (t_.twin(h) < 0) {
        own = true;
      } else if (pb == star.next(pa) && (star.closed || pa < L - 1)) {
        own = starOwnsLinkEdge(star, pa);
      } else {
        for (size_t i2 = 0; i2 < count; ++i2) {
          if (i2 == i) continue;
          bool shares = false;
          for (int k2 = 0; k2 < 3; ++k2)
            shares |= triangles[3 * i2 + k2] == pb && triangles[3 * i2 + (k2 + 1) % 3] == pa;
          if (shares) {
            own = fan ? i > i2 : i < i2;
            break;
          }
        }
      }
      live_.owns[h] = own;
    }
  }
}

double CarriedError::indexedDeal(const Star& star, const std::vector<int32_t>& triangles,
                                 const std::vector<int32_t>& newSlots, bool fan, int /*centreCone*/) {
  const size_t count = triangles.size() / 3;
  setEdgeOwners(star, triangles, newSlots, fan);
  // Seeds: the worst points of the star's sectors, one of which each new triangle may hold.
  uint32_t seeds[256];
  int seedCount = 0;
  for (int32_t slot : star.slots) {
    // (the old slots may be new ones now: their worst points were read before being overwritten)
    if (seedCount < 256 && live_.worst[slot] != kNone) seeds[seedCount++] = live_.worst[slot];
  }
  if (seedCount < 256) seeds[seedCount++] = star.center;
  float dealtMax = 0;
  std::vector<float> errors(count);
  std::vector<uint32_t> worstAt(count, kNone);
  std::vector<uint8_t> counts(count);
  for (size_t i = 0; i < count; ++i) {
    const uint32_t a = star.link[triangles[3 * i]], b = star.link[triangles[3 * i + 1]],
                   c = star.link[triangles[3 * i + 2]];
    TriangleRegion region{*this,
                          {xyz_.x(a), xyz_.y(a), xyz_.x(b), xyz_.y(b), xyz_.x(c), xyz_.y(c)},
                          static_cast<int32_t>(3 * static_cast<uint32_t>(newSlots[i])),
                          {},
                          &planes_[i]};
    if (fan)
      region.plane = {tx_, ty_, tz_, planes_[i].gx, planes_[i].gy, planes_[i].flat};
    else
      region.plane = {planeBase_[i].dx, planeBase_[i].dy, planeBase_[i].dz,
                      planes_[i].gx,    planes_[i].gy,    planes_[i].flat};
    counts[i] = static_cast<uint8_t>(tree_->countUpTo(region, 2));
    if (counts[i] == 0) continue;
    double worst = -1;
    uint32_t at = kNone;
    for (int s = 0; s < seedCount; ++s) {
      const double error = region.error(seeds[s], ResidualTree::kMixed);
      if (error > worst) worst = error, at = seeds[s];
    }
    worst = tree_->maxError(region, worst, std::numeric_limits<double>::infinity(), &at);
    errors[i] = roundedUp(worst);
    worstAt[i] = at;
    dealtMax = std::max(dealtMax, errors[i]);
  }
  for (size_t i = 0; i < count; ++i) {
    const int32_t slot = newSlots[i];
    live_.error[slot] = errors[i];
    live_.worst[slot] = worstAt[i];
    live_.count[slot] = counts[i];
  }
  return dealtMax;
}

}  // namespace rlod
