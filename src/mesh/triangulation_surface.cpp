// Surface mode's construction: a corner table over a real mesh, defects and all (triangulation.h).
//
// Nothing is moved or dropped that a level could miss: the input's defects stay in every level as
// they are, because every vertex they touch is locked. What the rounds then see is a clean
// 2-manifold (with boundary) in the triangulation's own ids, in which a contraction that passes the
// link condition on the caller's ids cannot add a defect.
#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/space_geometry.h"
#include "mesh/triangulation.h"

namespace rlod {

Status Triangulation::buildSurface(Coordinates coordinates, const uint32_t* indices, uint32_t triangleCount,
                                   SurfaceRepairs& repairs) {
  clear();
  repairs = SurfaceRepairs();
  coordinates_ = std::move(coordinates);
  surface_ = true;
  callerVertexCount_ = coordinates_.size();
  const uint32_t vertexCount = coordinates_.size();
  if (!coordinates_.hasHeights()) {
    clear();
    return Status::error("surface mode needs x, y, z positions (stride 3)");
  }
  for (uint32_t t = 0; t < triangleCount; ++t)
    for (int i = 0; i < 3; ++i) {
      const uint32_t v = indices[3 * t + i];
      if (v >= vertexCount) {
        clear();
        return Status::error("index " + std::to_string(v) + " in triangle " + std::to_string(t) +
                             " is out of range (there are " + std::to_string(vertexCount) + " vertices)");
      }
      if (!std::isfinite(x(v)) || !std::isfinite(y(v)) || !std::isfinite(coordinates_.z(v))) {
        clear();
        return Status::error("vertex " + std::to_string(v) + " has a non-finite coordinate");
      }
    }
  const uint32_t kept = storeSurfaceTriangles(indices, triangleCount);
  repairs.droppedTriangles = triangleCount - kept;
  if (kept == 0) {
    clear();
    return Status::error("the mesh has no triangles");
  }
  locked_.assign(vertexCount, 0);
  matchSurfaceTwins(repairs);
  splitFans(repairs);
  aliveTriangles_ = kept;
  Status status = findBoundary();
  if (status.ok) status = checkVertexFans();  // cannot fail after splitFans(); a cheap guard
  if (!status.ok) {
    clear();
    return status;
  }
  lockZeroAreaTriangles(repairs);
  return Status::success();
}

// The triangles as given (no orientation is imposed on a surface), without those that name a
// vertex twice: they have no area and no edges of their own that a level could need.
uint32_t Triangulation::storeSurfaceTriangles(const uint32_t* indices, uint32_t triangleCount) {
  uint32_t kept = 0;
  for (uint32_t t = 0; t < triangleCount; ++t) {
    const uint32_t a = indices[3 * t], b = indices[3 * t + 1], c = indices[3 * t + 2];
    kept += a != b && b != c && a != c;
  }
  corner_.resize(3 * static_cast<size_t>(kept));
  size_t at = 0;
  for (uint32_t t = 0; t < triangleCount; ++t) {
    const uint32_t a = indices[3 * t], b = indices[3 * t + 1], c = indices[3 * t + 2];
    if (a == b || b == c || a == c) continue;
    corner_[at++] = static_cast<int32_t>(a);
    corner_[at++] = static_cast<int32_t>(b);
    corner_[at++] = static_cast<int32_t>(c);
  }
  return kept;
}

// Half-edges grouped by undirected edge: a counting sort on the smaller endpoint, then each bucket
// sorted on (larger endpoint, half-edge) keys of its own, a few per vertex (sorting the bucket by
// reading both endpoints of each half-edge at every comparison took twice as long). An edge of one
// half-edge is a boundary edge; of two opposite ones, an interior edge (twins); anything else is cut.
// twin_ is allocated before the sorting arrays, which then go back to the top of the heap, where the
// rounds' arrays reuse them.
void Triangulation::matchSurfaceTwins(SurfaceRepairs& repairs) {
  const uint32_t vertexCount = coordinates_.size();
  const uint32_t halfEdges = static_cast<uint32_t>(corner_.size());
  twin_.assign(halfEdges, -1);
  // Half-edge h runs from corner_[h] to corner_[to(h)]: next(h) without its division by 3 (these
  // loops run over every half-edge).
  auto to = [](uint32_t h, int i) { return i == 2 ? h - 2 : h + 1; };
  auto low = [&](uint32_t h, int i) { return static_cast<uint32_t>(std::min(corner_[h], corner_[to(h, i)])); };
  auto high = [&](uint32_t h) { return static_cast<uint32_t>(std::max(corner_[h], corner_[next(h)])); };
  // begin[a] counts a's half-edges, then (prefix sums) ends a's bucket, and the fill walks it back to
  // the bucket's start; a's bucket ends where a + 1's begins.
  std::vector<uint32_t> begin(vertexCount + 1, 0);
  for (uint32_t s = 0; s < halfEdges; s += 3)
    for (int i = 0; i < 3; ++i) ++begin[low(s + i, i)];
  for (uint32_t v = 1; v <= vertexCount; ++v) begin[v] += begin[v - 1];
  std::vector<uint32_t> bucket(halfEdges);
  for (uint32_t s = halfEdges; s > 0;) {
    s -= 3;
    for (int i = 3; i-- > 0;) bucket[--begin[low(s + i, i)]] = s + i;
  }
  std::vector<uint64_t> keys;
  for (uint32_t a = 0; a < vertexCount; ++a) {
    keys.clear();
    for (uint32_t i = begin[a]; i < begin[a + 1]; ++i) keys.push_back(uint64_t{high(bucket[i])} << 32 | bucket[i]);
    // A bucket holds a few keys: sorted by insertion, without std::sort's set-up on each.
    if (keys.size() > 16) {
      std::sort(keys.begin(), keys.end());
    } else {
      for (size_t i = 1; i < keys.size(); ++i) {
        const uint64_t key = keys[i];
        size_t j = i;
        for (; j > 0 && keys[j - 1] > key; --j) keys[j] = keys[j - 1];
        keys[j] = key;
      }
    }
    for (size_t group = 0; group < keys.size();) {
      const uint32_t b = static_cast<uint32_t>(keys[group] >> 32);
      size_t end = group + 1;
      while (end < keys.size() && static_cast<uint32_t>(keys[end] >> 32) == b) ++end;
      const uint32_t g = static_cast<uint32_t>(keys[group]);
      if (end - group == 2 && corner_[g] != corner_[static_cast<uint32_t>(keys[group + 1])]) {
        const uint32_t h = static_cast<uint32_t>(keys[group + 1]);
        twin_[g] = static_cast<int32_t>(h);
        twin_[h] = static_cast<int32_t>(g);
      } else if (end - group > 1) {
        ++repairs.cutEdges;
        locked_[a] |= kLocked;
        locked_[b] |= kLocked;
      }
      group = end;
    }
  }
}

// Each fan of triangles round a vertex (a maximal run joined by twins) gets its own id: the first
// fan found keeps the caller's id, every further one a copy. Split vertices never move.
void Triangulation::splitFans(SurfaceRepairs& repairs) {
  const uint32_t vertexCount = coordinates_.size();
  const uint32_t halfEdges = static_cast<uint32_t>(corner_.size());
  std::vector<uint8_t> visited(halfEdges, 0), seen(vertexCount, 0);
  std::vector<uint32_t> fan;
  for (uint32_t h = 0; h < halfEdges; ++h) {
    if (visited[h]) continue;
    const uint32_t v = static_cast<uint32_t>(corner_[h]);
    // Half-edges leaving v: counter-clockwise via twin(prev), clockwise via next(twin).
    fan.assign(1, h);
    visited[h] = 1;
    bool closed = false;
    for (int32_t g = twin_[prev(h)]; g >= 0; g = twin_[prev(static_cast<uint32_t>(g))]) {
      if (static_cast<uint32_t>(g) == h) {
        closed = true;
        break;
      }
      fan.push_back(static_cast<uint32_t>(g));
      visited[g] = 1;
    }
    if (!closed)
      for (int32_t t = twin_[h]; t >= 0;) {
        const uint32_t g = next(static_cast<uint32_t>(t));
        fan.push_back(g);
        visited[g] = 1;
        t = twin_[g];
      }
    if (!seen[v]) {
      seen[v] = 1;
      continue;
    }
    const uint32_t copy = static_cast<uint32_t>(callerVertexCount_ + callerOf_.size());
    callerOf_.push_back(v);
    for (uint32_t g : fan) corner_[g] = static_cast<int32_t>(copy);
  }
  if (callerOf_.empty()) return;
  coordinates_.appendCopies(callerOf_);
  locked_.resize(coordinates_.size(), 0);
  for (uint32_t i = 0; i < callerOf_.size(); ++i) {
    const uint32_t v = callerOf_[i], copy = callerVertexCount_ + i;
    if (!(locked_[v] & kSplit)) {
      ++repairs.splitVertices;
      copyGroups_.push_back({v, v});
    }
    copyGroups_.push_back({v, copy});
    locked_[v] |= kLocked | kSplit;
    locked_[copy] |= kLocked | kSplit;
  }
  std::sort(copyGroups_.begin(), copyGroups_.end());
}

// A zero-area triangle has no normal for the normal test to compare, nor for the projection:
// its corners stay where they are, so it is never part of a contraction's star.
void Triangulation::lockZeroAreaTriangles(SurfaceRepairs& repairs) {
  for (uint32_t s = 0; s < slotCount(); ++s) {
    const uint32_t a = corner(3 * s), b = corner(3 * s + 1), c = corner(3 * s + 2);
    if (!collinear3(coordinates_, a, b, c)) continue;
    ++repairs.zeroAreaTriangles;
    locked_[a] |= kLocked;
    locked_[b] |= kLocked;
    locked_[c] |= kLocked;
  }
}

bool Triangulation::edgeExists(uint32_t a, uint32_t b) const {
  bool found = false;
  forEachCopy(a, [&](uint32_t p) {
    forEachCopy(b, [&](uint32_t q) { found = found || findHalfEdge(p, q) >= 0 || findHalfEdge(q, p) >= 0; });
  });
  return found;
}

}  // namespace rlod
