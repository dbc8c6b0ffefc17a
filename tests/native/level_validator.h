// An independent validator for the levels the library produces, written for the tests only (it does
// not use Triangulation): exact orientation, edge manifoldness, one component, a disk (Euler), a
// simple boundary with the same corners as level 0 (the same vertex cycle with keepBoundary), the
// same area, a vertex set nested in the previous level's, every pinned vertex and edge present.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "restricted_lod_internal.h"

namespace rlod::testing {

struct LevelCheck {
  const std::vector<double>* xy;
  const std::vector<uint32_t>* level0;
  std::vector<uint32_t> pinned;
  std::vector<uint32_t> pinnedEdges;
  bool keepBoundary = false;
};

namespace detail {

inline int orient(const std::vector<double>& xy, uint32_t a, uint32_t b, uint32_t c) {
  const double d = orient2d(xy[2 * a], xy[2 * a + 1], xy[2 * b], xy[2 * b + 1], xy[2 * c], xy[2 * c + 1]);
  return (d > 0) - (d < 0);
}

// Boundary loop (vertex cycle) of a triangle list, or empty with a message.
inline std::vector<uint32_t> boundaryLoop(const std::vector<uint32_t>& tris, std::string& error) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (size_t t = 0; t < tris.size(); t += 3)
    for (int i = 0; i < 3; ++i) {
      const auto key = std::make_pair(tris[t + i], tris[t + (i + 1) % 3]);
      if (++directed[key] > 1) {
        error = "directed edge (" + std::to_string(key.first) + ", " + std::to_string(key.second) + ") repeated";
        return {};
      }
    }
  std::map<uint32_t, uint32_t> nextOnBoundary;
  size_t boundaryEdges = 0;
  for (const auto& [edge, count] : directed) {
    if (directed.count({edge.second, edge.first})) continue;
    ++boundaryEdges;
    if (nextOnBoundary.count(edge.first)) {
      error = "vertex " + std::to_string(edge.first) + " is on the boundary twice";
      return {};
    }
    nextOnBoundary[edge.first] = edge.second;
  }
  if (nextOnBoundary.empty()) {
    error = "no boundary";
    return {};
  }
  std::vector<uint32_t> loop;
  uint32_t v = nextOnBoundary.begin()->first;
  do {
    loop.push_back(v);
    auto it = nextOnBoundary.find(v);
    if (it == nextOnBoundary.end()) {
      error = "boundary is not closed";
      return {};
    }
    v = it->second;
  } while (v != loop.front() && loop.size() <= boundaryEdges);
  if (loop.size() != boundaryEdges) {
    error = "more than one boundary loop";
    return {};
  }
  return loop;
}

inline std::vector<uint32_t> corners(const std::vector<double>& xy, const std::vector<uint32_t>& loop) {
  std::vector<uint32_t> out;
  const size_t n = loop.size();
  for (size_t i = 0; i < n; ++i)
    if (orient(xy, loop[(i + n - 1) % n], loop[i], loop[(i + 1) % n]) != 0) out.push_back(loop[i]);
  return out;
}

inline bool sameCycle(std::vector<uint32_t> a, const std::vector<uint32_t>& b) {
  if (a.size() != b.size()) return false;
  if (a.empty()) return true;
  auto it = std::find(a.begin(), a.end(), b.front());
  if (it == a.end()) return false;
  std::rotate(a.begin(), it, a.end());
  return a == b;
}

inline bool onSegment(const std::vector<double>& xy, uint32_t a, uint32_t b, uint32_t p) {
  return std::min(xy[2 * a], xy[2 * b]) <= xy[2 * p] && xy[2 * p] <= std::max(xy[2 * a], xy[2 * b]) &&
         std::min(xy[2 * a + 1], xy[2 * b + 1]) <= xy[2 * p + 1] &&
         xy[2 * p + 1] <= std::max(xy[2 * a + 1], xy[2 * b + 1]);
}

inline bool segmentsMeet(const std::vector<double>& xy, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  const int o1 = orient(xy, a, b, c), o2 = orient(xy, a, b, d), o3 = orient(xy, c, d, a), o4 = orient(xy, c, d, b);
  if (o1 != o2 && o3 != o4 && o1 * o2 <= 0 && o3 * o4 <= 0) {
    if (o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0) return true;
  }
  if (o1 == 0 && onSegment(xy, a, b, c)) return true;
  if (o2 == 0 && onSegment(xy, a, b, d)) return true;
  if (o3 == 0 && onSegment(xy, c, d, a)) return true;
  if (o4 == 0 && onSegment(xy, c, d, b)) return true;
  return false;
}

// O(b^2) brute force: fine for the boundary sizes of the tests.
inline bool simplePolygon(const std::vector<double>& xy, const std::vector<uint32_t>& loop) {
  const size_t n = loop.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const uint32_t a = loop[i], b = loop[(i + 1) % n], c = loop[j], d = loop[(j + 1) % n];
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a vertex
      if (segmentsMeet(xy, a, b, c, d)) return false;
    }
  return true;
}

}  // namespace detail

