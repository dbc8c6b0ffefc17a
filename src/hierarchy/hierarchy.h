// The level-of-detail hierarchy: a DAG of triangles built by rounds of independent contractions.
//
// Storage is the contraction log (contraction_log.h): each contraction's record names the star it
// removed, and each star triangle names the contraction that made it. A triangle made by contraction c
// (in round r) is alive from level r until the contraction whose record lists it; the triangles that
// survive every round are kept apart. A triangle made at level r links to the sectors of its maker's
// record that it overlaps with positive area -- its parents. Descending through makers from the
// coarsest level locates a point in any level (Kirkpatrick's point location).
//
// Every triangle indexes the one input vertex buffer: a level's index buffer is all triangles alive at
// that level. Level 0 is the input's index buffer, which the hierarchy keeps. In surface mode the
// build may have split a non-manifold vertex into copies (triangulation.h); the records name the
// copies, and every index buffer handed out names the caller's vertices again.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "base/chunked_array.h"
#include "base/coordinates.h"
#include "base/options.h"
#include "base/realloc_array.h"
#include "base/status.h"
#include "geometry/triangle_grid.h"
#include "hierarchy/contraction_log.h"
#include "hierarchy/cut_bounds.h"
#include "mesh/surface_repairs.h"

namespace rlod {

struct RoundStats {
  uint32_t removed = 0;
  std::vector<uint32_t> steps;  // steps[k]: contractions that took k steps (index 0 unused)
};

// Everything a hierarchy holds, as its build records it (hierarchy_recorder.h).
struct HierarchyParts {
  Coordinates coordinates;
  ReallocArray<uint32_t> inputIndices;  // level 0, as the caller gave it
  bool flippedInput = false;            // the input was all clockwise (planar mode)
  bool surface = false;
  SurfaceRepairs repairs;
  uint32_t callerVertexCount = 0xFFFFFFFFu;  // ids from here on are copies (surface mode)
  std::vector<uint32_t> copySources;         // per copy, the caller's vertex
  ContractionLog log;
  // madeBy[i]: contractions made up to level i (madeBy[0] = 0). A triangle made by c is in level i
  // when c <= madeBy[i] and its record (if any) is later than madeBy[i].
  std::vector<uint32_t> madeBy;
  std::vector<uint32_t> coarsestCorners, coarsestMakers;  // triangles of the coarsest level
  std::vector<uint32_t> levelVertices, levelTriangles;
  std::vector<RoundStats> rounds;
  uint64_t nodes = 0;  // triangles ever made, the input's included
  double buildMs = 0;
  // Per level, as the build measured it; empty when it did not (then measured when first asked).
  std::vector<double> levelErrors;
  // What cuts need, when the build measured it (priority kError with heights, planar mode).
  bool supportsCuts = false;
  CutBounds cuts;
};

// Made by buildHierarchy() (build_hierarchy.h); it owns everything it reads afterwards
// (coordinates, the input's index buffer, the contraction log).
class Hierarchy {
 public:
  Hierarchy() = default;
  explicit Hierarchy(HierarchyParts parts);
  Hierarchy(const Hierarchy&) = delete;
  Hierarchy& operator=(const Hierarchy&) = delete;
  Hierarchy(Hierarchy&&) = default;
  Hierarchy& operator=(Hierarchy&&) = default;

  int levelCount() const { return static_cast<int>(p_.levelVertices.size()); }
  // Whether the input was taken as a surface in space (Options::mode), and what its build worked
  // round (surface mode only).
  bool isSurface() const { return p_.surface; }
  const SurfaceRepairs& repairs() const { return p_.repairs; }
  uint32_t levelVertexCount(int level) const { return p_.levelVertices[level]; }
  uint32_t levelTriangleCount(int level) const { return p_.levelTriangles[level]; }
  // The level's index buffer, in time proportional to the level's size plus the triangles born later.
  // Level 0 is the input's triangles in input order (counter-clockwise if the input was flipped).
  void level(int level, std::vector<uint32_t>& indices) const;
  // The same triangles in the same order, visit(a, b, c) for each, without building the buffer.
  template <typename Visit>
  void forEachTriangle(int level, Visit visit) const;
  // The triangle of `level` containing (x, y) (closed), via the DAG, into `corners`; false when outside
  // the domain. Planar mode only (false in surface mode).
  bool locate(double x, double y, int level, uint32_t corners[3]) const;

