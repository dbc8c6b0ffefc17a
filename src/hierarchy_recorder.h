// Records a build into a Hierarchy (hierarchy.h): level 0, each contraction the rounds report, the
// end of each level, and the coarsest level when the build finishes.
//
// Each contraction appends one record to the log (contraction_log.h): the removed vertex, its link,
// and for each triangle of its star the contraction that made it, which the triangulation's slot
// tags remember; the new triangles are tagged with the new record's number. Under carried planar
// errors the record also keeps each sector's error, and the cut bounds grow by one (cut_bounds.h).
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "hierarchy.h"
#include "realloc_array.h"
#include "round_mode.h"
#include "triangulation.h"

namespace rlod {

class HierarchyRecorder : public ContractionRecorder {
 public:
  // Level 0: the input triangulation `t`, pinned, before any round, and the index buffer it was
  // built from, which the hierarchy keeps as level 0. `measureCuts`: record what cuts need (planar
  // mode with heights). From here on `t` tags its slots with the contractions that made them.
  HierarchyRecorder(Triangulation& t, ReallocArray<uint32_t> inputIndices, const SurfaceRepairs& repairs,
                    bool measureCuts);

  void recordContraction(const ContractionReport& report) override;
  // Whether the log reached its 4 GiB limit (the build cannot go on).
  bool logFull() const { return logFull_; }

  int levelCount() const { return static_cast<int>(parts_.levelVertices.size()); }
  // A round made the next level: `t` as it is now. `maxError` is the level's error as the rounds
  // carried it; without carried errors none is given.
  void endLevel(RoundStats stats, uint32_t vertexCount);
  void endLevel(RoundStats stats, uint32_t vertexCount, double maxError);
  double levelError(int level) const { return parts_.levelErrors[level]; }

  // The coarsest level is `t` as it is now. `errorsCarried`: the levels' errors were given to
  // endLevel() (else they are measured when first asked); `coarsestError(slot)`, when cuts are
  // measured, is each live triangle's carried error (null: 0).
  Hierarchy finish(bool errorsCarried, bool supportsCuts, const std::function<float(uint32_t)>& coarsestError,
                   double buildMs);

 private:
  Triangulation& t_;
  HierarchyParts parts_;
  bool measureCuts_;
  bool logFull_ = false;
  std::vector<uint32_t> makers_;  // scratch
};

}  // namespace rlod
