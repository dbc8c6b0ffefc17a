// Input coordinates -- x, y per vertex and optional heights z -- kept in the caller's precision.
//
// Float inputs stay float: every read widens exactly to double, so the exact predicates decide on
// the very numbers the caller gave, and the coordinates take half the memory (a 1025 x 1025 grid:
// 12 bytes per vertex instead of 24). Double inputs stay double.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "base/realloc_array.h"

namespace rlod {

class Coordinates {
 public:
  Coordinates() = default;
  // `z` is empty or one height per vertex.
  static Coordinates fromDoubles(const std::vector<double>& xy, const std::vector<double>& z = {}) {
    return adopt(ReallocArray<double>::copyOf(xy.data(), xy.size()), ReallocArray<double>::copyOf(z.data(), z.size()));
  }
  static Coordinates fromFloats(const std::vector<float>& xy, const std::vector<float>& z = {}) {
    return adopt(ReallocArray<float>::copyOf(xy.data(), xy.size()), ReallocArray<float>::copyOf(z.data(), z.size()));
  }
  // From `count` interleaved vertices of `stride` values each (2: x, y; 3: x, y, z with z a height),
  // float or double as T, which the coordinates keep.
  template <typename T>
  static Coordinates fromInterleaved(const T* values, uint32_t count, int stride) {
    ReallocArray<T> xy, z;
    xy.resize(2 * static_cast<size_t>(count));
    if (stride == 3) z.resize(count);
    for (size_t v = 0; v < count; ++v) {
      xy[2 * v] = values[v * stride];
      xy[2 * v + 1] = values[v * stride + 1];
      if (stride == 3) z[v] = values[v * stride + 2];
    }
    return adopt(std::move(xy), std::move(z));
  }
  // Takes over x, y pairs and heights (empty, or one per vertex) without a copy.
  template <typename T>
  static Coordinates adopt(ReallocArray<T> xy, ReallocArray<T> z) {
    Coordinates c;
    c.vertices_ = static_cast<uint32_t>(xy.size() / 2);
    if constexpr (std::is_same_v<T, float>) {
      c.isFloat_ = true;
      c.fxy_ = std::move(xy);
      c.fz_ = std::move(z);
    } else {
      c.dxy_ = std::move(xy);
      c.dz_ = std::move(z);
    }
    return c;
  }

  uint32_t size() const { return vertices_; }
  bool hasHeights() const { return isFloat_ ? !fz_.empty() : !dz_.empty(); }
  double x(uint32_t v) const { return isFloat_ ? static_cast<double>(fxy_[2 * size_t{v}]) : dxy_[2 * size_t{v}]; }
  double y(uint32_t v) const {
    return isFloat_ ? static_cast<double>(fxy_[2 * size_t{v} + 1]) : dxy_[2 * size_t{v} + 1];
  }
  double z(uint32_t v) const { return isFloat_ ? static_cast<double>(fz_[v]) : dz_[v]; }
  // Appends a copy of each vertex in `sources`, in order: new ids size(), size() + 1, ...
  void appendCopies(const std::vector<uint32_t>& sources) {
    if (sources.empty()) return;
    if (isFloat_)
      appendTo(fxy_, fz_, sources);
    else
      appendTo(dxy_, dz_, sources);
    vertices_ += static_cast<uint32_t>(sources.size());
  }
  size_t memoryBytes() const { return dxy_.size() * 8 + dz_.size() * 8 + fxy_.size() * 4 + fz_.size() * 4; }

  // The coordinates of `ids`, in order, in the same precision (a region's vertices).
  Coordinates gather(const std::vector<uint32_t>& ids) const {
    return isFloat_ ? gatherFrom(fxy_, fz_, ids) : gatherFrom(dxy_, dz_, ids);
  }
  // The stored values: x, y pairs and heights, as float (isFloat()) or double.
  bool isFloat() const { return isFloat_; }
  const float* floatXY() const { return fxy_.data(); }
  const float* floatZ() const { return fz_.data(); }
  const double* doubleXY() const { return dxy_.data(); }
  const double* doubleZ() const { return dz_.data(); }

 private:
  template <typename T>
  void appendTo(ReallocArray<T>& xy, ReallocArray<T>& z, const std::vector<uint32_t>& sources) const {
    const size_t n = vertices_, added = sources.size();
    xy.resize(2 * (n + added));
    if (!z.empty()) z.resize(n + added);
    for (size_t i = 0; i < added; ++i) {
      const uint32_t from = sources[i];
      xy[2 * (n + i)] = xy[2 * size_t{from}];
      xy[2 * (n + i) + 1] = xy[2 * size_t{from} + 1];
      if (!z.empty()) z[n + i] = z[from];
    }
  }

  template <typename T>
  static Coordinates gatherFrom(const ReallocArray<T>& xy, const ReallocArray<T>& z, const std::vector<uint32_t>& ids) {
    ReallocArray<T> gxy, gz;
    gxy.resize(2 * ids.size());
    if (!z.empty()) gz.resize(ids.size());
    for (size_t i = 0; i < ids.size(); ++i) {
      gxy[2 * i] = xy[2 * size_t{ids[i]}];
      gxy[2 * i + 1] = xy[2 * size_t{ids[i]} + 1];
      if (!z.empty()) gz[i] = z[ids[i]];
    }
    return adopt(std::move(gxy), std::move(gz));
  }

  bool isFloat_ = false;
  uint32_t vertices_ = 0;
  ReallocArray<double> dxy_, dz_;
  ReallocArray<float> fxy_, fz_;
};

// Barycentric weights of (x, y) in the triangle with corners c (counter-clockwise), in floating
// point: for measuring heights, never for deciding. Returns the smallest weight (how far inside the
// point lies; negative outside), or -infinity, leaving w unset, when the rounded area is not positive.
inline double barycentric(const Coordinates& xy, const uint32_t c[3], double x, double y, double w[3]) {
  const double ax = xy.x(c[0]), ay = xy.y(c[0]);
  const double bx = xy.x(c[1]), by = xy.y(c[1]);
  const double qx = xy.x(c[2]), qy = xy.y(c[2]);
  const double area = (bx - ax) * (qy - ay) - (by - ay) * (qx - ax);
  if (!(area > 0)) return -std::numeric_limits<double>::infinity();
  w[0] = ((bx - x) * (qy - y) - (by - y) * (qx - x)) / area;
  w[1] = ((qx - x) * (ay - y) - (qy - y) * (ax - x)) / area;
  w[2] = 1 - w[0] - w[1];
  return std::min(w[0], std::min(w[1], w[2]));
}

}  // namespace rlod
