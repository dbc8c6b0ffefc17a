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

#include "hierarchy.h"

namespace rlod {

namespace {

// Barycentric weights of (x, y) in the triangle; returns the smallest (how far inside it lies).
double weights(const Coordinates& xy, const uint32_t c[3], double x, double y, double w[3]) {
  const double ax = xy.x(c[0]), ay = xy.y(c[0]);
  const double bx = xy.x(c[1]), by = xy.y(c[1]);
  const double qx = xy.x(c[2]), qy = xy.y(c[2]);
  const double area = (bx - ax) * (qy - ay) - (by - ay) * (qx - ax);
  w[0] = ((bx - x) * (qy - y) - (by - y) * (qx - x)) / area;
  w[1] = ((qx - x) * (ay - y) - (qy - y) * (ax - x)) / area;
  w[2] = 1 - w[0] - w[1];
  return std::min(w[0], std::min(w[1], w[2]));
}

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
    const double inside = weights(xy, c, x, y, w);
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
      if (k == b) ++next[b];
      else std::swap(items[next[b]], items[next[k]++]);
    }
}

// A uniform grid over the coarsest level's triangles, so that finding where each of n points starts
// costs O(1) even when the coarsest level is large (kept boundaries, early stops).
class TriangleGrid {
 public:
  TriangleGrid(const Coordinates& xy, const std::vector<uint32_t>& corners) : xy_(xy), corners_(corners) {
    const size_t count = corners.size() / 3;
    minX_ = minY_ = std::numeric_limits<double>::infinity();
    double maxX = -minX_, maxY = -minY_;
    for (uint32_t v : corners) {
      minX_ = std::min(minX_, xy.x(v)), maxX = std::max(maxX, xy.x(v));
      minY_ = std::min(minY_, xy.y(v)), maxY = std::max(maxY, xy.y(v));
    }
    side_ = std::max<int>(1, static_cast<int>(std::sqrt(static_cast<double>(count))));
    cellW_ = (maxX - minX_) / side_;
    cellH_ = (maxY - minY_) / side_;
    start_.assign(static_cast<size_t>(side_) * side_ + 1, 0);
    forEachCell(count, [&](size_t cell, uint32_t) { ++start_[cell + 1]; });
    for (size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
    entries_.resize(start_.back());
    std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
    forEachCell(count, [&](size_t cell, uint32_t t) { entries_[fill[cell]++] = t; });
  }

  // The triangle (index into the corner list) the point lies deepest in, with its weights.
  int64_t find(double x, double y, double w[3]) const {
    const size_t cell = cellOf(x, y);
    int64_t best = -1;
    double bestInside = -std::numeric_limits<double>::infinity(), wt[3];
    for (uint32_t e = start_[cell]; e < start_[cell + 1]; ++e) {
      const double inside = weights(xy_, &corners_[3 * entries_[e]], x, y, wt);
      if (inside > bestInside) {
        bestInside = inside;
        best = entries_[e];
        std::copy(wt, wt + 3, w);
      }
    }
    return best;
  }

 private:
  int clampCell(double t) const { return std::min(side_ - 1, std::max(0, static_cast<int>(t))); }
  size_t cellOf(double x, double y) const {
    const int i = cellW_ > 0 ? clampCell((x - minX_) / cellW_) : 0;
    const int j = cellH_ > 0 ? clampCell((y - minY_) / cellH_) : 0;
    return static_cast<size_t>(j) * side_ + i;
  }
  template <typename Visit>
  void forEachCell(size_t count, Visit visit) const {
    for (uint32_t t = 0; t < count; ++t) {
      const uint32_t* c = &corners_[3 * t];
      double x0 = xy_.x(c[0]), x1 = x0, y0 = xy_.y(c[0]), y1 = y0;
      for (int i = 1; i < 3; ++i) {
        x0 = std::min(x0, xy_.x(c[i])), x1 = std::max(x1, xy_.x(c[i]));
        y0 = std::min(y0, xy_.y(c[i])), y1 = std::max(y1, xy_.y(c[i]));
      }
      const size_t a = cellOf(x0, y0), b = cellOf(x1, y1);
      for (size_t j = a / side_; j <= b / side_; ++j)
        for (size_t i = a % side_; i <= b % side_; ++i) visit(j * side_ + i, t);
    }
  }

  const Coordinates& xy_;
  const std::vector<uint32_t>& corners_;
  double minX_, minY_, cellW_ = 0, cellH_ = 0;
  int side_ = 1;
  std::vector<uint32_t> start_, entries_;
};

}  // namespace

