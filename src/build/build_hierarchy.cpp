// The build's policy: checks the input and options, builds the triangulation (planar or surface),
// and runs rounds (rounds.h) within the depth budget until a stop rule holds, handing every
// contraction and level to the recorder (hierarchy_recorder.h).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "build/build_hierarchy.h"
#include "build/build_policy.h"
#include "build/hierarchy_recorder.h"
#include "build/round_loop.h"
#include "hierarchy/hierarchy_assembler.h"
#include "mesh/triangulation.h"
#include "rounds/planar_mode.h"
#include "rounds/rounds.h"
#include "rounds/surface_mode.h"

namespace rlod {

namespace {}  // namespace

Status triangulateInput(HierarchyInput& input, const Options& options, Triangulation& t, SurfaceRepairs& repairs) {
  Status status = checkOptions(options);
  if (!status.ok) return status;
  const uint32_t triangles = static_cast<uint32_t>(input.indices.size() / 3);
  if (options.mode == Mode::kSurface) {
    status = t.buildSurface(std::move(input.coordinates), input.indices.data(), triangles, repairs);
  } else {
    status = t.tryBuild(input.coordinates, input.indices.data(), triangles);
    // 'auto': what is not a planar triangulation in x, y is taken as a surface in space.
    if (!status.ok && options.mode == Mode::kAuto && input.coordinates.hasHeights())
      status = t.buildSurface(std::move(input.coordinates), input.indices.data(), triangles, repairs);
  }
  if (status.ok) status = t.pin(input.pinned.data(), input.pinned.size());
  if (status.ok) status = t.pinEdges(input.pinnedEdges.data(), input.pinnedEdges.size() / 2);
  // The triangulation has its own copy of the pins; these go before the rounds reach their peak.
  std::vector<uint32_t>().swap(input.pinned);
  std::vector<uint32_t>().swap(input.pinnedEdges);
  return status;
}

Status buildHierarchy(HierarchyInput input, const Options& options, Hierarchy& out, const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  out.clear();
  Triangulation t;
  SurfaceRepairs repairs;
  Status status = triangulateInput(input, options, t, repairs);
  if (!status.ok) return status;
  const bool planarWithHeights = !t.isSurface() && t.coordinates().hasHeights();
  HierarchyAssembler assembler(t, std::move(input.indices), repairs, planarWithHeights);
  t.enableSlotTags();  // every input triangle: made by "contraction 0"
  const BuildPolicy policy(t, options);
  if (t.isSurface()) {
    Rounds<SurfaceMode> rounds(t, options);
    return roundsToHierarchy(t, rounds, policy, assembler, planarWithHeights, progress, start, out);
  }
  Rounds<PlanarMode> rounds(t, options);
  return roundsToHierarchy(t, rounds, policy, assembler, planarWithHeights, progress, start, out);
}

}  // namespace rlod
