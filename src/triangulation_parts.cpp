// Triangulation::buildFromParts: a corner table over part of a mesh that a build already checked
// (triangulation.h). Twins are matched as surface mode matches them (an edge of exactly two opposite
// half-edges), except across edges the whole mesh has no twin for; every vertex gets an outgoing
// half-edge, a boundary one where it has one.
#include <algorithm>

#include "triangulation.h"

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

  // Half-edges by their smaller endpoint (a counting sort), then matched within each bucket.
  const uint32_t halfEdges = static_cast<uint32_t>(corner_.size());
  twin_.assign(halfEdges, -1);
  auto low = [&](uint32_t h) { return static_cast<uint32_t>(std::min(corner_[h], corner_[next(h)])); };
  auto high = [&](uint32_t h) { return static_cast<uint32_t>(std::max(corner_[h], corner_[next(h)])); };
  auto matchable = [&](uint32_t h) { return !(noTwin[h / 3] >> (h % 3) & 1); };
  {
    std::vector<uint32_t> begin(vertexCount + 1, 0);
    for (uint32_t h = 0; h < halfEdges; ++h)
      if (matchable(h)) ++begin[low(h)];
    for (uint32_t v = 1; v <= vertexCount; ++v) begin[v] += begin[v - 1];
    std::vector<uint32_t> bucket(begin[vertexCount]);
    for (uint32_t h = halfEdges; h-- > 0;)
      if (matchable(h)) bucket[--begin[low(h)]] = h;
    std::vector<uint64_t> keys;
    for (uint32_t a = 0; a < vertexCount; ++a) {
      keys.clear();
      for (uint32_t i = begin[a]; i < begin[a + 1]; ++i) keys.push_back(uint64_t{high(bucket[i])} << 32 | bucket[i]);
      std::sort(keys.begin(), keys.end());
      for (size_t group = 0; group < keys.size();) {
        size_t end = group + 1;
        while (end < keys.size() && keys[end] >> 32 == keys[group] >> 32) ++end;
        const uint32_t g = static_cast<uint32_t>(keys[group]);
        if (end - group == 2) {
          const uint32_t h = static_cast<uint32_t>(keys[group + 1]);
          if (corner_[g] != corner_[h]) {
            twin_[g] = static_cast<int32_t>(h);
            twin_[h] = static_cast<int32_t>(g);
          }
        }
        group = end;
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
