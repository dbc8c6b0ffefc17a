#include "rounds/rounds.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "rounds/candidate_line.h"
#include "rounds/planar_mode.h"
#include "rounds/round_share.h"
#include "rounds/surface_mode.h"

namespace rlod {

template <typename Mode>
Rounds<Mode>::Rounds(Triangulation& t, const Options& options) : t_(t), mode_(t, options) {
  const uint32_t n = t.inputVertexCount();
  state_.assign(n, kUnknown);
  blocked_.assign(n, 0);
  target_.assign(n, ChosenVertex::kReplan);
}

template <typename Mode>
template <typename Visit>
void Rounds<Mode>::forEachAlive(Visit visit) {
  if (aliveListed_) {
    for (uint32_t v : alive_) visit(v);
    return;
  }
  const uint32_t n = t_.inputVertexCount();
  for (uint32_t v = 0; v < n; ++v)
    if (t_.isAlive(v)) visit(v);
}

template <typename Mode>
bool Rounds<Mode>::evaluate(uint32_t v, bool byError) {
  state_[v] = kRejected;
  float cost;
  uint8_t target;
  if (!mode_.evaluate(v, cachedFor_, byError, cost, target)) return false;
  if (byError) cost_[v] = cost;
  target_[v] = target;
  state_[v] = kCandidate;
  return true;
}

template <typename Mode>
void Rounds<Mode>::admit(uint32_t v, bool fresh) {
  chosen_.push_back({v, target_[v], fresh});
  blocked_[v] = stamp_;
  t_.forEachNeighbour(v, [&](uint32_t u) { blocked_[u] = stamp_; });
}

template <typename Mode>
void Rounds<Mode>::beginRound(const Options& given, uint32_t levelVertexCount) {
  if (contracted_ && !aliveListed_) {
    alive_.reserve(t_.vertexCount());
    forEachAlive([&](uint32_t v) { alive_.push_back(v); });
    aliveListed_ = true;
  }
  const Options options = mode_.adjust(given, levelVertexCount);
  mode_.startRound(t_.vertexCount());
  const bool sameOptions = cacheValid_ && cachedFor_.maxDegree == options.maxDegree &&
                           cachedFor_.maxSteps == options.maxSteps && cachedFor_.keepBoundary == options.keepBoundary &&
                           cachedFor_.priority == options.priority && cachedFor_.maxNormalTurn == options.maxNormalTurn;
  if (!sameOptions) std::fill(state_.begin(), state_.end(), kUnknown);
  byError_ = options.priority == Priority::kError && mode_.canCarryError();
  if (byError_ && cost_.empty()) {
    mode_.startErrors();
    cost_.assign(state_.size(), -1.0f);
    std::fill(state_.begin(), state_.end(), kUnknown);  // their prices were never measured
  }
  cachedFor_ = options;
  cacheValid_ = true;
  cap_ = priceCap(options.maxError);
  if (++stamp_ == 0) {  // the 8-bit stamp wrapped: old marks could match again
    std::fill(blocked_.begin(), blocked_.end(), 0);
    stamp_ = 1;
  }
  chosen_.clear();
}

template <typename Mode>
uint32_t Rounds<Mode>::select(const Options& given, uint32_t shareBase) {
  beginRound(given, t_.vertexCount());
  const Options& options = cachedFor_;
  const uint32_t n = t_.vertexCount();
  const uint32_t want = roundWant(options, n, shareBase, byError_);
  if (!byError_) return selectByIndex(want);
  // Past the fewest a round may remove, a mode that stops early takes nothing dearer than
  // mode.dearest().
  const size_t fewest = roundFewest(options, shareBase);
  lineUp(fewest);
  admitCheapest(mode_.dearest(options, n), fewest, want);
  return finishSelection();
}

template <typename Mode>
uint32_t Rounds<Mode>::selectByIndex(uint32_t want) {
  // Rounds choose about a quarter of the vertices; growing from there avoids most copies.
  if (chosen_.capacity() == 0) chosen_.reserve(t_.vertexCount() / 4);
  forEachAlive([&](uint32_t v) {
    if (chosen_.size() >= want || blocked_[v] == stamp_ || state_[v] == kRejected) return;
    const bool planning = state_[v] != kCandidate;
    if (planning && !evaluate(v, false)) return;
    admit(v, planning);
  });
  return static_cast<uint32_t>(chosen_.size());
}

template <typename Mode>
void Rounds<Mode>::lineUp(size_t fewest) {
  const Options& options = cachedFor_;
  const uint32_t n = t_.vertexCount();
  // Every candidate with its price: never priced vertices are priced now, in id order (the
  // triangulation is walked coherently); changed ones keep their stale price as a guess, unless the
  // mode's cheap refusals turn them down. At most one entry per vertex: reserved (growing by
  // doubling would peak at 3x), and given back as the levels shrink.
  order_.clear();
  if (order_.capacity() > 2 * static_cast<size_t>(n)) order_.shrink_to_fit();
  order_.reserve(n);
  forEachAlive([&](uint32_t v) {
    if (state_[v] == kRejected) return;
    if (state_[v] == kUnknown) {
      if (cost_[v] >= 0) {
        if (!mode_.guess(v, options)) {
          state_[v] = kRejected;
          return;
        }
        state_[v] = kGuessed;
      } else if (!evaluate(v, true)) {
        return;
      }
    }
    // Under a price cap (Options::maxError) the line holds only what may be taken: a guess above
    // it is priced now (a stale guess can be dearer than the truth, and a guess never priced would
    // stay out of line for good), and an exact price above it stays out.
    if (cost_[v] > cap_) {
      if (state_[v] == kGuessed && !evaluate(v, true)) return;
      if (cost_[v] > cap_) return;
    }
    order_.push_back(lineEntry(cost_[v], v));
  });
  later_.clear();
  lineExact_ = false;
  next_ = batchEnd_ = 0;
  batch_ = mode_.firstBatch(fewest);
}

template <typename Mode>
void Rounds<Mode>::admitCheapest(double maxCost, size_t fewest, uint32_t want) {
  // Cheapest first, lazily: a guessed vertex is priced when it comes up, and admitted only if its
  // price is still no more than the next in line's (else it goes back in line, into later_). The
  // line is order_ sorted a batch at a time (a round takes a fraction of it), merged with the heap
  // of those sent back. Once `fewest` are chosen, the first dearer than maxCost ends the call; it
  // goes back in line, so that a later call with a higher bound goes on from there. Free
  // contractions come first: while only free ones are chosen, a dearer one ends the call even
  // short of `fewest` where the mode allows it (coarse surface levels, Mode::mayStopShort), and
  // the next round takes the free ones this one's choice blocked before any that costs something.
  // Forced to its fewest, a 6 x 6 jittered box went from 20 triangles at float noise to 16 at 6%
  // of its diagonal (95,000x meshoptimizer's distance), not to its 12 flat ones.
  const auto cheapestFirst = std::greater<uint64_t>();
  auto sendBack = [&](uint64_t entry) {
    later_.push_back(entry);
    std::push_heap(later_.begin(), later_.end(), cheapestFirst);
  };
  if (chosen_.capacity() < std::min<size_t>(want, order_.size()))
    chosen_.reserve(std::min<size_t>(want, order_.size()));
  if (chosen_.empty()) onlyFree_ = true;
  while (chosen_.size() < want) {
    if (next_ == batchEnd_ && next_ < order_.size()) {
      const size_t left = want - chosen_.size();
      const size_t wanted = left > std::numeric_limits<size_t>::max() / Mode::kBatchPerWanted
                                ? std::numeric_limits<size_t>::max() - 1024
                                : Mode::kBatchPerWanted * left;
      batchEnd_ = std::min(order_.size(), next_ + std::min(batch_, wanted) + 1024);
      if (batch_ <= std::numeric_limits<size_t>::max() / 2) batch_ *= 2;
      const auto first = order_.begin() + static_cast<std::ptrdiff_t>(next_);
      const auto last = order_.begin() + static_cast<std::ptrdiff_t>(batchEnd_);
      if (batchEnd_ < order_.size()) std::nth_element(first, last, order_.end());
      sortLine(order_.data() + next_, order_.data() + batchEnd_);
    }
    const bool fromBatch = next_ < batchEnd_ && (later_.empty() || order_[next_] <= later_.front());
    if (!fromBatch && later_.empty()) break;
    uint64_t entry;
    if (fromBatch) {
      entry = order_[next_++];
      if (batchEnd_ - next_ > kAhead) touch(vertexOf(order_[next_ + kAhead]));
    } else {
      std::pop_heap(later_.begin(), later_.end(), cheapestFirst);
      entry = later_.back();
      later_.pop_back();
    }
    const uint32_t v = vertexOf(entry);
    if (blocked_[v] == stamp_ || state_[v] == kRejected) continue;
    bool fresh = false;
    if (state_[v] == kGuessed) {
      if (!evaluate(v, true)) continue;
      fresh = true;
      // Next in line: in the batch, or past it (nth_element left the least of the rest at batchEnd).
      const float inLine = next_ < order_.size() ? costOf(order_[next_]) : std::numeric_limits<float>::infinity();
      const float ahead =
          std::min(inLine, later_.empty() ? std::numeric_limits<float>::infinity() : costOf(later_.front()));
      if (cost_[v] > ahead) {
        sendBack(lineEntry(cost_[v], v));
        continue;
      }
    }
    // A dear one is taken short of the round's fewest, or the round stops before it. Where the
    // mode's guesses may be far above the truth (Mode::distrustsGuesses), every guess still in
    // line is priced first.
    if (cost_[v] > maxCost && cost_[v] <= cap_ && mode_.distrustsGuesses() && guessesInLine()) {
      sendBack(lineEntry(cost_[v], v));
      priceTheLine();
      continue;
    }
    // Past the cap the rest of the line is dearer still (lineUp left every guess above it out).
    const bool mayStop = chosen_.size() >= fewest || mayStopShort();
    if (cost_[v] > cap_ || (mayStop && cost_[v] > maxCost)) {
      sendBack(lineEntry(cost_[v], v));
      break;
    }
    onlyFree_ = onlyFree_ && cost_[v] <= mode_.freePrice();
    admit(v, fresh);
  }
}

template <typename Mode>
void Rounds<Mode>::priceTheLine() {
  for (size_t i = next_; i < order_.size(); ++i) {
    const uint32_t v = vertexOf(order_[i]);
    if (blocked_[v] == stamp_ || state_[v] == kRejected) continue;
    if (state_[v] == kGuessed && !evaluate(v, true)) continue;
    later_.push_back(lineEntry(cost_[v], v));
  }
  std::make_heap(later_.begin(), later_.end(), std::greater<uint64_t>());
  next_ = batchEnd_ = order_.size();
  lineExact_ = true;
}

template <typename Mode>
bool Rounds<Mode>::guessesInLine() {
  // No guess enters the line after lineUp() (those priced again go to later_), so once none is
  // left, none is for the rest of the round.
  if (lineExact_) return false;
  for (size_t i = next_; i < order_.size(); ++i)
    if (state_[vertexOf(order_[i])] == kGuessed) return true;
  lineExact_ = true;
  return false;
}

template <typename Mode>
uint32_t Rounds<Mode>::finishSelection() {
  // Independent contractions commute: carried out in id order, they walk the mesh coherently.
  radixSort(
      chosen_.data(), chosen_.data() + chosen_.size(), [](const ChosenVertex& c) { return c.vertex; }, 4);
  return static_cast<uint32_t>(chosen_.size());
}

template <typename Mode>
void Rounds<Mode>::contract(ContractionRecorder* recorder, std::vector<uint32_t>& steps,
                            std::vector<Contraction>* done) {
  steps.clear();
  if (done) done->clear();
  mode_.beginContract();
  recorder_ = recorder;
  for (const ChosenVertex& c : chosen_) {
    // The star is read again for its outer half-edges, which neighbouring contractions may have
    // renewed; its link order is unchanged.
    t_.star(c.vertex, star_);
    const bool targetChanged = c.target != ChosenVertex::kReplan && state_[star_.link[c.target]] == kUnknown;
    const CarriedOut r = mode_.carryOut(c, star_, cachedFor_, byError_, targetChanged, triangles_);
    if (!r.done) {
      state_[c.vertex] = kUnknown;
      continue;
    }
    for (uint32_t u : star_.link) state_[u] = kUnknown;
    state_[c.vertex] = kRejected;
    t_.replaceStar(star_, triangles_, this);
    mode_.raiseStale(star_, cost_);
    if (steps.size() <= static_cast<size_t>(r.k)) steps.resize(r.k + 1, 0);
    ++steps[r.k];
    if (done) done->push_back({c.vertex, star_.link[r.target], r.k, r.flips});
  }
  chosen_.clear();
  recorder_ = nullptr;
  if (aliveListed_)
    alive_.erase(std::remove_if(alive_.begin(), alive_.end(), [&](uint32_t v) { return !t_.isAlive(v); }),
                 alive_.end());
  contracted_ = true;
}

template <typename Mode>
void Rounds<Mode>::onStarReplaced(const Star& star, const std::vector<int32_t>& triangles,
                                  const std::vector<int32_t>& newSlots) {
  const typename Mode::Dealt dealt = mode_.deal(star, triangles, newSlots);
  if (recorder_) recorder_->recordContraction({star, triangles, newSlots, dealt.starErrors, dealt.error});
}

template <typename Mode>
void Rounds<Mode>::compact() {
  mode_.compactAlongside();
  t_.compact();
}

template class Rounds<PlanarMode>;
template class Rounds<SurfaceMode>;

}  // namespace rlod
