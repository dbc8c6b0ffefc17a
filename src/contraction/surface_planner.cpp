#include "contraction/surface_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/predicates.h"

namespace rlod {

// The direction a star is seen along: its mean normal, unless a sector faces away from that (a
// crumpled star, common at the coarse levels of noisy scans), when the sectors facing away are
// given more say: their unit normals are added, a few times at most (a perceptron's steps, which
// find a direction every sector faces whenever there is one and the steps suffice). The sum is
// normalised only at the end: normalised after every step, each step weighed as much as all before
// it, and at a crease of two large side sectors and two small cap ones the view swung between side
// and cap for good. Only a guide: the projection's exact orientation test below decides.
Vec3 SurfacePlanner::viewDirection(Vec3 mean, int sectors) const {
  Vec3 d = mean;
  for (int step = 0; step < kViewSteps; ++step) {
    Vec3 push;
    bool away = false;
    for (int j = 0; j < sectors; ++j) {
      const Vec3& m = sectorNormals_[j];
      if (dot(m, d) > 0) continue;
      const double l = length(m);
      if (l > 0) push = push + (1 / l) * m;
      away = true;
    }
    if (!away) break;
    d = d + push;
  }
  const double l = length(d);
  if (!(l > 0) || !std::isfinite(l)) return mean;
  return (1 / l) * d;
}

bool SurfacePlanner::load(const Triangulation& t, const Star& star, double maxNormalTurn) {
  star_ = &star;
  if (!(maxNormalTurn == turnOfCos_)) cosMaxTurn_ = std::cos(maxNormalTurn), turnOfCos_ = maxNormalTurn;
  const Coordinates& xyz = t.coordinates();
  const int L = star.size();
  if (L < 3) return false;
  centre_ = pointOf(xyz, star.center);
  // Scratch read by position only: it grows and never shrinks (resizing it to each star's size,
  // up and down, cost more than filling it).
  if (points_.size() < static_cast<size_t>(L)) points_.resize(L), sectorNormals_.resize(L), height_.resize(L);
  for (int i = 0; i < L; ++i) points_[i] = pointOf(xyz, star.link[i]);
  const int sectors = static_cast<int>(star.slots.size());
  meanNormal_ = Vec3();
  for (int j = 0; j < sectors; ++j) {
    sectorNormals_[j] = areaNormal(centre_, points_[j], points_[star.next(j)]);
    meanNormal_ = meanNormal_ + sectorNormals_[j];
  }
  const double len = length(meanNormal_);
  if (!(len > 0) || !std::isfinite(len)) return false;
  const Vec3 n = viewDirection((1 / len) * meanNormal_, sectors);
  // A basis of the plane across that direction: the first axis crosses it with the coordinate axis
  // it is least aligned with.
  const double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
  const Vec3 axis = ax <= ay && ax <= az ? Vec3{1, 0, 0} : ay <= az ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
  Vec3 e1 = cross(n, axis);
  e1 = (1 / length(e1)) * e1;
  const Vec3 e2 = cross(n, e1);
  px_.resize(L);  // exactly L: the planar planner takes them by size
  py_.resize(L);
  for (int i = 0; i < L; ++i) {
    const Vec3 d = points_[i] - centre_;
    px_[i] = dot(d, e1);
    py_[i] = dot(d, e2);
    height_[i] = dot(d, n);
  }
  crumpled_ = false;
  for (int j = 0; j < sectors; ++j) {
    const int k = star.next(j);
    if (orient2d(0, 0, px_[j], py_[j], px_[k], py_[k]) <= 0) crumpled_ = true;
  }
  // A closed star that folds in every view (a spike or crease of a raw scan) may still be replaced
  // by a fan that does not fold: see oneStepValid(). A boundary star that folds has no plan.
  if (crumpled_ && !star.closed) return false;
  view_ = n;
  planar_.loadPoints(0, 0, px_, py_, star.closed);
  if (stamp_.size() < t.callerVertexCount()) stamp_.assign(t.callerVertexCount(), 0), mark_ = 0;
  return true;
}

bool SurfacePlanner::oneStepValid(const Triangulation& t, int target) {
  if (!planar_.isOneStepTarget(target) || (crumpled_ && !fanWindsOnce(target))) return false;
  ContractionPlanner::oneStepTriangles(*star_, target, fan_);
  return geometryValid(t, fan_, target) && fanLinkConditionHolds(t, target);
}

// linkConditionHolds() for the fan from `target`: its new edges all end at the target.
bool SurfacePlanner::fanLinkConditionHolds(const Triangulation& t, int target) {
  const Star& star = *star_;
  const int L = star.size();
  if (star.closed && L == 3)
    return !triangleExists(t, star.link[0], star.link[1], star.link[2]) && !allLockedInRegion(t, star.link);
  markNeighbours(t, star.link[target]);
  const bool lockedTarget = t.isRegion() && t.isLocked(star.link[target]);
  // Closed: chords to every link vertex but the target's two link neighbours. Open (target 0 or
  // L - 1): chords to all but the target's one link neighbour, the closing edge included.
  int first, last;
  if (star.closed)
    first = target + 2, last = target + L - 2;
  else if (target == 0)
    first = 2, last = L - 1;
  else
    first = 0, last = L - 3;
  for (int j = first; j <= last; ++j)
    if (marked(t, star.link[j % L]) || (lockedTarget && t.isLocked(star.link[j % L]))) return false;
  return true;
}

// The fan from `target` of a crumpled star, every triangle counter-clockwise in the projection: its
// chords turn round the target by less than a full turn, so the fan covers its polygon once and the
// new surface does not fold in the view (floating point: it only guides, like the view itself).
bool SurfacePlanner::fanWindsOnce(int target) const {
  const int L = star_->size();
  const double tx = px_[target], ty = py_[target];
  double turn = 0;
  for (int s = 1; s + 1 < L; ++s) {
    const int a = (target + s) % L, b = (target + s + 1) % L;
    const double ax = px_[a] - tx, ay = py_[a] - ty, bx = px_[b] - tx, by = py_[b] - ty;
    turn += std::atan2(ax * by - ay * bx, ax * bx + ay * by);
  }
  constexpr double kFullTurn = 6.283185307179586;
  return turn < kFullTurn - 1e-9;
}

bool SurfacePlanner::plan(const Triangulation& t, int maxSteps, ContractionPlan& out) {
  if (crumpled_) return false;
  // A projected 1-step fan the caller already refused leaves no room for k >= 2 in this planner
  // (it returns the smallest k): then there is no plan.
  if (!planar_.planLoaded(*star_, maxSteps, out) || out.k == 1) return false;
  return valid(t, out.triangles);
}

bool SurfacePlanner::valid(const Triangulation& t, const std::vector<int32_t>& triangles) {
  return geometryValid(t, triangles) && linkConditionHolds(t, triangles);
}

// cos(angle) >= cosMaxTurn_, without square roots: compared squared, on the side the signs allow.
bool SurfacePlanner::turnsWithinBound(Vec3 normal, Vec3 reference, double cosTurn) const {
  const double d = dot(normal, reference);
  const double bound2 = cosTurn * cosTurn * dot(normal, normal) * dot(reference, reference);
  if (cosTurn >= 0) return d > 0 && d * d >= bound2;
  return d >= 0 || d * d <= bound2;
}

bool SurfacePlanner::geometryValid(const Triangulation&, const std::vector<int32_t>& triangles, int fanTarget) const {
  const Star& star = *star_;
  const int L = star.size(), sectors = static_cast<int>(star.slots.size());
  for (size_t i = 0; i < triangles.size(); i += 3) {
    const int* q = &triangles[i];
    // points_ holds the coordinates as read (widened exactly): collinear3() on them, without reading
    // them again.
    const Vec3 &a = points_[q[0]], &b = points_[q[1]], &c = points_[q[2]];
    if (orient2d(a.x, a.y, b.x, b.y, c.x, c.y) == 0 && orient2d(a.y, a.z, b.y, b.z, c.y, c.z) == 0 &&
        orient2d(a.z, a.x, b.z, b.x, c.z, c.x) == 0)
      return false;
    const Vec3 normal = areaNormal(a, b, c);
    bool onLinkEdge = false;
    for (int e = 0; e < 3; ++e) {
      const int p = q[e], r = q[e == 2 ? 0 : e + 1];
      if (p >= sectors || r != (p + 1 == L ? 0 : p + 1)) continue;  // not a sector's link edge
      onLinkEdge = true;
      // A crumpled star's new triangles all face the view (they are counter-clockwise in it): a
      // sector that faces away is what the contraction smooths out, no reference to turn from.
      const bool vanishing = fanTarget >= 0 && (p == fanTarget || r == fanTarget);
      if (!crumpled_ && !turnsWithinBound(normal, sectorNormals_[p], vanishing ? kCosVanishingTurn : cosMaxTurn_))
        return false;
    }
    if ((crumpled_ || !onLinkEdge) && !turnsWithinBound(normal, crumpled_ ? view_ : meanNormal_, cosMaxTurn_))
      return false;
  }
  return true;
}

void SurfacePlanner::markNeighbours(const Triangulation& t, uint32_t v) {
  if (++mark_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    mark_ = 1;
  }
  t.forEachCopy(v, [&](uint32_t c) { t.forEachNeighbour(c, [&](uint32_t w) { stamp_[t.callerId(w)] = mark_; }); });
}

bool SurfacePlanner::allLockedInRegion(const Triangulation& t, const std::vector<uint32_t>& link) {
  if (!t.isRegion()) return false;
  for (uint32_t v : link)
    if (!t.isLocked(v)) return false;
  return true;
}

bool SurfacePlanner::triangleExists(const Triangulation& t, uint32_t a, uint32_t b, uint32_t c) const {
  const uint32_t cb = t.callerId(b), cc = t.callerId(c);
  bool found = false;
  Star& around = around_;
  t.forEachCopy(a, [&](uint32_t copy) {
    if (found) return;
    t.star(copy, around);
    for (size_t j = 0; j < around.slots.size() && !found; ++j) {
      const uint32_t x = t.callerId(around.link[j]), y = t.callerId(around.link[around.next(static_cast<int>(j))]);
      found = (x == cb && y == cc) || (x == cc && y == cb);
    }
  });
  return found;
}

bool SurfacePlanner::linkConditionHolds(const Triangulation& t, const std::vector<int32_t>& triangles) {
  const Star& star = *star_;
  const int L = star.size();
  if (star.closed && L == 3)
    return !triangleExists(t, star.link[0], star.link[1], star.link[2]) && !allLockedInRegion(t, star.link);
  // The new edges: chords of the polygon (each in two new triangles; taken once, from its smaller
  // end), and for a boundary star the edge that closes its polygon. Grouped by their first end so
  // that a fan marks its target's neighbours once.
  std::vector<std::pair<int, int>>& edges = edges_;
  edges.clear();
  for (size_t i = 0; i < triangles.size(); i += 3)
    for (int e = 0; e < 3; ++e) {
      const int p = triangles[i + e], q = triangles[i + (e + 1) % 3];
      const bool polygonEdge = q == star.next(p) || p == star.next(q);
      if (!polygonEdge && p < q) edges.push_back({p, q});
    }
  if (!star.closed) edges.push_back({0, L - 1});
  std::sort(edges.begin(), edges.end());
  int marked = -1;
  for (const auto& [p, q] : edges) {
    if (p != marked) {
      markNeighbours(t, star.link[p]);
      marked = p;
    }
    if (this->marked(t, star.link[q])) return false;
    if (t.isRegion() && t.isLocked(star.link[p]) && t.isLocked(star.link[q])) return false;
  }
  return true;
}

// A boundary star's new polygon lacks the centre: its closing edge (a, b) = (link[L - 1], link[0])
// cuts the corner at the centre off, or adds area beyond it. When it cuts it off (the centre lies on
// or beyond the edge in projection), the new triangles plus the corner triangle T = (a, centre, b)
// tile the old polygon, and the overlay is measured against them; every point of T lies within
// dist(centre, segment ab) of the edge, which stays (the distance is convex, and 0 at a and b).
// The new surface's height at the origin by the projected triangle (a, b, c), and the origin's
// least barycentric weight in it (negative outside); 0 and -infinity for a triangle of no area.
std::pair<double, double> SurfacePlanner::heightAtCentre(int a, int b, int c) const {
  const double area = (px_[b] - px_[a]) * (py_[c] - py_[a]) - (py_[b] - py_[a]) * (px_[c] - px_[a]);
  if (!(area > 0)) return {0.0, -std::numeric_limits<double>::infinity()};
  const double wa = (px_[b] * py_[c] - py_[b] * px_[c]) / area;
  const double wb = (px_[c] * py_[a] - py_[c] * px_[a]) / area;
  const double wc = 1 - wa - wb;
  return {wa * height_[a] + wb * height_[b] + wc * height_[c], std::min(wa, std::min(wb, wc))};
}

double SurfacePlanner::centreGap(const std::vector<int32_t>& triangles) const {
  // The height from the new triangle that holds the centre best.
  if (closingEdgeCutsCentre()) return 0;
  double best = -std::numeric_limits<double>::infinity(), centreHeight = 0;
  for (size_t i = 0; i < triangles.size(); i += 3) {
    const auto [height, inside] = heightAtCentre(triangles[i], triangles[i + 1], triangles[i + 2]);
    if (inside > best) best = inside, centreHeight = height;
  }
  return std::fabs(centreHeight);
}

// The fan from `target` of a closed star: fan vertex s (1 <= s < L) is link position target + s, and
// fan triangle s (1 <= s <= L - 2) is (target, w_s, w_s+1), ccw in the projection.
SurfacePlanner::FanCentre SurfacePlanner::fanCentre(int target) const {
  const int L = star_->size();
  auto w = [&](int s) { return target + s < L ? target + s : target + s - L; };
  const double tx = px_[target], ty = py_[target];
  // orient(target, w_s, centre): >= 0 at s = 1 and < 0 at s = L - 1 (the sectors are ccw), so
  // the walk always finds a triangle where the sign changes.
  auto side = [&](int s) { return -(px_[w(s)] - tx) * ty + (py_[w(s)] - ty) * tx; };
  int cone = L - 2;
  double left = side(1);
  for (int s = 1; s < L - 2; ++s) {
    const double right = side(s + 1);
    if (left >= 0 && right < 0) {
      cone = s;
      break;
    }
    left = right;
  }
  return {cone, std::fabs(heightAtCentre(target, w(cone), w(cone + 1)).first)};
}

double SurfacePlanner::fanDeviation(int target, FanCentre centre, double base, double ceiling) const {
  // The spoke to w_k crosses exactly the chords (target, w_m) between the centre's triangle and
  // w_k (the fan is valid, so its chords are ordered round the target): no other pair is tried.
  const int L = star_->size();
  auto w = [&](int s) { return target + s < L ? target + s : target + s - L; };
  const double tx = px_[target], ty = py_[target], th = height_[target];
  double worst = centre.gap;
  if (spokes_.size() < static_cast<size_t>(L)) spokes_.resize(L);
  spokes_[target] = centre.gap;  // the spoke to the target crosses no chord
  for (int k = 1; k < L; ++k) {
    const int from = k > centre.cone ? centre.cone + 1 : k + 1, to = k > centre.cone ? k - 1 : centre.cone;
    const int spoke = w(k);
    const double dx = px_[spoke], dy = py_[spoke];
    double along = centre.gap;
    for (int m = from; m <= to; ++m) {
      const int chord = w(m);
      const double ex = px_[chord] - tx, ey = py_[chord] - ty;
      const double cross = dx * ey - dy * ex;
      if (cross == 0) continue;
      // centre + s (w_k - centre) = target + u (w_m - target), the centre at the origin.
      const double s = std::clamp((tx * ey - ty * ex) / cross, 0.0, 1.0);
      const double u = std::clamp((tx * dy - ty * dx) / cross, 0.0, 1.0);
      along = std::max(along, std::fabs(s * height_[spoke] - ((1 - u) * th + u * height_[chord])));
    }
    spokes_[spoke] = along;
    worst = std::max(worst, along);
    if (base + worst >= ceiling) return worst;
  }
  return worst;
}

double SurfacePlanner::deviation(const std::vector<int32_t>& triangles) const {
  const Star& star = *star_;
  const int L = star.size();
  // The centre: the new surface's height at the origin (0 when it is a corner of T).
  double worst = centreGap(triangles);
  // Crossings of old spokes (origin to link point k) with new chords (a, b), the closing edge of a
  // boundary star's polygon included.
  auto crossings = [&](int a, int b) {
    const double dx = px_[b] - px_[a], dy = py_[b] - py_[a];
    for (int k = 0; k < L; ++k) {
      if (k == a || k == b) continue;
      const double denominator = px_[k] * dy - py_[k] * dx;
      if (denominator == 0) continue;
      const double sNumerator = px_[a] * dy - py_[a] * dx, uNumerator = px_[a] * py_[k] - py_[a] * px_[k];
      // Most spokes miss the chord: a quotient in (0, 1) needs its numerator strictly between 0
      // and the denominator, and rounding is monotonic, so the spokes skipped here are only ones
      // the test below refuses -- without its two divisions.
      const bool inside =
          denominator > 0 ? sNumerator > 0 && sNumerator < denominator && uNumerator > 0 && uNumerator < denominator
                          : sNumerator < 0 && sNumerator > denominator && uNumerator < 0 && uNumerator > denominator;
      if (!inside) continue;
      const double s = sNumerator / denominator;  // along the spoke
      const double u = uNumerator / denominator;  // along the chord
      if (!(s > 0 && s < 1 && u > 0 && u < 1)) continue;
      worst = std::max(worst, std::fabs(s * height_[k] - ((1 - u) * height_[a] + u * height_[b])));
    }
  };
  for (size_t i = 0; i < triangles.size(); i += 3)
    for (int e = 0; e < 3; ++e) {
      const int a = triangles[i + e], b = triangles[i + (e + 1) % 3];
      if (b == star.next(a) || a == star.next(b) || a > b) continue;  // a polygon edge, or the chord's twin
      crossings(a, b);
    }
  if (star.closed) return worst;
  crossings(0, L - 1);
  if (!closingEdgeCutsCentre()) return worst;
  return worst + centreToClosingEdge();
}

bool SurfacePlanner::closingEdgeCutsCentre() const {
  const int L = star_->size();
  return !star_->closed && orient2d(px_[L - 1], py_[L - 1], 0, 0, px_[0], py_[0]) >= 0;
}

double SurfacePlanner::noiseOf(Vec3 p) const {
  return noiseUlps_ * std::numeric_limits<float>::epsilon() * largestCoordinate(p);
}

double SurfacePlanner::noise() const {
  double largest = noiseOf(centre_);
  for (int i = 0; i < star_->size(); ++i) largest = std::max(largest, noiseOf(points_[i]));
  return largest;
}

bool SurfacePlanner::makesSliver(const std::vector<int32_t>& triangles) const {
  for (size_t i = 0; i < triangles.size(); i += 3) {
    const Vec3 &a = points_[triangles[i]], &b = points_[triangles[i + 1]], &c = points_[triangles[i + 2]];
    // Twice the area over the longest edge is the height across it; compared squared.
    const Vec3 normal = areaNormal(a, b, c);
    const double longest2 = std::max({dot(b - a, b - a), dot(c - b, c - b), dot(a - c, a - c)});
    const double noise = std::max({noiseOf(a), noiseOf(b), noiseOf(c)});
    if (dot(normal, normal) <= noise * noise * longest2) return true;
  }
  return false;
}

double SurfacePlanner::largestHeight() const {
  double largest = 0;
  for (int i = 0; i < star_->size(); ++i) largest = std::max(largest, std::fabs(height_[i]));
  return largest;
}

double SurfacePlanner::starArea() const {
  double twice = 0;
  for (size_t j = 0; j < star_->slots.size(); ++j) twice += length(sectorNormals_[j]);
  return 0.5 * twice;
}

double SurfacePlanner::centreToClosingEdge() const {
  // In space, the segment from link[L - 1] to link[0].
  return distanceToSegment(centre_, points_[star_->size() - 1], points_[0]);
}

bool SurfacePlanner::linkRepeatsCallerVertex(const Triangulation& t) const {
  std::vector<uint32_t>& callers = callers_;
  callers.clear();
  for (uint32_t u : star_->link)
    if (t.hasCopies(u)) callers.push_back(t.callerId(u));
  std::sort(callers.begin(), callers.end());
  return std::adjacent_find(callers.begin(), callers.end()) != callers.end();
}

}  // namespace rlod
