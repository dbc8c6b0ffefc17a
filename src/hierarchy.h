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

#include "chunked_array.h"
#include "contraction_log.h"
#include "coordinates.h"
#include "options.h"
#include "realloc_array.h"
#include "triangulation.h"
#include "status.h"
#include "triangle_grid.h"

namespace rlod {

struct RoundStats {
  uint32_t removed = 0;
  std::vector<uint32_t> steps;  // steps[k]: contractions that took k steps (index 0 unused)
};

// Made by buildHierarchy() (build_hierarchy.h), which fills it through HierarchyBuilder; it owns
// everything it reads afterwards (coordinates, the input's index buffer, the contraction log).
class Hierarchy {
 public:
  Hierarchy() = default;
  Hierarchy(const Hierarchy&) = delete;
  Hierarchy& operator=(const Hierarchy&) = delete;

  int levelCount() const { return static_cast<int>(levelVertices_.size()); }
  // Whether the input was taken as a surface in space (Options::mode), and what its build worked
  // round (surface mode only).
  bool isSurface() const { return surface_; }
  const SurfaceRepairs& repairs() const { return repairs_; }
  uint32_t levelVertexCount(int level) const { return levelVertices_[level]; }
  uint32_t levelTriangleCount(int level) const { return levelTriangles_[level]; }
  // The level's index buffer, in time proportional to the level's size plus the triangles born later.
  // Level 0 is the input's triangles in input order (counter-clockwise if the input was flipped).
  void level(int level, std::vector<uint32_t>& indices) const;
  // The same triangles in the same order, visit(a, b, c) for each, without building the buffer.
  template <typename Visit>
  void forEachTriangle(int level, Visit visit) const;
  // The triangle of `level` containing (x, y) (closed), via the DAG, into `corners`; false when outside
  // the domain. Planar mode only (false in surface mode).
  bool locate(double x, double y, int level, uint32_t corners[3]) const;

  // Triangles ever made (the input's and every contraction's) and parent links between them.
  uint64_t nodeCount() const { return nodes_; }
  uint64_t edgeCount() const { return edges_; }
  const std::vector<RoundStats>& rounds() const { return rounds_; }
  // Planar mode: largest |z_input - z_level| over the input vertices, per level (0 at level 0).
  // Measured by the build when it carried the error (priority kError), else computed on first use
  // (hierarchy_errors.cpp); empty without heights. Surface mode: a bound on the distance from every
  // input vertex to the level's surface (surface_rounds.h), for either priority.
  const std::vector<double>& levelMaxErrors() const;
  // The coarsest level whose maximum error is at most e (level 0 when none is coarser); the finest
  // level with at most n triangles (level 0 when none has so few).
  int levelForError(double e) const;
  int levelForTriangles(uint64_t n) const;
  // What cuts need of each contraction c (1-based, [c - 1]), when the build carried the error (else
  // empty): the largest error of a triangle it or any contraction it depends on made, and a box
  // holding every such triangle, in steps of a grid over the input's bounding box (CutGrid). Both
  // are made by max and min alone, so they never shrink along dependencies, exactly: a distance to
  // a box computed in floating point never grows along them either (cuts.h relies on it).
  struct CutBound {
    float error;  // rounded up
    uint16_t lo[3], hi[3];
  };
  // The grid boxes are measured in: coordinate i of step q is origin[i] + q * step[i].
  struct CutGrid {
    double origin[3] = {0, 0, 0}, step[3] = {1, 1, 1};
    uint16_t below(int i, double v) const;  // the last step at or below v
    uint16_t above(int i, double v) const;  // the first step at or above v
    double at(int i, uint16_t q) const { return origin[i] + q * step[i]; }
  };
  // Contraction c's bound (c >= 1), and its error alone: errors and boxes are kept apart, so that a
  // cut by error reads 4 bytes a contraction, not 16.
  CutBound cutBound(uint32_t c) const {
    const CutBox& box = cutBoxes_[c - 1];
    CutBound b;
    b.error = cutErrors_[c - 1];
    for (int i = 0; i < 3; ++i) b.lo[i] = box.lo[i], b.hi[i] = box.hi[i];
    return b;
  }
  float cutError(uint32_t c) const { return cutErrors_[c - 1]; }
  const CutGrid& cutGrid() const { return cutGrid_; }
  // Whether the build measured what cuts need (cuts.h): priority kError with heights.
  bool supportsCuts() const { return supportsCuts_; }
  // The error each coarsest-level triangle carries (in finalCorners_ order), with cutBound().
  const std::vector<float>& finalErrors() const { return finalErrors_; }
  const ContractionLog& log() const { return log_; }
  const Coordinates& coordinates() const { return coordinates_; }
  // Triangles of the coarsest level (three corners each) and the contraction that made each.
  const std::vector<uint32_t>& coarsestCorners() const { return finalCorners_; }
  const std::vector<uint32_t>& coarsestMakers() const { return finalMakers_; }
  size_t memoryBytes() const;
  // Wall time of buildHierarchy(), input checks included.
  double buildMs() const { return buildMs_; }
  // Frees everything: no levels.
  void clear() { *this = Hierarchy(); }

