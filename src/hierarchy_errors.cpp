// The per-level maximum vertical error of a hierarchy: for every removed input vertex u, the largest
// |z_u - z_level(u)| where z_level interpolates the level's triangle containing u.
//
// Each removed vertex is followed down the DAG from the coarsest level to the level it was removed
// at: one record read per triangle on the way. This is a measurement, not a decision, so it uses
// floating-point barycentric weights and, where u lies on a shared edge, takes the triangle it lies
// deepest in (both interpolate the same there).
#include <algorithm>
#include <cmath>
#include <limits>

#include "hierarchy.h"

namespace rlod {

namespace {

// Barycentric weights of (x, y) in the triangle; returns the smallest (how far inside it lies).
double weights(const double* xy, const uint32_t c[3], double x, double y, double w[3]) {
  const double ax = xy[2 * c[0]], ay = xy[2 * c[0] + 1];
  const double bx = xy[2 * c[1]], by = xy[2 * c[1] + 1];
  const double qx = xy[2 * c[2]], qy = xy[2 * c[2] + 1];
  const double area = (bx - ax) * (qy - ay) - (by - ay) * (qx - ax);
  w[0] = ((bx - x) * (qy - y) - (by - y) * (qx - x)) / area;
  w[1] = ((qx - x) * (ay - y) - (qy - y) * (ax - x)) / area;
  w[2] = 1 - w[0] - w[1];
  return std::min(w[0], std::min(w[1], w[2]));
}

// The sector of the record's star holding (x, y), from the sides of the spokes seen from the centre
// (the point is in the star's link polygon, and the centre in its kernel); where rounding leaves no
// clear answer, the sector the point lies deepest in.
int sectorOf(const double* xy, const ContractionRecord& r, double x, double y) {
  const double cx = xy[2 * r.center], cy = xy[2 * r.center + 1];
  const int sectors = r.sectors();
  auto side = [&](int j) {  // > 0: (x, y) is counter-clockwise of spoke j
    const uint32_t u = r.link[j == static_cast<int>(r.link.size()) ? 0 : j];
    return (xy[2 * u] - cx) * (y - cy) - (xy[2 * u + 1] - cy) * (x - cx);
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

// A uniform grid over the coarsest level's triangles, so that finding where each of n points starts
// costs O(1) even when the coarsest level is large (kept boundaries, early stops).
class TriangleGrid {
 public:
  TriangleGrid(const double* xy, const std::vector<uint32_t>& corners) : xy_(xy), corners_(corners) {
    const size_t count = corners.size() / 3;
    minX_ = minY_ = std::numeric_limits<double>::infinity();
    double maxX = -minX_, maxY = -minY_;
    for (uint32_t v : corners) {
      minX_ = std::min(minX_, xy[2 * v]), maxX = std::max(maxX, xy[2 * v]);
      minY_ = std::min(minY_, xy[2 * v + 1]), maxY = std::max(maxY, xy[2 * v + 1]);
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
      double x0 = xy_[2 * c[0]], x1 = x0, y0 = xy_[2 * c[0] + 1], y1 = y0;
      for (int i = 1; i < 3; ++i) {
        x0 = std::min(x0, xy_[2 * c[i]]), x1 = std::max(x1, xy_[2 * c[i]]);
        y0 = std::min(y0, xy_[2 * c[i] + 1]), y1 = std::max(y1, xy_[2 * c[i] + 1]);
      }
      const size_t a = cellOf(x0, y0), b = cellOf(x1, y1);
      for (size_t j = a / side_; j <= b / side_; ++j)
        for (size_t i = a % side_; i <= b % side_; ++i) visit(j * side_ + i, t);
    }
  }

  const double* xy_;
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
  if (heights_.empty() || finalMakers_.empty()) return levelErrors_;
  const int levels = levelCount();
  levelErrors_.assign(levels, 0.0);
  const TriangleGrid coarsest(xy_, finalCorners_);
  ContractionRecord record, removed;
  uint32_t corners[3];
  for (uint32_t c = 1; c <= log_.size(); ++c) {
    log_.read(c, removed);
    const uint32_t u = removed.center;
    const int removedAt = roundOf(c);  // the first level without u
    const double x = xy_[2 * u], y = xy_[2 * u + 1];
    double w[3];
    const int64_t start = coarsest.find(x, y, w);
    if (start < 0) continue;  // cannot happen: the coarsest level covers the domain
    std::copy(&finalCorners_[3 * start], &finalCorners_[3 * start] + 3, corners);
    uint32_t maker = finalMakers_[start];
    int aliveUntil = levels;  // the triangle is alive on levels [roundOf(maker), aliveUntil)
    while (true) {
      const int born = maker == 0 ? 0 : roundOf(maker);
      const double z = w[0] * heights_[corners[0]] + w[1] * heights_[corners[1]] + w[2] * heights_[corners[2]];
      const double error = std::fabs(z - heights_[u]);
      for (int level = std::max(born, removedAt); level < aliveUntil; ++level)
        levelErrors_[level] = std::max(levelErrors_[level], error);
      if (born <= removedAt) break;
      // Down to the maker's star: the sector between the spokes (centre, link[j]) that u lies
      // counter-clockwise of, and clockwise of the next one.
      log_.read(maker, record);
      const int chosen = sectorOf(xy_, record, x, y);
      record.sector(chosen, corners);
      weights(xy_, corners, x, y, w);
      aliveUntil = born;
      maker = record.makers[chosen];
    }
  }
  return levelErrors_;
}

}  // namespace rlod
