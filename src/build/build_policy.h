// How far a build goes and how much each round takes: the depth budget, the share of a level a
// round removes, and when the rounds stop. The same for a build in one instance (build_hierarchy.cpp)
// and in workers (async_build.h).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "base/options.h"
#include "mesh/triangulation.h"
#include "rounds/round_share.h"

namespace rlod {

class BuildPolicy {
 public:
  // For a build of the input `t` (pinned, before any round).
  BuildPolicy(const Triangulation& t, const Options& options);

  const Options& options() const { return options_; }
  // Whether another round may start at level `levelCount` with `callerVertices` vertices (as the
  // caller counts them: copies of a split vertex are one).
  bool mayContinue(int levelCount, uint32_t callerVertices) const {
    return static_cast<uint32_t>(levelCount) < levelLimit_ && callerVertices > floor_;
  }
  // The vertices of a level of `vertices` that a round's share (roundFraction, stopFraction) is
  // of: on a surface those that may move, as its fixed ones (locked: pins, a defect's corners; the
  // boundary under keepBoundary) never do -- a mesh whose defects lock a third of it would otherwise
  // end where its rounds can no longer find a share of the whole. Planar levels count them all.
  uint32_t shareBase(uint32_t vertices) const {
    return surface_ ? std::max<uint32_t>(1, vertices - std::min(vertices, fixed_)) : vertices;
  }
  // The round's options: under priority kError the share of the level a round removes grows, when
  // the depth budget runs short, to what reaches the goal in the levels left.
  Options roundFor(int levelCount, uint32_t vertexCount) const;
  // Whether a round that chose `chosen` of `vertices` is no round: the build ends there.
  bool tooFew(uint32_t chosen, uint32_t vertices) const {
    return chosen == 0 || static_cast<double>(chosen) < options_.stopFraction * shareBase(vertices);
  }

 private:
  // A surface build ends at this fraction of its input's vertices (or minVertices, if more).
  static constexpr uint32_t kSurfaceFloor = 128;
  // Pressed rounds aim at this many vertices of the share base in the levels left.
  static constexpr double kGoal = 4;
  Options options_;
  bool surface_;
  uint32_t fixed_;  // vertices that never move (see the constructor)
  uint32_t levelLimit_;
  uint32_t floor_;  // the build ends at this many vertices (as the caller counts them)
};

}  // namespace rlod
