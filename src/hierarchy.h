// The level-of-detail hierarchy: a DAG of triangles built by rounds of independent contractions.
//
// Each triangle is stored once with the level it is born at and the level it dies at (it is alive on
// levels born <= i < died). A triangle born at level i+1 links to each triangle of the same star that
// died at level i+1 and that it overlaps with positive area -- its parents. Descending through parents
// from the coarsest level locates a point in any level (Kirkpatrick's point location).
//
// Every triangle indexes the one input vertex buffer: a level's index buffer is all triangles alive at
// that level.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "rounds.h"
#include "status.h"
#include "triangulation.h"

namespace rlod {

struct HierarchyOptions {
  RoundOptions round;
  uint32_t minVertices = 0;          // stop when a level has no more than this many vertices
  double stopFraction = 1.0 / 28.0;  // stop when a round would remove fewer than this fraction
  uint32_t maxLevels = 0xFFFFFFFFu;
};

struct RoundStats {
  uint32_t removed = 0;
  std::vector<uint32_t> steps;  // steps[k]: contractions that took k steps (index 0 unused)
};

class Hierarchy : private StarListener {
 public:
  // Consumes `t`: it ends as the coarsest level, and its coordinates are taken over (t is unusable
  // afterwards). `heights` (one per input vertex, or empty) serve Priority::kError and the
  // per-level vertical error.
  Status build(Triangulation& t, std::vector<double> heights, const HierarchyOptions& options,
               const std::function<void(int round, uint32_t vertexCount)>& progress);

  int levelCount() const { return static_cast<int>(levelVertices_.size()); }
  uint32_t levelVertexCount(int level) const { return levelVertices_[level]; }
  uint32_t levelTriangleCount(int level) const { return levelTriangles_[level]; }
  // The level's index buffer, in time proportional to the level's size plus the triangles born later.
  // Level 0 is the input's triangles in input order.
  void level(int level, std::vector<uint32_t>& indices) const;
  // The triangle of `level` containing (x, y) (closed), via the DAG; -1 when outside the domain.
  int64_t locate(double x, double y, int level) const;
  const uint32_t* triangle(int64_t id) const { return &corners_[3 * id]; }
  uint16_t born(int64_t id) const { return born_[id]; }
  uint16_t died(int64_t id) const { return died_[id]; }

  size_t nodeCount() const { return born_.size(); }
  size_t edgeCount() const { return parents_.size(); }
  const std::vector<RoundStats>& rounds() const { return rounds_; }
  // Largest |z_input - z_level| over the input vertices, per level (0 at level 0). Computed on first
  // use by walking each removed vertex forward through the DAG (in floating point: it is a
  // measurement, not a decision); empty without heights.
  const std::vector<double>& levelMaxErrors() const;
  size_t memoryBytes() const;

 private:
  void onStarReplaced(const Star& star, const std::vector<int32_t>& triangles,
                      const std::vector<int32_t>& newSlots) override;
  void fanSides(const Star& star, int target);
  bool contains(int64_t id, double x, double y) const;
  void orderByDeath();

  const double* xy_ = nullptr;         // x, y per input vertex: the triangulation's during build()
  std::vector<double> coordinates_;    // then taken over from it
  std::vector<double> heights_;
  std::vector<uint32_t> corners_;       // 3 per triangle
  std::vector<uint16_t> born_, died_;
  std::vector<uint32_t> parentStart_;   // per triangle born after level 0, into parents_; one extra at the end
  std::vector<uint32_t> parents_;
  uint32_t inputTriangles_ = 0;
  std::vector<uint32_t> slotTriangle_;  // working slot -> triangle id
  std::vector<uint16_t> removedAt_;     // per input vertex: first level it is absent from
  std::vector<uint32_t> byDeath_;       // triangle ids, latest death first
  std::vector<uint32_t> levelVertices_, levelTriangles_;
  std::vector<RoundStats> rounds_;
  uint16_t currentLevel_ = 0;
  std::vector<int32_t> oldTriangles_;   // scratch
  std::vector<int> sideOfChord_;        // scratch for fan contractions
  mutable std::vector<double> levelErrors_;
  mutable bool errorsReady_ = false;
};

constexpr uint16_t kAlive = 0xFFFF;  // died_ of a triangle alive at the coarsest level

}  // namespace rlod
