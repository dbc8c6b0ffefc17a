// Surface mode's construction: a corner table over a real mesh, defects and all (triangulation.h).
//
// Nothing is moved or dropped that a level could miss: the input's defects stay in every level as
// they are, because every vertex they touch is locked. The one exception adds no surface: a
// triangle repeated on the same three corners is kept once (or once each way, where neither winding
// agrees with its neighbours better), so that its corners are not locked for a copy's sake. What
// the rounds then see is a clean 2-manifold (with boundary) in the triangulation's own ids, in which
// a contraction that passes the link condition on the caller's ids cannot add a defect.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <unordered_map>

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
  // A repeated triangle's edges are cut, so only a mesh with cut edges can have one to drop; without
  // it, the twins are matched again from scratch.
  if (repairs.cutEdges > 0) {
    repairs.repeatedTriangles = dropRepeatedTriangles();
    if (repairs.repeatedTriangles > 0) {
      repairs.cutEdges = 0;
      locked_.assign(vertexCount, 0);
      matchSurfaceTwins(repairs);
    }
  }
  splitFans(repairs);
  aliveTriangles_ = slotCount();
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

// Triangles on the same three corners: of each winding one copy is kept, and of the two windings
// the one that agrees with the neighbours across its edges (each neighbour's half-edge running the
// other way counts for it, one running the same way against it) -- both where they agree equally,
// as a sheet modelled double-sided does. Only a triangle with a corner on a cut edge can be repeated
// with anything left to gain. Returns the number of triangles dropped (corner_ is compacted, in
// order).
uint32_t Triangulation::dropRepeatedTriangles() {
  struct Copy {
    std::array<uint32_t, 3> corners;  // sorted
    bool even;                        // the stored order is an even permutation of `corners`
    uint32_t slot;
    bool operator<(const Copy& o) const {
      return corners != o.corners ? corners < o.corners : even != o.even ? even : slot < o.slot;
    }
  };
  std::vector<Copy> copies;
  for (uint32_t s = 0; s < slotCount(); ++s) {
    const uint32_t a = corner(3 * s), b = corner(3 * s + 1), c = corner(3 * s + 2);
    if (!(locked_[a] || locked_[b] || locked_[c])) continue;
    std::array<uint32_t, 3> sorted = {a, b, c};
    std::sort(sorted.begin(), sorted.end());
    // (a, b, c) is an even permutation of its sorted order iff it is one of its rotations.
    const bool even =
        (a == sorted[0] && b == sorted[1]) || (b == sorted[0] && c == sorted[1]) || (c == sorted[0] && a == sorted[1]);
    copies.push_back({sorted, even, s});
  }
  std::sort(copies.begin(), copies.end());
  auto directed = [](uint32_t from, uint32_t to) { return uint64_t{from} << 32 | to; };
  // Half-edges counted for the edges of repeated triangles only, both ways.
  std::unordered_map<uint64_t, uint32_t> count;
  auto forGroups = [&](auto visit) {
    for (size_t begin = 0; begin < copies.size();) {
      size_t end = begin + 1;
      while (end < copies.size() && copies[end].corners == copies[begin].corners) ++end;
      if (end - begin > 1) visit(begin, end);
      begin = end;
    }
  };
  forGroups([&](size_t begin, size_t) {
    const auto& q = copies[begin].corners;
    for (int i = 0; i < 3; ++i) {
      count[directed(q[i], q[(i + 1) % 3])] = 0;
      count[directed(q[(i + 1) % 3], q[i])] = 0;
    }
  });
  if (count.empty()) return 0;
  for (uint32_t h = 0; h < corner_.size(); ++h) {
    const auto it = count.find(directed(corner(h), corner(next(h))));
    if (it != count.end()) ++it->second;
  }
  std::vector<uint8_t> drop(slotCount(), 0);
  uint32_t dropped = 0;
  forGroups([&](size_t begin, size_t end) {
    size_t evenCopies = 0;
    while (begin + evenCopies < end && copies[begin + evenCopies].even) ++evenCopies;
    const size_t oddCopies = end - begin - evenCopies;
    // The even winding's half-edges run q0 -> q1 -> q2; how much better than the odd one its
    // neighbours outside the group agree with it.
    const auto& q = copies[begin].corners;
    int64_t agreement = 0;
    for (int i = 0; i < 3; ++i) {
      const uint32_t from = q[i], to = q[(i + 1) % 3];
      agreement += (int64_t{count[directed(to, from)]} - static_cast<int64_t>(oddCopies)) -
                   (int64_t{count[directed(from, to)]} - static_cast<int64_t>(evenCopies));
    }
    const bool keepEven = evenCopies > 0 && (oddCopies == 0 || agreement >= 0);
    const bool keepOdd = oddCopies > 0 && (evenCopies == 0 || agreement <= 0);
    for (size_t i = begin; i < end; ++i) {
      const bool first = i == begin || i == begin + evenCopies;
      const bool kept = first && (copies[i].even ? keepEven : keepOdd);
      if (!kept) {
        drop[copies[i].slot] = 1;
        ++dropped;
      }
    }
  });
  if (dropped == 0) return 0;
  size_t at = 0;
  for (uint32_t s = 0; s < slotCount(); ++s) {
    if (drop[s]) continue;
    for (int i = 0; i < 3; ++i) corner_[at++] = corner_[3 * s + i];
  }
  corner_.resize(at);
  return dropped;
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
