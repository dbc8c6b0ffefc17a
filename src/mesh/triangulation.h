// A planar triangulation of a disk, or (surface mode) a 2-manifold triangle mesh in space, stored as a
// corner table (half-edges in int32 arrays).
//
// Half-edge h lives in triangle slot h / 3 and runs from corner(h) to corner(next(h)); twin(h) is the
// opposite half-edge in the neighbouring triangle, or -1 on the domain boundary. Slots freed by a
// contraction are reused, so the arrays never grow past the input's size, and compact() gives the
// unused ones back as the triangulation shrinks.
//
// Coordinates are kept in the caller's precision (coordinates.h); every orientation decision uses the
// exact predicate in predicates.h.
//
// Surface mode (buildSurface, triangulation_surface.cpp) takes real meshes as they come. An edge that is not
// a clean manifold edge (in three or more triangles, or in two with the same direction) is cut: its
// half-edges get no twins and its endpoints never move. A vertex whose triangles then form several
// fans gets one id per fan -- the extra ids are copies appended after the caller's vertices, and
// callerId() names the caller's vertex again. Every question about edges that decides validity
// (edgeExists) is asked of the caller's vertices, so two copies never make a doubled edge.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "base/coordinates.h"
#include "base/realloc_array.h"
#include "base/status.h"
#include "mesh/star.h"
#include "mesh/surface_repairs.h"

namespace rlod {

// Told about every star retriangulation, so the hierarchy can record births, deaths and overlaps.
class StarListener {
 public:
  virtual ~StarListener() = default;
  // Called after the star's triangles were replaced. `triangles` holds the new triangles as link
  // positions (three per triangle) and `newSlots` the slot each one was stored in.
  virtual void onStarReplaced(const Star& star, const std::vector<int32_t>& triangles,
                              const std::vector<int32_t>& newSlots) = 0;
};

class Triangulation {
 public:
  // Builds from interleaved x, y coordinates and three indices per triangle, checking that the input is
  // a planar triangulation of a disk (see validate()). All-clockwise input is accepted and flipped.
  // On error the triangulation is left empty and the message names the offending item.
  Status build(const double* xy, uint32_t vertexCount, const uint32_t* indices, uint32_t triangleCount);
  // The same, taking over the coordinates (and their heights, if any) instead of copying them.
  Status build(Coordinates coordinates, const uint32_t* indices, uint32_t triangleCount);

  // Surface mode: builds from x, y, z (the heights are the third coordinate) without any planar check,
  // working round non-manifold edges and vertices, zero-area and repeated-vertex triangles (see the
  // top of this file). Errors only for input that is not a mesh: an index out of range, a non-finite
  // coordinate, no heights, no triangle.
  Status buildSurface(Coordinates coordinates, const uint32_t* indices, uint32_t triangleCount,
                      SurfaceRepairs& repairs);
  // The planar build(), except that on failure the coordinates go back to the caller (for a second
  // try in surface mode) instead of being freed.
  Status tryBuild(Coordinates& coordinates, const uint32_t* indices, uint32_t triangleCount);
  bool isSurface() const { return surface_; }

  // A part of a mesh that a build has already checked and stored (a region of a build in workers,
  // triangulation_parts.cpp): triangles as stored (counter-clockwise in planar mode), nothing
  // checked again. noTwin[t] bit e: edge e of triangle t (corner e to corner e + 1) has no twin in
  // the whole mesh (its boundary, or a cut edge), so it is not matched even when a triangle across
  // it is here. locked[v] != 0: v never moves. Ids from callerVertexCount on are copies, callerOf
  // naming the vertex each stands for. Vertices no triangle uses are allowed (a region's removed
  // vertices). A vertex at the part's edge may have an incomplete star: it must be locked.
  void buildFromParts(Coordinates coordinates, const uint32_t* corners, uint32_t triangleCount, const uint8_t* noTwin,
                      const uint8_t* locked, bool surface, uint32_t callerVertexCount, std::vector<uint32_t> callerOf);
  // Whether edge e of live slot s has no twin (the counterpart of noTwin above).
  bool hasNoTwin(uint32_t slot, int e) const { return twin_[3 * slot + e] < 0; }
  // A region of a build in workers: another region may join two of this part's locked vertices by
  // an edge this part does not hold (both are shared, and each region sees only its own side), so
  // surface contractions here make no edge or triangle between locked vertices only.
  void markRegion() { region_ = true; }
  bool isRegion() const { return region_; }