  // Triangles ever made (the input's and every contraction's), and parent links between them: a
  // made triangle links to each sector of its maker's star it overlaps with positive area (in
  // surface mode, where overlap has no meaning, to every sector). The links are counted from the
  // log when first asked.
  uint64_t nodeCount() const { return p_.nodes; }
  uint64_t edgeCount() const;
  const std::vector<RoundStats>& rounds() const { return p_.rounds; }
  // Planar mode: largest |z_input - z_level| over the input vertices, per level (0 at level 0).
  // Measured by the build when it carried the error (priority kError), else computed on first use
  // (hierarchy_errors.cpp); empty without heights. Surface mode: a bound on the distance from every
  // input vertex to the level's surface (surface_mode.h), for either priority.
  const std::vector<double>& levelMaxErrors() const;
  // The coarsest level whose maximum error is at most e (level 0 when none is coarser); the finest
  // level with at most n triangles (level 0 when none has so few).
  int levelForError(double e) const;
  int levelForTriangles(uint64_t n) const;
  // What cuts read (cut_bounds.h), when supportsCuts().
  using CutBound = rlod::CutBound;
  using CutGrid = rlod::CutGrid;
  CutBound cutBound(uint32_t c) const { return p_.cuts.bound(c); }
  float cutError(uint32_t c) const { return p_.cuts.error(c); }
  const CutGrid& cutGrid() const { return p_.cuts.grid(); }
  bool supportsCuts() const { return p_.supportsCuts; }
  // The error each coarsest-level triangle carries (in coarsestCorners() order), with cutBound().
  const std::vector<float>& finalErrors() const { return p_.cuts.coarsestErrors(); }
  const ContractionLog& log() const { return p_.log; }
  const Coordinates& coordinates() const { return p_.coordinates; }
  // Triangles of the coarsest level (three corners each) and the contraction that made each.
  const std::vector<uint32_t>& coarsestCorners() const { return p_.coarsestCorners; }
  const std::vector<uint32_t>& coarsestMakers() const { return p_.coarsestMakers; }
  size_t memoryBytes() const;
  // Wall time of buildHierarchy(), input checks included.
  double buildMs() const { return p_.buildMs; }
  // Frees everything: no levels.
  void clear() { *this = Hierarchy(); }

 private:
  bool contains(const uint32_t corners[3], double x, double y) const;
  // The caller's id of a vertex the records name (a copy's original in surface mode).
  uint32_t callerId(uint32_t v) const {
    return v < p_.callerVertexCount ? v : p_.copySources[v - p_.callerVertexCount];
  }
  uint64_t countParentLinks() const;
  // The round whose contractions made level r: contraction c belongs to the smallest r with
  // madeBy[r] >= c.
  int roundOf(uint32_t contraction) const;

  HierarchyParts p_;
  mutable std::unique_ptr<TriangleGrid> coarsest_;  // over the coarsest level, made by the first locate()
  mutable std::vector<double> levelErrors_;         // levelMaxErrors(), measured when first asked
  mutable bool errorsReady_ = false;
  mutable int64_t edges_ = -1;  // edgeCount(), -1 until asked
};

template <typename Visit>
void Hierarchy::forEachTriangle(int level, Visit visit) const {
  if (level == 0) {
    // The input triangles, in input order (counter-clockwise if the input was flipped).
    for (size_t t = 0; 3 * t < p_.inputIndices.size(); ++t) {
      const uint32_t* c = &p_.inputIndices[3 * t];
      if (p_.flippedInput)
        visit(c[0], c[2], c[1]);
      else
        visit(c[0], c[1], c[2]);
    }
    return;
  }
  // Alive at `level`: made by then, and removed by a later contraction or never.
  const uint32_t made = p_.madeBy[level];
  ContractionRecord record;
  uint32_t corners[3];
  for (uint32_t c = p_.log.size(); c > made; --c) {
    p_.log.read(c, record);
    for (int j = 0; j < record.sectors(); ++j) {
      if (record.makers[j] > made) continue;
      record.sector(j, corners);
      visit(callerId(corners[0]), callerId(corners[1]), callerId(corners[2]));
    }
  }
  const std::vector<uint32_t>& corners3 = p_.coarsestCorners;
  for (size_t t = 0; t < p_.coarsestMakers.size(); ++t)
    if (p_.coarsestMakers[t] <= made)
      visit(callerId(corners3[3 * t]), callerId(corners3[3 * t + 1]), callerId(corners3[3 * t + 2]));
}

}  // namespace rlod
