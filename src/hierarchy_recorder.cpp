#include "hierarchy_recorder.h"

#include <algorithm>

namespace rlod {

HierarchyRecorder::HierarchyRecorder(Triangulation& t, ReallocArray<uint32_t> inputIndices,
                                     const SurfaceRepairs& repairs, bool measureCuts)
    : t_(t), measureCuts_(measureCuts) {
  if (measureCuts) parts_.cuts = CutBounds(t);
  parts_.inputIndices = std::move(inputIndices);
  parts_.flippedInput = t.flippedInput();
  parts_.surface = t.isSurface();
  parts_.repairs = repairs;
  parts_.callerVertexCount = t.callerVertexCount();
  parts_.copySources = t.copySources();
  parts_.madeBy.assign(1, 0);
  parts_.nodes = t.triangleCount();
  // Level 0 is the caller's buffer as given (in surface mode with any triangles the build left out).
  uint32_t inputVertices = t.vertexCount();
  if (t.isSurface()) {
    std::vector<uint8_t> used(t.callerVertexCount(), 0);
    for (size_t i = 0; i < parts_.inputIndices.size(); ++i) used[parts_.inputIndices[i]] = 1;
    inputVertices = static_cast<uint32_t>(std::count(used.begin(), used.end(), 1));
  }
  parts_.levelVertices.assign(1, inputVertices);
  parts_.levelTriangles.assign(1, static_cast<uint32_t>(parts_.inputIndices.size() / 3));
  parts_.levelErrors.assign(1, 0.0);
  t.enableSlotTags();  // every input triangle: made by "contraction 0"
}

void HierarchyRecorder::recordContraction(const ContractionReport& report) {
  const Star& star = report.star;
  // The star's slots were reused for the new triangles, but their tags still name the old ones' makers.
  const int sectors = static_cast<int>(star.slots.size());
  makers_.resize(sectors);
  for (int j = 0; j < sectors; ++j) makers_[j] = t_.slotTag(star.slots[j]);
  const uint32_t c = parts_.log.append(star.center, star.closed, star.link, makers_.data(), report.starErrors);
  if (c == 0) logFull_ = true;
  for (int32_t slot : report.newSlots) t_.setSlotTag(slot, c);
  parts_.nodes += report.newSlots.size();
  if (measureCuts_ && report.starErrors) parts_.cuts.record(t_.coordinates(), star, report.error, makers_);
}

void HierarchyRecorder::endLevel(RoundStats stats, uint32_t vertexCount) {
  parts_.rounds.push_back(std::move(stats));
  parts_.madeBy.push_back(parts_.log.size());
  parts_.levelVertices.push_back(vertexCount);
  parts_.levelTriangles.push_back(t_.triangleCount());
}

void HierarchyRecorder::endLevel(RoundStats stats, uint32_t vertexCount, double maxError) {
  endLevel(std::move(stats), vertexCount);
  parts_.levelErrors.push_back(maxError);
}

Hierarchy HierarchyRecorder::finish(bool errorsCarried, bool supportsCuts,
                                    const std::function<float(uint32_t)>& coarsestError, double buildMs) {
  for (uint32_t s = 0; s < t_.slotCount(); ++s) {
    if (!t_.slotAlive(s)) continue;
    for (int i = 0; i < 3; ++i) parts_.coarsestCorners.push_back(t_.corner(3 * s + i));
    parts_.coarsestMakers.push_back(t_.slotTag(s));
    if (measureCuts_) parts_.cuts.keepCoarsest(coarsestError ? coarsestError(s) : 0.0f);
  }
  if (!errorsCarried) parts_.levelErrors.clear();
  parts_.supportsCuts = supportsCuts;
  parts_.coordinates = t_.takeCoordinates();
  parts_.buildMs = buildMs;
  return Hierarchy(std::move(parts_));
}

}  // namespace rlod
