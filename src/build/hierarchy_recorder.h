// Records the rounds of one instance into a HierarchyAssembler (hierarchy_assembler.h): the makers
// of a contraction's star come from the triangulation's slot tags, and its new triangles are tagged
// with its number.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "hierarchy/hierarchy_assembler.h"
#include "mesh/triangulation.h"
#include "rounds/round_mode.h"

namespace rlod {

class HierarchyRecorder : public ContractionRecorder {
 public:
  // `t` is the triangulation the rounds run on; its slot tags name the contraction that made each
  // triangle (0: the input), which enableSlotTags() gives every slot to begin with.
  HierarchyRecorder(Triangulation& t, HierarchyAssembler& assembler) : t_(t), assembler_(assembler) {}

  void recordContraction(const ContractionReport& report) override;

  // A round made the next level, `t` as it is now.
  void endLevel(RoundStats stats, uint32_t vertexCount) {
    assembler_.endLevel(std::move(stats), vertexCount, t_.triangleCount());
  }
  void endLevel(RoundStats stats, uint32_t vertexCount, double maxError) {
    assembler_.endLevel(std::move(stats), vertexCount, t_.triangleCount(), maxError);
  }

  // The coarsest level is `t` as it is now; `coarsestError(slot)` (when given) is each live
  // triangle's carried error, for cuts. Takes the triangulation's coordinates.
  Hierarchy finish(bool errorsCarried, bool supportsCuts, const std::function<float(uint32_t)>& coarsestError,
                   double buildMs);

 private:
  Triangulation& t_;
  HierarchyAssembler& assembler_;
  std::vector<uint32_t> makers_;  // scratch
};

}  // namespace rlod
