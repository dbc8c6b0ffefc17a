#include "hierarchy/hierarchy_assembler.h"

#include <algorithm>

namespace rlod {

HierarchyAssembler::HierarchyAssembler(const Triangulation& t, ReallocArray<uint32_t> inputIndices,
                                       const SurfaceRepairs& repairs, bool measureCuts)
    : measureCuts_(measureCuts) {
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
}

uint32_t HierarchyAssembler::appendRecord(const Coordinates& xyz, uint32_t center, bool closed,
                                          const std::vector<uint32_t>& link, const std::vector<uint32_t>& makers,
                                          const float* starErrors, double error) {
  const uint32_t c = parts_.log.append(center, closed, link, makers.data(), starErrors);
  if (c == 0) logFull_ = true;
  parts_.nodes += link.size() - 2;  // a star of L link vertices becomes L - 2 triangles
  if (measureCuts_ && starErrors) parts_.cuts.record(xyz, center, link, error, makers);
  return c;
}

void HierarchyAssembler::endLevel(RoundStats stats, uint32_t vertexCount, uint32_t triangleCount) {
  parts_.rounds.push_back(std::move(stats));
  parts_.madeBy.push_back(parts_.log.size());
  parts_.levelVertices.push_back(vertexCount);
  parts_.levelTriangles.push_back(triangleCount);
}

void HierarchyAssembler::endLevel(RoundStats stats, uint32_t vertexCount, uint32_t triangleCount, double maxError) {
  endLevel(std::move(stats), vertexCount, triangleCount);
  parts_.levelErrors.push_back(maxError);
}

Hierarchy HierarchyAssembler::finish(Coordinates coordinates, std::vector<uint32_t> coarsestCorners,
                                     std::vector<uint32_t> coarsestMakers, const std::vector<float>& coarsestErrors,
                                     bool errorsCarried, bool supportsCuts, double buildMs) {
  parts_.coarsestCorners = std::move(coarsestCorners);
  parts_.coarsestMakers = std::move(coarsestMakers);
  if (measureCuts_)
    for (size_t t = 0; t < parts_.coarsestMakers.size(); ++t)
      parts_.cuts.keepCoarsest(t < coarsestErrors.size() ? coarsestErrors[t] : 0.0f);
  if (!errorsCarried) parts_.levelErrors.clear();
  parts_.supportsCuts = supportsCuts;
  parts_.coordinates = std::move(coordinates);
  parts_.buildMs = buildMs;
  return Hierarchy(std::move(parts_));
}

}  // namespace rlod