  // Ids the triangulation uses: the caller's vertices, then (surface mode) the copies.
  uint32_t inputVertexCount() const { return static_cast<uint32_t>(out_.size()); }
  // The caller's vertex count, and the caller's id of vertex v (v itself unless v is a copy).
  uint32_t callerVertexCount() const { return callerVertexCount_; }
  uint32_t callerId(uint32_t v) const { return v < callerVertexCount_ ? v : callerOf_[v - callerVertexCount_]; }
  // Per copy (id callerVertexCount() + i), the caller's vertex it copies.
  const std::vector<uint32_t>& copySources() const { return callerOf_; }
  // Calls visit(w) for every id w with callerId(w) == callerId(v), v included.
  template <typename Visit>
  void forEachCopy(uint32_t v, Visit visit) const {
    if (!(locked_[v] & kSplit)) {
      visit(v);
      return;
    }
    const uint32_t caller = callerId(v);
    auto it = std::lower_bound(copyGroups_.begin(), copyGroups_.end(), std::make_pair(caller, 0u));
    for (; it != copyGroups_.end() && it->first == caller; ++it) visit(it->second);
  }
  bool hasCopies(uint32_t v) const { return (locked_[v] & kSplit) != 0; }
  // Whether some triangle has an edge between the caller's vertices of a and b.
  bool edgeExists(uint32_t a, uint32_t b) const;
  uint32_t vertexCount() const { return aliveVertices_; }
  uint32_t triangleCount() const { return aliveTriangles_; }
  // True when build() flipped an all-clockwise input.
  bool flippedInput() const { return flippedInput_; }

  bool isAlive(uint32_t v) const { return v < out_.size() && out_[v] >= 0; }
  bool isBoundary(uint32_t v) const { return isAlive(v) && boundary_[v] != 0; }
  // Number of neighbours; 0 for a removed or unused vertex.
  int degree(uint32_t v) const;
  // Reads v's first triangle and x, for a caller that will ask for v's star soon: the loads that miss
  // the cache then overlap with its other work. Returns v's outgoing half-edge (-1 if v is gone),
  // for the caller's own data on that triangle; `sink` takes what was read (it means nothing).
  int32_t touch(uint32_t v, int32_t& sink) const {
    const int32_t h = out_[v];
    if (h < 0) return h;
    sink ^= corner_[h] ^ twin_[h] ^ static_cast<int32_t>(coordinates_.x(v) != 0);
    return h;
  }
  // Fills `star` (link in counter-clockwise order). Precondition: isAlive(v).
  void star(uint32_t v, Star& star) const;
  // Calls visit(u) for each neighbour u of v, counter-clockwise. Precondition: isAlive(v).
  template <typename Visit>
  void forEachNeighbour(uint32_t v, Visit visit) const {
    const uint32_t first = static_cast<uint32_t>(out_[v]);
    uint32_t h = first;
    while (true) {
      visit(static_cast<uint32_t>(corner_[next(h)]));
      const uint32_t p = prev(h);
      const int32_t t = twin_[p];
      if (t < 0) {
        visit(static_cast<uint32_t>(corner_[p]));
        return;
      }
      if (static_cast<uint32_t>(t) == first) return;
      h = static_cast<uint32_t>(t);
    }
  }
  // The current triangles, three vertex ids each, in slot order.
  void indices(std::vector<uint32_t>& out) const;

  double x(uint32_t v) const { return coordinates_.x(v); }
  double y(uint32_t v) const { return coordinates_.y(v); }
  const Coordinates& coordinates() const { return coordinates_; }
  // Moves the coordinates out; the triangulation is unusable afterwards (the hierarchy takes them
  // over at the end of its build instead of keeping a second copy).
  Coordinates takeCoordinates() { return std::move(coordinates_); }

  // Replaces the star's triangles by `triangles` (link positions, three per triangle) and removes the
  // centre. The caller guarantees the new triangles tile the link polygon with positive orientation.
  void replaceStar(const Star& star, const std::vector<int32_t>& triangles, StarListener* listener);

  // Flips edge (a, b) when the two triangles beside it form a strictly convex quadrilateral.
  // Returns false (and changes nothing) when (a, b) is not an interior edge, is pinned, or the quad
  // is not convex.
  bool flip(uint32_t a, uint32_t b);
  // The half-edge a -> b, or -1.
  int32_t findHalfEdge(uint32_t a, uint32_t b) const;

