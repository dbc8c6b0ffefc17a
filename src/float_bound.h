// Errors and bounds are stored as floats rounded up, so that a stored bound never understates.
#pragma once
#include <cmath>
#include <limits>

namespace rlod {

// The float nearest to e from above, and from below (e finite).
inline float roundedUp(double e) {
  float f = static_cast<float>(e);
  if (static_cast<double>(f) < e) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}
inline float roundedDown(double e) {
  float f = static_cast<float>(e);
  if (static_cast<double>(f) > e) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

}  // namespace rlod
