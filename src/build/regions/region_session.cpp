#include "build/regions/region_session.h"

#include <cstdlib>
#include <cstring>

#include "base/float_bound.h"
#include "base/radix_sort.h"
#include "mesh/triangulation.h"
#include "rounds/planar_mode.h"
#include "rounds/rounds.h"
#include "rounds/surface_mode.h"

namespace rlod {

namespace {

// Slot tags of a region: the build's number of the contraction that made the triangle, a halo
// triangle (another region's, never changed here), or one made this round, numbered within it
// until assignNumbers().
constexpr uint32_t kHalo = 0xFFFFFFFFu;
constexpr uint32_t kThisRound = 0x80000000u;

uint32_t bitsOf(float f) {
  uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  return bits;
}

template <typename Mode>
class RegionRounds final : public RegionSession, private ContractionRecorder {
 public:
  RegionRounds(bool surface, const Options& options) : surface_(surface), options_(options) {}

  Status build(RegionMesh mesh) override {
    const uint32_t triangles = static_cast<uint32_t>(mesh.makers.size());
    globalOf_ = std::move(mesh.globalOf);
    locked_ = std::move(mesh.locked);
    t_.buildFromParts(std::move(mesh.coordinates), mesh.corners.data(), triangles, mesh.noTwin.data(), locked_.data(),
                      surface_, mesh.callerCount, std::move(mesh.callerOf));
    t_.markRegion();
    t_.enableSlotTags();
    for (uint32_t s = 0; s < triangles; ++s) t_.setSlotTag(s, s < mesh.ownedTriangles ? mesh.makers[s] : kHalo);
    haloTriangles_ = triangles - mesh.ownedTriangles;
    rounds_ = std::make_unique<Rounds<Mode>>(t_, options_);
    if (options_.priority == Priority::kError) rounds_->startErrors();
    if (PointLists* lists = rounds_->pointLists()) {
      for (size_t i = 0; i < mesh.pointVertex.size(); ++i)
        lists->place(mesh.pointVertex[i], static_cast<int32_t>(mesh.pointTriangle[i]), mesh.pointError[i]);
      lists->finishPlacing(t_);
    }
    if (rounds_->hasPrices())
      for (uint32_t v = 0; v < mesh.price.size(); ++v)
        if (mesh.price[v] >= 0 && !locked_[v]) rounds_->setPrice(v, mesh.price[v]);
    for (uint32_t v = 0; v < mesh.reach.size(); ++v)
      if (mesh.reach[v] > 0) rounds_->raiseBorderReach(v, mesh.reach[v]);
    return Status::success();
  }

  void prepare(const Options& options, size_t fewest, uint32_t levelVertexCount,
               std::vector<uint32_t>& histogram) override {
    rounds_->beginSelection(options, fewest, levelVertexCount);
    buckets_.clear();
    rounds_->forEachPriceInLine([&](float price) { buckets_.push_back(bitsOf(price) >> kPriceBucketShift); });
    radixSort(
        buckets_.data(), buckets_.data() + buckets_.size(), [](uint32_t b) { return b; }, 4);
    histogram.clear();
    for (size_t i = 0; i < buckets_.size();) {
      size_t j = i + 1;
      while (j < buckets_.size() && buckets_[j] == buckets_[i]) ++j;
      histogram.push_back(buckets_[i]);
      histogram.push_back(static_cast<uint32_t>(j - i));
      i = j;
    }
  }

  uint32_t admit(double maxCost, uint32_t most) override {
    rounds_->admitUpTo(maxCost, most);
    return rounds_->chosenCount();
  }

  void contract(RegionRound& out) override {
    rounds_->finishSelection();
    const uint32_t before = t_.vertexCount();
    out_ = &out;
    out.records.clear();
    out.recordCount = 0;
    rounds_->contract(this, out.steps);
    out_ = nullptr;
    out.removed = before - t_.vertexCount();
    out.triangles = t_.triangleCount() - haloTriangles_;
    out.maxError = rounds_->carriesError() ? rounds_->levelMaxError() : 0;
    // A round frees two slots per contraction; giving them back keeps the region's memory in step.
    if (t_.freeSlotCount() > t_.slotCount() / 8) rounds_->compact();
  }

