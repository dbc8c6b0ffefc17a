// What a build in workers (docs/DESIGN.md, "Builds in workers") hands between its instances.
//
// Between rounds the mesh is its live triangles, each with the contraction that made it, and the
// removed input vertices ("points") each triangle owns with their errors (fact 5): MeshParts. A
// phase of the build cuts it into regions (partition()): a region owns a slab of triangles (cut
// across the mesh along one axis by their centroids), and also receives a halo,
// the other regions' triangles round every vertex it touches, so that each of its vertices has its
// whole star. Every vertex a halo triangle touches is locked in the region, so a contraction there
// only replaces triangles the region owns (fact 7), and the regions of a phase can run their rounds
// in separate instances at once: together they make one dependency-closed set of contractions
// (fact 6). Successive phases cut differently (`parity`), so that one phase's locked vertices are
// inside a region in the next.
//
// Vertex ids in MeshParts are the build's own: the caller's ids, then (surface mode) the copies of
// split vertices. A region numbers its vertices afresh (RegionMesh::globalOf).
#pragma once
#include <cstdint>
#include <vector>

#include "base/coordinates.h"
#include "mesh/triangulation.h"

namespace rlod {

struct MeshParts {
  std::vector<uint32_t> corners;  // three per triangle
  std::vector<uint32_t> makers;   // per triangle: the contraction that made it (0: the input)
  std::vector<uint8_t> noTwin;    // per triangle: bit e, its edge e has no twin in the mesh
  // The removed vertices, each with the triangle that owns it and its stored error there.
  std::vector<uint32_t> pointVertex, pointTriangle;
  std::vector<float> pointError;
  // Prices of live vertices from the last round (guesses for the next), where there is one.
  std::vector<uint32_t> priceVertex;
  std::vector<float> price;
  // Vertices whose boundary edges have slid off the input, with how far (Rounds::borderReach);
  // a vertex two regions share may come from both, and the larger counts.
  std::vector<uint32_t> reachVertex;
  std::vector<float> reach;

  uint32_t triangleCount() const { return static_cast<uint32_t>(makers.size()); }
  // Appends `other`, its point triangles renumbered after these triangles.
  void append(const MeshParts& other);
  void clear() { *this = MeshParts(); }
};

// A region as its instance receives it: the triangles it owns, then its halo.
struct RegionMesh {
  std::vector<uint32_t> globalOf;  // per local vertex: its id in the build
  Coordinates coordinates;         // per local vertex
  std::vector<uint8_t> locked;     // per local vertex: never moves in this region
  // Local ids from callerCount on are copies of split vertices; callerOf names each one's local
  // caller vertex (surface mode).
  uint32_t callerCount = 0;
  std::vector<uint32_t> callerOf;
  std::vector<uint32_t> corners;  // local ids, three per triangle
  std::vector<uint32_t> makers;   // per triangle
  std::vector<uint8_t> noTwin;    // per triangle
  uint32_t ownedTriangles = 0;    // triangles [0, ownedTriangles) are the region's; the rest its halo
  std::vector<uint32_t> pointVertex, pointTriangle;  // local vertex, owned triangle
  std::vector<float> pointError;
  std::vector<float> price;  // per local vertex, -1 where there is none
  std::vector<float> reach;  // per local vertex, or empty where none has any
};

// What the whole build knows of its vertices (the main instance keeps it for every phase).
struct BuildVertices {
  const Coordinates* coordinates;
  const std::vector<uint8_t>* locked;  // per vertex: pinned, an end of a pinned or cut edge, ...
  uint32_t callerVertexCount;
  const std::vector<uint32_t>* copySources;  // per copy (id callerVertexCount + i): its caller vertex
  bool surface;
};

// The parts of a triangulation as it stands (no points: the input, before any round).
MeshParts partsOf(const Triangulation& t);

// Cuts `parts` into `regionCount` slabs of about the same work (triangles and their points) across
// the mesh's widest extent (`parity` 0) or its second widest (1), so that the cuts of one phase run
// across the regions of the next.
// `sharedVertices`: how many vertices the cut shares between regions (locked in each) beyond those
// the build locks anyway.
std::vector<RegionMesh> partition(const MeshParts& parts, const BuildVertices& vertices, int regionCount, int parity,
                                  uint32_t& sharedVertices);

}  // namespace rlod
