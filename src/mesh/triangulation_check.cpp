// Deciding that a state is a planar triangulation of a disk, exactly.
//
// Why these checks suffice: when every triangle is strictly counter-clockwise, the surface is an
// edge- and vertex-manifold disk, and its one boundary loop is a simple polygon, the winding number of
// the boundary is 1 inside it and 0 outside, and each point is covered by exactly as many triangles as
// that winding number. So no two triangles overlap: the triangulation is planar. A fan that winds past
// 360 degrees passes every local test and is caught by the boundary test.
#include <string>

#include "geometry/predicates.h"
#include "geometry/simple_polygon.h"
#include "mesh/triangulation.h"

namespace rlod {

namespace {
std::string vertexName(uint32_t v) { return "vertex " + std::to_string(v); }
}  // namespace

Status Triangulation::checkTopology() const {
  const uint32_t slots = slotCount();
  // One component: a flood fill over triangle neighbours.
  std::vector<uint8_t> seen(slots, 0);
  uint32_t firstSlot = slots;
  for (uint32_t s = 0; s < slots && firstSlot == slots; ++s)
    if (slotAlive(s)) firstSlot = s;
  if (firstSlot == slots) return Status::error("the mesh has no triangles");
  std::vector<uint32_t> queue{firstSlot};
  seen[firstSlot] = 1;
  uint32_t reached = 0;
  while (!queue.empty()) {
    const uint32_t s = queue.back();
    queue.pop_back();
    ++reached;
    for (int i = 0; i < 3; ++i) {
      const int32_t o = twin_[3 * s + i];
      if (o >= 0 && !seen[o / 3]) {
        seen[o / 3] = 1;
        queue.push_back(static_cast<uint32_t>(o / 3));
      }
    }
  }
  if (reached != aliveTriangles_) {
    uint32_t other = 0;
    for (uint32_t s = 0; s < slots; ++s)
      if (slotAlive(s) && !seen[s]) {
        other = s;
        break;
      }
    return Status::error("the mesh has more than one component: triangle " + std::to_string(other) +
                         " is not connected to triangle " + std::to_string(firstSlot));
  }

  // Boundary loops: from a boundary half-edge a -> b the loop continues with b's boundary half-edge.
  std::vector<uint8_t> onLoop(corner_.size(), 0);
  std::vector<uint32_t> loop;
  int loops = 0;
  uint32_t boundaryHalfEdges = 0;
  uint32_t secondLoopVertex = 0;
  for (uint32_t h = 0; h < corner_.size(); ++h) {
    if (!slotAlive(h / 3) || twin_[h] >= 0) continue;
    ++boundaryHalfEdges;
    if (onLoop[h]) continue;
    ++loops;
    if (loops == 2) secondLoopVertex = corner(h);
    uint32_t e = h;
    do {
      onLoop[e] = 1;
      if (loops == 1) loop.push_back(corner(e));
      e = static_cast<uint32_t>(out_[corner(next(e))]);
    } while (e != h && !onLoop[e]);
  }
  if (loops == 0) return Status::error("the mesh has no boundary (it is closed); planar mode needs a disk");
  if (loops > 1)
    return Status::error("the mesh has a hole: " + std::to_string(loops) + " boundary loops (" +
                         vertexName(secondLoopVertex) + " is on a second loop); planar mode needs a disk");

  // Euler characteristic of a disk.
  const int64_t edges = (3 * static_cast<int64_t>(aliveTriangles_) + boundaryHalfEdges) / 2;
  const int64_t euler = static_cast<int64_t>(aliveVertices_) - edges + aliveTriangles_;
  if (euler != 1) return Status::error("the mesh is not a disk (Euler characteristic " + std::to_string(euler) + ")");

  // The sweep reads doubles: the loop's own coordinates, renumbered along it (O(boundary) memory).
  std::vector<double> loopXy(2 * loop.size());
  std::vector<uint32_t> along(loop.size());
  for (size_t i = 0; i < loop.size(); ++i) {
    loopXy[2 * i] = x(loop[i]);
    loopXy[2 * i + 1] = y(loop[i]);
    along[i] = static_cast<uint32_t>(i);
  }
  const PolygonIntersection crossing = findSelfIntersection(loopXy.data(), along.data(), along.size());
  if (crossing.found) {
    const size_t n = loop.size();
    auto edgeName = [&](size_t i) {
      return "(" + std::to_string(loop[i]) + ", " + std::to_string(loop[(i + 1) % n]) + ")";
    };
    return Status::error("the boundary is not a simple polygon: boundary edges " + edgeName(crossing.edgeA) + " and " +
                         edgeName(crossing.edgeB) + " meet");
  }
  return Status::success();
}

Status Triangulation::validate() const {
  const uint32_t vertices = inputVertexCount();
  std::vector<uint32_t> incident(vertices, 0);
  uint32_t triangles = 0;
  for (uint32_t s = 0; s < slotCount(); ++s) {
    if (!slotAlive(s)) continue;
    ++triangles;
    const uint32_t a = corner(3 * s), b = corner(3 * s + 1), c = corner(3 * s + 2);
    if (a >= vertices || b >= vertices || c >= vertices || !isAlive(a) || !isAlive(b) || !isAlive(c))
      return Status::error("triangle slot " + std::to_string(s) + " uses a removed or unknown vertex");
    if (a == b || b == c || a == c) return Status::error("triangle slot " + std::to_string(s) + " repeats a vertex");
    if (orientSign(x(a), y(a), x(b), y(b), x(c), y(c)) <= 0)
      return Status::error("triangle (" + std::to_string(a) + ", " + std::to_string(b) + ", " + std::to_string(c) +
                           ") is not strictly counter-clockwise");
    for (int i = 0; i < 3; ++i) {
      const uint32_t h = 3 * s + i;
      ++incident[corner(h)];
      const int32_t g = twin_[h];
      if (g < 0) continue;
      if (!slotAlive(static_cast<uint32_t>(g) / 3) || twin_[g] != static_cast<int32_t>(h) ||
          corner(static_cast<uint32_t>(g)) != corner(next(h)) || corner(next(static_cast<uint32_t>(g))) != corner(h))
        return Status::error("inconsistent neighbours at triangle slot " + std::to_string(s));
    }
  }
  if (triangles != aliveTriangles_) return Status::error("triangle count is out of date");

  // Each vertex: the sweep from its outgoing half-edge visits all its triangles once, with distinct
  // neighbours (a repeated neighbour would be a doubled edge).
  std::vector<uint32_t> stamp(vertices, UINT32_MAX);
  uint32_t alive = 0;
  Star s;
  for (uint32_t v = 0; v < vertices; ++v) {
    if (!isAlive(v)) {
      if (incident[v]) return Status::error(vertexName(v) + " is marked removed but still used");
      continue;
    }
    ++alive;
    const int32_t o = out_[v];
    if (!slotAlive(static_cast<uint32_t>(o) / 3) || corner(static_cast<uint32_t>(o)) != v)
      return Status::error(vertexName(v) + " has a stale outgoing half-edge");
    if ((twin_[o] < 0) != (boundary_[v] != 0)) return Status::error(vertexName(v) + " has a wrong boundary flag");
    // Guard the sweep against a broken cycle before trusting star().
    uint32_t steps = 0;
    uint32_t h = static_cast<uint32_t>(o);
    while (steps <= incident[v]) {
      ++steps;
      const int32_t t = twin_[prev(h)];
      if (t < 0 || t == o) break;
      h = static_cast<uint32_t>(t);
    }
    if (steps != incident[v])
      return Status::error(vertexName(v) + " is non-manifold: its triangles form more than one fan");
    star(v, s);
    for (uint32_t u : s.link) {
      if (stamp[u] == v) return Status::error("edge (" + std::to_string(v) + ", " + std::to_string(u) + ") is doubled");
      stamp[u] = v;
    }
  }
  if (alive != aliveVertices_) return Status::error("vertex count is out of date");
  for (uint32_t v = 0; v < vertices; ++v)
    if (isLocked(v) && !isAlive(v)) return Status::error("pinned " + vertexName(v) + " is missing");
  for (size_t i = 0; i < pinnedEdges_.size(); i += 2)
    if (findHalfEdge(pinnedEdges_[i], pinnedEdges_[i + 1]) < 0 &&
        findHalfEdge(pinnedEdges_[i + 1], pinnedEdges_[i]) < 0)
      return Status::error("pinned edge (" + std::to_string(pinnedEdges_[i]) + ", " +
                           std::to_string(pinnedEdges_[i + 1]) + ") is missing");
  return checkTopology();
}

// Pins name the caller's vertices; pinning one pins all its copies (surface mode).
Status Triangulation::pin(const uint32_t* ids, size_t count) {
  for (size_t i = 0; i < count; ++i) {
    if (ids[i] >= callerVertexCount())
      return Status::error("pinned vertex " + std::to_string(ids[i]) + " is out of range (there are " +
                           std::to_string(callerVertexCount()) + " vertices)");
    if (!isAlive(ids[i]))
      return Status::error("pinned vertex " + std::to_string(ids[i]) + " is not a vertex of the triangulation");
  }
  for (size_t i = 0; i < count; ++i) forEachCopy(ids[i], [&](uint32_t w) { locked_[w] |= kLocked; });
  return Status::success();
}

Status Triangulation::pinEdges(const uint32_t* pairs, size_t pairCount) {
  for (size_t i = 0; i < pairCount; ++i) {
    const uint32_t a = pairs[2 * i], b = pairs[2 * i + 1];
    const std::string name = "pinned edge (" + std::to_string(a) + ", " + std::to_string(b) + ")";
    if (a >= callerVertexCount() || b >= callerVertexCount())
      return Status::error(name + " has a vertex out of range (there are " + std::to_string(callerVertexCount()) +
                           " vertices)");
    if (!edgeExists(a, b)) return Status::error(name + " is not an edge of the triangulation");
  }
  for (size_t i = 0; i < pairCount; ++i) {
    for (int e = 0; e < 2; ++e) forEachCopy(pairs[2 * i + e], [&](uint32_t w) { locked_[w] |= kLocked; });
    pinnedEdges_.push_back(pairs[2 * i]);
    pinnedEdges_.push_back(pairs[2 * i + 1]);
  }
  return Status::success();
}

}  // namespace rlod
