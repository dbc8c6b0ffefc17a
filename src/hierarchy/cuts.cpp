#include "hierarchy/cuts.h"

#include <algorithm>
#include <functional>

namespace rlod {

// ---- Criteria ----

CutCriterion CutCriterion::byError(double maxError) {
  CutCriterion c;
  c.kind = Kind::kError;
  c.maxError = maxError;
  return c;
}

CutCriterion CutCriterion::byView(const double eye[3], double fovY, double viewportHeight, double pixelError) {
  CutCriterion c;
  c.kind = Kind::kView;
  for (int i = 0; i < 3; ++i) c.eye[i] = eye[i];
  c.fovY = fovY;
  c.viewportHeight = viewportHeight;
  c.pixelError = pixelError;
  return c;
}

bool CutCriterion::accepts(const Hierarchy::CutGrid& grid, const Hierarchy::CutBound& b) const {
  if (kind == Kind::kError) return acceptsError(b.error);
  // Distance from the eye to the contraction's box. Every step is monotone in the box's bounds
  // (the grid's coordinates, differences, max, squares, sums, square root all round monotonically),
  // so a box holding another is never found farther: acceptance never skips a dependency, even in
  // floating point.
  double squared = 0;
  for (int i = 0; i < 3; ++i) {
    const double gap = std::max(0.0, std::max(grid.at(i, b.lo[i]) - eye[i], eye[i] - grid.at(i, b.hi[i])));
    squared += gap * gap;
  }
  return b.error * pixelsPerUnit() <= pixelError * std::sqrt(squared) * kMargin;
}

// ---- From scratch ----

namespace {

// Down from the coarsest level: a triangle whose maker the criterion rejects gives way to its
// maker's star, whose triangles are kept or give way in turn. A rejected contraction is expanded
// once, however many of its triangles lead to it, and everything rejected that it depends on is
// reached the same way. emit(corners, error, record, sector) for each triangle of the cut, with
// record 0 for the coarsest level (sector = its index there); expanded[c] ends 1 for each
// contraction left out.
// A contraction depends only on earlier ones, so the rejected ones are expanded in decreasing
// number: the log is read backwards in the order it was written, not wherever a stack would jump.
template <typename Emit>
void walkDown(const Hierarchy& h, const CutCriterion& criterion, std::vector<uint8_t>& expanded, Emit emit) {
  const std::vector<uint32_t>& corners = h.coarsestCorners();
  const std::vector<uint32_t>& makers = h.coarsestMakers();
  const std::vector<float>& finalErrors = h.finalErrors();
  expanded.assign(h.log().size() + 1, 0);
  uint32_t highest = 0;
  size_t outstanding = 0;  // expanded, not yet read
  auto expand = [&](uint32_t m) {
    if (expanded[m]) return;
    expanded[m] = 1;
    highest = std::max(highest, m);
    ++outstanding;
  };
  for (size_t k = 0; k < makers.size(); ++k) {
    if (criterion.accepts(h, makers[k]))
      emit(&corners[3 * k], finalErrors[k], 0u, static_cast<int>(k));
    else
      expand(makers[k]);
  }
  ContractionRecord record;
  uint32_t sector[3];
  for (uint32_t c = highest; outstanding > 0; --c) {
    if (!expanded[c]) continue;
    --outstanding;
    h.log().read(c, record);
    for (int j = 0; j < record.sectors(); ++j) {
      const uint32_t m = record.makers[j];
      if (criterion.accepts(h, m)) {
        record.sector(j, sector);
        emit(sector, record.errors[j], c, j);
      } else {
        expand(m);
      }
    }
  }
}

uint32_t countVertices(const std::vector<uint32_t>& indices, uint32_t vertexCount) {
  std::vector<uint8_t> used(vertexCount, 0);
  uint32_t count = 0;
  for (uint32_t v : indices) count += !used[v], used[v] = 1;
  return count;
}

}  // namespace

void extractCut(const Hierarchy& h, const CutCriterion& criterion, Cut& out) {
  out.indices.clear();
  out.maxError = 0;
  std::vector<uint8_t> expanded;
  walkDown(h, criterion, expanded, [&](const uint32_t corners[3], float error, uint32_t, int) {
    out.indices.insert(out.indices.end(), corners, corners + 3);
    out.maxError = std::max(out.maxError, static_cast<double>(error));
  });
  out.vertexCount = countVertices(out.indices, h.coordinates().size());
}

// ---- Incremental ----

void IncrementalCut::Front::add(uint32_t c, const Hierarchy::CutBound& b) {
  position[c] = static_cast<uint32_t>(entries.size());
  entries.push_back({c, b});
  added.push_back(c);
}

void IncrementalCut::Front::remove(uint32_t c) {
  const uint32_t at = position[c];
  entries[at] = entries.back();
  position[entries[at].contraction] = at;
  entries.pop_back();
  position[c] = kNone;
}

IncrementalCut::IncrementalCut(const Hierarchy& h) : h_(h) {
  const ContractionLog& log = h.log();
  const uint32_t records = log.size();
  // Triangle ids, makers and consumers (one pass over the records), and per contraction the
  // triangles it made (CSR).
  sectorBase_.assign(records + 2, 0);
  for (uint32_t c = 1; c <= records; ++c) {
    log.read(c, record_);
    sectorBase_[c + 1] = sectorBase_[c] + static_cast<uint32_t>(record_.sectors());
    for (int j = 0; j < record_.sectors(); ++j) {
      makerOf_.push_back(record_.makers[j]);
      consumerOf_.push_back(c);
    }
  }
  for (uint32_t m : h.coarsestMakers()) {
    makerOf_.push_back(m);
    consumerOf_.push_back(kNone);
  }
  const uint32_t ids = static_cast<uint32_t>(makerOf_.size());
  madeStart_.assign(records + 2, 0);
  for (uint32_t id = 0; id < ids; ++id) ++madeStart_[makerOf_[id] + 1];
  for (uint32_t c = 0; c <= records; ++c) madeStart_[c + 1] += madeStart_[c];
  made_.resize(ids);
  std::vector<uint32_t> fill(madeStart_.begin(), madeStart_.end() - 1);
  for (uint32_t id = 0; id < ids; ++id) made_[fill[makerOf_[id]]++] = id;
  applied_.assign(records + 1, 0);
  applied_[0] = 1;
  position_.assign(ids, kNone);
  uses_.assign(h.coordinates().size(), 0);
  undoable_.position.assign(records + 1, kNone);
  applicable_.position.assign(records + 1, kNone);
}

void IncrementalCut::start(const CutCriterion& criterion) {
  // The first cut from the coarsest level down, as extractCut() finds it; then the fronts.
  std::vector<uint8_t> expanded;
  walkDown(h_, criterion, expanded, [&](const uint32_t corners[3], float error, uint32_t record, int j) {
    expose(record == 0 ? finalId(static_cast<uint32_t>(j)) : sectorBase_[record] + static_cast<uint32_t>(j), corners,
           error);
  });
  for (uint32_t c = 1; c < applied_.size(); ++c) applied_[c] = !expanded[c];
  for (uint32_t c = 1; c < applied_.size(); ++c) refreshFronts(c);
  undoable_.added.clear();
  applicable_.added.clear();
  started_ = true;
}

void IncrementalCut::expose(uint32_t id, const uint32_t corners[3], float error) {
  position_[id] = static_cast<uint32_t>(ids_.size());
  ids_.push_back(id);
  corners_.insert(corners_.end(), corners, corners + 3);
  errors_.push_back(error);
  for (int i = 0; i < 3; ++i) vertices_ += uses_[corners[i]]++ == 0;
  ++changed_;
}

void IncrementalCut::hide(uint32_t id) {
  // The last triangle of the cut takes the hidden one's place.
  const uint32_t at = position_[id], last = static_cast<uint32_t>(ids_.size()) - 1;
  for (int i = 0; i < 3; ++i) vertices_ -= --uses_[corners_[3 * at + i]] == 0;
  if (at != last) {
    ids_[at] = ids_[last];
    errors_[at] = errors_[last];
    std::copy(corners_.begin() + 3 * last, corners_.begin() + 3 * last + 3, corners_.begin() + 3 * at);
    position_[ids_[at]] = at;
  }
  ids_.pop_back();
  errors_.pop_back();
  corners_.resize(3 * static_cast<size_t>(last));
  position_[id] = kNone;
  ++changed_;
}

bool IncrementalCut::madeAllExposed(uint32_t c) const {
  for (uint32_t k = madeStart_[c]; k < madeStart_[c + 1]; ++k)
    if (!exposed(made_[k])) return false;
  return true;
}

bool IncrementalCut::starAllExposed(uint32_t c) const {
  for (uint32_t id = sectorBase_[c]; id < sectorBase_[c + 1]; ++id)
    if (!exposed(id)) return false;
  return true;
}

void IncrementalCut::refreshFronts(uint32_t c) {
  if (c == 0) return;
  const bool undoable = applied_[c] && madeAllExposed(c), applicable = !applied_[c] && starAllExposed(c);
  if (undoable != undoable_.has(c)) undoable ? undoable_.add(c, h_.cutBound(c)) : undoable_.remove(c);
  if (applicable != applicable_.has(c)) applicable ? applicable_.add(c, h_.cutBound(c)) : applicable_.remove(c);
}

void IncrementalCut::exposeMadeBy(uint32_t c) {
  // The triangles c made are sectors of the records of their consumers (or of the coarsest level).
  uint32_t sector[3];
  uint32_t loaded = kNone;
  for (uint32_t k = madeStart_[c]; k < madeStart_[c + 1]; ++k) {
    const uint32_t id = made_[k], consumer = consumerOf_[id];
    if (consumer == kNone) {
      const uint32_t f = id - sectorBase_.back();
      expose(id, &h_.coarsestCorners()[3 * f], h_.finalErrors()[f]);
      continue;
    }
    if (consumer != loaded) h_.log().read(consumer, record_), loaded = consumer;
    const int j = static_cast<int>(id - sectorBase_[consumer]);
    record_.sector(j, sector);
    expose(id, sector, record_.errors[j]);
  }
}

void IncrementalCut::undo(uint32_t c) {
  // Everything c made leaves, c's star returns. What changes front: c itself, the contractions
  // that made its star (their triangles are back) and those that consumed what c made.
  for (uint32_t k = madeStart_[c]; k < madeStart_[c + 1]; ++k) hide(made_[k]);
  applied_[c] = 0;
  h_.log().read(c, record_);
  uint32_t sector[3];
  for (int j = 0; j < record_.sectors(); ++j) {
    record_.sector(j, sector);
    expose(sectorBase_[c] + j, sector, record_.errors[j]);
  }
  refreshFronts(c);
  for (uint32_t id = sectorBase_[c]; id < sectorBase_[c + 1]; ++id) refreshFronts(makerOf_[id]);
  for (uint32_t k = madeStart_[c]; k < madeStart_[c + 1]; ++k)
    if (consumerOf_[made_[k]] != kNone) refreshFronts(consumerOf_[made_[k]]);
}

void IncrementalCut::apply(uint32_t c) {
  // c's star leaves, what c made enters; the same neighbours change front.
  for (uint32_t id = sectorBase_[c]; id < sectorBase_[c + 1]; ++id) hide(id);
  applied_[c] = 1;
  exposeMadeBy(c);
  refreshFronts(c);
  for (uint32_t id = sectorBase_[c]; id < sectorBase_[c + 1]; ++id) refreshFronts(makerOf_[id]);
  for (uint32_t k = madeStart_[c]; k < madeStart_[c + 1]; ++k)
    if (consumerOf_[made_[k]] != kNone) refreshFronts(consumerOf_[made_[k]]);
}

uint64_t IncrementalCut::update(const CutCriterion& criterion) {
  changed_ = 0;
  if (!started_) {
    start(criterion);
    return changed_;
  }
  // Refine: undoable contractions the criterion rejects are undone, and those that join the front
  // meanwhile (the makers of an undone star) are looked at in turn. Any undoable one may go first:
  // every triangle it made is in the cut. Rejection never skips a dependency, so this reaches every
  // rejected contraction of the cut from its top down.
  work_.clear();
  for (const Front::Entry& e : undoable_.entries)
    if (!criterion.accepts(h_.cutGrid(), e.bound)) work_.push_back(e.contraction);
  undoable_.added.clear();
  while (!work_.empty()) {
    const uint32_t c = work_.back();
    work_.pop_back();
    if (!undoable_.has(c)) continue;
    undo(c);
    for (uint32_t m : undoable_.added)
      if (!criterion.accepts(h_, m)) work_.push_back(m);
    undoable_.added.clear();
  }
  // Coarsen: applicable contractions it accepts are applied, and those that become applicable.
  applicable_.added.clear();
  for (const Front::Entry& e : applicable_.entries)
    if (criterion.accepts(h_.cutGrid(), e.bound)) work_.push_back(e.contraction);
  while (!work_.empty()) {
    const uint32_t c = work_.back();
    work_.pop_back();
    if (!applicable_.has(c)) continue;
    apply(c);
    for (uint32_t m : applicable_.added)
      if (criterion.accepts(h_, m)) work_.push_back(m);
    applicable_.added.clear();
  }
  undoable_.added.clear();
  applicable_.added.clear();
  return changed_;
}

double IncrementalCut::maxError() const {
  float worst = 0;
  for (float e : errors_) worst = std::max(worst, e);
  return worst;
}

}  // namespace rlod