  // Pins: a pinned vertex, or an endpoint of a pinned edge, is never contracted. Pinned edges must be
  // edges of the current triangulation; they survive because their endpoints do (docs/DESIGN.md, fact 4).
  Status pin(const uint32_t* ids, size_t count);
  Status pinEdges(const uint32_t* pairs, size_t pairCount);
  bool isLocked(uint32_t v) const { return (locked_[v] & kLocked) != 0; }
  bool isPinnedEdge(uint32_t a, uint32_t b) const;

  // Full exact consistency and planarity check of the current state, O(n log n).
  Status validate() const;

  // Slot tags: one number per triangle slot, carried along by compact(), for the hierarchy to remember
  // which contraction made each triangle. Off (no memory) until enabled; enabling sets every tag to 0.
  // replaceStar() leaves the tags of reused slots as they were: the listener reads the old triangles'
  // tags, then sets the new ones.
  void enableSlotTags() { tag_.assign(slotCount(), 0); }
  uint32_t slotTag(uint32_t slot) const { return tag_[slot]; }
  void setSlotTag(uint32_t slot, uint32_t tag) { tag_[slot] = tag; }

  // Renumbers the live slots 0..triangleCount()-1 (keeping their order) and returns the rest of the
  // arrays to the allocator. Slot and half-edge numbers held elsewhere are invalid afterwards; vertex
  // ids and every star are unchanged.
  void compact();
  uint32_t freeSlotCount() const { return slotCount() - aliveTriangles_; }

  // Slots, for code that walks all triangles (the hierarchy recorder, tests).
  uint32_t slotCount() const { return static_cast<uint32_t>(corner_.size() / 3); }
  bool slotAlive(uint32_t slot) const { return corner_[3 * slot] >= 0; }
  uint32_t corner(uint32_t halfEdge) const { return static_cast<uint32_t>(corner_[halfEdge]); }
  int32_t twin(uint32_t halfEdge) const { return twin_[halfEdge]; }

  static uint32_t next(uint32_t h) { return h % 3 == 2 ? h - 2 : h + 1; }
  static uint32_t prev(uint32_t h) { return h % 3 == 0 ? h + 2 : h - 1; }

 private:
  static constexpr uint8_t kLocked = 1, kSplit = 2;  // bits of locked_

  void clear();
  // The steps of buildSurface(), in order (triangulation_surface.cpp).
  uint32_t storeSurfaceTriangles(const uint32_t* indices, uint32_t triangleCount);
  void matchSurfaceTwins(SurfaceRepairs& repairs);
  uint32_t dropRepeatedTriangles();
  void splitFans(SurfaceRepairs& repairs);
  void lockZeroAreaTriangles(SurfaceRepairs& repairs);
  // The steps of build(), in order.
  Status checkIndices(const uint32_t* indices, uint32_t triangleCount) const;
  Status checkFinite(const uint32_t* indices, uint32_t triangleCount) const;
  Status storeCounterClockwise(const uint32_t* indices, uint32_t triangleCount);
  Status matchTwins();
  Status findBoundary();
  Status checkVertexFans();
  Status edgeConflict(uint32_t a, uint32_t b) const;
  int32_t allocateSlot();
  void releaseSlot(int32_t slot);
  // Re-points out_[v] at an outgoing half-edge, the boundary one for a boundary vertex.
  void repairOutgoing(uint32_t v, uint32_t outgoing);
  Status checkTopology() const;

  Coordinates coordinates_;
  // 3 per slot: vertex id, or -1 for a free slot (whose second entry links the free list).
  ReallocArray<int32_t> corner_;
  ReallocArray<int32_t> twin_;     // 3 per slot
  ReallocArray<uint32_t> tag_;     // per slot when enabled, else empty
  std::vector<int32_t> out_;       // per vertex: an outgoing half-edge (the boundary one on the boundary), -1 if absent
  std::vector<uint8_t> boundary_;  // per vertex
  int32_t freeHead_ = -1;          // first free slot, -1 when none
  std::vector<int32_t> newSlotsScratch_;
  std::vector<uint8_t> locked_;  // per vertex: kLocked (pinned, or an endpoint of a pinned or cut edge), kSplit
  bool surface_ = false;
  bool region_ = false;
  uint32_t callerVertexCount_ = 0;
  std::vector<uint32_t> callerOf_;                         // per copy
  std::vector<std::pair<uint32_t, uint32_t>> copyGroups_;  // (caller id, id), sorted: every id of a split vertex
  std::vector<uint32_t> pinnedEdges_;                      // pairs
  uint32_t aliveVertices_ = 0;
  uint32_t aliveTriangles_ = 0;
  bool flippedInput_ = false;
};

}  // namespace rlod
