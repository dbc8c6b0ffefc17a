// The build: checks the input, runs the rounds over its triangulation (planar mode: rounds.h; surface
// mode: surface_rounds.h) and records them into the Hierarchy. As each star is replaced, the builder
// appends the contraction's record to the log, tags the new triangles with it and counts the DAG's
// nodes and parent links.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "build_hierarchy.h"
#include "float_bound.h"
#include "predicates.h"
#include "rounds.h"
#include "surface_rounds.h"
#include "triangulation.h"

namespace rlod {

class HierarchyBuilder : private StarListener {
 public:
  // `t` is the input, pinned; `inputIndices` what it was built from (the hierarchy keeps them as
  // level 0). `t` ends as the coarsest level and its coordinates move into the hierarchy.
  HierarchyBuilder(Hierarchy& out, Triangulation& t, ReallocArray<uint32_t> inputIndices,
                   const SurfaceRepairs& repairs);
  // `start`: when buildHierarchy() was called, for Hierarchy::buildMs().
  Status run(const Options& options, const Progress& progress, std::chrono::steady_clock::time_point start);

 private:
  template <typename Rounds>
  Status runRounds(Rounds& rounds, const Options& options, const Progress& progress);
  // The level's vertices as the caller counts them (copies of a split vertex are one).
  uint32_t callerVertexCount() const { return t_.vertexCount() - static_cast<uint32_t>(t_.copySources().size()); }
  void onStarReplaced(const Star& star, const std::vector<int32_t>& triangles,
                      const std::vector<int32_t>& newSlots) override;
  uint64_t countParents(const Star& star, const std::vector<int32_t>& triangles);
  void fanSides(const Star& star, int target);
  void keepCoarsestLevel(const RoundRunner* runner);
  Hierarchy::CutBound cutBound(const Star& star) const;
  void measureCutGrid();
  uint32_t fixedVertexCount() const;
  uint32_t depthBudget(uint32_t fixed) const;
  Options roundFor(const Options& options, uint32_t levelLimit, double goal) const;

