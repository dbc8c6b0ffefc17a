#include "errors/point_lists.h"

namespace rlod {

PointLists::PointLists(const Triangulation& t) {
  head_.assign(t.slotCount(), kNone);
  points_.assign(t.inputVertexCount(), Point{kNone, 0.0f});
}

float PointLists::maxError(const Triangulation& t) const {
  float worst = 0;
  for (uint32_t s = 0; s < t.slotCount(); ++s)
    if (t.slotAlive(s) && head_[s] != kNone) worst = std::max(worst, points_[head_[s]].error);
  return worst;
}

void PointLists::beginDeal(size_t count, uint32_t slotCount) {
  if (slotCount > head_.size()) head_.resize(slotCount, kNone);  // not reached by contractions
  dealtHead_.assign(count, kNone);
  dealtWorst_.assign(count, -1.0f);
  dealtMax_ = 0;
}

float PointLists::endDeal(const std::vector<int32_t>& newSlots) {
  for (size_t i = 0; i < dealtHead_.size(); ++i) orderInBands(newSlots[i], dealtHead_[i], dealtWorst_[i]);
  return dealtMax_;
}

// Every point after one of error e, outside the last band, has error at most 2e (scanBound). Band
// order costs a pass over the list, where a full sort would cost a log factor on the long lists of
// the coarse levels.
void PointLists::orderInBands(int32_t slot, uint32_t list, float worst) {
  // Lists of up to two points (most, at the fine levels) need only their worst in front; the loop
  // below would order them the same way.
  if (list == kNone || points_[list].next == kNone) {
    head_[slot] = list;
    return;
  }
  const uint32_t second = points_[list].next;
  if (points_[second].next == kNone) {
    if (points_[list].error == worst) {
      head_[slot] = list;
    } else {
      points_[second].next = list;
      points_[list].next = kNone;
      head_[slot] = second;
    }
    return;
  }
  uint32_t bandHead[kBands], bandTail[kBands];
  std::fill(bandHead, bandHead + kBands, kNone);
  uint32_t first = kNone;
  for (uint32_t p = list; p != kNone;) {
    const uint32_t following = points_[p].next;
    if (first == kNone && points_[p].error == worst) {
      first = p;
    } else {
      const int b = bandOf(points_[p].error, worst);
      if (bandHead[b] == kNone) bandTail[b] = p;
      points_[p].next = bandHead[b];
      bandHead[b] = p;
    }
    p = following;
  }
  // Concatenated from the last band to the first, behind the worst point.
  uint32_t rest = kNone;
  for (int b = kBands - 1; b >= 0; --b) {
    if (bandHead[b] == kNone) continue;
    points_[bandTail[b]].next = rest;
    rest = bandHead[b];
  }
  if (first != kNone) points_[first].next = rest;
  head_[slot] = first;
}

int PointLists::bandOf(float error, float worst) {
  int band = 0;
  for (float limit = worst * 0.5f; band < kBands - 1 && error <= limit; limit *= 0.5f) ++band;
  return band;
}

void PointLists::finishPlacing(const Triangulation& t) {
  for (uint32_t s = 0; s < t.slotCount(); ++s) {
    const uint32_t list = head_[s];
    if (list == kNone) continue;
    float worst = 0;
    for (uint32_t p = list; p != kNone; p = points_[p].next) worst = std::max(worst, points_[p].error);
    orderInBands(static_cast<int32_t>(s), list, worst);
  }
}

void PointLists::compactAlongside(const Triangulation& t) {
  uint32_t to = 0;
  for (uint32_t s = 0; s < t.slotCount(); ++s)
    if (t.slotAlive(s)) head_[to++] = head_[s];
  head_.resize(to);
}

}  // namespace rlod
