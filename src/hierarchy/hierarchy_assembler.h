// Assembles a Hierarchy (hierarchy.h) from a build's contractions and levels, whoever made them: the
// rounds of one instance (hierarchy_recorder.h) or the regions of a build in workers
// (async_build.h), whose records arrive numbered already.
//
// Each contraction appends one record to the log (contraction_log.h): the removed vertex, its link,
// and for each triangle of its star the contraction that made it. Under carried planar errors the
// record also keeps each sector's error, and the cut bounds grow by one (cut_bounds.h).
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "base/realloc_array.h"
#include "hierarchy/hierarchy.h"
#include "mesh/triangulation.h"

namespace rlod {

class HierarchyAssembler {
 public:
  // Level 0: the input triangulation `t`, pinned, before any round, and the index buffer it was
  // built from, which the hierarchy keeps as level 0. `measureCuts`: record what cuts need (planar
  // mode with heights).
  HierarchyAssembler(const Triangulation& t, ReallocArray<uint32_t> inputIndices, const SurfaceRepairs& repairs,
                     bool measureCuts);

  // The next contraction: its star (centre, link, open or closed), the contraction that made each
  // sector's triangle, the error each carried (null without carried errors) and the largest error
  // of the triangles it makes. Returns its number (1, 2, ...), or 0 when the log is full.
  uint32_t appendRecord(const Coordinates& xyz, uint32_t center, bool closed, const std::vector<uint32_t>& link,
                        const std::vector<uint32_t>& makers, const float* starErrors, double error);
  bool logFull() const { return logFull_; }
  uint32_t recordCount() const { return parts_.log.size(); }

  int levelCount() const { return static_cast<int>(parts_.levelVertices.size()); }
  // A round made the next level. `maxError` is the level's error as the rounds carried it; without
  // carried errors none is given.
  void endLevel(RoundStats stats, uint32_t vertexCount, uint32_t triangleCount);
  void endLevel(RoundStats stats, uint32_t vertexCount, uint32_t triangleCount, double maxError);
  double levelError(int level) const { return parts_.levelErrors[level]; }

  // The coarsest level: its triangles (three corners each), the contraction that made each, and,
  // when cuts are measured, the error each carries. `errorsCarried`: the levels' errors were given
  // to endLevel() (else they are measured when first asked).
  Hierarchy finish(Coordinates coordinates, std::vector<uint32_t> coarsestCorners, std::vector<uint32_t> coarsestMakers,
                   const std::vector<float>& coarsestErrors, bool errorsCarried, bool supportsCuts, double buildMs);

 private:
  HierarchyParts parts_;
  bool measureCuts_;
  bool logFull_ = false;
};

}  // namespace rlod
