// restricted-lod's public C++ interface: everything the wasm bindings, the native benchmarks and
// the fuzz targets use, and all a program that links the core needs.
//
//   rlod::Hierarchy h;
//   rlod::Status s = rlod::buildHierarchy(rlod::HierarchyInput::fromBuffers(xyz, n, 3, indices, t), {}, h);
//   std::vector<uint32_t> level;
//   h.level(h.levelCount() - 1, level);
//
// docs/API.md describes the same interface as JavaScript sees it; docs/DESIGN.md how it works.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "async_build.h"      // AsyncBuild: the coordinator of a build in workers
#include "build_hierarchy.h"  // buildHierarchy, HierarchyInput, Progress; Options, Hierarchy, Status
#include "contraction.h"      // Contractor: one vertex's smallest-k plan, and carrying it out
#include "cuts.h"             // extractCut, IncrementalCut: cuts for an error bound or a view
#include "predicates.h"       // orient2d: the exact orientation predicate every decision uses
#include "region_session.h"   // RegionSession: one region of a build in workers
#include "region_wire.h"      // regions and their parts as bytes, between instances
#include "round_mode.h"       // Contraction
#include "simple_polygon.h"   // findSelfIntersection: the exact test that a polygon is simple
#include "triangulation.h"    // Triangulation: the mesh, its checks and step-by-step edits

namespace rlod {

class PlanarMode;
template <typename Mode>
class Rounds;

// Consecutive rounds of independent contractions on one planar triangulation outside a build (the
// JavaScript Triangulation.round()): what a round learns of its candidates is kept for the next
// while the options stay the same.
class TriangulationRounds {
 public:
  explicit TriangulationRounds(Triangulation& t);
  ~TriangulationRounds();
  TriangulationRounds(const TriangulationRounds&) = delete;
  TriangulationRounds& operator=(const TriangulationRounds&) = delete;

  // Chooses an independent set of candidates (the options' maxDegree, maxSteps, keepBoundary,
  // priority, roundFraction, minVertices) without changing the triangulation; `chosen` (when given)
  // lists them.
  uint32_t select(const Options& options, std::vector<uint32_t>* chosen = nullptr);
  // Contracts the vertices the last select() chose.
  void contract(std::vector<Contraction>& done);
  // Under priority kError with heights: the current level's largest vertical error.
  double levelMaxError() const;
  // Triangulation::compact(), keeping the rounds' per-triangle data in step.
  void compact();

 private:
  std::unique_ptr<Rounds<PlanarMode>> rounds_;
  std::vector<uint32_t> steps_;
};

}  // namespace rlod
