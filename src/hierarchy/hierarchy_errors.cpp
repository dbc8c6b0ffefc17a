// The per-level maximum vertical error of a hierarchy: for every removed input vertex u, the largest
// |z_u - z_level(u)| where z_level interpolates the level's triangle containing u.
//
// The removed vertices are carried down the DAG from the coarsest level, each to the level it was
// removed at, all of a triangle's together: one record read per triangle. This is a measurement,
// not a decision, so it uses floating-point barycentric weights and, where u lies on a shared edge,
// takes either triangle (both interpolate the same there).
#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/triangle_grid.h"
#include "hierarchy/hierarchy.h"

namespace rlod {

namespace {

// The sector of the record's star holding (x, y), from the sides of the spokes seen from the centre
// (the point is in the star's link polygon, and the centre in its kernel); where rounding leaves no
// clear answer, the sector the point lies deepest in.
int sectorOf(const Coordinates& xy, const ContractionRecord& r, double x, double y) {
  const double cx = xy.x(r.center), cy = xy.y(r.center);
  const int sectors = r.sectors();
  auto side = [&](int j) {  // > 0: (x, y) is counter-clockwise of spoke j
    const uint32_t u = r.link[j == static_cast<int>(r.link.size()) ? 0 : j];
    return (xy.x(u) - cx) * (y - cy) - (xy.y(u) - cy) * (x - cx);
  };
  double first = side(0), previous = first;
  for (int j = 0; j < sectors; ++j) {
    const double next = j + 1 == static_cast<int>(r.link.size()) ? first : side(j + 1);
    if (previous >= 0 && next < 0) return j;
    previous = next;
  }
  int best = 0;
  double deepest = -std::numeric_limits<double>::infinity(), w[3];
  uint32_t c[3];
  for (int j = 0; j < sectors; ++j) {
    r.sector(j, c);
    const double inside = barycentric(xy, c, x, y, w);
    if (inside > deepest) deepest = inside, best = j;
  }
  return best;
}

// Sorts items[begin, end) by their `bucket` (< buckets) in place, swapping each into its bucket's
// next free place (no second array); `ends[b]` is where bucket b ends afterwards.
template <typename Item>
void sortByBucket(std::vector<Item>& items, uint32_t begin, uint32_t end, uint32_t buckets,
                  std::vector<uint32_t>& ends) {
  std::vector<uint32_t> next(buckets, 0);
  for (uint32_t i = begin; i < end; ++i) ++next[items[i].bucket];
  ends.resize(buckets);
  for (uint32_t b = 0, at = begin; b < buckets; ++b) {
    const uint32_t count = next[b];
    next[b] = at;
    at += count;
    ends[b] = at;
  }
  for (uint32_t b = 0; b < buckets; ++b)
    while (next[b] < ends[b]) {
      const uint32_t k = items[next[b]].bucket;
      if (k == b)
        ++next[b];
      else
        std::swap(items[next[b]], items[next[k]++]);
    }
}

}  // namespace

const std::vector<double>& Hierarchy::levelMaxErrors() const {
  if (errorsReady_) return levelErrors_;
  errorsReady_ = true;
  levelErrors_.clear();
  if (!p_.coordinates.hasHeights() || p_.coarsestMakers.empty()) return levelErrors_;
  const int levels = levelCount();
  levelErrors_.assign(levels, 0.0);

  // Every removed vertex, with the first level it is absent from; `bucket` is where it goes next (a
  // coarsest triangle, then a sector), for the in-place sorts.
  struct Point {
    uint32_t vertex;
    int32_t removedAt;
    uint32_t bucket;
  };
  std::vector<Point> points;
  points.reserve(p_.log.size());
  std::vector<uint32_t> end;  // bucket ends after a sort
  {
    const TriangleGrid coarsest(p_.coordinates, p_.coarsestCorners);
    ContractionRecord removed;
    double w[3];
    for (uint32_t c = 1; c <= p_.log.size(); ++c) {
      p_.log.read(c, removed);
      const uint32_t u = removed.center;
      // The coarsest triangle u lies deepest in (always one: the coarsest level covers the domain).
      const double x = p_.coordinates.x(u), y = p_.coordinates.y(u);
      int64_t t = -1;
      double deepest = -std::numeric_limits<double>::infinity();
      coarsest.forEachNear(x, y, [&](uint32_t candidate) {
        const double inside = barycentric(p_.coordinates, &p_.coarsestCorners[3 * candidate], x, y, w);
        if (inside > deepest) deepest = inside, t = candidate;
      });
      if (t >= 0) points.push_back({u, roundOf(c), static_cast<uint32_t>(t)});
    }
  }
  sortByBucket(points, 0, static_cast<uint32_t>(points.size()), static_cast<uint32_t>(p_.coarsestMakers.size()), end);

  // Down the DAG, a triangle at a time: each triangle's points take its error on the levels it is
  // alive on, and those removed before it was made go on to the sectors of its maker's record,
  // which is read once for all of them.
  struct Node {
    uint32_t corners[3];
    uint32_t maker;
    int aliveUntil;       // the triangle is alive on levels [roundOf(maker), aliveUntil)
    uint32_t begin, end;  // its points
  };
  std::vector<Node> stack;
  for (size_t t = 0, from = 0; t < p_.coarsestMakers.size(); from = end[t++]) {
    if (from == end[t]) continue;
    stack.push_back({{p_.coarsestCorners[3 * t], p_.coarsestCorners[3 * t + 1], p_.coarsestCorners[3 * t + 2]},
                     p_.coarsestMakers[t],
                     levels,
                     static_cast<uint32_t>(from),
                     end[t]});
  }
  ContractionRecord record;
  while (!stack.empty()) {
    const Node node = stack.back();
    stack.pop_back();
    const int born = roundOf(node.maker);
    uint32_t onward = node.begin;  // points removed before `born` are moved to the front
    for (uint32_t p = node.begin; p < node.end; ++p) {
      const Point point = points[p];
      const uint32_t u = point.vertex;
      double w[3];
      // A triangle that rounding makes flat (it is exactly valid) cannot weigh the point: its
      // levels go without this point's measure rather than take a meaningless one.
      if (barycentric(p_.coordinates, node.corners, p_.coordinates.x(u), p_.coordinates.y(u), w) >
          -std::numeric_limits<double>::infinity()) {
        const double z = w[0] * p_.coordinates.z(node.corners[0]) + w[1] * p_.coordinates.z(node.corners[1]) +
                         w[2] * p_.coordinates.z(node.corners[2]);
        const double error = std::fabs(z - p_.coordinates.z(u));
        for (int level = std::max(born, point.removedAt); level < node.aliveUntil; ++level)
          levelErrors_[level] = std::max(levelErrors_[level], error);
      }
      if (point.removedAt < born) std::swap(points[onward++], points[p]);
    }
    if (onward == node.begin) continue;
    p_.log.read(node.maker, record);
    for (uint32_t p = node.begin; p < onward; ++p) {
      const uint32_t u = points[p].vertex;
      points[p].bucket =
          static_cast<uint32_t>(sectorOf(p_.coordinates, record, p_.coordinates.x(u), p_.coordinates.y(u)));
    }
    const int sectors = record.sectors();
    sortByBucket(points, node.begin, onward, static_cast<uint32_t>(sectors), end);
    uint32_t from = node.begin;
    for (int j = 0; j < sectors; from = end[j++]) {
      if (from == end[j]) continue;
      Node child{{}, record.makers[j], born, from, end[j]};
      record.sector(j, child.corners);
      stack.push_back(child);
    }
  }
  return levelErrors_;
}

}  // namespace rlod
