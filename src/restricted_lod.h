// restricted-lod's public C++ interface: what a program that links the core calls. Everything
// else under src/ is internal (src/restricted_lod_internal.h gathers what the wasm bindings, the
// benchmarks and the fuzz targets use beyond this).
//
//   rlod::Hierarchy h;
//   rlod::Status s = rlod::buildHierarchy(rlod::HierarchyInput::fromBuffers(xyz, n, 3, indices, t), {}, h);
//   std::vector<uint32_t> level;
//   if (s.ok) h.level(h.levelCount() - 1, level);
//
// The calls, and what each needs of its caller:
//
// - Options (base/options.h): every option with its default and range; checkOptions(options) says
//   which one is out of range. A build checks them itself.
// - HierarchyInput::fromBuffers(positions, vertexCount, stride, indices, triangleCount, pinned,
//   pinnedCount, pinnedEdges, pinnedEdgeCount) (build/build_hierarchy.h): stride is 2 (x, y) or
//   3 (x, y, z), positions hold vertexCount * stride floats or doubles, indices three vertex ids
//   per triangle; pinned are vertex ids, pinnedEdges pairs of them. Nothing else is assumed of the
//   buffers: buildHierarchy checks ids, triangles, planarity and pins itself.
// - buildHierarchy(input, options, out, progress) (build/build_hierarchy.h): Status ok, or an error
//   naming the offending item, with `out` left empty; progress(round, vertexCount) returning false
//   cancels (the Status is then cancelled). Planar mode needs a triangulated disk; anything else builds in
//   surface mode under mode 'auto'.
// - Hierarchy (hierarchy/hierarchy.h): levelCount(); level(i, indices), levelVertexCount(i),
//   levelTriangleCount(i) and levelMaxErrors()[i] for 0 <= i < levelCount(); levelForError(e),
//   levelForTriangles(n); locate(x, y, i, corners) on planar hierarchies only (isSurface() false).
// - Cuts (hierarchy/cuts.h): extractCut(h, criterion, out) and IncrementalCut need a planar
//   hierarchy built under priority kError from positions with heights (h.supportsCuts()).
//
// docs/API.md describes the same interface as JavaScript sees it; docs/DESIGN.md how it works.
#pragma once
#include "base/options.h"           // Options and their defaults
#include "base/status.h"            // Status: ok, or what is wrong
#include "build/build_hierarchy.h"  // buildHierarchy, HierarchyInput, Progress
#include "hierarchy/cuts.h"         // extractCut, IncrementalCut, CutCriterion
#include "hierarchy/hierarchy.h"    // Hierarchy: levels, errors, locate

namespace rlod {

// The library's version, the package's (package.json).
inline constexpr const char* kVersion = "0.1.0";

}  // namespace rlod
