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
  reachVertex.insert(reachVertex.end(), other.reachVertex.begin(), other.reachVertex.end());
  reach.insert(reach.end(), other.reach.begin(), other.reach.end());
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
std::vector<uint8_t> slabsOf(const MeshParts& parts, const BuildVertices& vertices,
                             const std::vector<uint32_t>& pointsOf, uint32_t R, int parity) {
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

constexpr uint8_t kNoRegion = 0xFF, kShared = 0xFE;

// Which regions touch each caller vertex: touchedBy[c] is its one region, kShared, or kNoRegion;
// for the shared ones, (vertex << 8 | region) pairs, sorted. A vertex's copies are one vertex for
// the link condition (triangulation.h), so regions meet at caller vertices.
struct Sharing {
  std::vector<uint8_t> touchedBy;
  std::vector<uint64_t> sharedBy;

  template <typename Visit>
  void forRegionsTouching(uint32_t c, Visit visit) const {
    auto it = std::lower_bound(sharedBy.begin(), sharedBy.end(), uint64_t{c} << 8);
    for (; it != sharedBy.end() && (*it >> 8) == c; ++it) visit(static_cast<uint8_t>(*it & 0xFF));
  }
};

template <typename CallerOf>
Sharing sharingOf(const MeshParts& parts, const std::vector<uint8_t>& regionOf, uint32_t callerCount,
                  CallerOf callerOf) {
  Sharing s;
  s.touchedBy.assign(callerCount, kNoRegion);
  const uint32_t triangles = parts.triangleCount();
  for (uint32_t t = 0; t < triangles; ++t)
    for (int k = 0; k < 3; ++k) {
      uint8_t& r = s.touchedBy[callerOf(parts.corners[3 * t + k])];
      if (r == kNoRegion)
        r = regionOf[t];
      else if (r != regionOf[t])
        r = kShared;
    }
  for (uint32_t t = 0; t < triangles; ++t)
    for (int k = 0; k < 3; ++k) {
      const uint32_t c = callerOf(parts.corners[3 * t + k]);
      if (s.touchedBy[c] == kShared) s.sharedBy.push_back(uint64_t{c} << 8 | regionOf[t]);
    }
  std::sort(s.sharedBy.begin(), s.sharedBy.end());
  s.sharedBy.erase(std::unique(s.sharedBy.begin(), s.sharedBy.end()), s.sharedBy.end());
  return s;
}

// Each region's triangles: owned ones in the order of the parts (coherent: the input's, or what the
// regions handed back), and its halo, the other regions' triangles round each caller vertex it
// touches.
template <typename CallerOf>
void ownedAndHalo(const MeshParts& parts, const std::vector<uint8_t>& regionOf, const Sharing& sharing,
                  CallerOf callerOf, std::vector<std::vector<uint32_t>>& owned,
                  std::vector<std::vector<uint32_t>>& halo) {
  const uint32_t triangles = parts.triangleCount();
  for (uint32_t t = 0; t < triangles; ++t) owned[regionOf[t]].push_back(t);
  for (uint32_t t = 0; t < triangles; ++t) {
    uint64_t seen = 0;  // regions this triangle already went to (R <= 64)
    for (int k = 0; k < 3; ++k) {
      const uint32_t c = callerOf(parts.corners[3 * t + k]);
      if (sharing.touchedBy[c] != kShared) continue;
      sharing.forRegionsTouching(c, [&](uint8_t r) {
        if (r == regionOf[t] || (seen >> r & 1)) return;
        seen |= uint64_t{1} << r;
        halo[r].push_back(t);
      });
    }
  }
}

// The points each triangle owns, as ranges of one array: points of t are byTriangle[start[t] ..
// start[t + 1]).
struct PointsByTriangle {
  std::vector<uint32_t> start, byTriangle;

  explicit PointsByTriangle(const MeshParts& parts)
      : start(parts.triangleCount() + 1, 0), byTriangle(parts.pointTriangle.size()) {
    for (uint32_t t : parts.pointTriangle) ++start[t + 1];
    for (uint32_t t = 0; t < parts.triangleCount(); ++t) start[t + 1] += start[t];
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (uint32_t p = 0; p < parts.pointTriangle.size(); ++p) byTriangle[fill[parts.pointTriangle[p]]++] = p;
  }
};

// What gathering a region needs: the parts, the build's vertices, the points and prices indexed,
// and scratch arrays over every id, reset after each region.
struct Gatherer {
  const MeshParts& parts;
  const BuildVertices& vertices;
  const PointsByTriangle& points;
  const std::vector<float>& priceOf;  // per id, or empty
  const std::vector<float>& reachOf;  // per id, or empty
  std::vector<uint32_t> localOf;
  std::vector<uint8_t> seenIn;  // the region an id was last collected for

  uint32_t callerOf(uint32_t v) const {
    const uint32_t C = vertices.callerVertexCount;
    return v < C ? v : (*vertices.copySources)[v - C];
  }

  // Local ids: the caller vertices (and the callers of copies) in increasing id, then the copies.
  std::vector<uint32_t> idsOf(uint32_t r, const std::vector<uint32_t>& owned, const std::vector<uint32_t>& halo) {
    std::vector<uint32_t> ids;
    auto add = [&](uint32_t v) {
      if (seenIn[v] == r) return;
      seenIn[v] = static_cast<uint8_t>(r);
      ids.push_back(v);
    };
    for (const auto* list : {&owned, &halo})
      for (uint32_t t : *list)
        for (int k = 0; k < 3; ++k) {
          const uint32_t v = parts.corners[3 * t + k];
          add(v);
          if (v >= vertices.callerVertexCount) add(callerOf(v));
        }
    for (uint32_t t : owned)
      for (uint32_t i = points.start[t]; i < points.start[t + 1]; ++i) add(parts.pointVertex[points.byTriangle[i]]);
    radixSort(
        ids.data(), ids.data() + ids.size(), [](uint32_t v) { return v; }, 4);
    return ids;
  }

  RegionMesh region(uint32_t r, const std::vector<uint32_t>& owned, const std::vector<uint32_t>& halo) {
    RegionMesh m;
    std::vector<uint32_t> ids = idsOf(r, owned, halo);
    const uint32_t C = vertices.callerVertexCount;
    m.callerCount = static_cast<uint32_t>(std::lower_bound(ids.begin(), ids.end(), C) - ids.begin());
    for (uint32_t i = 0; i < ids.size(); ++i) localOf[ids[i]] = i;
    for (uint32_t i = m.callerCount; i < ids.size(); ++i) m.callerOf.push_back(localOf[callerOf(ids[i])]);
    m.coordinates = vertices.coordinates->gather(ids);
    m.locked.resize(ids.size());
    for (uint32_t i = 0; i < ids.size(); ++i) m.locked[i] = (*vertices.locked)[ids[i]];
    const size_t triangleCount = owned.size() + halo.size();
    m.corners.reserve(3 * triangleCount);
    m.makers.reserve(triangleCount);
    m.noTwin.reserve(triangleCount);
    auto addTriangle = [&](uint32_t t) {
      for (int k = 0; k < 3; ++k) m.corners.push_back(localOf[parts.corners[3 * t + k]]);
      m.makers.push_back(parts.makers[t]);
      m.noTwin.push_back(parts.noTwin[t]);
    };
    for (uint32_t t : owned) addTriangle(t);
    m.ownedTriangles = static_cast<uint32_t>(owned.size());
    for (uint32_t t : halo) {  // the halo's vertices are locked: fact 7
      addTriangle(t);
      for (int k = 0; k < 3; ++k) m.locked[localOf[parts.corners[3 * t + k]]] = 1;
    }
    for (uint32_t i = 0; i < owned.size(); ++i) {
      const uint32_t t = owned[i];
      for (uint32_t j = points.start[t]; j < points.start[t + 1]; ++j) {
        const uint32_t p = points.byTriangle[j];
        m.pointVertex.push_back(localOf[parts.pointVertex[p]]);
        m.pointTriangle.push_back(i);
        m.pointError.push_back(parts.pointError[p]);
      }
    }
    if (!priceOf.empty()) {
      m.price.resize(ids.size());
      for (uint32_t i = 0; i < ids.size(); ++i) m.price[i] = priceOf[ids[i]];
    }
    if (!reachOf.empty()) {
      m.reach.resize(ids.size());
      for (uint32_t i = 0; i < ids.size(); ++i) m.reach[i] = reachOf[ids[i]];
    }
    m.globalOf = std::move(ids);
    for (uint32_t v : m.globalOf) localOf[v] = 0xFFFFFFFFu;
    return m;
  }
};

}  // namespace

