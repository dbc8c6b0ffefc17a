#include "build/build_policy.h"

namespace rlod {

// The depth the rounds may reach: 8 log2(n / (m + b)) + 8 levels, m the vertices that never move
// (pinned, ends of pinned edges; on a surface also a defect's corners) and b the boundary
// vertices. Rounds that remove the cheapest fifth of a level stay well inside it on terrains; a
// mesh made mostly of boundary reaches it, and then its rounds take more (see roundFor) and its
// coarsest level keeps more vertices.
// On a surface a boundary vertex slides along the boundary unless keepBoundary is set, so only the
// locked ones count there (a model made of open patches, nearly all boundary, would otherwise end
// far above its fixed vertices). A surface whose defects lock most of it may also take
// 8 log2(M / 4) levels, M the vertices that may move: what its rounds need to bring those down to a
// handful (still at most 8 log2(n) + 8 levels).
BuildPolicy::BuildPolicy(const Triangulation& t, const Options& options) : options_(options), surface_(t.isSurface()) {
  const bool boundaryMoves = t.isSurface() && !options.keepBoundary;
  uint32_t fixed = 0;
  for (uint32_t v = 0; v < t.inputVertexCount(); ++v)
    if (t.isAlive(v) && (t.isLocked(v) || (!boundaryMoves && t.isBoundary(v)))) ++fixed;
  fixed_ = fixed;
  const double n = t.vertexCount();
  double levels = 8 * std::log2(n / std::max<double>(1, fixed)) + 8;
  if (surface_) levels = std::max(levels, 8 * std::log2(shareBase(t.vertexCount()) / kGoal));
  levelLimit_ = std::min(options.maxLevels, static_cast<uint32_t>(std::max(2.0, std::floor(levels))));
  // A surface's levels below a small share of the input each cost a pass over every removed vertex
  // (a coarse star owns most of them) and add little: its build ends there.
  const uint32_t callerVertices = t.vertexCount() - static_cast<uint32_t>(t.copySources().size());
  floor_ = t.isSurface() ? std::max(options.minVertices, callerVertices / kSurfaceFloor) : options.minVertices;
}

Options BuildPolicy::roundFor(int levelCount, uint32_t vertexCount) const {
  Options round = options_;
  if (options_.priority != Priority::kError) return round;
  // A build to an error bound ends at the bound, not at the goal: no pressing towards it.
  if (options_.maxError < std::numeric_limits<double>::infinity()) return round;
  const double left = static_cast<double>(levelLimit_) - levelCount;
  const double vertices = shareBase(vertexCount);
  // Rounds press on towards a handful of vertices: planar ones of the whole level, surface ones of
  // those that may move (shareBase). Surface rounds stop early where contractions get dear
  // (surface_mode.h), and pressing switches that off, so a surface presses only when its budget is
  // really short.
  if (left >= 1 && vertices > kGoal)
    round.roundFraction = std::max(options_.roundFraction, 1 - std::pow(kGoal / vertices, 1 / left));
  return round;
}

}  // namespace rlod
