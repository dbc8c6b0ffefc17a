#include "errors/surface_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/float_bound.h"

namespace rlod {

namespace {

// The squared distance from p to triangle (a, b, c): to the closest point of the feature (corner,
// edge or face) whose region holds p.
double squaredDistanceInRange(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  auto squared = [&](Vec3 q) {
    const Vec3 d = p - q;
    return dot(d, d);
  };
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return squared(a);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return squared(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return squared(a + (d1 / (d1 - d3)) * ab);
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return squared(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return squared(a + (d2 / (d2 - d6)) * ac);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return squared(b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b));
  const double scale = 1 / (va + vb + vc);
  return squared(a + (vb * scale) * ab + (vc * scale) * ac);
}

// With coordinates beyond about 1e77 the products of four coordinates above overflow, and inf - inf
// makes the distance NaN, which every comparison of dealing fails (it linked a point into a list
// that did not exist). Such a distance is infinite: it still bounds, and it ranks last.
double squaredDistanceToTriangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  const double d = squaredDistanceInRange(p, a, b, c);
  return std::isnan(d) ? std::numeric_limits<double>::infinity() : d;
}

}  // namespace

SurfaceError::SurfaceError(const Triangulation& t) : t_(t), lists_(t) {}

float SurfaceError::starWorst(const Star& star) const {
  float worst = 0;
  for (int32_t slot : star.slots) worst = std::max(worst, triangleError(slot));
  return worst;
}

void SurfaceError::loadTriangles(const Star& star, const std::vector<int32_t>& triangles) {
  const Coordinates& xyz = t_.coordinates();
  const size_t count = triangles.size() / 3;
  triangles_.resize(count);
  onLinkEdge_.assign(star.size(), 0);
  for (size_t i = 0; i < count; ++i) {
    Corners& c = triangles_[i];
    c.a = pointOf(xyz, star.link[triangles[3 * i]]);
    c.b = pointOf(xyz, star.link[triangles[3 * i + 1]]);
    c.c = pointOf(xyz, star.link[triangles[3 * i + 2]]);
    const Vec3 normal = areaNormal(c.a, c.b, c.c);
    const double len = length(normal);
    c.unitNormal = len > 0 ? (1 / len) * normal : Vec3{};
    for (int e = 0; e < 3; ++e) {
      const int from = triangles[3 * i + e], to = triangles[3 * i + (e + 1) % 3];
      if (to == star.next(from)) onLinkEdge_[from] = static_cast<int>(i);
    }
  }
}

std::pair<double, int> SurfaceError::nearest(Vec3 q, int first) const {
  // A triangle is no nearer than its plane: one whose plane is already farther than the best so
  // far is passed over.
  const Corners& f = triangles_[first];
  double best = squaredDistanceToTriangle(q, f.a, f.b, f.c);
  int at = first;
  for (int i = 0; i < static_cast<int>(triangles_.size()); ++i) {
    if (i == first) continue;
    const Corners& c = triangles_[i];
    const double plane = dot(c.unitNormal, q - c.a);
    if (plane * plane >= best) continue;
    const double d = squaredDistanceToTriangle(q, c.a, c.b, c.c);
    if (d < best) best = d, at = i;
  }
  return {best, at};
}

double SurfaceError::cost(const Star& star, const std::vector<int32_t>& triangles, double shift,
                          const double* sectorShift, double floor, double bound) {
  if (floor >= bound) return floor;
  loadTriangles(star, triangles);
  const Coordinates& xyz = t_.coordinates();
  const Vec3 centre = pointOf(xyz, star.center);
  // A point no farther than `worst` from the triangle it tries first cannot raise the largest.
  auto distance = [&](uint32_t p, int first, double worst) {
    const Vec3 q = pointOf(xyz, p);
    const Corners& f = triangles_[first];
    if (squaredDistanceToTriangle(q, f.a, f.b, f.c) <= worst * worst) return 0.0;
    return std::sqrt(nearest(q, first).first);
  };
  double worst = std::max(floor, distance(star.center, 0, floor));
  if (worst >= bound) return worst;
  // How far sector j's points can move, when `shift` bounds nothing: the distance to a triangle is
  // convex, so no point of the sector lies farther from the new triangle on its link edge than the
  // sector's corners do, and of those only the centre is off that triangle.
  const size_t sectors = star.slots.size();
  if (sectorShift)
    shifts_.assign(sectorShift, sectorShift + sectors);
  else
    shifts_.assign(sectors, shift);
  if (!sectorShift && !std::isfinite(shift))
    for (size_t j = 0; j < sectors; ++j) {
      const Corners& c = triangles_[onLinkEdge_[j]];
      shifts_[j] = std::sqrt(squaredDistanceToTriangle(centre, c.a, c.b, c.c));
    }
  // Each list's worst point first (the likeliest maxima), then the rest while they can matter; a
  // point within its error plus the shift of the largest so far is passed over.
  for (size_t j = 0; j < sectors; ++j) {
    const uint32_t head = lists_.head(star.slots[j]);
    if (head != PointLists::kNone && lists_.error(head) + shifts_[j] > worst)
      worst = std::max(worst, distance(head, onLinkEdge_[j], worst));
  }
  if (worst >= bound) return worst;
  for (size_t j = 0; j < sectors; ++j) {
    const uint32_t head = lists_.head(star.slots[j]);
    if (head == PointLists::kNone) continue;
    const double top = lists_.error(head), last = PointLists::lastBand(top), move = shifts_[j];
    for (uint32_t p = lists_.next(head);
         p != PointLists::kNone && PointLists::scanBound(lists_.error(p), top, last) + move > worst; p = lists_.next(p))
      if (lists_.error(p) + move > worst) worst = std::max(worst, distance(p, onLinkEdge_[j], worst));
    if (worst >= bound) return worst;
  }
  return worst;
}

float SurfaceError::deal(const Star& star, const std::vector<int32_t>& triangles,
                         const std::vector<int32_t>& newSlots) {
  // Each point goes to its nearest new triangle: a point of sector j tries the new triangle on link
  // edge j first, the centre the first new triangle.
  loadTriangles(star, triangles);
  lists_.beginDeal(triangles_.size(), t_.slotCount());
  const Coordinates& xyz = t_.coordinates();
  auto dealTo = [&](uint32_t p, int first) {
    const auto [squared, at] = nearest(pointOf(xyz, p), first);
    lists_.keep(p, at, std::sqrt(squared));
  };
  dealTo(star.center, 0);
  for (size_t j = 0; j < star.slots.size(); ++j)
    lists_.takeList(star.slots[j], [&](uint32_t p) { dealTo(p, onLinkEdge_[j]); });
  return lists_.endDeal(newSlots);
}

}  // namespace rlod
