#include "hierarchy/hierarchy.h"

#include <algorithm>
#include <cmath>

#include "geometry/predicates.h"

namespace rlod {

Hierarchy::Hierarchy(HierarchyParts parts) : p_(std::move(parts)) {
  if (!p_.levelErrors.empty()) {
    levelErrors_ = std::move(p_.levelErrors);
    errorsReady_ = true;
  }
}

int Hierarchy::roundOf(uint32_t contraction) const {
  return static_cast<int>(std::lower_bound(p_.madeBy.begin(), p_.madeBy.end(), contraction) - p_.madeBy.begin());
}

void Hierarchy::level(int level, std::vector<uint32_t>& indices) const {
  indices.clear();
  indices.reserve(3 * static_cast<size_t>(p_.levelTriangles[level]));
  forEachTriangle(level, [&](uint32_t a, uint32_t b, uint32_t c) { indices.insert(indices.end(), {a, b, c}); });
}

bool Hierarchy::contains(const uint32_t c[3], double x, double y) const {
  const Coordinates& xy = p_.coordinates;
  for (int i = 0; i < 3; ++i) {
    const uint32_t a = c[i], b = c[(i + 1) % 3];
    if (orient2d(xy.x(a), xy.y(a), xy.x(b), xy.y(b), x, y) < 0) return false;
  }
  return true;
}

bool Hierarchy::locate(double x, double y, int level, uint32_t corners[3]) const {
  const std::vector<uint32_t>& finalCorners = p_.coarsestCorners;
  if (p_.coarsestMakers.empty() || p_.surface || !std::isfinite(x) || !std::isfinite(y)) return false;
  if (!coarsest_) coarsest_ = std::make_unique<TriangleGrid>(p_.coordinates, finalCorners);
  uint32_t maker = 0;
  bool found = false;
  coarsest_->forEachNear(x, y, [&](uint32_t t) {
    if (found || !contains(&finalCorners[3 * t], x, y)) return;
    std::copy(&finalCorners[3 * t], &finalCorners[3 * t] + 3, corners);
    maker = p_.coarsestMakers[t];
    found = true;
  });
  if (!found) return false;
  // A triangle made after `level` is covered by its maker's star; one of those sectors holds the point.
  ContractionRecord record;
  while (maker > p_.madeBy[level]) {
    p_.log.read(maker, record);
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

int Hierarchy::levelForError(double e) const {
  const std::vector<double>& errors = levelMaxErrors();
  int best = 0;
  for (int i = 0; i < static_cast<int>(errors.size()); ++i)
    if (errors[i] <= e) best = i;
  return best;
}

int Hierarchy::levelForTriangles(uint64_t n) const {
  for (int i = 0; i < levelCount(); ++i)
    if (p_.levelTriangles[i] <= n) return i;
  return 0;
}

uint64_t Hierarchy::edgeCount() const {
  if (edges_ < 0) edges_ = static_cast<int64_t>(countParentLinks());
  return static_cast<uint64_t>(edges_);
}

namespace {

// How many sectors of the maker's star (the record of the contraction that made `corners`) the
// triangle overlaps with positive area. Seen from the maker's removed centre, which lies in the
// kernel of its link polygon, every sector is an angular range and so is the triangle: the range
// between the ends of the chain of its edges that have the centre strictly on their inner side
// (the whole turn when all three do). The triangle's corners are link vertices, in link order.
uint64_t overlappedSectors(const Coordinates& xy, const uint32_t corners[3], const ContractionRecord& maker) {
  const int L = static_cast<int>(maker.link.size());
  int position[3];
  for (int i = 0; i < 3; ++i)
    position[i] = static_cast<int>(std::find(maker.link.begin(), maker.link.end(), corners[i]) - maker.link.begin());
  const double cx = xy.x(maker.center), cy = xy.y(maker.center);
  bool inner[3];
  int innerCount = 0;
  for (int i = 0; i < 3; ++i) {
    const uint32_t a = corners[i], b = corners[(i + 1) % 3];
    inner[i] = orientSign(xy.x(a), xy.y(a), xy.x(b), xy.y(b), cx, cy) > 0;
    innerCount += inner[i];
  }
  if (innerCount == 3) return static_cast<uint64_t>(maker.sectors());
  // The chain of inner edges runs from corner `from` to corner `to`, counter-clockwise.
  int from = 0, to = 0;
  for (int i = 0; i < 3; ++i) {
    if (inner[i] && !inner[(i + 2) % 3]) from = i;          // an inner edge after an outer one
    if (inner[i] && !inner[(i + 1) % 3]) to = (i + 1) % 3;  // an inner edge before an outer one
  }
  int span = position[to] - position[from];
  if (span <= 0) span += L;
  return static_cast<uint64_t>(span);
}

}  // namespace

uint64_t Hierarchy::countParentLinks() const {
  const ContractionLog& log = p_.log;
  uint64_t links = 0;
  ContractionRecord record, maker;
  if (p_.surface) {
    // Every made triangle links to every sector of its maker's star: a closed star of L sectors
    // made L - 2 triangles, an open one (L - 1 sectors) L - 2.
    for (uint32_t c = 1; c <= log.size(); ++c) {
      log.read(c, record);
      const uint64_t sectors = static_cast<uint64_t>(record.sectors());
      links += sectors * (record.link.size() - 2);
    }
    return links;
  }
  uint32_t loaded = 0;
  auto count = [&](const uint32_t corners[3], uint32_t m) {
    if (m == 0) return;  // an input triangle
    if (loaded != m) log.read(m, maker), loaded = m;
    links += overlappedSectors(p_.coordinates, corners, maker);
  };
  uint32_t corners[3];
  for (uint32_t c = 1; c <= log.size(); ++c) {
    log.read(c, record);
    for (int j = 0; j < record.sectors(); ++j) {
      record.sector(j, corners);
      count(corners, record.makers[j]);
    }
  }
  for (size_t t = 0; t < p_.coarsestMakers.size(); ++t) count(&p_.coarsestCorners[3 * t], p_.coarsestMakers[t]);
  return links;
}

size_t Hierarchy::memoryBytes() const {
  return p_.log.memoryBytes() +
         (p_.madeBy.capacity() + p_.coarsestCorners.capacity() + p_.coarsestMakers.capacity()) * 4 +
         p_.cuts.memoryBytes() + p_.coordinates.memoryBytes() + p_.inputIndices.size() * 4 +
         p_.copySources.capacity() * 4 + (coarsest_ ? coarsest_->memoryBytes() : 0);
}

}  // namespace rlod
