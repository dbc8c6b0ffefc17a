// The coordinator of a build in workers (docs/DESIGN.md, "Builds in workers"), in the caller's
// instance: it checks the input as buildHierarchy does, cuts the mesh into regions for the workers'
// instances (region.h, region_session.h), keeps their rounds in step under the build's policy,
// numbers and records their contractions into one hierarchy, and runs the last, coarse rounds itself.
//
// The JavaScript side (wasm/async-build.js) carries the regions to and from the workers and picks
// each round's price bound from their histograms; this class holds the build's state between calls.
#pragma once
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "base/status.h"
#include "build/build_hierarchy.h"
#include "build/build_policy.h"
#include "build/regions/region.h"
#include "hierarchy/hierarchy_assembler.h"

namespace rlod {

// What the coordinator asks of a round: the options, how many contractions it wants, the fewest it
// takes before an early stop may end it, and the price past which that stop comes (infinity: none).
struct RoundPlan {
  Options options;
  uint32_t want = 0;
  size_t fewest = 0;
  double dearest = 0;
};

class AsyncBuild {
 public:
  // Checks the input and options and takes level 0; on error nothing is kept.
  Status start(HierarchyInput input, const Options& options);
  bool isSurface() const { return surface_; }
  // Whether the rounds take the cheapest first (priority kError with something to price by).
  bool byError() const { return byError_; }
  uint32_t vertexCount() const { return vertices_; }
  uint32_t inputVertexCount() const { return inputVertices_; }
  int levelCount() const { return assembler_->levelCount(); }

  // The next round's plan; false when the policy ends the build here.
  bool nextRound(RoundPlan& plan) const;
  // Whether a round that chose `chosen` is too small to count (the policy's stop rule).
  bool tooFew(uint32_t chosen) const { return policy_->tooFew(chosen, vertices_); }

  // One price bound for every region: the round's choice begins with each region's histogram of
  // the prices in its line (region_session.h), and nextBound() gives the bound of each admit()
  // until the regions together have about what the round wants (false: the choice is made).
  // `admitted`: what each region has chosen so far. A region admits about `yield` of the entries
  // its line has up to a bound (the rest are next to an admitted one, or priced dearer again):
  // measured round by round per region, it turns the histograms into counts.
  // Each region also gets a cap, its share of what the round still wants by the same counts: a round
  // that takes more than it wants takes dearer contractions, and levels get worse fast (options.h,
  // roundFraction).
  void beginChoice(const RoundPlan& plan, std::vector<std::vector<uint32_t>> histograms);
  bool nextBound(const std::vector<uint32_t>& admitted, double& bound, std::vector<uint32_t>& caps);

  // Whether the regions still pay: while they do, rounds run in regions; after, here (finish()).
  bool regionsPay() const { return vertices_ > kTailVertices && vertices_ > inputVertices_ / kTailShare; }
  // Whether the phase should end: its locked vertices have become too large a share of the level,
  // or the round found too few candidates (locked vertices hold them back).
  bool phaseOver(uint32_t lockedVertices) const { return lockedVertices > kLockedShare * vertices_; }

  // A phase: the current mesh cut into regions (the parts are handed over and dropped here).
  // `lockedVertices` is how many vertices the cut shares between regions, locked in every one.
  std::vector<RegionMesh> partition(int regions, int parity, uint32_t& lockedVertices);
  // One region's records of the round (region_session.h), in region order; returns the number of
  // its first record, 0 when the log is full.
  uint32_t appendRecords(const uint32_t* words, size_t wordCount, uint32_t recordCount);
  // The round is over: every region's records are in. `removed`, `triangles`: summed over the
  // regions; `maxError`: the largest. Returns false when the build ends (two rounds in a row that
  // removed nothing).
  bool endRound(uint32_t removed, const std::vector<uint32_t>& steps, uint32_t triangles, double maxError,
                const Progress& progress, bool& cancelled);
  // At the end of a phase each region hands its parts back.
  void addParts(MeshParts parts) { parts_.append(parts); }

  // The rounds left, in this instance, then the hierarchy.
  Status finish(const Progress& progress, Hierarchy& out);

 private:
  Options options_;
  std::unique_ptr<BuildPolicy> policy_;
  std::unique_ptr<HierarchyAssembler> assembler_;
  Coordinates coordinates_;
  std::vector<uint8_t> locked_;  // per vertex: never moves (pins, pinned and cut edges, copies, ...)
  uint32_t callerVertexCount_ = 0;
  std::vector<uint32_t> copySources_;
  bool surface_ = false, planarWithHeights_ = false, byError_ = false;
  uint32_t inputVertices_ = 0, vertices_ = 0;  // alive vertices, copies included
  double levelError_ = 0;                      // the last round's largest carried error
  double noise_ = 0;                           // a surface's SurfaceMode::inputNoise()
  int idleRounds_ = 0;
  MeshParts parts_;
  // The levels below which regions no longer pay. Under exact carried errors a coarse round costs
  // about as much as a fine one (its stars own all the input's points), but a new cut costs about
  // as much as a round too (the points travel with their triangles), and below 1/16 of the input a
  // cut's locked vertices pass kLockedShare within a round or two: each phase there bought one
  // round for the price of two (fuji: 8 of its 10 phases), and its seams cost quality.
  static constexpr uint32_t kTailVertices = 2048;
  static constexpr uint32_t kTailShare = 16;
  static constexpr double kLockedShare = 0.015;
  // The choice of the current round.
  RoundPlan plan_;
  struct Line {
    std::vector<uint32_t> buckets, below;            // sorted buckets; below[i]: entries in buckets[0..i]
    uint32_t processedBelow(uint32_t bucket) const;  // entries in buckets <= bucket
  };
  std::vector<Line> lines_;
  std::vector<double> yields_;
  int iteration_ = 0;
  int64_t lastBucket_ = -1;  // the bucket the last bound ended in
  std::vector<uint32_t> makers_, link_;
  std::vector<float> starErrors_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace rlod
