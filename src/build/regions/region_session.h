// One region of a build in workers, in its own instance (region.h, docs/DESIGN.md "Builds in
// workers"): the region's triangulation and rounds, driven a step at a time by the coordinator,
// which keeps every region's rounds in step, numbers their contractions and records them.
//
// A round: prepare() lines up the region's candidates and tells their prices (a histogram the
// coordinator picks one price bound for all regions from); admit() takes the cheapest up to the
// bound, again with a higher one if the coordinator wants more; contract() carries them out and
// hands back their records, in which the makers of a star's triangles are the build's contraction
// numbers; assignNumbers() then tells the region the number of its first record, for the tags of
// the triangles it made. exportParts() hands the region's triangles, points and prices back.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "base/options.h"
#include "base/status.h"
#include "build/regions/region.h"

namespace rlod {

// A contraction record as a region hands it over, in 32-bit words: centre, flags (bit 0 closed,
// bit 1 with sector errors), link size L, the link, sector count S, the S makers, then (with
// sector errors) the S errors and the new triangles' largest error, as float bits. Vertex ids and
// makers are the build's.
struct RegionRound {
  std::vector<uint32_t> records;
  uint32_t recordCount = 0;
  uint32_t removed = 0;
  std::vector<uint32_t> steps;  // steps[k]: contractions that took k steps
  uint32_t triangles = 0;       // the region's own, after the round
  double maxError = 0;          // the largest error a triangle of the region carries
};

// The prices in a region's line as (bucket, count) pairs: a price's bucket is its float bits shifted
// right by kPriceBucketShift, which keeps 7 mantissa bits, so bucket order is price order.
constexpr int kPriceBucketShift = 16;

class RegionSession {
 public:
  virtual ~RegionSession() = default;
  // A region of a planar or surface build; `options` are the build's.
  static std::unique_ptr<RegionSession> create(bool surface, const Options& options);

  virtual Status build(RegionMesh mesh) = 0;
  // `fewest`: the fewest the whole round may take, for the size of the line's first sorted batch;
  // `levelVertexCount`: the whole level's vertices.
  virtual void prepare(const Options& options, size_t fewest, uint32_t levelVertexCount,
                       std::vector<uint32_t>& histogram) = 0;
  // Admits the cheapest candidates up to `maxCost`, until `most` are chosen; returns how many are
  // chosen so far this round.
  virtual uint32_t admit(double maxCost, uint32_t most = 0xFFFFFFFFu) = 0;
  virtual void contract(RegionRound& out) = 0;
  // The region's records of the last round are numbered from `first` on in the whole build.
  virtual void assignNumbers(uint32_t first) = 0;
  virtual MeshParts exportParts() = 0;
  virtual size_t memoryBytes() const = 0;
};

}  // namespace rlod