  Hierarchy& h_;
  Triangulation& t_;
  RoundRunner* runner_ = nullptr;  // during a planar run()
  bool logFull_ = false;
  std::vector<uint32_t> makers_;   // scratch
  std::vector<int> sideOfChord_;   // scratch for fan contractions
};

HierarchyBuilder::HierarchyBuilder(Hierarchy& out, Triangulation& t, ReallocArray<uint32_t> inputIndices,
                                   const SurfaceRepairs& repairs)
    : h_(out), t_(t) {
  if (t.coordinates().hasHeights() && !t.isSurface()) measureCutGrid();
  h_.inputIndices_ = std::move(inputIndices);
  h_.flippedInput_ = t.flippedInput();
  h_.surface_ = t.isSurface();
  h_.repairs_ = repairs;
  h_.callerVertexCount_ = t.callerVertexCount();
  h_.copySources_ = t.copySources();
  h_.madeBy_.assign(1, 0);
  h_.nodes_ = t.triangleCount();
  // Level 0 is the caller's buffer as given (in surface mode with any triangles the build left out).
  uint32_t inputVertices = t.vertexCount();
  if (t.isSurface()) {
    std::vector<uint8_t> used(t.callerVertexCount(), 0);
    for (size_t i = 0; i < h_.inputIndices_.size(); ++i) used[h_.inputIndices_[i]] = 1;
    inputVertices = static_cast<uint32_t>(std::count(used.begin(), used.end(), 1));
  }
  h_.levelVertices_.assign(1, inputVertices);
  h_.levelTriangles_.assign(1, static_cast<uint32_t>(h_.inputIndices_.size() / 3));
  h_.levelErrors_.assign(1, 0.0);
  t.enableSlotTags();  // every input triangle: made by "contraction 0"
}

// The depth the rounds may reach: 8 log2(n / (m + b)) + 8 levels, m the vertices that never move
// (pinned, or ends of pinned edges) and b the boundary vertices. Rounds that remove the cheapest
// fifth of a level stay well inside it on terrains; a mesh made mostly of boundary reaches it, and
// then its rounds take more (see roundFor) and its coarsest level keeps more vertices.
uint32_t HierarchyBuilder::fixedVertexCount() const {
  uint32_t fixed = 0;
  for (uint32_t v = 0; v < t_.inputVertexCount(); ++v)
    if (t_.isAlive(v) && (t_.isLocked(v) || t_.isBoundary(v))) ++fixed;
  return fixed;
}

uint32_t HierarchyBuilder::depthBudget(uint32_t fixed) const {
  const double n = t_.vertexCount();
  const double levels = 8 * std::log2(n / std::max<double>(1, fixed)) + 8;
  return static_cast<uint32_t>(std::max(2.0, std::floor(levels)));
}

// The round's options: under priority kError the share of the level a round removes grows, when
// the depth budget runs short, to what reaches `goal` vertices in the levels left.
Options HierarchyBuilder::roundFor(const Options& options, uint32_t levelLimit, double goal) const {
  Options round = options;
  if (options.priority != Priority::kError) return round;
  const double left = static_cast<double>(levelLimit) - h_.levelCount();
  const double vertices = t_.vertexCount();
  if (left >= 1 && vertices > goal)
    round.roundFraction = std::max(options.roundFraction, 1 - std::pow(goal / vertices, 1 / left));
  return round;
}

Status HierarchyBuilder::run(const Options& options, const Progress& progress,
                             std::chrono::steady_clock::time_point start) {
  Status status;
  if (t_.isSurface()) {
    SurfaceRounds rounds(t_, options);
    status = runRounds(rounds, options, progress);
    // The rounds bound every level's error (surface_rounds.h); there are no cuts on a surface.
    h_.errorsReady_ = true;
  } else {
    RoundRunner runner(t_);
    runner_ = &runner;
    status = runRounds(runner, options, progress);
    runner_ = nullptr;
    // Rounds that carried the error measured every level exactly; otherwise levelMaxErrors() measures
    // them when first asked.
    h_.errorsReady_ = runner.carriesError();
    if (!h_.errorsReady_) h_.levelErrors_.clear();
    // Without a round the input is the coarsest level and every error is 0.
    h_.supportsCuts_ = t_.coordinates().hasHeights() && options.priority == Priority::kError &&
                       (runner.carriesError() || h_.rounds_.empty());
    if (status.ok) keepCoarsestLevel(&runner);
  }
  if (!status.ok) return status;
  if (t_.isSurface()) keepCoarsestLevel(nullptr);
  h_.coordinates_ = t_.takeCoordinates();
  h_.buildMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return Status::success();
}

template <typename Rounds>
Status HierarchyBuilder::runRounds(Rounds& rounds, const Options& options, const Progress& progress) {
  const uint32_t fixed = fixedVertexCount();
  const uint32_t levelLimit = std::min(options.maxLevels, depthBudget(fixed));
  // Planar rounds press on towards a handful of vertices. Surface rounds stop early where
  // contractions get dear (surface_rounds.h), and pressing switches that off: they press only
  // towards the m + b vertices the budget is measured against, so that a boundary-heavy surface
  // keeps its early stops until the budget is really short.
  const double goal = t_.isSurface() ? std::max(4.0, static_cast<double>(fixed)) : 4.0;
  int idleRounds = 0;
  while (static_cast<uint32_t>(h_.levelCount()) < levelLimit) {
    const uint32_t vertices = t_.vertexCount();
    if (callerVertexCount() <= options.minVertices) break;
    const uint32_t chosen = rounds.select(roundFor(options, levelLimit, goal));
    if (chosen == 0 || static_cast<double>(chosen) < options.stopFraction * vertices) break;
    RoundStats stats;
    rounds.contract(this, stats.steps);
    if (logFull_) return Status::error("the hierarchy outgrew its 4 GiB log");
    // In surface mode a chosen contraction whose link condition an earlier one in the round broke
    // waits (surface_rounds.h); a round left with none is no level, and two in a row end the build.
    stats.removed = vertices - t_.vertexCount();
    if (stats.removed == 0) {
      if (++idleRounds == 2) break;
      continue;
    }
    idleRounds = 0;
    h_.rounds_.push_back(std::move(stats));
    h_.madeBy_.push_back(h_.log_.size());
    h_.levelVertices_.push_back(callerVertexCount());
    h_.levelTriangles_.push_back(t_.triangleCount());
    if (rounds.carriesError()) {
      // On a surface a re-dealt vertex may come nearer the surface, so a level's own bound can
      // fall below the previous level's: the bound reported is never below the previous one (still
      // a bound, and levels read by error stay in order). Planar errors are exact as measured.
      const double error = rounds.levelMaxError();
      h_.levelErrors_.push_back(t_.isSurface() ? std::max(error, h_.levelErrors_.back()) : error);
    }
    // A round frees two slots per contraction; giving them back lets the log grow into that memory.
    if (t_.freeSlotCount() > t_.slotCount() / 8) rounds.compact();
    if (progress && !progress(static_cast<int>(h_.rounds_.size()), callerVertexCount())) return Status::cancel();
  }
  return Status::success();
}

// `runner`: the planar rounds, whose carried errors cuts read; null in surface mode.
void HierarchyBuilder::keepCoarsestLevel(const RoundRunner* runner) {
  for (uint32_t s = 0; s < t_.slotCount(); ++s) {
    if (!t_.slotAlive(s)) continue;
    for (int i = 0; i < 3; ++i) h_.finalCorners_.push_back(t_.corner(3 * s + i));
    h_.finalMakers_.push_back(t_.slotTag(s));
    if (runner) h_.finalErrors_.push_back(runner->carriesError() ? static_cast<float>(runner->triangleError(s)) : 0.0f);
  }
}

// 65535 steps over the bounding box of the used vertices on each axis (a flat axis gets step 1).
void HierarchyBuilder::measureCutGrid() {
  const Coordinates& xyz = t_.coordinates();
  double lo[3], hi[3];
  for (int i = 0; i < 3; ++i) lo[i] = std::numeric_limits<double>::infinity(), hi[i] = -lo[i];
  for (uint32_t v = 0; v < t_.inputVertexCount(); ++v) {
    if (!t_.isAlive(v)) continue;
    const double p[3] = {xyz.x(v), xyz.y(v), xyz.z(v)};
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  }
  Hierarchy::CutGrid& grid = h_.cutGrid_;
  for (int i = 0; i < 3; ++i) {
    grid.origin[i] = lo[i];
    grid.step[i] = hi[i] > lo[i] ? (hi[i] - lo[i]) / 65534 : 1;
  }
}

// The contraction's error and box (Hierarchy::CutBound): its own new triangles' error and the box of
// its star, grown to hold those of the contractions that made its star's triangles.
Hierarchy::CutBound HierarchyBuilder::cutBound(const Star& star) const {
  const Coordinates& xyz = t_.coordinates();
  const Hierarchy::CutGrid& grid = h_.cutGrid_;
  Hierarchy::CutBound b;
  b.error = roundedUp(runner_->contractionError());
  // The star's box in coordinates first: below() and above() are monotone, so the grid steps of
  // its corners are those of the extremes.
  double lo[3] = {xyz.x(star.center), xyz.y(star.center), xyz.z(star.center)};
  double hi[3] = {lo[0], lo[1], lo[2]};
  for (uint32_t u : star.link) {
    const double p[3] = {xyz.x(u), xyz.y(u), xyz.z(u)};
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  }
  for (int i = 0; i < 3; ++i) b.lo[i] = grid.below(i, lo[i]), b.hi[i] = grid.above(i, hi[i]);
  for (uint32_t m : makers_) {
    if (m == 0) continue;
    const Hierarchy::CutBound made = h_.cutBound(m);
    b.error = std::max(b.error, made.error);
    for (int i = 0; i < 3; ++i) b.lo[i] = std::min(b.lo[i], made.lo[i]), b.hi[i] = std::max(b.hi[i], made.hi[i]);
  }
  return b;
}

void HierarchyBuilder::onStarReplaced(const Star& star, const std::vector<int32_t>& triangles,
                                      const std::vector<int32_t>& newSlots) {
  // The star's slots were reused for the new triangles, but their tags still name the old ones' makers.
  const int sectors = static_cast<int>(star.slots.size());
  makers_.resize(sectors);
  for (int j = 0; j < sectors; ++j) makers_[j] = t_.slotTag(star.slots[j]);
  const bool errors = runner_ && runner_->carriesError();
  const uint32_t c = h_.log_.append(star.center, star.closed, star.link, makers_.data(),
                                    errors ? runner_->starErrors().data() : nullptr);
  if (c == 0) logFull_ = true;
  for (int32_t slot : newSlots) t_.setSlotTag(slot, c);
  h_.nodes_ += newSlots.size();
  h_.edges_ += countParents(star, triangles);
  if (errors) h_.appendCutBound(cutBound(star));
}

// Parent links of the new triangles: each overlaps the old sectors (center, link[j], link[j+1]) that
// its angular range seen from the centre covers. The centre lies in the star's kernel, so: if it is
// strictly beyond edge (a, b) of the triangle, or on that edge, the range runs from b round to a;
// otherwise the triangle contains the centre and covers every sector.
uint64_t HierarchyBuilder::countParents(const Star& star, const std::vector<int32_t>& triangles) {
  const int L = star.size();
  const int sectors = static_cast<int>(star.slots.size());
  const size_t count = triangles.size() / 3;
  // On a surface, overlap has no meaning: every new triangle links to every old sector.
  if (t_.isSurface()) return static_cast<uint64_t>(count) * sectors;
  const Coordinates& xy = t_.coordinates();
  const double cx = xy.x(star.center), cy = xy.y(star.center);
  auto px = [&](int p) { return xy.x(star.link[p]); };
  auto py = [&](int p) { return xy.y(star.link[p]); };
  // A 1-step contraction of an interior vertex is a fan from its target: its sectors follow from
  // L - 3 orientations instead of three per triangle.
  bool fan = star.closed;
  for (size_t t = 0; fan && t < count; ++t) fan = triangles[3 * t] == triangles[0];
  if (fan) fanSides(star, triangles[0]);
  uint64_t links = 0;
  for (size_t t = 0; t < count; ++t) {
    const int* q = &triangles[3 * t];
    int side[3];
    if (fan) {
      // Triangle (t, u_j, u_j+1): its edges (t, u_j) and (u_j+1, t) are chords of the fan.
      side[0] = sideOfChord_[q[1]];
      side[1] = 1;  // a link edge: the old star triangle over it is positive
      side[2] = -sideOfChord_[q[2]];
    } else {
      for (int i = 0; i < 3; ++i) {
        const int a = q[i], b = q[(i + 1) % 3];
        side[i] = orientSign(cx, cy, px(a), py(a), px(b), py(b));
      }
    }
    int edge = -1;
    for (int i = 0; i < 3 && edge < 0; ++i)
      if (side[i] < 0) edge = i;
    for (int i = 0; i < 3 && edge < 0; ++i)
      if (side[i] == 0) edge = i;
    if (edge < 0) {
      links += sectors;
      continue;
    }
    const int from = q[(edge + 1) % 3];
    int to = q[edge];
    if (to <= from) to += L;
    links += to - from;
  }
  return links;
}

void HierarchyBuilder::fanSides(const Star& star, int target) {
  const int L = star.size();
  sideOfChord_.resize(L);
  const uint32_t c = star.center, t = star.link[target];
  const Coordinates& xy = t_.coordinates();
  for (int step = 1; step < L; ++step) {
    const int j = (target + step) % L;
    if (step == 1) sideOfChord_[j] = 1;
    else if (step == L - 1) sideOfChord_[j] = -1;
    else {
      const uint32_t u = star.link[j];
      sideOfChord_[j] = orientSign(xy.x(c), xy.y(c), xy.x(t), xy.y(t), xy.x(u), xy.y(u));
    }
  }
}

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
  HierarchyBuilder builder(out, t, std::move(input.indices), repairs);
  status = builder.run(options, progress, start);
  if (!status.ok) out.clear();
  return status;
}

}  // namespace rlod
