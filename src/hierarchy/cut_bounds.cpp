#include "hierarchy/cut_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/float_bound.h"

namespace rlod {

uint16_t CutGrid::below(int i, double v) const {
  double q = std::floor((v - origin[i]) / step[i]);
  while (q > 0 && at(i, static_cast<uint16_t>(std::min(q, 65535.0))) > v) --q;  // rounding put it a step too high
  return static_cast<uint16_t>(std::max(0.0, std::min(q, 65535.0)));
}

uint16_t CutGrid::above(int i, double v) const {
  double q = std::ceil((v - origin[i]) / step[i]);
  while (q < 65535 && at(i, static_cast<uint16_t>(std::max(q, 0.0))) < v) ++q;
  return static_cast<uint16_t>(std::max(0.0, std::min(q, 65535.0)));
}

CutGrid CutGrid::over(const Triangulation& t) {
  const Coordinates& xyz = t.coordinates();
  double lo[3], hi[3];
  for (int i = 0; i < 3; ++i) lo[i] = std::numeric_limits<double>::infinity(), hi[i] = -lo[i];
  for (uint32_t v = 0; v < t.inputVertexCount(); ++v) {
    if (!t.isAlive(v)) continue;
    const double p[3] = {xyz.x(v), xyz.y(v), xyz.z(v)};
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  }
  CutGrid grid;
  for (int i = 0; i < 3; ++i) {
    grid.origin[i] = lo[i];
    grid.step[i] = hi[i] > lo[i] ? (hi[i] - lo[i]) / 65534 : 1;
  }
  return grid;
}

void CutBounds::record(const Coordinates& xyz, uint32_t center, const std::vector<uint32_t>& link, double error,
                       const std::vector<uint32_t>& makers) {
  CutBound b;
  b.error = roundedUp(error);
  // The star's box in coordinates first: below() and above() are monotone, so the grid steps of
  // its corners are those of the extremes.
  double lo[3] = {xyz.x(center), xyz.y(center), xyz.z(center)};
  double hi[3] = {lo[0], lo[1], lo[2]};
  for (uint32_t u : link) {
    const double p[3] = {xyz.x(u), xyz.y(u), xyz.z(u)};
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  }
  for (int i = 0; i < 3; ++i) b.lo[i] = grid_.below(i, lo[i]), b.hi[i] = grid_.above(i, hi[i]);
  for (uint32_t m : makers) {
    if (m == 0) continue;
    const CutBound made = bound(m);
    b.error = std::max(b.error, made.error);
    for (int i = 0; i < 3; ++i) b.lo[i] = std::min(b.lo[i], made.lo[i]), b.hi[i] = std::max(b.hi[i], made.hi[i]);
  }
  errors_.push_back(b.error);
  boxes_.push_back({{b.lo[0], b.lo[1], b.lo[2]}, {b.hi[0], b.hi[1], b.hi[2]}});
}

}  // namespace rlod
