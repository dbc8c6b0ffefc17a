// The build's policy: checks the input and options, builds the triangulation (planar or surface),
// and runs rounds (rounds.h) within the depth budget until a stop rule holds, handing every
// contraction and level to the recorder (hierarchy_recorder.h).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "build_hierarchy.h"
#include "hierarchy_recorder.h"
#include "planar_mode.h"
#include "rounds.h"
#include "surface_mode.h"
#include "triangulation.h"

namespace rlod {

namespace {

// The level's vertices as the caller counts them (copies of a split vertex are one).
uint32_t callerVertexCount(const Triangulation& t) {
  return t.vertexCount() - static_cast<uint32_t>(t.copySources().size());
}

// A surface build ends at this fraction of its input's vertices (or minVertices, if more).
constexpr uint32_t kSurfaceFloor = 128;

// The depth the rounds may reach: 8 log2(n / (m + b)) + 8 levels, m the vertices that never move
// (pinned, or ends of pinned edges) and b the boundary vertices. Rounds that remove the cheapest
// fifth of a level stay well inside it on terrains; a mesh made mostly of boundary reaches it, and
// then its rounds take more (see roundFor) and its coarsest level keeps more vertices.
// On a surface a boundary vertex slides along the boundary unless keepBoundary is set, so only the
// locked ones count there (a model made of open patches, nearly all boundary, would otherwise end
// far above its fixed vertices).
uint32_t fixedVertexCount(const Triangulation& t, bool keepBoundary) {
  const bool boundaryMoves = t.isSurface() && !keepBoundary;
  uint32_t fixed = 0;
  for (uint32_t v = 0; v < t.inputVertexCount(); ++v)
    if (t.isAlive(v) && (t.isLocked(v) || (!boundaryMoves && t.isBoundary(v)))) ++fixed;
  return fixed;
}

uint32_t depthBudget(const Triangulation& t, uint32_t fixed) {
  const double n = t.vertexCount();
  const double levels = 8 * std::log2(n / std::max<double>(1, fixed)) + 8;
  return static_cast<uint32_t>(std::max(2.0, std::floor(levels)));
}

// The round's options: under priority kError the share of the level a round removes grows, when
// the depth budget runs short, to what reaches `goal` vertices in the levels left.
Options roundFor(const Options& options, int levelCount, uint32_t levelLimit, double goal, uint32_t vertexCount) {
  Options round = options;
  if (options.priority != Priority::kError) return round;
  const double left = static_cast<double>(levelLimit) - levelCount;
  const double vertices = vertexCount;
  if (left >= 1 && vertices > goal)
    round.roundFraction = std::max(options.roundFraction, 1 - std::pow(goal / vertices, 1 / left));
  return round;
}

template <typename Mode>
Status runRounds(Triangulation& t, Rounds<Mode>& rounds, HierarchyRecorder& recorder, const Options& options,
                 const Progress& progress) {
  const uint32_t fixed = fixedVertexCount(t, options.keepBoundary);
  const uint32_t levelLimit = std::min(options.maxLevels, depthBudget(t, fixed));
  // Planar rounds press on towards a handful of vertices. Surface rounds stop early where
  // contractions get dear (surface_mode.h), and pressing switches that off: they press only
  // towards the m + b vertices the budget is measured against, so that a boundary-heavy surface
  // keeps its early stops until the budget is really short.
  const double goal = t.isSurface() ? std::max(4.0, static_cast<double>(fixed)) : 4.0;
  // A surface's levels below a small share of the input each cost a pass over every removed vertex
  // (a coarse star owns most of them) and add little: its build ends there.
  const uint32_t floor = t.isSurface() ? std::max(options.minVertices, callerVertexCount(t) / kSurfaceFloor) : options.minVertices;
  int idleRounds = 0;
  while (static_cast<uint32_t>(recorder.levelCount()) < levelLimit) {
    const uint32_t vertices = t.vertexCount();
    if (callerVertexCount(t) <= floor) break;
    const uint32_t chosen = rounds.select(roundFor(options, recorder.levelCount(), levelLimit, goal, vertices));
    if (chosen == 0 || static_cast<double>(chosen) < options.stopFraction * vertices) break;
    RoundStats stats;
    rounds.contract(&recorder, stats.steps);
    if (recorder.logFull()) return Status::error("the hierarchy outgrew its 4 GiB log");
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
      if (t.isSurface()) error = std::max(error, recorder.levelError(recorder.levelCount() - 1));
      recorder.endLevel(std::move(stats), callerVertexCount(t), error);
    } else {
      recorder.endLevel(std::move(stats), callerVertexCount(t));
    }
    // A round frees two slots per contraction; giving them back lets the log grow into that memory.
    if (t.freeSlotCount() > t.slotCount() / 8) rounds.compact();
    if (progress && !progress(recorder.levelCount() - 1, callerVertexCount(t))) return Status::cancel();
  }
  return Status::success();
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Status buildHierarchy(HierarchyInput input, const Options& options, Hierarchy& out, const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  out.clear();
  Status status = checkOptions(options);
  if (!status.ok) return status;
  Triangulation t;
  SurfaceRepairs repairs;
  const uint32_t triangles = static_cast<uint32_t>(input.indices.size() / 3);
  if (options.mode == Mode::kSurface) {
    status = t.buildSurface(std::move(input.coordinates), input.indices.data(), triangles, repairs);
  } else {
    status = t.tryBuild(input.coordinates, input.indices.data(), triangles);
    // 'auto': what is not a planar triangulation in x, y is taken as a surface in space.
    if (!status.ok && options.mode == Mode::kAuto && input.coordinates.hasHeights())
      status = t.buildSurface(std::move(input.coordinates), input.indices.data(), triangles, repairs);
  }
  if (status.ok) status = t.pin(input.pinned.data(), input.pinned.size());
  if (status.ok) status = t.pinEdges(input.pinnedEdges.data(), input.pinnedEdges.size() / 2);
  if (!status.ok) return status;
  // The triangulation has its own copy of the pins; these go before the rounds reach their peak.
  std::vector<uint32_t>().swap(input.pinned);
  std::vector<uint32_t>().swap(input.pinnedEdges);
  const bool planarWithHeights = !t.isSurface() && t.coordinates().hasHeights();
  HierarchyRecorder recorder(t, std::move(input.indices), repairs, planarWithHeights);
  if (t.isSurface()) {
    // The rounds bound every level's error (surface_mode.h); there are no cuts on a surface.
    Rounds<SurfaceMode> rounds(t, options);
    status = runRounds(t, rounds, recorder, options, progress);
    if (status.ok) out = recorder.finish(true, false, nullptr, millisecondsSince(start));
  } else {
    Rounds<PlanarMode> rounds(t, options);
    status = runRounds(t, rounds, recorder, options, progress);
    // Rounds that carried the error measured every level exactly; otherwise levelMaxErrors()
    // measures them when first asked. Without a round the input is the coarsest level and every
    // error is 0.
    const bool carried = rounds.carriesError();
    const bool supportsCuts = planarWithHeights && options.priority == Priority::kError &&
                              (carried || recorder.levelCount() == 1);
    std::function<float(uint32_t)> coarsestError;
    if (carried) coarsestError = [&](uint32_t slot) { return static_cast<float>(rounds.triangleError(slot)); };
    if (status.ok) out = recorder.finish(carried, supportsCuts, coarsestError, millisecondsSince(start));
  }
  return status;
}

}  // namespace rlod
