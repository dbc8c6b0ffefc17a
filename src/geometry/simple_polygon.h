// Exact test that a closed polygon is simple (no two edges meet except consecutive ones at their
// shared vertex), in O(b log b) by a Shamos-Hoey sweep with exact predicates.
#pragma once
#include <cstddef>
#include <cstdint>

namespace rlod {

struct PolygonIntersection {
  bool found = false;
  size_t edgeA = 0;  // edge i runs from loop[i] to loop[(i + 1) % count]
  size_t edgeB = 0;
};

// xy: interleaved vertex coordinates (x0, y0, x1, y1, ...); loop: vertex ids of the polygon in order.
// A repeated vertex in the loop, a zero-length edge, or edges that touch or overlap make it not simple.
PolygonIntersection findSelfIntersection(const double* xy, const uint32_t* loop, size_t count);

}  // namespace rlod
