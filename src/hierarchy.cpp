#include "hierarchy.h"

#include <algorithm>

#include "predicates.h"

namespace rlod {

Status Hierarchy::build(Triangulation& t, const uint32_t* inputIndices, const HierarchyOptions& options,
                        const std::function<void(int, uint32_t)>& progress) {
  xy_ = &t.coordinates();  // until the build ends and the coordinates are taken over
  building_ = &t;
  inputIndices_ = inputIndices;
  inputTriangles_ = t.triangleCount();
  flippedInput_ = t.flippedInput();
  t.enableSlotTags();  // every input triangle: made by "contraction 0"
  log_.clear();
  logFull_ = false;
  madeBy_.assign(1, 0);
  nodes_ = inputTriangles_;
  edges_ = 0;
  rounds_.clear();
  levelVertices_.assign(1, t.vertexCount());
  levelTriangles_.assign(1, t.triangleCount());
  errorsReady_ = false;

  RoundRunner runner(t);
  while (static_cast<uint32_t>(levelCount()) < options.maxLevels) {
    const uint32_t vertices = t.vertexCount();
    if (vertices <= options.minVertices) break;
    const uint32_t chosen = runner.select(options.round);
    if (chosen == 0 || static_cast<double>(chosen) < options.stopFraction * vertices) break;
    RoundStats stats;
    stats.removed = chosen;
    log_.reserve(log_.size() + chosen);  // exactly: doubling would leave up to half of it unused
    runner.contract(this, stats.steps);
    if (logFull_) return Status::error("the hierarchy outgrew its 4 GiB log");
    rounds_.push_back(std::move(stats));
    madeBy_.push_back(log_.size());
    levelVertices_.push_back(t.vertexCount());
    levelTriangles_.push_back(t.triangleCount());
    // A round frees two slots per contraction; giving them back lets the log grow into that memory.
    if (t.freeSlotCount() > t.slotCount() / 8) t.compact();
    if (progress) progress(static_cast<int>(rounds_.size()), t.vertexCount());
  }
  finalCorners_.clear();
  finalMakers_.clear();
  coarsest_.reset();
  for (uint32_t s = 0; s < t.slotCount(); ++s) {
    if (!t.slotAlive(s)) continue;
    for (int i = 0; i < 3; ++i) finalCorners_.push_back(t.corner(3 * s + i));
    finalMakers_.push_back(t.slotTag(s));
  }
  building_ = nullptr;
  coordinates_ = t.takeCoordinates();
  xy_ = &coordinates_;
  return Status::success();
}

int Hierarchy::roundOf(uint32_t contraction) const {
  return static_cast<int>(std::lower_bound(madeBy_.begin(), madeBy_.end(), contraction) - madeBy_.begin());
}

void Hierarchy::onStarReplaced(const Star& star, const std::vector<int32_t>& triangles,
                               const std::vector<int32_t>& newSlots) {
  // The star's slots were reused for the new triangles, but their tags still name the old ones' makers.
  const int sectors = static_cast<int>(star.slots.size());
  makers_.resize(sectors);
  for (int j = 0; j < sectors; ++j) makers_[j] = building_->slotTag(star.slots[j]);
  const uint32_t c = log_.append(star.center, star.closed, star.link, makers_.data());
  if (c == 0) logFull_ = true;
  for (int32_t slot : newSlots) building_->setSlotTag(slot, c);
  nodes_ += newSlots.size();
  edges_ += countParents(star, triangles);
}

// Parent links of the new triangles: each overlaps the old sectors (center, link[j], link[j+1]) that
// its angular range seen from the centre covers. The centre lies in the star's kernel, so: if it is
// strictly beyond edge (a, b) of the triangle, or on that edge, the range runs from b round to a;
// otherwise the triangle contains the centre and covers every sector.
uint64_t Hierarchy::countParents(const Star& star, const std::vector<int32_t>& triangles) {
  const int L = star.size();
  const int sectors = static_cast<int>(star.slots.size());
  const size_t count = triangles.size() / 3;
  const double cx = xy_->x(star.center), cy = xy_->y(star.center);
  auto px = [&](int p) { return xy_->x(star.link[p]); };
  auto py = [&](int p) { return xy_->y(star.link[p]); };
  // A 1-step contraction of an interior vertex is a fan from its target: its sectors follow from
  // L - 3 orientations instead of three per triangle.
  bool fan = star.closed;
  for (size_t t = 0; fan && t < count; ++t) fan = triangles[3 * t] == triangles[0];
  if (fan) fanSides(star, triangles[0]);
  uint64_t links = 0;
  for (size_t t = 0; t < count; ++t) {
    const int* q = &triangles[3 * t];
    int side[3];
    if (fan) {
      // Triangle (t, u_j, u_j+1): its edges (t, u_j) and (u_j+1, t) are chords of the fan.
      side[0] = sideOfChord_[q[1]];
      side[1] = 1;  // a link edge: the old star triangle over it is positive
      side[2] = -sideOfChord_[q[2]];
    } else {
      for (int i = 0; i < 3; ++i) {
        const int a = q[i], b = q[(i + 1) % 3];
        side[i] = orientSign(cx, cy, px(a), py(a), px(b), py(b));
      }
    }
    int edge = -1;
    for (int i = 0; i < 3 && edge < 0; ++i)
      if (side[i] < 0) edge = i;
    for (int i = 0; i < 3 && edge < 0; ++i)
      if (side[i] == 0) edge = i;
    if (edge < 0) {
      links += sectors;
      continue;
    }
    const int from = q[(edge + 1) % 3];
    int to = q[edge];
    if (to <= from) to += L;
    links += to - from;
  }
  return links;
}

void Hierarchy::fanSides(const Star& star, int target) {
  const int L = star.size();
  sideOfChord_.resize(L);
  const uint32_t c = star.center, t = star.link[target];
  const Coordinates& xy = *xy_;
  for (int step = 1; step < L; ++step) {
    const int j = (target + step) % L;
    if (step == 1) sideOfChord_[j] = 1;
    else if (step == L - 1) sideOfChord_[j] = -1;
    else {
      const uint32_t u = star.link[j];
      sideOfChord_[j] = orientSign(xy.x(c), xy.y(c), xy.x(t), xy.y(t), xy.x(u), xy.y(u));
    }
  }
}

void Hierarchy::level(int level, std::vector<uint32_t>& indices) const {
  indices.clear();
  indices.reserve(3 * static_cast<size_t>(levelTriangles_[level]));
  forEachTriangle(level, [&](uint32_t a, uint32_t b, uint32_t c) { indices.insert(indices.end(), {a, b, c}); });
}

bool Hierarchy::contains(const uint32_t c[3], double x, double y) const {
  for (int i = 0; i < 3; ++i) {
    const uint32_t a = c[i], b = c[(i + 1) % 3];
    if (orient2d(xy_->x(a), xy_->y(a), xy_->x(b), xy_->y(b), x, y) < 0) return false;
  }
  return true;
}

bool Hierarchy::locate(double x, double y, int level, uint32_t corners[3]) const {
  if (finalMakers_.empty()) return false;
  if (!coarsest_) coarsest_ = std::make_unique<TriangleGrid>(*xy_, finalCorners_);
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

size_t Hierarchy::memoryBytes() const {
  return log_.memoryBytes() + (madeBy_.capacity() + finalCorners_.capacity() + finalMakers_.capacity()) * 4 +
         coordinates_.memoryBytes() + (coarsest_ ? coarsest_->memoryBytes() : 0);
}

}  // namespace rlod
