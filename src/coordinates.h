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
#include <utility>
#include <vector>

namespace rlod {

class Coordinates {
 public:
  Coordinates() = default;
  // `z` is empty or one height per vertex.
  static Coordinates fromDoubles(std::vector<double> xy, std::vector<double> z = {}) {
    Coordinates c;
    c.isFloat_ = false;
    c.vertices_ = static_cast<uint32_t>(xy.size() / 2);
    c.dxy_ = std::move(xy);
    c.dz_ = std::move(z);
    return c;
  }
  static Coordinates fromFloats(std::vector<float> xy, std::vector<float> z = {}) {
    Coordinates c;
    c.isFloat_ = true;
    c.vertices_ = static_cast<uint32_t>(xy.size() / 2);
    c.fxy_ = std::move(xy);
    c.fz_ = std::move(z);
    return c;
  }

  uint32_t size() const { return vertices_; }
  bool hasHeights() const { return isFloat_ ? !fz_.empty() : !dz_.empty(); }
  double x(uint32_t v) const { return isFloat_ ? static_cast<double>(fxy_[2 * size_t{v}]) : dxy_[2 * size_t{v}]; }
  double y(uint32_t v) const { return isFloat_ ? static_cast<double>(fxy_[2 * size_t{v} + 1]) : dxy_[2 * size_t{v} + 1]; }
  double z(uint32_t v) const { return isFloat_ ? static_cast<double>(fz_[v]) : dz_[v]; }
  size_t memoryBytes() const {
    return dxy_.capacity() * 8 + dz_.capacity() * 8 + fxy_.capacity() * 4 + fz_.capacity() * 4;
  }

 private:
  bool isFloat_ = false;
  uint32_t vertices_ = 0;
  std::vector<double> dxy_, dz_;
  std::vector<float> fxy_, fz_;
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