// "" when `level` is valid; `previous` (may be null) is the level before it.
inline std::string validateLevel(const LevelCheck& check, const std::vector<uint32_t>& level,
                                 const std::vector<uint32_t>* previous) {
  const std::vector<double>& xy = *check.xy;
  if (level.empty() || level.size() % 3) return "empty or ragged index buffer";
  for (size_t t = 0; t < level.size(); t += 3)
    if (detail::orient(xy, level[t], level[t + 1], level[t + 2]) <= 0)
      return "triangle " + std::to_string(t / 3) + " is not strictly counter-clockwise";
  std::string error;
  const std::vector<uint32_t> loop = detail::boundaryLoop(level, error);
  if (loop.empty()) return error;
  // Euler characteristic of a disk and one component.
  std::set<uint32_t> vertices(level.begin(), level.end());
  std::set<std::pair<uint32_t, uint32_t>> edges;
  for (size_t t = 0; t < level.size(); t += 3)
    for (int i = 0; i < 3; ++i) {
      const uint32_t a = level[t + i], b = level[t + (i + 1) % 3];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  const long euler =
      static_cast<long>(vertices.size()) - static_cast<long>(edges.size()) + static_cast<long>(level.size() / 3);
  if (euler != 1) return "not a disk: Euler characteristic " + std::to_string(euler);
  std::map<uint32_t, uint32_t> parent;
  for (uint32_t v : vertices) parent[v] = v;
  std::function<uint32_t(uint32_t)> find = [&](uint32_t v) { return parent[v] == v ? v : parent[v] = find(parent[v]); };
  for (const auto& e : edges) parent[find(e.first)] = find(e.second);
  for (uint32_t v : vertices)
    if (find(v) != find(*vertices.begin())) return "more than one component";
  if (!detail::simplePolygon(xy, loop)) return "boundary is not a simple polygon";

  std::string error0;
  const std::vector<uint32_t> loop0 = detail::boundaryLoop(*check.level0, error0);
  if (check.keepBoundary) {
    if (!detail::sameCycle(loop, loop0)) return "boundary vertex cycle differs from level 0";
  } else if (!detail::sameCycle(detail::corners(xy, loop), detail::corners(xy, loop0))) {
    return "boundary corners differ from level 0";
  }
  long double area = 0, area0 = 0;
  auto twiceArea = [&](const std::vector<uint32_t>& tris) {
    long double sum = 0;
    for (size_t t = 0; t < tris.size(); t += 3) {
      const uint32_t a = tris[t], b = tris[t + 1], c = tris[t + 2];
      sum +=
          (static_cast<long double>(xy[2 * b]) - xy[2 * a]) *
              (static_cast<long double>(xy[2 * c + 1]) - xy[2 * a + 1]) -
          (static_cast<long double>(xy[2 * b + 1]) - xy[2 * a + 1]) * (static_cast<long double>(xy[2 * c]) - xy[2 * a]);
    }
    return sum;
  };
  area = twiceArea(level);
  area0 = twiceArea(*check.level0);
  if (std::fabs(static_cast<double>(area - area0)) > 1e-9 * std::fabs(static_cast<double>(area0)))
    return "area differs from level 0";

  if (previous) {
    std::set<uint32_t> before(previous->begin(), previous->end());
    for (uint32_t v : vertices)
      if (!before.count(v)) return "vertex " + std::to_string(v) + " is not in the previous level";
  }
  for (uint32_t p : check.pinned)
    if (!vertices.count(p)) return "pinned vertex " + std::to_string(p) + " is missing";
  for (size_t i = 0; i + 1 < check.pinnedEdges.size(); i += 2) {
    const uint32_t a = check.pinnedEdges[i], b = check.pinnedEdges[i + 1];
    if (!edges.count({std::min(a, b), std::max(a, b)}))
      return "pinned edge (" + std::to_string(a) + ", " + std::to_string(b) + ") is missing";
  }
  return "";
}

}  // namespace rlod::testing
