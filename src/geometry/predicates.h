// Exact geometric predicates for planar mode.
//
// Every planarity decision in restricted-lod goes through these functions. They are exact for all
// finite doubles: a fast floating-point filter answers the easy cases and an adaptive expansion
// arithmetic fallback answers the rest, so the sign is always the sign of the true determinant.
#pragma once
#include <cmath>

namespace rlod {

namespace detail {
// The cases the filter below cannot decide (predicates.cpp): adaptive expansion arithmetic.
double orient2dExact(double ax, double ay, double bx, double by, double cx, double cy);
// Shewchuk's bound for the filter, and slack for products that underflow (predicates.cpp).
constexpr double kOrientErrorBound = (3.0 + 16.0 * 0x1p-53) * 0x1p-53;
constexpr double kOrientUnderflowSlack = 0x1p-1060;
}  // namespace detail

// Twice the signed area of triangle (a, b, c), with an exact sign:
// > 0 when a, b, c turn counter-clockwise, < 0 clockwise, == 0 exactly collinear.
// The magnitude is only approximate; use the sign.
//
// The filter is inline (it decides almost every call in a few operations); its bound holds whether
// or not the compiler fuses a multiply and an add, which only skips a rounding.
inline double orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
  const double detLeft = (ax - cx) * (by - cy);
  const double detRight = (ay - cy) * (bx - cx);
  const double det = detLeft - detRight;
  // inf or NaN anywhere makes this comparison false and sends the case to the exact path.
  const double bound =
      detail::kOrientErrorBound * (std::fabs(detLeft) + std::fabs(detRight)) + detail::kOrientUnderflowSlack;
  if (std::fabs(det) > bound) return det;
  return detail::orient2dExact(ax, ay, bx, by, cx, cy);
}

// The plain floating-point determinant (not exact); for benchmarks and as a reference only.
double orient2dNaive(double ax, double ay, double bx, double by, double cx, double cy);

// Sign of orient2d as -1, 0 or +1.
inline int orientSign(double ax, double ay, double bx, double by, double cx, double cy) {
  const double d = orient2d(ax, ay, bx, by, cx, cy);
  return (d > 0) - (d < 0);
}

}  // namespace rlod
