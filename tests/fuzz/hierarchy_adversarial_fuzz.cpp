// libFuzzer target: whole hierarchies of adversarial generated triangulations (fuzz_meshes.h: the
// paper's Figure 5 hexagons and k-step pinwheels wrapped in rings, near-collinear points, high-degree
// stars, random flips and insertions, coordinates near 1e30 and 1e-30), in float or double, with pins,
// pinned edges and an option mix from the bytes. Every level is checked by the independent
// validator, and level(), locate(), extractCut() and IncrementalCut by fuzz_common.h.
//
// Input layout: the mesh bytes (generateMesh), a byte for float coordinates, pin and pinned-edge
// strides, the options (readOptions), then locate queries and cut parameters.
#include <cstdint>
#include <vector>

#include "fuzz_common.h"
#include "fuzz_meshes.h"

using namespace rlod;
using rlod::fuzz::Bytes;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in(data, size);
  fuzz::Mesh m = fuzz::generateMesh(in);
  const uint8_t mode = in.byte();
  const uint32_t pinEvery = in.byte(), edgeEvery = in.byte();
  const Options options = fuzz::readOptions(in);
  if (m.triangleCount() == 0) return 0;

  fuzz::Expected e;
  e.keepBoundary = options.keepBoundary;
  e.level0 = m.indices;
  if (pinEvery)
    for (uint32_t v = pinEvery % 7; v < m.vertexCount(); v += pinEvery) e.pinned.push_back(v);
  if (edgeEvery)
    for (uint32_t t = edgeEvery % 5; t < m.triangleCount(); t += edgeEvery) {
      e.pinnedEdges.push_back(m.indices[3 * t + t % 3]);
      e.pinnedEdges.push_back(m.indices[3 * t + (t + 1) % 3]);
    }
  HierarchyInput input;
  if (mode & 1) {
    std::vector<float> xy(m.xy.begin(), m.xy.end()), z(m.z.begin(), m.z.end());
    e.xy.assign(xy.begin(), xy.end());  // what the build sees: the rounded floats
    input.coordinates = Coordinates::fromFloats(xy, (mode & 2) ? std::vector<float>() : z);
  } else {
    e.xy = m.xy;
    input.coordinates = Coordinates::fromDoubles(m.xy, (mode & 2) ? std::vector<double>() : m.z);
  }
  input.indices = ReallocArray<uint32_t>::copyOf(m.indices.data(), m.indices.size());
  input.pinned = e.pinned;
  input.pinnedEdges = e.pinnedEdges;

  // Cancel the build at a round from the bytes (0: never): a cancelled build must leave nothing.
  const int cancelAt = (mode & 4) ? 1 + (mode >> 4) : 0;
  Progress progress;
  if (cancelAt) progress = [&](int round, uint32_t) { return round < cancelAt; };
  Hierarchy h;
  const Status status = buildHierarchy(std::move(input), options, h, progress);
  if (!status.ok) {
    FUZZ_CHECK(h.levelCount() == 0, "a failed build left levels behind: " + status.message);
    return 0;
  }
  if (h.isSurface()) return fuzz::checkSurfaceHierarchy(h, e), 0;
  std::vector<uint32_t> level0;
  h.level(0, level0);
  FUZZ_CHECK(level0.size() == e.level0.size(), "level 0 has the wrong size");
  e.level0 = level0;
  if (options.maxLevels != Options::kUnlimited)
    FUZZ_CHECK(static_cast<uint32_t>(h.levelCount()) <= options.maxLevels, "more levels than maxLevels");
  fuzz::checkHierarchy(h, e, in);
  return 0;
}
