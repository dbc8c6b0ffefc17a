#include "build/regions/region.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "base/radix_sort.h"

namespace rlod {

void MeshParts::append(const MeshParts& other) {
  const uint32_t offset = triangleCount();
  corners.insert(corners.end(), other.corners.begin(), other.corners.end());
  makers.insert(makers.end(), other.makers.begin(), other.makers.end());
  noTwin.insert(noTwin.end(), other.noTwin.begin(), other.noTwin.end());
  pointVertex.insert(pointVertex.end(), other.pointVertex.begin(), other.pointVertex.end());
  for (uint32_t t : other.pointTriangle) pointTriangle.push_back(offset + t);
  pointError.insert(pointError.end(), other.pointError.begin(), other.pointError.end());
  priceVertex.insert(priceVertex.end(), other.priceVertex.begin(), other.priceVertex.end());
  price.insert(price.end(), other.price.begin(), other.price.end());
}

MeshParts partsOf(const Triangulation& t) {
  MeshParts parts;
  for (uint32_t s = 0; s < t.slotCount(); ++s) {
    if (!t.slotAlive(s)) continue;
    uint8_t open = 0;
    for (int e = 0; e < 3; ++e) {
      parts.corners.push_back(t.corner(3 * s + e));
      if (t.hasNoTwin(s, e)) open |= static_cast<uint8_t>(1 << e);
    }
    parts.makers.push_back(0);
    parts.noTwin.push_back(open);
  }
  return parts;
}

namespace {

// Slabs across the mesh's widest extent (in x, y; on a surface in x, y, z) for parity 0, its second
// widest for parity 1: the regions of a phase meet along a few straight cuts, and those of the next
// phase along cuts across them. Each triangle goes by its centroid; the cuts are found on a fine
// histogram of the centroids weighted by the work (so no sort), each slab holding about 1/R of it.
std::vector<uint8_t> slabsOf(const MeshParts& parts, const BuildVertices& vertices, const std::vector<uint32_t>& pointsOf,
                             uint32_t R, int parity) {
  const Coordinates& xyz = *vertices.coordinates;
  const int axes = vertices.surface ? 3 : 2;
  auto coordinate = [&](uint32_t v, int i) { return i == 0 ? xyz.x(v) : i == 1 ? xyz.y(v) : xyz.z(v); };
  double lo[3], hi[3];
  for (int i = 0; i < 3; ++i) lo[i] = std::numeric_limits<double>::infinity(), hi[i] = -lo[i];
  for (uint32_t v : parts.corners)
    for (int i = 0; i < axes; ++i) lo[i] = std::min(lo[i], coordinate(v, i)), hi[i] = std::max(hi[i], coordinate(v, i));
  int byExtent[3] = {0, 1, 2};
  std::sort(byExtent, byExtent + axes, [&](int a, int b) { return hi[a] - lo[a] > hi[b] - lo[b]; });
  const int axis = byExtent[parity % axes];
  constexpr uint32_t kBins = 1 << 16;
  const double scale = hi[axis] > lo[axis] ? kBins / (3 * (hi[axis] - lo[axis])) : 0;
  const uint32_t triangles = parts.triangleCount();
  std::vector<uint16_t> binOf(triangles);
  std::vector<double> weight(kBins, 0.0);
  for (uint32_t t = 0; t < triangles; ++t) {
    double c = 0;
    for (int k = 0; k < 3; ++k) c += coordinate(parts.corners[3 * t + k], axis) - lo[axis];
    binOf[t] = static_cast<uint16_t>(std::min<double>(kBins - 1, c * scale));
    weight[binOf[t]] += 1.0 + pointsOf[t];
  }
  // Bin b goes to slab floor(R * (work before b + half of b's) / total).
  double total = 0;
  for (double w : weight) total += w;
  std::vector<uint8_t> slabOfBin(kBins);
  double done = 0;
  for (uint32_t b = 0; b < kBins; ++b) {
    slabOfBin[b] = static_cast<uint8_t>(std::min<double>(R - 1, std::floor(R * (done + 0.5 * weight[b]) / total)));
    done += weight[b];
  }
  std::vector<uint8_t> regionOf(triangles);
  for (uint32_t t = 0; t < triangles; ++t) regionOf[t] = slabOfBin[binOf[t]];
  return regionOf;
}

}  // namespace

std::vector<RegionMesh> partition(const MeshParts& parts, const BuildVertices& vertices, int regionCount, int parity,
                                  uint32_t& sharedVertices) {
  const uint32_t triangles = parts.triangleCount();
  const uint32_t R = static_cast<uint32_t>(std::max(1, regionCount));
  // Work per triangle: the triangle itself and the points it owns, which its contractions deal.
  std::vector<uint32_t> pointsOf(triangles, 0);
  for (uint32_t t : parts.pointTriangle) ++pointsOf[t];
  const std::vector<uint8_t> regionOf = slabsOf(parts, vertices, pointsOf, R, parity);
  // Every region receives, as its halo, the triangles of other regions round each caller vertex it
  // touches: a vertex's copies are one vertex for the link condition (triangulation.h).
  const uint32_t C = vertices.callerVertexCount;
  auto callerOf = [&](uint32_t v) { return v < C ? v : (*vertices.copySources)[v - C]; };
  constexpr uint8_t kNoRegion = 0xFF, kShared = 0xFE;
  std::vector<uint8_t> touchedBy(C, kNoRegion);
  for (uint32_t t = 0; t < triangles; ++t)
    for (int k = 0; k < 3; ++k) {
      uint8_t& r = touchedBy[callerOf(parts.corners[3 * t + k])];
      if (r == kNoRegion) r = regionOf[t];
      else if (r != regionOf[t]) r = kShared;
    }
  sharedVertices = 0;
  for (uint32_t c = 0; c < C; ++c) sharedVertices += touchedBy[c] == kShared && !(*vertices.locked)[c];
  // For each shared caller vertex, the regions that touch it (few): pairs sorted by vertex.
  std::vector<uint64_t> sharedBy;
  for (uint32_t t = 0; t < triangles; ++t)
    for (int k = 0; k < 3; ++k) {
      const uint32_t c = callerOf(parts.corners[3 * t + k]);
      if (touchedBy[c] == kShared) sharedBy.push_back(uint64_t{c} << 8 | regionOf[t]);
    }
  std::sort(sharedBy.begin(), sharedBy.end());
  sharedBy.erase(std::unique(sharedBy.begin(), sharedBy.end()), sharedBy.end());
  auto regionsTouching = [&](uint32_t c, auto visit) {
    auto it = std::lower_bound(sharedBy.begin(), sharedBy.end(), uint64_t{c} << 8);
    for (; it != sharedBy.end() && (*it >> 8) == c; ++it) visit(static_cast<uint8_t>(*it & 0xFF));
  };
  // Triangles per region: owned ones in the order of the parts (coherent: the input's, or what the
  // regions handed back), then the halo.
  std::vector<std::vector<uint32_t>> owned(R), halo(R);
  for (uint32_t t = 0; t < triangles; ++t) owned[regionOf[t]].push_back(t);
  for (uint32_t t = 0; t < triangles; ++t) {
    uint64_t seen = 0;  // regions this triangle already went to (R <= 64)
    for (int k = 0; k < 3; ++k) {
      const uint32_t c = callerOf(parts.corners[3 * t + k]);
      if (touchedBy[c] != kShared) continue;
      regionsTouching(c, [&](uint8_t r) {
        if (r == regionOf[t] || (seen >> r & 1)) return;
        seen |= uint64_t{1} << r;
        halo[r].push_back(t);
      });
    }
  }
  // Points by triangle, and prices by vertex, for gathering.
  std::vector<uint32_t> pointStart(triangles + 1, 0);
  for (uint32_t t : parts.pointTriangle) ++pointStart[t + 1];
  for (uint32_t t = 0; t < triangles; ++t) pointStart[t + 1] += pointStart[t];
  std::vector<uint32_t> pointsByTriangle(parts.pointTriangle.size());
  {
    std::vector<uint32_t> fill(pointStart.begin(), pointStart.end() - 1);
    for (uint32_t p = 0; p < parts.pointTriangle.size(); ++p) pointsByTriangle[fill[parts.pointTriangle[p]]++] = p;
  }
  const uint32_t idCount = vertices.coordinates->size();
  std::vector<float> priceOf;
  if (!parts.priceVertex.empty()) {
    priceOf.assign(idCount, -1.0f);
    for (size_t i = 0; i < parts.priceVertex.size(); ++i) priceOf[parts.priceVertex[i]] = parts.price[i];
  }

  std::vector<RegionMesh> regions(R);
  std::vector<uint32_t> localOf(idCount, 0xFFFFFFFFu);
  std::vector<uint8_t> seenIn(idCount, 0xFF);  // the region an id was last collected for
  for (uint32_t r = 0; r < R; ++r) {
    RegionMesh& m = regions[r];
    // Local ids: the caller vertices (and the callers of copies) in increasing id, then the copies.
    std::vector<uint32_t> ids;
    auto add = [&](uint32_t v) {
      if (seenIn[v] == r) return;
      seenIn[v] = static_cast<uint8_t>(r);
      ids.push_back(v);
    };
    for (const auto* list : {&owned[r], &halo[r]})
      for (uint32_t t : *list)
        for (int k = 0; k < 3; ++k) {
          const uint32_t v = parts.corners[3 * t + k];
          add(v);
          if (v >= C) add(callerOf(v));
        }
    for (uint32_t t : owned[r])
      for (uint32_t i = pointStart[t]; i < pointStart[t + 1]; ++i) add(parts.pointVertex[pointsByTriangle[i]]);
    radixSort(ids.data(), ids.data() + ids.size(), [](uint32_t v) { return v; }, 4);
    m.callerCount = static_cast<uint32_t>(std::lower_bound(ids.begin(), ids.end(), C) - ids.begin());
    for (uint32_t i = 0; i < ids.size(); ++i) localOf[ids[i]] = i;
    for (uint32_t i = m.callerCount; i < ids.size(); ++i) m.callerOf.push_back(localOf[callerOf(ids[i])]);
    m.coordinates = vertices.coordinates->gather(ids);
    m.locked.resize(ids.size());
    for (uint32_t i = 0; i < ids.size(); ++i) m.locked[i] = (*vertices.locked)[ids[i]];
    const size_t triangleCount = owned[r].size() + halo[r].size();
    m.corners.reserve(3 * triangleCount);
    m.makers.reserve(triangleCount);
    m.noTwin.reserve(triangleCount);
    auto addTriangle = [&](uint32_t t) {
      for (int k = 0; k < 3; ++k) m.corners.push_back(localOf[parts.corners[3 * t + k]]);
      m.makers.push_back(parts.makers[t]);
      m.noTwin.push_back(parts.noTwin[t]);
    };
    for (uint32_t t : owned[r]) addTriangle(t);
    m.ownedTriangles = static_cast<uint32_t>(owned[r].size());
    for (uint32_t t : halo[r]) {
      addTriangle(t);
      for (int k = 0; k < 3; ++k) m.locked[localOf[parts.corners[3 * t + k]]] = 1;
    }
    for (uint32_t i = 0; i < owned[r].size(); ++i) {
      const uint32_t t = owned[r][i];
      for (uint32_t j = pointStart[t]; j < pointStart[t + 1]; ++j) {
        const uint32_t p = pointsByTriangle[j];
        m.pointVertex.push_back(localOf[parts.pointVertex[p]]);
        m.pointTriangle.push_back(i);
        m.pointError.push_back(parts.pointError[p]);
      }
    }
    if (!priceOf.empty()) {
      m.price.resize(ids.size());
      for (uint32_t i = 0; i < ids.size(); ++i) m.price[i] = priceOf[ids[i]];
    }
    m.globalOf = std::move(ids);
    for (uint32_t v : m.globalOf) localOf[v] = 0xFFFFFFFFu;
  }
  return regions;
}

}  // namespace rlod
