#include "build/regions/async_build.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "build/regions/region_session.h"
#include "build/round_loop.h"
#include "mesh/triangulation.h"
#include "rounds/planar_mode.h"
#include "rounds/rounds.h"
#include "rounds/surface_mode.h"

namespace rlod {

Status AsyncBuild::start(HierarchyInput input, const Options& options) {
  start_ = std::chrono::steady_clock::now();
  Triangulation t;
  SurfaceRepairs repairs;
  const Status status = triangulateInput(input, options, t, repairs);
  if (!status.ok) return status;
  options_ = options;
  surface_ = t.isSurface();
  planarWithHeights_ = !surface_ && t.coordinates().hasHeights();
  byError_ = options.priority == Priority::kError && (surface_ || planarWithHeights_);
  policy_ = std::make_unique<BuildPolicy>(t, options);
  assembler_ = std::make_unique<HierarchyAssembler>(t, std::move(input.indices), repairs, planarWithHeights_);
  parts_ = partsOf(t);
  locked_.assign(t.inputVertexCount(), 0);
  for (uint32_t v = 0; v < t.inputVertexCount(); ++v) locked_[v] = t.isLocked(v) ? 1 : 0;
  callerVertexCount_ = t.callerVertexCount();
  if (surface_) noise_ = SurfaceMode::inputNoise(t);
  copySources_ = t.copySources();
  inputVertices_ = vertices_ = t.vertexCount();
  coordinates_ = t.takeCoordinates();
  return Status::success();
}

bool AsyncBuild::nextRound(RoundPlan& plan) const {
  const uint32_t callerVertices = vertices_ - static_cast<uint32_t>(copySources_.size());
  if (!policy_->mayContinue(assembler_->levelCount(), callerVertices)) return false;
  plan.options = policy_->roundFor(assembler_->levelCount(), vertices_);
  plan.want = roundWant(plan.options, vertices_, policy_->shareBase(vertices_), byError_);
  plan.fewest = roundFewest(plan.options, policy_->shareBase(vertices_));
  // Surface rounds stop early before contractions dearer than kEarlyStop times the level's error,
  // unless the policy presses them for depth (SurfaceMode::dearest, for the whole level).
  plan.dearest = std::numeric_limits<double>::infinity();
  if (surface_ && byError_ && !(plan.options.roundFraction > options_.roundFraction))
    plan.dearest = std::max(SurfaceMode::kEarlyStop * levelError_, noise_);
  return true;
}

uint32_t AsyncBuild::Line::processedBelow(uint32_t bucket) const {
  const auto it = std::upper_bound(buckets.begin(), buckets.end(), bucket);
  return it == buckets.begin() ? 0 : below[it - buckets.begin() - 1];
}

void AsyncBuild::beginChoice(const RoundPlan& plan, std::vector<std::vector<uint32_t>> histograms) {
  plan_ = plan;
  lines_.assign(histograms.size(), Line());
  if (yields_.size() != histograms.size()) yields_.assign(histograms.size(), 0.5);
  for (size_t r = 0; r < histograms.size(); ++r) {
    const std::vector<uint32_t>& h = histograms[r];
    uint32_t sum = 0;
    for (size_t i = 0; i + 1 < h.size(); i += 2) {
      lines_[r].buckets.push_back(h[i]);
      lines_[r].below.push_back(sum += h[i + 1]);
    }
  }
  iteration_ = 0;
  lastBucket_ = -1;
}

bool AsyncBuild::nextBound(const std::vector<uint32_t>& admitted, double& bound, std::vector<uint32_t>& caps) {
  constexpr int kIterations = 4;
  uint64_t total = 0;
  for (uint32_t a : admitted) total += a;
  uint32_t lastOfAll = 0;
  bool any = false;
  for (const Line& line : lines_)
    if (!line.buckets.empty()) lastOfAll = std::max(lastOfAll, line.buckets.back()), any = true;
  auto upper = [](int64_t bucket) {
    const uint32_t bits = static_cast<uint32_t>(((bucket + 1) << kPriceBucketShift) - 1);
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return static_cast<double>(f);
  };
  if (iteration_ > 0) {
    // What each region took of the entries its line had up to the last bound.
    for (size_t r = 0; r < lines_.size(); ++r) {
      const uint32_t processed = lines_[r].processedBelow(static_cast<uint32_t>(lastBucket_));
      if (processed > 0) yields_[r] = (admitted[r] + 1.0) / (processed + 2.0);
    }
    if (total >= 0.97 * plan_.want || iteration_ >= kIterations || !any || lastBucket_ >= lastOfAll) return false;
    if (total >= plan_.fewest && upper(lastBucket_) >= plan_.dearest) return false;
  }
  caps.assign(lines_.size(), 0xFFFFFFFFu);
  if (!any) {
    bound = std::numeric_limits<double>::infinity();
    ++iteration_;
    lastBucket_ = 0;
    return iteration_ == 1;
  }
  // Estimated count once a bound ends in `bucket`.
  auto estimate = [&](int64_t bucket) {
    double e = static_cast<double>(total);
    for (size_t r = 0; r < lines_.size(); ++r) {
      const uint32_t from = lastBucket_ < 0 ? 0 : lines_[r].processedBelow(static_cast<uint32_t>(lastBucket_));
      e += yields_[r] * (lines_[r].processedBelow(static_cast<uint32_t>(bucket)) - from);
    }
    return e;
  };
  // The first bound aims a little short: undershooting costs another step, overshooting cannot be
  // taken back.
  double target = (iteration_ == 0 ? 0.9 : 1.0) * plan_.want;
  if (std::isfinite(plan_.dearest)) {
    uint32_t dearBits;
    const float dear = static_cast<float>(plan_.dearest);
    std::memcpy(&dearBits, &dear, sizeof dearBits);
    const int64_t dearBucket = dearBits >> kPriceBucketShift;
    // Past the fewest a round takes nothing dearer than `dearest`; before, whatever it needs.
    const double upToDearest = estimate(std::max<int64_t>(dearBucket, lastBucket_ + 1));
    target = upToDearest >= plan_.fewest ? std::min(target, upToDearest) : static_cast<double>(plan_.fewest);
  }
  // The smallest bucket past the last whose estimate reaches the target (or the last of all).
  std::vector<uint32_t> candidates;
  for (const Line& line : lines_)
    for (uint32_t b : line.buckets)
      if (b > lastBucket_) candidates.push_back(b);
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  int64_t chosen = lastOfAll;
  for (uint32_t b : candidates)
    if (estimate(b) >= target) {
      chosen = b;
      break;
    }
  bound = chosen >= lastOfAll ? std::numeric_limits<double>::infinity() : upper(chosen);
  if (std::isfinite(plan_.dearest) && total + 0.0 >= plan_.fewest) bound = std::min(bound, plan_.dearest);
  // Caps: what the round still wants, shared by each region's expected count up to the bound.
  std::vector<double> expected(lines_.size());
  double sum = 0;
  for (size_t r = 0; r < lines_.size(); ++r) {
    const uint32_t from = lastBucket_ < 0 ? 0 : lines_[r].processedBelow(static_cast<uint32_t>(lastBucket_));
    expected[r] = yields_[r] * (lines_[r].processedBelow(static_cast<uint32_t>(chosen)) - from);
    sum += expected[r];
  }
  const double left = plan_.want > total ? static_cast<double>(plan_.want - total) : 0.0;
  for (size_t r = 0; r < lines_.size(); ++r)
    caps[r] = admitted[r] + static_cast<uint32_t>(std::ceil(sum > 0 ? left * expected[r] / sum : left / lines_.size()));
  lastBucket_ = chosen;
  ++iteration_;
  return true;
}

std::vector<RegionMesh> AsyncBuild::partition(int regions, int parity, uint32_t& lockedVertices) {
  const BuildVertices vertices{&coordinates_, &locked_, callerVertexCount_, &copySources_, surface_};
  std::vector<RegionMesh> meshes = rlod::partition(parts_, vertices, regions, parity, lockedVertices);
  parts_.clear();
  return meshes;
}

uint32_t AsyncBuild::appendRecords(const uint32_t* w, size_t wordCount, uint32_t recordCount) {
  const uint32_t first = assembler_->recordCount() + 1;
  size_t at = 0;
  for (uint32_t r = 0; r < recordCount && at < wordCount; ++r) {
    const uint32_t center = w[at++];
    const uint32_t flags = w[at++];
    const uint32_t L = w[at++];
    link_.assign(w + at, w + at + L);
    at += L;
    const uint32_t S = w[at++];
    makers_.assign(w + at, w + at + S);
    at += S;
    const bool withErrors = flags & 2;
    float error = 0;
    if (withErrors) {
      starErrors_.resize(S);
      if (S) std::memcpy(starErrors_.data(), w + at, S * sizeof(float));
      at += S;
      std::memcpy(&error, w + at, sizeof error);
      ++at;
    }
    if (assembler_->appendRecord(coordinates_, center, flags & 1, link_, makers_,
                                 withErrors ? starErrors_.data() : nullptr, error) == 0)
      return 0;
  }
  return first;
}

bool AsyncBuild::endRound(uint32_t removed, const std::vector<uint32_t>& steps, uint32_t triangles, double maxError,
                          const Progress& progress, bool& cancelled) {
  cancelled = false;
  if (removed == 0) return ++idleRounds_ < 2;
  idleRounds_ = 0;
  vertices_ -= removed;
  levelError_ = maxError;
  RoundStats stats;
  stats.removed = removed;
  stats.steps = steps;
  const uint32_t callerVertices = vertices_ - static_cast<uint32_t>(copySources_.size());
  if (byError_) {
    // As in one instance (round_loop.h): a surface's bound never falls below the previous level's.
    double error = maxError;
    if (surface_) error = std::max(error, assembler_->levelError(assembler_->levelCount() - 1));
    assembler_->endLevel(std::move(stats), callerVertices, triangles, error);
  } else {
    assembler_->endLevel(std::move(stats), callerVertices, triangles);
  }
  if (progress && !progress(assembler_->levelCount() - 1, callerVertices)) cancelled = true;
  return !cancelled;
}

namespace {

template <typename Mode>
Status finishIn(Triangulation& t, const Options& options, const MeshParts& parts, const BuildPolicy& policy,
                HierarchyAssembler& assembler, bool planarWithHeights, const Progress& progress,
                std::chrono::steady_clock::time_point start, Hierarchy& out) {
  Rounds<Mode> rounds(t, options);
  if (options.priority == Priority::kError) rounds.startErrors();
  if (PointLists* lists = rounds.pointLists()) {
    for (size_t i = 0; i < parts.pointVertex.size(); ++i)
      lists->place(parts.pointVertex[i], static_cast<int32_t>(parts.pointTriangle[i]), parts.pointError[i]);
    lists->finishPlacing(t);
  }
  if (rounds.hasPrices())
    for (size_t i = 0; i < parts.priceVertex.size(); ++i) rounds.setPrice(parts.priceVertex[i], parts.price[i]);
  for (size_t i = 0; i < parts.reachVertex.size(); ++i) rounds.raiseBorderReach(parts.reachVertex[i], parts.reach[i]);
  return roundsToHierarchy(t, rounds, policy, assembler, planarWithHeights, progress, start, out);
}

}  // namespace

Status AsyncBuild::finish(const Progress& progress, Hierarchy& out) {
  // The whole mesh in this instance, in the build's own ids: nothing is locked but what the build locks.
  Triangulation t;
  t.buildFromParts(std::move(coordinates_), parts_.corners.data(), parts_.triangleCount(), parts_.noTwin.data(),
                   locked_.data(), surface_, callerVertexCount_, copySources_);
  t.enableSlotTags();
  for (uint32_t s = 0; s < parts_.triangleCount(); ++s) t.setSlotTag(s, parts_.makers[s]);
  const MeshParts parts = std::move(parts_);
  parts_.clear();
  if (surface_) return finishIn<SurfaceMode>(t, options_, parts, *policy_, *assembler_, false, progress, start_, out);
  return finishIn<PlanarMode>(t, options_, parts, *policy_, *assembler_, planarWithHeights_, progress, start_, out);
}

}  // namespace rlod