 private:
  friend class HierarchyBuilder;
  Hierarchy(Hierarchy&&) = default;
  Hierarchy& operator=(Hierarchy&&) = default;
  bool contains(const uint32_t corners[3], double x, double y) const;
  // The round whose contractions made level r: contraction c belongs to the smallest r with
  // madeBy_[r] >= c.
  int roundOf(uint32_t contraction) const;

  // The caller's id of a vertex the records name (a copy's original in surface mode).
  uint32_t callerId(uint32_t v) const { return v < callerVertexCount_ ? v : copySources_[v - callerVertexCount_]; }

  Coordinates coordinates_;
  ReallocArray<uint32_t> inputIndices_;  // level 0
  bool surface_ = false;
  SurfaceRepairs repairs_;
  uint32_t callerVertexCount_ = 0xFFFFFFFFu;  // ids from here on are copies (surface mode)
  std::vector<uint32_t> copySources_;
  bool flippedInput_ = false;
  ContractionLog log_;
  // madeBy_[i]: contractions made up to level i (madeBy_[0] = 0). A triangle made by c is in level i
  // when c <= madeBy_[i] and its record (if any) is later than madeBy_[i].
  std::vector<uint32_t> madeBy_;
  std::vector<uint32_t> finalCorners_, finalMakers_;  // triangles of the coarsest level
  mutable std::unique_ptr<TriangleGrid> coarsest_;      // over them, made by the first locate()
  std::vector<uint32_t> levelVertices_, levelTriangles_;
  std::vector<RoundStats> rounds_;
  uint64_t nodes_ = 0, edges_ = 0;
  double buildMs_ = 0;
  mutable std::vector<double> levelErrors_;
  mutable bool errorsReady_ = false;
  struct CutBox {
    uint16_t lo[3], hi[3];
  };
  ChunkedArray<float> cutErrors_;  // per contraction c, at [c - 1]
  ChunkedArray<CutBox> cutBoxes_;
  void appendCutBound(const CutBound& b) {
    cutErrors_.push_back(b.error);
    cutBoxes_.push_back({{b.lo[0], b.lo[1], b.lo[2]}, {b.hi[0], b.hi[1], b.hi[2]}});
  }
  CutGrid cutGrid_;
  bool supportsCuts_ = false;
  std::vector<float> finalErrors_;
};

template <typename Visit>
void Hierarchy::forEachTriangle(int level, Visit visit) const {
  if (level == 0) {
    // The input triangles, in input order (counter-clockwise if the input was flipped).
    for (size_t t = 0; 3 * t < inputIndices_.size(); ++t) {
      const uint32_t* c = &inputIndices_[3 * t];
      if (flippedInput_) visit(c[0], c[2], c[1]);
      else visit(c[0], c[1], c[2]);
    }
    return;
  }
  // Alive at `level`: made by then, and removed by a later contraction or never.
  const uint32_t made = madeBy_[level];
  ContractionRecord record;
  uint32_t corners[3];
  for (uint32_t c = log_.size(); c > made; --c) {
    log_.read(c, record);
    for (int j = 0; j < record.sectors(); ++j) {
      if (record.makers[j] > made) continue;
      record.sector(j, corners);
      visit(callerId(corners[0]), callerId(corners[1]), callerId(corners[2]));
    }
  }
  for (size_t t = 0; t < finalMakers_.size(); ++t)
    if (finalMakers_[t] <= made)
      visit(callerId(finalCorners_[3 * t]), callerId(finalCorners_[3 * t + 1]), callerId(finalCorners_[3 * t + 2]));
}

}  // namespace rlod
