#include "build/hierarchy_recorder.h"

namespace rlod {

void HierarchyRecorder::recordContraction(const ContractionReport& report) {
  const Star& star = report.star;
  // The star's slots were reused for the new triangles, but their tags still name the old ones' makers.
  const int sectors = static_cast<int>(star.slots.size());
  makers_.resize(sectors);
  for (int j = 0; j < sectors; ++j) makers_[j] = t_.slotTag(star.slots[j]);
  const uint32_t c = assembler_.appendRecord(t_.coordinates(), star.center, star.closed, star.link, makers_,
                                             report.starErrors, report.error);
  for (int32_t slot : report.newSlots) t_.setSlotTag(slot, c);
}

Hierarchy HierarchyRecorder::finish(bool errorsCarried, bool supportsCuts,
                                    const std::function<float(uint32_t)>& coarsestError, double buildMs) {
  std::vector<uint32_t> corners, makers;
  std::vector<float> errors;
  for (uint32_t s = 0; s < t_.slotCount(); ++s) {
    if (!t_.slotAlive(s)) continue;
    for (int i = 0; i < 3; ++i) corners.push_back(t_.corner(3 * s + i));
    makers.push_back(t_.slotTag(s));
    errors.push_back(coarsestError ? coarsestError(s) : 0.0f);
  }
  return assembler_.finish(t_.takeCoordinates(), std::move(corners), std::move(makers), errors, errorsCarried,
                           supportsCuts, buildMs);
}

}  // namespace rlod
