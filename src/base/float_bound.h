// Errors and bounds are stored as floats rounded up, so that a stored bound never understates.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace rlod {

// The float nearest to e from above, and from below (e finite).
inline float roundedUp(double e) {
  float f = static_cast<float>(e);
  if (!(static_cast<double>(f) < e)) return f;
  // Errors are non-negative: the next float up is the next bit pattern (nextafter is a library call
  // on the hot path of every dealt point).
  if (!std::signbit(f) && f < std::numeric_limits<float>::max()) {
    uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    ++bits;
    std::memcpy(&f, &bits, sizeof bits);
    return f;
  }
  return std::nextafter(f, std::numeric_limits<float>::infinity());
}
inline float roundedDown(double e) {
  float f = static_cast<float>(e);
  if (static_cast<double>(f) > e) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

}  // namespace rlod
