// Triangulation::buildFromParts: a corner table over part of a mesh that a build already checked
// (triangulation.h). Twins are matched except across edges the whole mesh has no twin for; every
// vertex gets an outgoing half-edge, a boundary one where it has one.
#include <algorithm>

#include "mesh/triangulation.h"

namespace rlod {

void Triangulation::buildFromParts(Coordinates coordinates, const uint32_t* corners, uint32_t triangleCount,
                                   const uint8_t* noTwin, const uint8_t* locked, bool surface,
                                   uint32_t callerVertexCount, std::vector<uint32_t> callerOf) {
  clear();
  coordinates_ = std::move(coordinates);
  surface_ = surface;
  callerVertexCount_ = callerVertexCount;
  callerOf_ = std::move(callerOf);
  const uint32_t vertexCount = coordinates_.size();
  corner_.resize(3 * static_cast<size_t>(triangleCount));
  for (size_t i = 0; i < corner_.size(); ++i) corner_[i] = static_cast<int32_t>(corners[i]);
  aliveTriangles_ = triangleCount;

  // Edges the whole mesh twins are manifold (its cut edges come marked): each is one half-edge a -> b
  // with a < b and one b -> a. The upward ones are bucketed by origin (a counting sort), and each
  // downward one finds its twin among the few of its head's bucket.
  const uint32_t halfEdges = static_cast<uint32_t>(corner_.size());
  twin_.assign(halfEdges, -1);
  auto matchable = [&](uint32_t h) { return !(noTwin[h / 3] >> (h % 3) & 1); };
  {
    std::vector<uint32_t> begin(vertexCount + 1, 0);
    for (uint32_t h = 0; h < halfEdges; ++h)
      if (matchable(h) && corner_[h] < corner_[next(h)]) ++begin[corner_[h] + 1];
    for (uint32_t v = 0; v < vertexCount; ++v) begin[v + 1] += begin[v];
    std::vector<uint32_t> up(begin[vertexCount]);
    {
      std::vector<uint32_t> fill(begin.begin(), begin.end() - 1);
      for (uint32_t h = 0; h < halfEdges; ++h)
        if (matchable(h) && corner_[h] < corner_[next(h)]) up[fill[corner_[h]]++] = h;
    }
    for (uint32_t h = 0; h < halfEdges; ++h) {
      const uint32_t b = static_cast<uint32_t>(corner_[h]), a = static_cast<uint32_t>(corner_[next(h)]);
      if (a > b || !matchable(h)) continue;
      for (uint32_t i = begin[a]; i < begin[a + 1]; ++i) {
        const uint32_t g = up[i];
        if (static_cast<uint32_t>(corner_[next(g)]) != b) continue;
        twin_[h] = static_cast<int32_t>(g);
        twin_[g] = static_cast<int32_t>(h);
        break;
      }
    }
  }

  out_.assign(vertexCount, -1);
  boundary_.assign(vertexCount, 0);
  for (uint32_t h = 0; h < halfEdges; ++h) {
    const uint32_t a = static_cast<uint32_t>(corner_[h]);
    if (twin_[h] < 0) {
      boundary_[a] = 1;
      out_[a] = static_cast<int32_t>(h);
    } else if (out_[a] < 0) {
      out_[a] = static_cast<int32_t>(h);
    }
  }
  for (uint32_t v = 0; v < vertexCount; ++v) aliveVertices_ += out_[v] >= 0;

  locked_.assign(vertexCount, 0);
  for (uint32_t v = 0; v < vertexCount; ++v)
    if (locked[v]) locked_[v] |= kLocked;
  for (uint32_t i = 0; i < callerOf_.size(); ++i) {
    const uint32_t v = callerOf_[i], copy = callerVertexCount_ + i;
    if (!(locked_[v] & kSplit)) copyGroups_.push_back({v, v});
    copyGroups_.push_back({v, copy});
    locked_[v] |= kLocked | kSplit;
    locked_[copy] |= kLocked | kSplit;
  }
  std::sort(copyGroups_.begin(), copyGroups_.end());
}

}  // namespace rlod
