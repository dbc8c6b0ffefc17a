// An independent validator for surface-mode levels, written for the tests only (it does not use
// Triangulation): it counts, on the caller's vertex ids, every defect a level could add -- edges in
// more than two triangles or in two with the same direction, vertices whose triangles form more
// than one fan, duplicate and zero-area triangles -- and the invariants it must keep: Euler
// characteristic, boundary loops, components, those of the distinct triangles (a further copy of a
// triangle adds no surface, so a level may keep it or leave it out). A level passes when it has no defect of any kind
// beyond the input's count of that kind, the same invariants, only input vertices, and every pin.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "restricted_lod_internal.h"

namespace rlod::testing {

struct SurfaceSummary {
  uint64_t nonManifoldEdges = 0, nonManifoldVertices = 0, duplicateTriangles = 0, zeroAreaTriangles = 0;
  int64_t euler = 0;
  uint64_t boundaryLoops = 0, components = 0;
};

namespace surface_detail {

inline bool collinear(const std::vector<double>& p, uint32_t a, uint32_t b, uint32_t c) {
  auto o = [&](int i, int j) {
    return orient2d(p[3 * a + i], p[3 * a + j], p[3 * b + i], p[3 * b + j], p[3 * c + i], p[3 * c + j]);
  };
  return o(0, 1) == 0 && o(1, 2) == 0 && o(2, 0) == 0;
}

struct UnionFind {
  std::vector<uint32_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  }
  void join(uint32_t a, uint32_t b) { parent[find(a)] = find(b); }
};

}  // namespace surface_detail

// `positions`: x, y, z per vertex. Triangles naming a vertex twice are left out (they have no area,
// edges or orientation of their own).
inline SurfaceSummary summarizeSurface(const std::vector<double>& positions, const std::vector<uint32_t>& indices) {
  using namespace surface_detail;
  SurfaceSummary s;
  const size_t n = positions.size() / 3;
  std::vector<std::array<uint32_t, 3>> triangles;
  for (size_t t = 0; 3 * t < indices.size(); ++t) {
    const uint32_t a = indices[3 * t], b = indices[3 * t + 1], c = indices[3 * t + 2];
    if (a != b && b != c && a != c) triangles.push_back({a, b, c});
  }
  // Edges: per undirected edge, its directed uses.
  struct Use {
    uint32_t triangle;
    bool forward;  // a < b
    bool repeat;   // a further copy of an earlier triangle
  };
  std::map<std::pair<uint32_t, uint32_t>, std::vector<Use>> edges;
  std::set<std::array<uint32_t, 3>> seen;
  std::vector<uint8_t> used(n, 0);
  for (uint32_t t = 0; t < triangles.size(); ++t) {
    const auto& q = triangles[t];
    std::array<uint32_t, 3> sorted = q;
    std::sort(sorted.begin(), sorted.end());
    const bool repeat = !seen.insert(sorted).second;
    if (repeat) ++s.duplicateTriangles;
    if (collinear(positions, q[0], q[1], q[2])) ++s.zeroAreaTriangles;
    for (int i = 0; i < 3; ++i) {
      const uint32_t a = q[i], b = q[(i + 1) % 3];
      used[a] = 1;
      edges[{std::min(a, b), std::max(a, b)}].push_back({t, a < b, repeat});
    }
  }
  // Manifold edges join the fans of their endpoints; boundary edges make the boundary graph.
  UnionFind corners(3 * triangles.size());  // corner 3t + i: triangle t at its vertex q[i]
  auto cornerOf = [&](uint32_t t, uint32_t v) {
    for (int i = 0; i < 3; ++i)
      if (triangles[t][i] == v) return 3 * t + i;
    return 3 * t;
  };
  UnionFind boundary(n), parts(n);
  std::vector<uint8_t> onBoundary(n, 0);
  for (const auto& [edge, uses] : edges) {
    const auto [a, b] = edge;
    parts.join(a, b);
    if (std::count_if(uses.begin(), uses.end(), [](const Use& u) { return !u.repeat; }) == 1) {
      boundary.join(a, b);
      onBoundary[a] = onBoundary[b] = 1;
    }
    if (uses.size() == 2 && uses[0].forward != uses[1].forward) {
      for (uint32_t v : {a, b}) corners.join(cornerOf(uses[0].triangle, v), cornerOf(uses[1].triangle, v));
    } else if (uses.size() > 1) {
      ++s.nonManifoldEdges;
    }
  }
  // A vertex is manifold when its corners form one fan.
  std::vector<uint32_t> fanOf(n, UINT32_MAX);
  std::vector<uint8_t> counted(n, 0);
  for (uint32_t t = 0; t < triangles.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      const uint32_t v = triangles[t][i], fan = corners.find(3 * t + i);
      if (fanOf[v] == UINT32_MAX)
        fanOf[v] = fan;
      else if (fanOf[v] != fan && !counted[v]) {
        counted[v] = 1;
        ++s.nonManifoldVertices;
      }
    }
  uint64_t vertices = 0;
  std::set<uint32_t> loops, components;
  for (uint32_t v = 0; v < n; ++v) {
    if (!used[v]) continue;
    ++vertices;
    components.insert(parts.find(v));
    if (onBoundary[v]) loops.insert(boundary.find(v));
  }
  s.euler = static_cast<int64_t>(vertices) - static_cast<int64_t>(edges.size()) + static_cast<int64_t>(seen.size());
  s.boundaryLoops = loops.size();
  s.components = components.size();
  return s;
}

