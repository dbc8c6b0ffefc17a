// What Triangulation::buildSurface() found and worked round in a surface mesh: counts that the
// hierarchy keeps for its stats, on their own so that the hierarchy needs no more of the mesh.
#pragma once
#include <cstdint>

namespace rlod {

// What buildSurface() found and worked round in the input.
struct SurfaceRepairs {
  uint32_t droppedTriangles = 0;   // triangles naming one vertex twice (left out of every level > 0)
  uint32_t repeatedTriangles = 0;  // further copies on a triangle's corners (left out of every level > 0)
  uint32_t zeroAreaTriangles = 0;  // exactly collinear corners (kept; their corners never move)
  uint32_t cutEdges = 0;           // non-manifold or inconsistently oriented edges (kept; never change)
  uint32_t splitVertices = 0;      // caller vertices with more than one fan (one id per fan)
};

}  // namespace rlod
