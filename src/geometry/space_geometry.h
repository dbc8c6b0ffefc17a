// Geometry in space for surface mode: exact tests built on the planar predicate, and floating-point
// vectors (normals, projections) that only ever rank, guide or bound, never decide validity.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "base/coordinates.h"
#include "geometry/predicates.h"

namespace rlod {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double length(Vec3 a) { return std::sqrt(dot(a, a)); }
// The distance from p to the segment (a, b).
inline double distanceToSegment(Vec3 p, Vec3 a, Vec3 b) {
  const Vec3 ab = b - a, ap = p - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(ap, ab) / len2, 0.0, 1.0) : 0.0;
  return length(ap - t * ab);
}

inline Vec3 pointOf(const Coordinates& c, uint32_t v) { return {c.x(v), c.y(v), c.z(v)}; }

// Exactly: the three points lie on one line (or coincide). The cross product of b - a and c - a is
// zero exactly when its three components are, and each component is the orientation of the
// projection onto a coordinate plane.
inline bool collinear3(const Coordinates& c, uint32_t a, uint32_t b, uint32_t d) {
  return orient2d(c.x(a), c.y(a), c.x(b), c.y(b), c.x(d), c.y(d)) == 0 &&
         orient2d(c.y(a), c.z(a), c.y(b), c.z(b), c.y(d), c.z(d)) == 0 &&
         orient2d(c.z(a), c.x(a), c.z(b), c.x(b), c.z(d), c.x(d)) == 0;
}

// Exactly: m lies strictly inside the segment (a, b), given that the three are collinear. On a line,
// m is between a and b when on every axis it is between them; comparisons are exact.
inline bool strictlyBetween(const Coordinates& c, uint32_t a, uint32_t m, uint32_t b) {
  auto between = [](double p, double q, double r) { return (p <= q && q <= r) || (r <= q && q <= p); };
  const bool distinct = (c.x(m) != c.x(a) || c.y(m) != c.y(a) || c.z(m) != c.z(a)) &&
                        (c.x(m) != c.x(b) || c.y(m) != c.y(b) || c.z(m) != c.z(b));
  return distinct && between(c.x(a), c.x(m), c.x(b)) && between(c.y(a), c.y(m), c.y(b)) &&
         between(c.z(a), c.z(m), c.z(b));
}

// The largest magnitude of a point's coordinates (float32 rounding noise scales with it).
inline double largestCoordinate(Vec3 p) { return std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}); }

// Twice the area vector of triangle (a, b, c): its normal scaled by twice its area.
inline Vec3 areaNormal(Vec3 a, Vec3 b, Vec3 c) { return cross(b - a, c - a); }

}  // namespace rlod