// "" when `level` is valid against the input summarized in `inputSummary` (see the top of this
// file), else what is wrong.
inline std::string checkSurfaceLevel(const std::vector<double>& positions, const SurfaceSummary& inputSummary,
                                     const std::vector<uint32_t>& level, const std::vector<uint32_t>& pinned = {},
                                     const std::vector<uint32_t>& pinnedEdges = {}) {
  const size_t n = positions.size() / 3;
  for (uint32_t v : level)
    if (v >= n) return "vertex " + std::to_string(v) + " is not an input vertex";
  const SurfaceSummary s = summarizeSurface(positions, level);
  const SurfaceSummary& in = inputSummary;
  auto more = [](const char* what, uint64_t got, uint64_t had) {
    return std::string(what) + ": " + std::to_string(got) + " (the input has " + std::to_string(had) + ")";
  };
  if (s.nonManifoldEdges > in.nonManifoldEdges)
    return more("non-manifold edges", s.nonManifoldEdges, in.nonManifoldEdges);
  if (s.nonManifoldVertices > in.nonManifoldVertices)
    return more("non-manifold vertices", s.nonManifoldVertices, in.nonManifoldVertices);
  if (s.duplicateTriangles > in.duplicateTriangles)
    return more("duplicate triangles", s.duplicateTriangles, in.duplicateTriangles);
  if (s.zeroAreaTriangles > in.zeroAreaTriangles)
    return more("zero-area triangles", s.zeroAreaTriangles, in.zeroAreaTriangles);
  if (s.euler != in.euler)
    return "Euler characteristic " + std::to_string(s.euler) + " (the input's is " + std::to_string(in.euler) + ")";
  if (s.boundaryLoops != in.boundaryLoops) return more("boundary loops", s.boundaryLoops, in.boundaryLoops);
  if (s.components != in.components) return more("components", s.components, in.components);
  std::set<uint32_t> present(level.begin(), level.end());
  for (uint32_t v : pinned)
    if (!present.count(v)) return "pinned vertex " + std::to_string(v) + " is missing";
  std::set<std::pair<uint32_t, uint32_t>> edges;
  for (size_t t = 0; 3 * t < level.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      const uint32_t a = level[3 * t + i], b = level[3 * t + (i + 1) % 3];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  for (size_t i = 0; i + 1 < pinnedEdges.size(); i += 2)
    if (!edges.count({std::min(pinnedEdges[i], pinnedEdges[i + 1]), std::max(pinnedEdges[i], pinnedEdges[i + 1])}))
      return "pinned edge (" + std::to_string(pinnedEdges[i]) + ", " + std::to_string(pinnedEdges[i + 1]) +
             ") is missing";
  return "";
}

}  // namespace rlod::testing