  void assignNumbers(uint32_t first) override {
    for (uint32_t s = 0; s < t_.slotCount(); ++s) {
      if (!t_.slotAlive(s)) continue;
      const uint32_t tag = t_.slotTag(s);
      if (tag != kHalo && (tag & kThisRound)) t_.setSlotTag(s, first + (tag & ~kThisRound));
    }
  }

  MeshParts exportParts() override {
    MeshParts parts;
    const PointLists* lists = rounds_->pointLists();
    for (uint32_t s = 0; s < t_.slotCount(); ++s) {
      if (!t_.slotAlive(s) || t_.slotTag(s) == kHalo) continue;
      const uint32_t triangle = parts.triangleCount();
      uint8_t open = 0;
      for (int e = 0; e < 3; ++e) {
        parts.corners.push_back(globalOf_[t_.corner(3 * s + e)]);
        if (t_.hasNoTwin(s, e)) open |= static_cast<uint8_t>(1 << e);
      }
      parts.makers.push_back(t_.slotTag(s));
      parts.noTwin.push_back(open);
      if (lists)
        lists->forEachPoint(static_cast<int32_t>(s), [&](uint32_t p) {
          parts.pointVertex.push_back(globalOf_[p]);
          parts.pointTriangle.push_back(triangle);
          parts.pointError.push_back(lists->error(p));
        });
    }
    for (uint32_t v = 0; v < globalOf_.size(); ++v) {
      if (!t_.isAlive(v) || locked_[v]) continue;
      const float price = rounds_->price(v);
      if (price < 0) continue;
      parts.priceVertex.push_back(globalOf_[v]);
      parts.price.push_back(price);
    }
    // Also a locked vertex's: a slide here may have raised it as an end of its closing edge.
    for (uint32_t v = 0; v < globalOf_.size(); ++v) {
      const float reach = t_.isAlive(v) ? rounds_->borderReach(v) : 0;
      if (reach <= 0) continue;
      parts.reachVertex.push_back(globalOf_[v]);
      parts.reach.push_back(reach);
    }
    return parts;
  }

  size_t memoryBytes() const override { return 0; }

 private:
  void recordContraction(const ContractionReport& report) override {
    const Star& star = report.star;
    std::vector<uint32_t>& w = out_->records;
    w.push_back(globalOf_[star.center]);
    w.push_back((star.closed ? 1u : 0u) | (report.starErrors ? 2u : 0u));
    w.push_back(static_cast<uint32_t>(star.link.size()));
    for (uint32_t u : star.link) w.push_back(globalOf_[u]);
    w.push_back(static_cast<uint32_t>(star.slots.size()));
    for (int32_t slot : star.slots) w.push_back(t_.slotTag(slot));
    if (report.starErrors) {
      for (size_t j = 0; j < star.slots.size(); ++j) w.push_back(bitsOf(report.starErrors[j]));
      w.push_back(bitsOf(roundedUp(report.error)));
    }
    for (int32_t slot : report.newSlots) t_.setSlotTag(slot, kThisRound | out_->recordCount);
    ++out_->recordCount;
  }

  const bool surface_;
  const Options options_;
  Triangulation t_;
  std::unique_ptr<Rounds<Mode>> rounds_;
  std::vector<uint32_t> globalOf_;
  std::vector<uint8_t> locked_;
  uint32_t haloTriangles_ = 0;
  std::vector<uint32_t> buckets_;
  RegionRound* out_ = nullptr;
};

}  // namespace

std::unique_ptr<RegionSession> RegionSession::create(bool surface, const Options& options) {
  if (surface) return std::make_unique<RegionRounds<SurfaceMode>>(true, options);
  return std::make_unique<RegionRounds<PlanarMode>>(false, options);
}

}  // namespace rlod
