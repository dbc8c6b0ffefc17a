// The library's entry point: from a mesh and its pins to a level-of-detail hierarchy.
//
//   rlod::Hierarchy h;
//   rlod::Status s = rlod::buildHierarchy(rlod::HierarchyInput::fromBuffers(...), rlod::Options{}, h);
//
// The input is taken by value: the hierarchy keeps the coordinates and the index buffer (level 0
// reads it), so a caller that moves them in pays for no copy. Every option and its default is in
// options.h.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "base/coordinates.h"
#include "base/options.h"
#include "base/realloc_array.h"
#include "base/status.h"
#include "hierarchy/hierarchy.h"

namespace rlod {

// Called after each round with the round's number (1, 2, ...) and the new level's vertex count;
// returning false cancels the build.
using Progress = std::function<bool(int round, uint32_t vertexCount)>;

struct HierarchyInput {
  Coordinates coordinates;            // x, y and optional heights z, in the caller's precision
  ReallocArray<uint32_t> indices;     // three vertex ids per triangle (a malloc'd block: see adopt())
  std::vector<uint32_t> pinned;       // vertex ids present in every level
  std::vector<uint32_t> pinnedEdges;  // pairs of vertex ids: existing edges present in every level

  // Copies caller-owned buffers: `stride` values per vertex (2: x, y; 3: x, y, z), float or double.
  template <typename T>
  static HierarchyInput fromBuffers(const T* positions, uint32_t vertexCount, int stride, const uint32_t* indices,
                                    uint32_t triangleCount, const uint32_t* pinned = nullptr, uint32_t pinnedCount = 0,
                                    const uint32_t* pinnedEdges = nullptr, uint32_t pinnedEdgeCount = 0) {
    HierarchyInput in;
    in.coordinates = Coordinates::fromInterleaved(positions, vertexCount, stride);
    in.indices = ReallocArray<uint32_t>::copyOf(indices, 3 * static_cast<size_t>(triangleCount));
    if (pinnedCount) in.pinned.assign(pinned, pinned + pinnedCount);
    if (pinnedEdgeCount) in.pinnedEdges.assign(pinnedEdges, pinnedEdges + 2 * static_cast<size_t>(pinnedEdgeCount));
    return in;
  }
};

// Builds the hierarchy into `out`. Bad input or options give an error naming the offending item (an
// index out of range, a zero-area triangle, a hole, a pinned edge that is not an edge, an option out
// of its range, ...) and leave `out` empty; so does a cancelled build (Status::cancelled).
Status buildHierarchy(HierarchyInput input, const Options& options, Hierarchy& out, const Progress& progress = {});

class Triangulation;
struct SurfaceRepairs;
// The first step of a build: the options checked, the input triangulated (planar, or surface in
// mode 'surface' or when 'auto' finds no planar triangulation) and pinned. The pins are freed.
Status triangulateInput(HierarchyInput& input, const Options& options, Triangulation& t, SurfaceRepairs& repairs);

}  // namespace rlod
