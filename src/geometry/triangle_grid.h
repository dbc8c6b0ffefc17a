// A uniform grid over a set of triangles (the coarsest level of a hierarchy), so that finding the
// triangles near a point costs O(1) on average even when the set is large (kept boundaries, early
// stops), instead of a scan over all of them.
//
// Each triangle is listed in every cell its bounding box meets. Long thin triangles (the coarsest
// level of a kept boundary has many) would be listed in very many cells, so the grid is made coarser
// until the lists hold at most a few entries per triangle.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "base/coordinates.h"

namespace rlod {

class TriangleGrid {
 public:
  // `corners`: three vertex ids per triangle.
  TriangleGrid(const Coordinates& xy, const std::vector<uint32_t>& corners) {
    const size_t count = corners.size() / 3;
    minX_ = minY_ = std::numeric_limits<double>::infinity();
    double maxX = -minX_, maxY = -minY_;
    for (uint32_t v : corners) {
      minX_ = std::min(minX_, xy.x(v)), maxX = std::max(maxX, xy.x(v));
      minY_ = std::min(minY_, xy.y(v)), maxY = std::max(maxY, xy.y(v));
    }
    for (side_ = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(count))));; side_ /= 2) {
      cellW_ = (maxX - minX_) / side_;
      cellH_ = (maxY - minY_) / side_;
      size_t listed = 0;
      forEachCell(xy, corners, [&](size_t, uint32_t) { ++listed; });
      if (side_ == 1 || listed <= 8 * count) break;
    }
    start_.assign(static_cast<size_t>(side_) * side_ + 1, 0);
    forEachCell(xy, corners, [&](size_t cell, uint32_t) { ++start_[cell + 1]; });
    for (size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
    entries_.resize(start_.back());
    std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
    forEachCell(xy, corners, [&](size_t cell, uint32_t t) { entries_[fill[cell]++] = t; });
  }

  // Calls visit(t) for every triangle whose bounding box may hold (x, y), among others; a point
  // outside all bounding boxes visits the nearest cell's.
  template <typename Visit>
  void forEachNear(double x, double y, Visit visit) const {
    const size_t cell = cellOf(x, y);
    for (uint32_t e = start_[cell]; e < start_[cell + 1]; ++e) visit(entries_[e]);
  }

  size_t memoryBytes() const { return (start_.capacity() + entries_.capacity()) * sizeof(uint32_t); }

 private:
  // Clamped before the conversion: a point far outside (or a domain whose extent overflows) gives a
  // cell coordinate past int's range or NaN, and converting those is undefined.
  int clampCell(double t) const {
    if (!(t > 0)) return 0;
    if (t >= side_ - 1) return side_ - 1;
    return static_cast<int>(t);
  }
  size_t cellOf(double x, double y) const {
    const int i = cellW_ > 0 ? clampCell((x - minX_) / cellW_) : 0;
    const int j = cellH_ > 0 ? clampCell((y - minY_) / cellH_) : 0;
    return static_cast<size_t>(j) * side_ + i;
  }
  template <typename Visit>
  void forEachCell(const Coordinates& xy, const std::vector<uint32_t>& corners, Visit visit) const {
    for (uint32_t t = 0; t < corners.size() / 3; ++t) {
      const uint32_t* c = &corners[3 * t];
      double x0 = xy.x(c[0]), x1 = x0, y0 = xy.y(c[0]), y1 = y0;
      for (int i = 1; i < 3; ++i) {
        x0 = std::min(x0, xy.x(c[i])), x1 = std::max(x1, xy.x(c[i]));
        y0 = std::min(y0, xy.y(c[i])), y1 = std::max(y1, xy.y(c[i]));
      }
      const size_t a = cellOf(x0, y0), b = cellOf(x1, y1);
      for (size_t j = a / side_; j <= b / side_; ++j)
        for (size_t i = a % side_; i <= b % side_; ++i) visit(j * side_ + i, t);
    }
  }

  double minX_, minY_, cellW_ = 0, cellH_ = 0;
  int side_ = 1;
  std::vector<uint32_t> start_, entries_;
};

}  // namespace rlod
