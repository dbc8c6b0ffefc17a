#include "hierarchy.h"

#include <algorithm>
#include <cmath>

#include "predicates.h"

namespace rlod {

int Hierarchy::roundOf(uint32_t contraction) const {
  return static_cast<int>(std::lower_bound(madeBy_.begin(), madeBy_.end(), contraction) - madeBy_.begin());
}

void Hierarchy::level(int level, std::vector<uint32_t>& indices) const {
  indices.clear();
  indices.reserve(3 * static_cast<size_t>(levelTriangles_[level]));
  forEachTriangle(level, [&](uint32_t a, uint32_t b, uint32_t c) { indices.insert(indices.end(), {a, b, c}); });
}

bool Hierarchy::contains(const uint32_t c[3], double x, double y) const {
  for (int i = 0; i < 3; ++i) {
    const uint32_t a = c[i], b = c[(i + 1) % 3];
    if (orient2d(coordinates_.x(a), coordinates_.y(a), coordinates_.x(b), coordinates_.y(b), x, y) < 0) return false;
  }
  return true;
}

bool Hierarchy::locate(double x, double y, int level, uint32_t corners[3]) const {
  if (finalMakers_.empty() || surface_ || !std::isfinite(x) || !std::isfinite(y)) return false;
  if (!coarsest_) coarsest_ = std::make_unique<TriangleGrid>(coordinates_, finalCorners_);
  uint32_t maker = 0;
  bool found = false;
  coarsest_->forEachNear(x, y, [&](uint32_t t) {
    if (found || !contains(&finalCorners_[3 * t], x, y)) return;
    std::copy(&finalCorners_[3 * t], &finalCorners_[3 * t] + 3, corners);
    maker = finalMakers_[t];
    found = true;
  });
  if (!found) return false;
  // A triangle made after `level` is covered by its maker's star; one of those sectors holds the point.
  ContractionRecord record;
  while (maker > madeBy_[level]) {
    log_.read(maker, record);
    found = false;
    for (int j = 0; j < record.sectors() && !found; ++j) {
      record.sector(j, corners);
      if (!contains(corners, x, y)) continue;
      maker = record.makers[j];
      found = true;
    }
    if (!found) return false;  // cannot happen for a consistent DAG
  }
  return true;
}

uint16_t Hierarchy::CutGrid::below(int i, double v) const {
  double q = std::floor((v - origin[i]) / step[i]);
  while (q > 0 && at(i, static_cast<uint16_t>(std::min(q, 65535.0))) > v) --q;  // rounding put it a step too high
  return static_cast<uint16_t>(std::max(0.0, std::min(q, 65535.0)));
}

uint16_t Hierarchy::CutGrid::above(int i, double v) const {
  double q = std::ceil((v - origin[i]) / step[i]);
  while (q < 65535 && at(i, static_cast<uint16_t>(std::max(q, 0.0))) < v) ++q;
  return static_cast<uint16_t>(std::max(0.0, std::min(q, 65535.0)));
}

int Hierarchy::levelForError(double e) const {
  const std::vector<double>& errors = levelMaxErrors();
  int best = 0;
  for (int i = 0; i < static_cast<int>(errors.size()); ++i)
    if (errors[i] <= e) best = i;
  return best;
}

int Hierarchy::levelForTriangles(uint64_t n) const {
  for (int i = 0; i < levelCount(); ++i)
    if (levelTriangles_[i] <= n) return i;
  return 0;
}

size_t Hierarchy::memoryBytes() const {
  return log_.memoryBytes() +
         (madeBy_.capacity() + finalCorners_.capacity() + finalMakers_.capacity() + finalErrors_.capacity()) * 4 +
         cutErrors_.memoryBytes() + cutBoxes_.memoryBytes() +
         coordinates_.memoryBytes() + inputIndices_.size() * 4 + copySources_.capacity() * 4 + (coarsest_ ? coarsest_->memoryBytes() : 0);
}

}  // namespace rlod
