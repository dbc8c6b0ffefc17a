// The rounds of one instance, level after level, until the build's policy says stop
// (build_policy.h): what buildHierarchy runs, and what a build in workers runs at its end.
#pragma once
#include <algorithm>
#include <chrono>
#include <functional>

#include "base/status.h"
#include "build/build_hierarchy.h"
#include "build/build_policy.h"
#include "build/hierarchy_recorder.h"
#include "hierarchy/hierarchy_assembler.h"
#include "mesh/triangulation.h"
#include "rounds/rounds.h"

namespace rlod {

// The level's vertices as the caller counts them (copies of a split vertex are one).
inline uint32_t callerVertexCount(const Triangulation& t) {
  return t.vertexCount() - static_cast<uint32_t>(t.copySources().size());
}

template <typename Mode>
Status runRounds(Triangulation& t, Rounds<Mode>& rounds, const BuildPolicy& policy, HierarchyAssembler& assembler,
                 HierarchyRecorder& recorder, const Progress& progress) {
  int idleRounds = 0;
  rounds.allowIndex();  // nothing hands this instance's points over any more
  while (policy.mayContinue(assembler.levelCount(), callerVertexCount(t))) {
    const uint32_t vertices = t.vertexCount();
    const uint32_t chosen =
        rounds.select(policy.roundFor(assembler.levelCount(), vertices), policy.shareBase(vertices));
    if (policy.tooFew(chosen, vertices) && !rounds.mayStopShort()) break;
    RoundStats stats;
    rounds.contract(&recorder, stats.steps);
    if (assembler.logFull()) return Status::error("the hierarchy outgrew its 4 GiB log");
    // In surface mode a chosen contraction whose link condition an earlier one in the round broke
    // waits (surface_mode.h); a round left with none is no level, and two in a row end the build.
    stats.removed = vertices - t.vertexCount();
    if (stats.removed == 0) {
      if (++idleRounds == 2) break;
      continue;
    }
    idleRounds = 0;
    if (rounds.carriesError()) {
      // On a surface a re-dealt vertex may come nearer the surface, so a level's own bound can
      // fall below the previous level's: the bound reported is never below the previous one (still
      // a bound, and levels read by error stay in order). Planar errors are exact as measured.
      double error = rounds.levelMaxError();
      if (t.isSurface()) error = std::max(error, assembler.levelError(assembler.levelCount() - 1));
      recorder.endLevel(std::move(stats), callerVertexCount(t), error);
    } else {
      recorder.endLevel(std::move(stats), callerVertexCount(t));
    }
    // A round frees two slots per contraction; giving them back lets the log grow into that memory.
    if (t.freeSlotCount() > t.slotCount() / 8) rounds.compact();
    if (progress && !progress(assembler.levelCount() - 1, callerVertexCount(t))) return Status::cancel();
  }
  return Status::success();
}

// The rounds, then the hierarchy into `out`: the coarsest level is `t` as the rounds leave it.
// `start`: when the build began, for Hierarchy::buildMs().
template <typename Mode>
Status roundsToHierarchy(Triangulation& t, Rounds<Mode>& rounds, const BuildPolicy& policy,
                         HierarchyAssembler& assembler, bool planarWithHeights, const Progress& progress,
                         std::chrono::steady_clock::time_point start, Hierarchy& out) {
  HierarchyRecorder recorder(t, assembler);
  const Status status = runRounds(t, rounds, policy, assembler, recorder, progress);
  if (!status.ok) return status;
  const double buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  // The rounds bound every level's error (surface_mode.h); there are no cuts on a surface.
  if (t.isSurface()) {
    out = recorder.finish(true, false, nullptr, buildMs);
    return status;
  }
  // Rounds that carried the error measured every level exactly; otherwise levelMaxErrors()
  // measures them when first asked. Without a round the input is the coarsest level and every
  // error is 0.
  const bool carried = rounds.carriesError();
  const bool supportsCuts =
      planarWithHeights && policy.options().priority == Priority::kError && (carried || assembler.levelCount() == 1);
  std::function<float(uint32_t)> coarsestError;
  if (carried) coarsestError = [&](uint32_t slot) { return static_cast<float>(rounds.triangleError(slot)); };
  out = recorder.finish(carried, supportsCuts, coarsestError, buildMs);
  return status;
}

}  // namespace rlod