const std::vector<double>& Hierarchy::levelMaxErrors() const {
  if (errorsReady_) return levelErrors_;
  errorsReady_ = true;
  levelErrors_.clear();
  if (!xy_->hasHeights() || finalMakers_.empty()) return levelErrors_;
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
  points.reserve(log_.size());
  std::vector<uint32_t> end;  // bucket ends after a sort
  {
    const TriangleGrid coarsest(*xy_, finalCorners_);
    ContractionRecord removed;
    double w[3];
    for (uint32_t c = 1; c <= log_.size(); ++c) {
      log_.read(c, removed);
      const uint32_t u = removed.center;
      const int64_t t = coarsest.find(xy_->x(u), xy_->y(u), w);
      if (t >= 0) points.push_back({u, roundOf(c), static_cast<uint32_t>(t)});  // always: the coarsest level covers the domain
    }
  }
  sortByBucket(points, 0, static_cast<uint32_t>(points.size()), static_cast<uint32_t>(finalMakers_.size()), end);

  // Down the DAG, a triangle at a time: each triangle's points take its error on the levels it is
  // alive on, and those removed before it was made go on to the sectors of its maker's record,
  // which is read once for all of them.
  struct Node {
    uint32_t corners[3];
    uint32_t maker;
    int aliveUntil;  // the triangle is alive on levels [roundOf(maker), aliveUntil)
    uint32_t begin, end;  // its points
  };
  std::vector<Node> stack;
  for (size_t t = 0, from = 0; t < finalMakers_.size(); from = end[t++]) {
    if (from == end[t]) continue;
    stack.push_back({{finalCorners_[3 * t], finalCorners_[3 * t + 1], finalCorners_[3 * t + 2]}, finalMakers_[t], levels,
                     static_cast<uint32_t>(from), end[t]});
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
      weights(*xy_, node.corners, xy_->x(u), xy_->y(u), w);
      const double z = w[0] * xy_->z(node.corners[0]) + w[1] * xy_->z(node.corners[1]) + w[2] * xy_->z(node.corners[2]);
      const double error = std::fabs(z - xy_->z(u));
      for (int level = std::max(born, point.removedAt); level < node.aliveUntil; ++level)
        levelErrors_[level] = std::max(levelErrors_[level], error);
      if (point.removedAt < born) std::swap(points[onward++], points[p]);
    }
    if (onward == node.begin) continue;
    log_.read(node.maker, record);
    for (uint32_t p = node.begin; p < onward; ++p) {
      const uint32_t u = points[p].vertex;
      points[p].bucket = static_cast<uint32_t>(sectorOf(*xy_, record, xy_->x(u), xy_->y(u)));
    }
    const int sectors = record.sectors();
    sortByBucket(points, node.begin, onward, static_cast<uint32_t>(sectors), end);
    for (int j = 0, from = static_cast<int>(node.begin); j < sectors; from = static_cast<int>(end[j++])) {
      if (static_cast<uint32_t>(from) == end[j]) continue;
      Node child{{}, record.makers[j], born, static_cast<uint32_t>(from), end[j]};
      record.sector(j, child.corners);
      stack.push_back(child);
    }
  }
  return levelErrors_;
}

}  // namespace rlod
