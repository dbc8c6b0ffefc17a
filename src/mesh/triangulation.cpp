// Construction and local operations of the corner-table triangulation. The checks that decide whether a
// state is a planar triangulation of a disk live in triangulation_check.cpp.
#include "mesh/triangulation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/predicates.h"

namespace rlod {

namespace {

std::string triangleName(uint32_t t) { return "triangle " + std::to_string(t); }

}  // namespace

void Triangulation::clear() {
  coordinates_ = Coordinates();
  corner_.clear();
  twin_.clear();
  tag_.clear();
  out_.clear();
  boundary_.clear();
  freeHead_ = -1;
  locked_.clear();
  surface_ = false;
  callerVertexCount_ = 0;
  callerOf_.clear();
  copyGroups_.clear();
  pinnedEdges_.clear();
  aliveVertices_ = 0;
  aliveTriangles_ = 0;
  flippedInput_ = false;
}

Status Triangulation::build(const double* xy, uint32_t vertexCount, const uint32_t* indices, uint32_t triangleCount) {
  return build(Coordinates::fromDoubles(std::vector<double>(xy, xy + 2 * static_cast<size_t>(vertexCount))), indices,
               triangleCount);
}

// Each step reads only what the steps before it have checked: indices before coordinates, the corner
// table before twins, twins before the sweeps around vertices.
Status Triangulation::build(Coordinates coordinates, const uint32_t* indices, uint32_t triangleCount) {
  return tryBuild(coordinates, indices, triangleCount);
}

Status Triangulation::tryBuild(Coordinates& coordinates, const uint32_t* indices, uint32_t triangleCount) {
  clear();
  coordinates_ = std::move(coordinates);
  callerVertexCount_ = coordinates_.size();
  Status status = checkIndices(indices, triangleCount);
  if (status.ok) status = checkFinite(indices, triangleCount);
  if (status.ok) status = storeCounterClockwise(indices, triangleCount);
  if (status.ok) status = matchTwins();
  if (status.ok) status = findBoundary();
  if (status.ok) status = checkVertexFans();
  if (status.ok) {
    aliveTriangles_ = triangleCount;
    locked_.assign(coordinates_.size(), 0);
    status = checkTopology();
  }
  if (!status.ok) {
    coordinates = std::move(coordinates_);
    clear();
  }
  return status;
}

Status Triangulation::checkIndices(const uint32_t* indices, uint32_t triangleCount) const {
  if (triangleCount == 0) return Status::error("the mesh has no triangles");
  const uint32_t vertexCount = coordinates_.size();
  for (uint32_t t = 0; t < triangleCount; ++t) {
    for (int i = 0; i < 3; ++i) {
      const uint32_t v = indices[3 * t + i];
      if (v >= vertexCount)
        return Status::error("index " + std::to_string(v) + " in " + triangleName(t) + " is out of range (there are " +
                             std::to_string(vertexCount) + " vertices)");
    }
    const uint32_t a = indices[3 * t], b = indices[3 * t + 1], c = indices[3 * t + 2];
    if (a == b || b == c || a == c)
      return Status::error(triangleName(t) + " repeats vertex " + std::to_string(a == b || a == c ? a : b));
  }
  return Status::success();
}

Status Triangulation::checkFinite(const uint32_t* indices, uint32_t triangleCount) const {
  // A height feeds only the error measure and the 'error' priority, but a NaN there would poison
  // both, so it is refused like a bad x or y (unused vertices may hold anything).
  const bool heights = coordinates_.hasHeights();
  for (uint32_t t = 0; t < 3 * triangleCount; ++t) {
    const uint32_t v = indices[t];
    if (!std::isfinite(x(v)) || !std::isfinite(y(v)) || (heights && !std::isfinite(coordinates_.z(v))))
      return Status::error("vertex " + std::to_string(v) + " has a non-finite coordinate");
  }
  return Status::success();
}

Status Triangulation::storeCounterClockwise(const uint32_t* indices, uint32_t triangleCount) {
  // All counter-clockwise, or all clockwise (then flipped).
  int firstSign = 0;
  uint32_t firstTriangle = 0;
  for (uint32_t t = 0; t < triangleCount; ++t) {
    const uint32_t a = indices[3 * t], b = indices[3 * t + 1], c = indices[3 * t + 2];
    const int s = orientSign(x(a), y(a), x(b), y(b), x(c), y(c));
    if (s == 0) return Status::error(triangleName(t) + " has zero area (its vertices are collinear)");
    if (firstSign == 0) {
      firstSign = s;
      firstTriangle = t;
    } else if (s != firstSign) {
      return Status::error("mixed orientation: " + triangleName(t) + " is " +
                           (s > 0 ? "counter-clockwise" : "clockwise") + " but " + triangleName(firstTriangle) +
                           " is " + (firstSign > 0 ? "counter-clockwise" : "clockwise"));
    }
  }
  flippedInput_ = firstSign < 0;
  corner_.resize(3 * static_cast<size_t>(triangleCount));
  for (uint32_t t = 0; t < triangleCount; ++t) {
    corner_[3 * t] = static_cast<int32_t>(indices[3 * t]);
    corner_[3 * t + 1] = static_cast<int32_t>(indices[3 * t + (flippedInput_ ? 2 : 1)]);
    corner_[3 * t + 2] = static_cast<int32_t>(indices[3 * t + (flippedInput_ ? 1 : 2)]);
  }
  return Status::success();
}

// Called when a half-edge a -> b (or its edge) turned up twice: says which of the two ways it is wrong.
Status Triangulation::edgeConflict(uint32_t a, uint32_t b) const {
  int count = 0;
  for (uint32_t t = 0; t < slotCount(); ++t) {
    int shared = 0;
    for (int i = 0; i < 3; ++i)
      shared += corner_[3 * t + i] == static_cast<int32_t>(a) || corner_[3 * t + i] == static_cast<int32_t>(b);
    count += shared == 2;
  }
  if (count > 2)
    return Status::error("edge (" + std::to_string(a) + ", " + std::to_string(b) + ") is in " + std::to_string(count) +
                         " triangles (at most two allowed)");
  return Status::error("two triangles overlap along edge (" + std::to_string(a) + ", " + std::to_string(b) +
                       "): both lie on the same side of it");
}

// An interior edge {a, b}, a < b, is the half-edges a -> b and b -> a: bucketing only the "upward"
// ones (a counting sort on a, O(n)) lets each downward b -> a find its twin among a's few, with half
// the memory of bucketing them all. A repeated half-edge means overlapping triangles or an edge in
// more than two: upward ones repeat inside a bucket (found with a stamp per destination), downward
// ones claim an already taken twin.
Status Triangulation::matchTwins() {
  const uint32_t vertexCount = coordinates_.size();
  const uint32_t halfEdges = static_cast<uint32_t>(corner_.size());
  // Counting sort of the upward half-edges on their origin: upEnd[a] counts them, then (prefix sums)
  // ends a's bucket in `up`, and the fill below walks it back to the bucket's start.
  std::vector<uint32_t> upEnd(vertexCount, 0);
  for (uint32_t h = 0; h < halfEdges; ++h)
    if (corner_[h] < corner_[next(h)]) ++upEnd[corner_[h]];
  for (uint32_t v = 1; v < vertexCount; ++v) upEnd[v] += upEnd[v - 1];
  std::vector<uint32_t> up(vertexCount ? upEnd[vertexCount - 1] : 0);
  for (uint32_t h = halfEdges; h-- > 0;)
    if (corner_[h] < corner_[next(h)]) up[--upEnd[corner_[h]]] = h;
  // The fill left upEnd[a] at the start of a's bucket; the bucket ends where a + 1's starts.
  auto bucketEnd = [&](uint32_t a) { return a + 1 < vertexCount ? upEnd[a + 1] : static_cast<uint32_t>(up.size()); };
  {
    std::vector<uint32_t> seenFrom(vertexCount, UINT32_MAX);
    for (uint32_t a = 0; a < vertexCount; ++a)
      for (uint32_t i = upEnd[a]; i < bucketEnd(a); ++i) {
        const uint32_t b = corner_[next(up[i])];
        if (seenFrom[b] == a) return edgeConflict(a, b);
        seenFrom[b] = a;
      }
  }
  twin_.assign(halfEdges, -1);
  for (uint32_t h = 0; h < halfEdges; ++h) {
    const uint32_t b = corner_[h], a = corner_[next(h)];
    if (a > b) continue;  // upward: found by its twin
    for (uint32_t i = upEnd[a]; i < bucketEnd(a); ++i) {
      const uint32_t g = up[i];
      if (corner_[next(g)] != static_cast<int32_t>(b)) continue;
      if (twin_[g] >= 0) return edgeConflict(a, b);
      twin_[h] = static_cast<int32_t>(g);
      twin_[g] = static_cast<int32_t>(h);
      break;
    }
  }
  return Status::success();
}

// Every vertex gets an outgoing half-edge, the boundary one on the boundary; a vertex the boundary
// passes twice is refused.
Status Triangulation::findBoundary() {
  const uint32_t vertexCount = coordinates_.size();
  out_.assign(vertexCount, -1);
  boundary_.assign(vertexCount, 0);
  for (uint32_t h = 0; h < corner_.size(); ++h) {
    const uint32_t a = corner_[h];
    if (twin_[h] < 0) {
      // Two unmatched a -> b (a downward half-edge repeated without a twin) overlap.
      if (boundary_[a] && corner_[next(h)] == corner_[next(static_cast<uint32_t>(out_[a]))])
        return edgeConflict(std::min<uint32_t>(a, corner_[next(h)]), std::max<uint32_t>(a, corner_[next(h)]));
      if (boundary_[a])
        return Status::error("vertex " + std::to_string(a) +
                             " is non-manifold: the boundary passes through it more than once");
      boundary_[a] = 1;
      out_[a] = static_cast<int32_t>(h);
    } else if (out_[a] < 0) {
      out_[a] = static_cast<int32_t>(h);
    }
  }
  return Status::success();
}

// Every triangle at v must be reached by the sweep around v, else its triangles form several fans.
Status Triangulation::checkVertexFans() {
  const uint32_t vertexCount = coordinates_.size();
  std::vector<uint32_t> incident(vertexCount, 0);  // triangles per vertex
  for (uint32_t h = 0; h < corner_.size(); ++h) ++incident[corner_[h]];
  for (uint32_t v = 0; v < vertexCount; ++v) {
    if (out_[v] < 0) continue;
    ++aliveVertices_;
    uint32_t visited = 0;
    uint32_t h = static_cast<uint32_t>(out_[v]);
    while (true) {
      ++visited;
      if (visited > incident[v]) break;
      const int32_t t = twin_[prev(h)];
      if (t < 0 || static_cast<uint32_t>(t) == static_cast<uint32_t>(out_[v])) break;
      h = static_cast<uint32_t>(t);
    }
    if (visited != incident[v])
      return Status::error("vertex " + std::to_string(v) + " is non-manifold: its triangles form more than one fan");
  }
  return Status::success();
}

int Triangulation::degree(uint32_t v) const {
  if (!isAlive(v)) return 0;
  const uint32_t first = static_cast<uint32_t>(out_[v]);
  int triangles = 0;
  uint32_t h = first;
  while (true) {
    ++triangles;
    const int32_t t = twin_[prev(h)];
    if (t < 0) return triangles + 1;  // a boundary vertex has one more neighbour than triangles
    if (static_cast<uint32_t>(t) == first) return triangles;
    h = static_cast<uint32_t>(t);
  }
}

void Triangulation::star(uint32_t v, Star& star) const {
  // Two sweeps: count, then fill by index. Growing the vectors element by element was a fifth of
  // the whole build time in wasm.
  const uint32_t first = static_cast<uint32_t>(out_[v]);
  int triangles = 0;
  bool closed = true;
  for (uint32_t h = first;;) {
    ++triangles;
    const int32_t t = twin_[prev(h)];
    if (t < 0) {
      closed = false;
      break;
    }
    if (static_cast<uint32_t>(t) == first) break;
    h = static_cast<uint32_t>(t);
  }
  const int L = closed ? triangles : triangles + 1;
  star.center = v;
  star.closed = closed;
  star.link.resize(L);
  star.slots.resize(triangles);
  star.outer.resize(L);
  uint32_t h = first;
  for (int j = 0; j < triangles; ++j) {
    const uint32_t n = next(h);
    star.link[j] = static_cast<uint32_t>(corner_[n]);
    star.slots[j] = static_cast<int32_t>(h / 3);
    star.outer[j] = twin_[n];
    const uint32_t p = prev(h);
    if (j + 1 == triangles) {
      if (!closed) {
        star.link[L - 1] = static_cast<uint32_t>(corner_[p]);
        star.outer[L - 1] = -1;
      }
      break;
    }
    h = static_cast<uint32_t>(twin_[p]);
  }
}

void Triangulation::indices(std::vector<uint32_t>& out) const {
  out.clear();
  out.reserve(3 * static_cast<size_t>(aliveTriangles_));
  for (size_t h = 0; h < corner_.size(); h += 3)
    if (corner_[h] >= 0)
      for (int i = 0; i < 3; ++i) out.push_back(static_cast<uint32_t>(corner_[h + i]));
}

int32_t Triangulation::allocateSlot() {
  if (freeHead_ >= 0) {
    const int32_t s = freeHead_;
    freeHead_ = corner_[3 * s + 1];
    corner_[3 * s + 1] = -1;
    return s;
  }
  // Not reached by contractions (a star of d triangles is replaced by at most d - 1, after its slots
  // were freed); growing one slot at a time would be slow, so grow by half.
  const size_t slots = slotCount();
  const size_t grown = slots + slots / 2 + 1;
  corner_.resize(3 * grown, -1);
  twin_.resize(3 * grown, -1);
  if (!tag_.empty()) tag_.resize(grown, 0);
  for (size_t s = grown - 1; s > slots; --s) releaseSlot(static_cast<int32_t>(s));
  return static_cast<int32_t>(slots);
}

void Triangulation::releaseSlot(int32_t slot) {
  for (int i = 0; i < 3; ++i) {
    corner_[3 * slot + i] = -1;
    twin_[3 * slot + i] = -1;
  }
  corner_[3 * slot + 1] = freeHead_;
  freeHead_ = slot;
}

void Triangulation::compact() {
  const size_t slots = slotCount();
  if (aliveTriangles_ == slots) return;
  // Live slots move down in order, never up, so walking upwards never overwrites one not yet moved.
  // Every twin and outgoing half-edge always names its half-edge's current place: a moving half-edge
  // tells its twin where it went, and a twin that moves later carries the news along.
  uint32_t to = 0;
  for (size_t s = 0; s < slots; ++s) {
    if (corner_[3 * s] < 0) continue;
    if (to != s) {
      for (int i = 0; i < 3; ++i) {
        const int32_t from = static_cast<int32_t>(3 * s + i), moved = static_cast<int32_t>(3 * to + i);
        const int32_t v = corner_[from], g = twin_[from];
        corner_[moved] = v;
        twin_[moved] = g;
        if (g >= 0) twin_[g] = moved;
        if (out_[v] == from) out_[v] = moved;
      }
      if (!tag_.empty()) tag_[to] = tag_[s];
    }
    ++to;
  }
  corner_.resize(3 * static_cast<size_t>(to));
  twin_.resize(3 * static_cast<size_t>(to));
  if (!tag_.empty()) tag_.resize(to);
  freeHead_ = -1;
}

void Triangulation::repairOutgoing(uint32_t v, uint32_t outgoing) {
  uint32_t h = outgoing;
  if (boundary_[v]) {
    // Sweep clockwise to the boundary half-edge, where every counter-clockwise sweep starts.
    while (twin_[h] >= 0) h = next(static_cast<uint32_t>(twin_[h]));
  }
  out_[v] = static_cast<int32_t>(h);
}

void Triangulation::replaceStar(const Star& star, const std::vector<int32_t>& triangles, StarListener* listener) {
  for (int32_t slot : star.slots) releaseSlot(slot);
  const size_t count = triangles.size() / 3;
  std::vector<int32_t>& newSlots = newSlotsScratch_;
  newSlots.resize(count);
  for (size_t t = 0; t < count; ++t) {
    newSlots[t] = allocateSlot();
    for (int i = 0; i < 3; ++i) corner_[3 * newSlots[t] + i] = static_cast<int32_t>(star.link[triangles[3 * t + i]]);
  }
  // Twins: a polygon edge p -> p+1 meets the outside; any other edge is shared by two new triangles.
  for (size_t t = 0; t < count; ++t) {
    for (int i = 0; i < 3; ++i) {
      const uint32_t h = 3 * newSlots[t] + i;
      const int p = triangles[3 * t + i], q = triangles[3 * t + (i + 1) % 3];
      if (q == star.next(p)) {
        const int32_t o = star.outer[p];
        twin_[h] = o;
        if (o >= 0) twin_[o] = static_cast<int32_t>(h);
        continue;
      }
      if (twin_[h] >= 0) continue;
      for (size_t u = t + 1; u < count && twin_[h] < 0; ++u)
        for (int j = 0; j < 3; ++j)
          if (triangles[3 * u + j] == q && triangles[3 * u + (j + 1) % 3] == p) {
            const uint32_t g = 3 * newSlots[u] + j;
            twin_[h] = static_cast<int32_t>(g);
            twin_[g] = static_cast<int32_t>(h);
            break;
          }
    }
  }
  out_[star.center] = -1;
  boundary_[star.center] = 0;
  --aliveVertices_;
  aliveTriangles_ = aliveTriangles_ - static_cast<uint32_t>(star.slots.size()) + static_cast<uint32_t>(count);
  // Every link vertex gets an outgoing half-edge in a new triangle (its old one may have been freed).
  for (size_t t = 0; t < count; ++t)
    for (int i = 0; i < 3; ++i) repairOutgoing(star.link[triangles[3 * t + i]], 3 * newSlots[t] + i);
  if (listener) listener->onStarReplaced(star, triangles, newSlots);
}

bool Triangulation::isPinnedEdge(uint32_t a, uint32_t b) const {
  if (!isAlive(a) || !isAlive(b) || !isLocked(a) || !isLocked(b)) return false;
  for (size_t i = 0; i < pinnedEdges_.size(); i += 2)
    if ((pinnedEdges_[i] == a && pinnedEdges_[i + 1] == b) || (pinnedEdges_[i] == b && pinnedEdges_[i + 1] == a))
      return true;
  return false;
}

int32_t Triangulation::findHalfEdge(uint32_t a, uint32_t b) const {
  if (!isAlive(a) || !isAlive(b)) return -1;
  const uint32_t first = static_cast<uint32_t>(out_[a]);
  uint32_t h = first;
  while (true) {
    if (static_cast<uint32_t>(corner_[next(h)]) == b) return static_cast<int32_t>(h);
    const uint32_t p = prev(h);
    const int32_t t = twin_[p];
    if (t < 0 || static_cast<uint32_t>(t) == first) return -1;
    h = static_cast<uint32_t>(t);
  }
}

bool Triangulation::flip(uint32_t a, uint32_t b) {
  if (isPinnedEdge(a, b)) return false;
  int32_t h = findHalfEdge(a, b);
  if (h < 0) {
    // On the boundary the only half-edge of (a, b) may run b -> a.
    h = findHalfEdge(b, a);
    if (h < 0) return false;
  }
  const int32_t g = twin_[h];
  if (g < 0) return false;  // boundary edge
  // Triangles (p, q, r) with h = p -> q and (q, p, s) with g = q -> p; the new diagonal is r - s.
  const uint32_t hn = next(h), hp = prev(h), gn = next(g), gp = prev(g);
  const uint32_t p = corner_[h], q = corner_[hn], r = corner_[hp], s = corner_[gp];
  if (orientSign(x(s), y(s), x(q), y(q), x(r), y(r)) <= 0) return false;
  if (orientSign(x(r), y(r), x(p), y(p), x(s), y(s)) <= 0) return false;
  // New triangles (s, q, r) in h's slot and (r, p, s) in g's slot, corners rotated so that the shared
  // diagonal is the first half-edge of each.
  const int32_t tQR = twin_[hn], tRP = twin_[hp], tPS = twin_[gn], tSQ = twin_[gp];
  const uint32_t H = h - h % 3, G = g - g % 3;
  corner_[H] = static_cast<int32_t>(r), corner_[H + 1] = static_cast<int32_t>(s),
  corner_[H + 2] = static_cast<int32_t>(q);
  corner_[G] = static_cast<int32_t>(s), corner_[G + 1] = static_cast<int32_t>(r),
  corner_[G + 2] = static_cast<int32_t>(p);
  auto link = [&](uint32_t e, int32_t o) {
    twin_[e] = o;
    if (o >= 0) twin_[o] = static_cast<int32_t>(e);
  };
  link(H, static_cast<int32_t>(G));
  link(H + 1, tSQ);  // s -> q
  link(H + 2, tQR);  // q -> r
  link(G + 1, tRP);  // r -> p
  link(G + 2, tPS);  // p -> s
  for (uint32_t v : {p, q, r, s}) {
    const uint32_t anyOut = v == r ? H : v == s ? G : v == q ? H + 2 : G + 2;
    repairOutgoing(v, anyOut);
  }
  return true;
}

}  // namespace rlod
