#include "hierarchy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "predicates.h"

namespace rlod {

Status Hierarchy::build(Triangulation& t, std::vector<double> heights, const HierarchyOptions& options,
                        const std::function<void(int, uint32_t)>& progress) {
  const uint32_t n = t.inputVertexCount();
  if (!heights.empty() && heights.size() != n) return Status::error("heights: one per vertex expected");
  heights_ = std::move(heights);
  xy_ = t.coordinates();  // until the build ends and the coordinates are taken over

  // Level 0: the input triangles, in slot order (build() stores triangle i in slot i).
  inputTriangles_ = t.slotCount();
  corners_.resize(3 * static_cast<size_t>(inputTriangles_));
  slotTriangle_.resize(inputTriangles_);
  for (uint32_t s = 0; s < inputTriangles_; ++s) {
    for (int i = 0; i < 3; ++i) corners_[3 * s + i] = t.corner(3 * s + i);
    slotTriangle_[s] = s;
  }
  born_.assign(inputTriangles_, 0);
  died_.assign(inputTriangles_, kAlive);
  parentStart_.assign(1, 0);
  parents_.clear();
  // Measured on terrains and random triangulations: about 1.7 triangles are born per input triangle
  // and 4.2 parent links made, so reserving that much avoids copying the arrays as they grow.
  const size_t expectedNodes = inputTriangles_ + inputTriangles_ * 7 / 4;
  corners_.reserve(3 * expectedNodes);
  born_.reserve(expectedNodes);
  died_.reserve(expectedNodes);
  parentStart_.reserve(expectedNodes - inputTriangles_ + 1);
  parents_.reserve(static_cast<size_t>(inputTriangles_) * 9 / 2);
  removedAt_.assign(n, kAlive);
  rounds_.clear();
  levelVertices_.assign(1, t.vertexCount());
  levelTriangles_.assign(1, t.triangleCount());
  errorsReady_ = false;

  RoundRunner runner(t, heights_.empty() ? nullptr : heights_.data());
  std::vector<uint32_t> chosen;
  std::vector<Contraction> done;
  while (static_cast<uint32_t>(levelCount()) < options.maxLevels && levelCount() < kAlive - 1) {
    const uint32_t vertices = t.vertexCount();
    if (vertices <= options.minVertices) break;
    runner.select(options.round, chosen);
    if (chosen.empty() || static_cast<double>(chosen.size()) < options.stopFraction * vertices) break;
    currentLevel_ = static_cast<uint16_t>(levelCount());
    runner.contract(done, this);
    RoundStats stats;
    stats.removed = static_cast<uint32_t>(done.size());
    for (const Contraction& c : done) {
      if (stats.steps.size() <= static_cast<size_t>(c.k)) stats.steps.resize(c.k + 1, 0);
      ++stats.steps[c.k];
    }
    rounds_.push_back(std::move(stats));
    levelVertices_.push_back(t.vertexCount());
    levelTriangles_.push_back(t.triangleCount());
    if (progress) progress(static_cast<int>(rounds_.size()), t.vertexCount());
  }
  orderByDeath();
  slotTriangle_.clear();
  slotTriangle_.shrink_to_fit();
  coordinates_ = t.takeCoordinates();
  xy_ = coordinates_.data();
  return Status::success();
}

void Hierarchy::onStarReplaced(const Star& star, const std::vector<int32_t>& triangles,
                               const std::vector<int32_t>& newSlots) {
  const int L = star.size();
  const int sectors = static_cast<int>(star.slots.size());
  // Read the dying triangles before their slots are reassigned below.
  oldTriangles_.resize(sectors);
  for (int j = 0; j < sectors; ++j) {
    oldTriangles_[j] = static_cast<int32_t>(slotTriangle_[star.slots[j]]);
    died_[oldTriangles_[j]] = currentLevel_;
  }
  removedAt_[star.center] = currentLevel_;
  const double cx = xy_[2 * star.center], cy = xy_[2 * star.center + 1];
  auto px = [&](int p) { return xy_[2 * star.link[p]]; };
  auto py = [&](int p) { return xy_[2 * star.link[p] + 1]; };
  // A 1-step contraction of an interior vertex is a fan from its target: its sectors follow from
  // L - 3 orientations instead of three per triangle.
  bool fan = star.closed;
  for (size_t t = 0; fan && t < newSlots.size(); ++t) fan = triangles[3 * t] == triangles[0];
  if (fan) fanSides(star, triangles[0]);
  for (size_t t = 0; t < newSlots.size(); ++t) {
    const int* q = &triangles[3 * t];
    const uint32_t id = static_cast<uint32_t>(born_.size());
    for (int i = 0; i < 3; ++i) corners_.push_back(star.link[q[i]]);
    born_.push_back(currentLevel_);
    died_.push_back(kAlive);
    slotTriangle_[newSlots[t]] = id;
    // The new triangle overlaps the old sectors (center, link[j], link[j+1]) that its angular range
    // seen from the centre covers. The centre lies in the star's kernel, so: if it is strictly
    // beyond edge (a, b) of the triangle, or on that edge, the range runs from b round to a;
    // otherwise the triangle contains the centre and covers every sector.
    int from = 0, to = sectors;  // sectors [from, to) cyclically, to exclusive
    int side[3];
    if (fan) {
      // Triangle (t, u_j, u_j+1): its edges (t, u_j) and (u_j+1, t) are chords of the fan.
      const int j = q[1], k = q[2];
      side[0] = sideOfChord_[j];
      side[1] = 1;  // a link edge: the old star triangle over it is positive
      side[2] = -sideOfChord_[k];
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
    if (edge >= 0) {
      from = q[(edge + 1) % 3];
      to = q[edge];
      if (to <= from) to += L;
    }
    for (int j = from; j < to; ++j) parents_.push_back(static_cast<uint32_t>(oldTriangles_[j % L]));
    parentStart_.push_back(static_cast<uint32_t>(parents_.size()));
  }
}

// sideOfChord_[j] = orientation of (centre, target, link[j]): which side of the fan's chord
// (target, link[j]) the centre is on. The first and last spokes are star edges, known positive and
// negative without a predicate.
void Hierarchy::fanSides(const Star& star, int target) {
  const int L = star.size();
  sideOfChord_.resize(L);
  const uint32_t c = star.center, t = star.link[target];
  const double* xy = xy_;
  for (int step = 1; step < L; ++step) {
    const int j = (target + step) % L;
    if (step == 1) sideOfChord_[j] = 1;
    else if (step == L - 1) sideOfChord_[j] = -1;
    else {
      const uint32_t u = star.link[j];
      sideOfChord_[j] = orientSign(xy[2 * c], xy[2 * c + 1], xy[2 * t], xy[2 * t + 1], xy[2 * u], xy[2 * u + 1]);
    }
  }
}

void Hierarchy::orderByDeath() {
  // Counting sort on death level, latest (alive at the coarsest level) first: a level's triangles are
  // then a prefix of byDeath_, filtered by birth.
  const int levels = levelCount();
  std::vector<uint32_t> count(levels + 1, 0);
  auto bucket = [&](uint16_t d) { return d == kAlive ? 0 : levels - d; };
  for (uint16_t d : died_) ++count[bucket(d) + 1];
  for (int i = 0; i < levels; ++i) count[i + 1] += count[i];
  byDeath_.resize(died_.size());
  for (uint32_t id = 0; id < died_.size(); ++id) byDeath_[count[bucket(died_[id])]++] = id;
}

void Hierarchy::level(int level, std::vector<uint32_t>& indices) const {
  indices.clear();
  if (level == 0) {
    // The input triangles, in input order (counter-clockwise if the input was flipped).
    indices.assign(corners_.begin(), corners_.begin() + 3 * static_cast<size_t>(inputTriangles_));
    return;
  }
  indices.reserve(3 * static_cast<size_t>(levelTriangles_[level]));
  for (uint32_t id : byDeath_) {
    if (died_[id] != kAlive && died_[id] <= level) break;
    if (born_[id] > level) continue;
    indices.insert(indices.end(), &corners_[3 * id], &corners_[3 * id] + 3);
  }
}

bool Hierarchy::contains(int64_t id, double x, double y) const {
  const uint32_t* c = &corners_[3 * id];
  for (int i = 0; i < 3; ++i) {
    const uint32_t a = c[i], b = c[(i + 1) % 3];
    if (orient2d(xy_[2 * a], xy_[2 * a + 1], xy_[2 * b], xy_[2 * b + 1], x, y) < 0)
      return false;
  }
  return true;
}

int64_t Hierarchy::locate(double x, double y, int level) const {
  int64_t current = -1;
  for (uint32_t id : byDeath_) {
    if (died_[id] != kAlive) break;
    if (contains(id, x, y)) {
      current = id;
      break;
    }
  }
  if (current < 0) return -1;
  // A triangle born after `level` is covered by its parents; one of them contains the point.
  while (born_[current] > level) {
    const uint32_t k = static_cast<uint32_t>(current) - inputTriangles_;
    int64_t found = -1;
    for (uint32_t e = parentStart_[k]; e < parentStart_[k + 1] && found < 0; ++e)
      if (contains(parents_[e], x, y)) found = parents_[e];
    if (found < 0) return -1;  // cannot happen for a consistent DAG
    current = found;
  }
  return current;
}

const std::vector<double>& Hierarchy::levelMaxErrors() const {
  if (errorsReady_) return levelErrors_;
  errorsReady_ = true;
  levelErrors_.clear();
  if (heights_.empty()) return levelErrors_;
  const int levels = levelCount();
  levelErrors_.assign(levels, 0.0);
  // Children of each triangle: the parent lists inverted.
  const size_t nodes = born_.size();
  std::vector<uint32_t> childStart(nodes + 1, 0);
  for (uint32_t p : parents_) ++childStart[p + 1];
  for (size_t i = 0; i < nodes; ++i) childStart[i + 1] += childStart[i];
  std::vector<uint32_t> children(parents_.size());
  {
    std::vector<uint32_t> fill(childStart.begin(), childStart.end() - 1);
    for (size_t k = 0; k + inputTriangles_ < nodes; ++k)
      for (uint32_t e = parentStart_[k]; e < parentStart_[k + 1]; ++e)
        children[fill[parents_[e]]++] = static_cast<uint32_t>(k + inputTriangles_);
  }
  // One input triangle per removed vertex to start its walk from.
  std::vector<uint32_t> startTriangle(removedAt_.size(), UINT32_MAX);
  for (uint32_t id = 0; id < inputTriangles_; ++id)
    for (int i = 0; i < 3; ++i) startTriangle[corners_[3 * id + i]] = id;
  // Barycentric weights of (x, y) in triangle id; the smallest says how far inside it lies.
  auto weights = [&](uint32_t id, double x, double y, double w[3]) {
    const uint32_t* c = &corners_[3 * id];
    const double ax = xy_[2 * c[0]], ay = xy_[2 * c[0] + 1];
    const double bx = xy_[2 * c[1]], by = xy_[2 * c[1] + 1];
    const double qx = xy_[2 * c[2]], qy = xy_[2 * c[2] + 1];
    const double area = (bx - ax) * (qy - ay) - (by - ay) * (qx - ax);
    w[0] = ((bx - x) * (qy - y) - (by - y) * (qx - x)) / area;
    w[1] = ((qx - x) * (ay - y) - (qy - y) * (ax - x)) / area;
    w[2] = 1 - w[0] - w[1];
    return std::min(w[0], std::min(w[1], w[2]));
  };
  for (uint32_t v = 0; v < removedAt_.size(); ++v) {
    if (removedAt_[v] == kAlive || startTriangle[v] == UINT32_MAX) continue;
    const double x = xy_[2 * v], y = xy_[2 * v + 1];
    uint32_t id = startTriangle[v];
    double w[3];
    weights(id, x, y, w);
    while (true) {
      const int end = died_[id] == kAlive ? levels : died_[id];
      const int begin = std::max<int>(born_[id], removedAt_[v]);
      if (begin < end) {
        const uint32_t* c = &corners_[3 * id];
        const double z = w[0] * heights_[c[0]] + w[1] * heights_[c[1]] + w[2] * heights_[c[2]];
        const double error = std::fabs(z - heights_[v]);
        for (int level = begin; level < end; ++level) levelErrors_[level] = std::max(levelErrors_[level], error);
      }
      if (died_[id] == kAlive) break;
      // The child the point lies deepest in (a point on a shared edge interpolates the same there).
      uint32_t next = UINT32_MAX;
      double best = -std::numeric_limits<double>::infinity(), wc[3];
      for (uint32_t e = childStart[id]; e < childStart[id + 1]; ++e) {
        const double inside = weights(children[e], x, y, wc);
        if (inside > best) {
          best = inside;
          next = children[e];
          std::copy(wc, wc + 3, w);
        }
      }
      if (next == UINT32_MAX) break;  // cannot happen for a consistent DAG
      id = next;
    }
  }
  return levelErrors_;
}

size_t Hierarchy::memoryBytes() const {
  return corners_.capacity() * 4 + (born_.capacity() + died_.capacity()) * 2 + parentStart_.capacity() * 4 +
         parents_.capacity() * 4 + byDeath_.capacity() * 4 + coordinates_.capacity() * 8 + heights_.capacity() * 8 +
         removedAt_.capacity() * 2;
}

}  // namespace rlod
