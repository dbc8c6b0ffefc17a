// Exact geometric predicates for planar mode.
//
// Every planarity decision in restricted-lod goes through these functions. They are exact for all
// finite doubles: a fast floating-point filter answers the easy cases and an adaptive expansion
// arithmetic fallback answers the rest, so the sign is always the sign of the true determinant.
#pragma once

namespace rlod {

// Twice the signed area of triangle (a, b, c), with an exact sign:
// > 0 when a, b, c turn counter-clockwise, < 0 clockwise, == 0 exactly collinear.
// The magnitude is only approximate; use the sign.
double orient2d(double ax, double ay, double bx, double by, double cx, double cy);

// The plain floating-point determinant (not exact); for benchmarks and as a reference only.
double orient2dNaive(double ax, double ay, double bx, double by, double cx, double cy);

// Sign of orient2d as -1, 0 or +1.
inline int orientSign(double ax, double ay, double bx, double by, double cx, double cy) {
  const double d = orient2d(ax, ay, bx, by, cx, cy);
  return (d > 0) - (d < 0);
}

}  // namespace rlod