std::vector<RegionMesh> partition(const MeshParts& parts, const BuildVertices& vertices, int regionCount, int parity,
                                  uint32_t& sharedVertices) {
  const uint32_t triangles = parts.triangleCount();
  const uint32_t R = static_cast<uint32_t>(std::max(1, regionCount));
  // Work per triangle: the triangle itself and the points it owns, which its contractions deal.
  std::vector<uint32_t> pointsOf(triangles, 0);
  for (uint32_t t : parts.pointTriangle) ++pointsOf[t];
  const std::vector<uint8_t> regionOf = slabsOf(parts, vertices, pointsOf, R, parity);
  const uint32_t C = vertices.callerVertexCount;
  auto callerOf = [&](uint32_t v) { return v < C ? v : (*vertices.copySources)[v - C]; };
  const Sharing sharing = sharingOf(parts, regionOf, C, callerOf);
  sharedVertices = 0;
  for (uint32_t c = 0; c < C; ++c) sharedVertices += sharing.touchedBy[c] == kShared && !(*vertices.locked)[c];
  std::vector<std::vector<uint32_t>> owned(R), halo(R);
  ownedAndHalo(parts, regionOf, sharing, callerOf, owned, halo);

  const uint32_t idCount = vertices.coordinates->size();
  std::vector<float> priceOf;
  if (!parts.priceVertex.empty()) {
    priceOf.assign(idCount, -1.0f);
    for (size_t i = 0; i < parts.priceVertex.size(); ++i) priceOf[parts.priceVertex[i]] = parts.price[i];
  }
  std::vector<float> reachOf;
  if (!parts.reachVertex.empty()) {
    reachOf.assign(idCount, 0.0f);
    for (size_t i = 0; i < parts.reachVertex.size(); ++i)
      reachOf[parts.reachVertex[i]] = std::max(reachOf[parts.reachVertex[i]], parts.reach[i]);
  }
  const PointsByTriangle points(parts);
  Gatherer gather{parts,
                  vertices,
                  points,
                  priceOf,
                  reachOf,
                  std::vector<uint32_t>(idCount, 0xFFFFFFFFu),
                  std::vector<uint8_t>(idCount, 0xFF)};
  std::vector<RegionMesh> regions(R);
  for (uint32_t r = 0; r < R; ++r) regions[r] = gather.region(r, owned[r], halo[r]);
  return regions;
}

}  // namespace rlod
