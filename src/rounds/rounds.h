// Rounds of independent contractions (the paper, section 4; docs/DESIGN.md, "Rounds"), for both
// modes: Rounds<PlanarMode> (planar_mode.h) and Rounds<SurfaceMode> (surface_mode.h).
//
// A round picks an independent set of candidates -- no two adjacent -- and contracts each:
// independent stars do not overlap, so the contractions do not interact and their order does not
// matter (docs/DESIGN.md, fact 3). The engine owns what both modes share: per-vertex state and
// prices, the marks of a round's chosen vertices and their neighbours, the list of live vertices,
// the line of candidates in price order, and carrying out the chosen plans. A mode supplies what
// differs: whether a vertex may move, its plan and price, and the carried error its contractions
// deal.
//
// Two orders (Options::priority):
//   kIndex  visits candidates by vertex id and takes a maximal independent set.
//   kError  prices each candidate by the error its contraction would leave and admits the cheapest
//           first, until Options::roundFraction of the level is removed (or, in a mode that stops
//           early, before the dear ones). A changed vertex keeps its stale price as a guess and is
//           priced again when it comes up; one found dearer goes back in line. Where the mode
//           distrusts its guesses (Mode::distrustsGuesses: a surface's coarse levels), a round
//           prices every guess left in line before it takes a dear one short of its fewest, or
//           stops before one.
// Without a carried error (planar mode without heights) kError rounds are kIndex rounds.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "base/options.h"
#include "errors/point_lists.h"
#include "mesh/triangulation.h"
#include "rounds/candidate_line.h"
#include "rounds/round_mode.h"

namespace rlod {

// The largest float price that Options::maxError admits: prices are the exact error rounded to the
// nearest float, so a price one float below the bound's is an error below the bound itself.
inline float priceCap(double maxError) {
  if (!(maxError < std::numeric_limits<double>::infinity())) return std::numeric_limits<float>::infinity();
  float f = static_cast<float>(maxError);
  if (f > maxError) f = std::nextafter(f, 0.0f);
  return std::nextafter(f, 0.0f);
}

template <typename Mode>
class Rounds : private StarListener {
 public:
  Rounds(Triangulation& t, const Options& options);

  // Chooses the round's independent set without changing the triangulation; returns its size. The
  // round reads the options' maxDegree, maxSteps, keepBoundary, priority, roundFraction,
  // stopFraction, minVertices and maxNormalTurn; its shares are of `shareBase` of the level's
  // vertices (those that may move: BuildPolicy::shareBase), or of all of them.
  uint32_t select(const Options& options, uint32_t shareBase);
  uint32_t select(const Options& options) { return select(options, t_.vertexCount()); }
  // Whether the round chosen so far may end short of its fewest: it holds only free contractions
  // (Mode::freePrice) and the mode allows it (Mode::mayStopShort). After select(), such a round
  // still makes progress for nothing: it is no build's end.
  bool mayStopShort() const { return !chosen_.empty() && mode_.mayStopShort(onlyFree_); }
  // The vertices the last select() chose, in the order they will be contracted.
  const std::vector<ChosenVertex>& chosen() const { return chosen_; }
  // Carries out the chosen contractions (in surface mode those whose link condition still holds),
  // telling `recorder` of each; `steps[k]` counts those that took k steps, and `done` (when given)
  // lists them.
  void contract(ContractionRecorder* recorder, std::vector<uint32_t>& steps, std::vector<Contraction>* done = nullptr);

  // Whether contractions carry the error, and the current level's largest (mode.h's measure), and
  // the error a live triangle carries.
  bool carriesError() const { return mode_.carriesError(); }
  double levelMaxError() const { return mode_.levelMaxError(); }
  double triangleError(uint32_t slot) const { return mode_.triangleError(slot); }

  // Triangulation::compact(), keeping the per-triangle data in step.
  void compact();

  // What a region of a build in workers hands over (region_session.h): the carried points (null
  // without carried errors; startErrors() first to receive them), and each vertex's price as a
  // guess for the next round (-1: never priced).
  void startErrors() {
    if (!mode_.canCarryError()) return;
    mode_.startErrors();
    if (cost_.empty()) cost_.assign(state_.size(), -1.0f);
  }
  PointLists* pointLists() { return mode_.pointLists(); }
  // Lets the mode trade its lists for a static index of the input (planar_mode.h, allowIndex): for
  // rounds whose points nobody hands over. See PlanarMode::allowIndex (0: its defaults).
  void allowIndex(uint32_t priceFrom = 0, uint32_t dropFrom = 0) { mode_.allowIndex(priceFrom, dropFrom); }
  const Mode& mode() const { return mode_; }
  bool hasPrices() const { return !cost_.empty(); }
  float price(uint32_t v) const { return cost_.empty() ? -1.0f : cost_[v]; }
  void setPrice(uint32_t v, float price) { cost_[v] = price; }
  // How far v's boundary edges may lie from the input (surface mode; 0 elsewhere).
  float borderReach(uint32_t v) const { return mode_.borderReach(v); }
  void raiseBorderReach(uint32_t v, float reach) { mode_.raiseBorderReach(v, reach); }

  // A round in steps, for regions whose rounds a coordinator keeps in step (region_session.h):
  // beginSelection() lines up every candidate with its price; admitUpTo() admits the cheapest while
  // no dearer than maxCost (again with a higher bound to go on); finishSelection() ends the choice.
  // Under priority kError only.
  // `levelVertexCount`: the vertices of the whole level, which the mode's choices may depend on.
  void beginSelection(const Options& options, size_t fewest, uint32_t levelVertexCount) {
    beginRound(options, levelVertexCount);
    lineUp(fewest);
  }
  void admitUpTo(double maxCost, uint32_t most = 0xFFFFFFFFu) { admitCheapest(maxCost, 0, most); }
  uint32_t chosenCount() const { return static_cast<uint32_t>(chosen_.size()); }
  // The prices in line (its entries not yet taken), for a coordinator's histogram.
  template <typename Visit>
  void forEachPriceInLine(Visit visit) const;
  uint32_t finishSelection();

 private:
  // kUnknown: the star changed since v was last looked at; kGuessed: cost_ is a stale price, a
  // guess (kError); kCandidate: planned, cost_ and target_ exact; kRejected: cannot move now.
  enum State : uint8_t { kUnknown = 0, kCandidate = 1, kRejected = 2, kGuessed = 3 };

  bool evaluate(uint32_t v, bool byError);
  void admit(uint32_t v, bool fresh);
  void beginRound(const Options& options, uint32_t levelVertexCount);
  uint32_t selectByIndex(uint32_t want);
  // Under kError: every candidate into the line with its price (`fewest`: what the line's first
  // batch is sized by), then admitCheapest() takes them in price order.
  void lineUp(size_t fewest);
  void admitCheapest(double maxCost, size_t fewest, uint32_t want);
  // Prices every guess left in line; the whole rest of the line then waits in the heap (later_).
  void priceTheLine();
  bool guessesInLine();
  bool lineExact_ = false;  // no guess is left in order_ (guessesInLine() found none, or priceTheLine())
  bool onlyFree_ = false;   // every contraction admitted in this round is free
  template <typename Visit>
  void forEachAlive(Visit visit);
  void onStarReplaced(const Star& star, const std::vector<int32_t>& triangles,
                      const std::vector<int32_t>& newSlots) override;
  // Reads the first triangle (and its list of points) of a vertex further along the line: the line
  // runs in price order, all over the mesh, so the next stars' data is seldom in cache, and wasm has
  // no prefetch; a plain load issued early lets its cache miss overlap with the current work.
  void touch(uint32_t v) {
    touched_ ^= state_[v] ^ blocked_[v];
    const int32_t h = t_.touch(v, touched_);
    if (h >= 0) touched_ ^= mode_.touch(static_cast<uint32_t>(h) / 3);
  }
  static constexpr size_t kAhead = 4;  // how far along the line touch() reads
  int32_t touched_ = 0;                // what touch() read, kept so that the reads are not optimised away

  Triangulation& t_;
  Mode mode_;
  std::vector<uint8_t> state_;
  std::vector<uint8_t> target_;   // per vertex: its plan's 1-step target (link position), or kReplan
  std::vector<float> cost_;       // per vertex under kError: its price (see State), -1 before the first
  std::vector<uint8_t> blocked_;  // == stamp_: chosen or next to a chosen vertex this round
  uint8_t stamp_ = 0;
  float cap_ = std::numeric_limits<float>::infinity();  // priceCap(Options::maxError)
  Options cachedFor_;
  bool cacheValid_ = false, byError_ = false;
  // Live vertex ids in increasing order. Listed only when the second round starts (the first walks
  // all ids): by then a fifth of the vertices are gone and the triangulation has given memory back,
  // so the list does not add to the peak.
  std::vector<uint32_t> alive_;
  bool aliveListed_ = false, contracted_ = false;
  std::vector<uint64_t> order_, later_;         // the line (candidate_line.h), and the entries priced again
  size_t next_ = 0, batchEnd_ = 0, batch_ = 0;  // order_[next_, batchEnd_) is sorted and unread
  std::vector<ChosenVertex> chosen_;
  Star star_;
  std::vector<int32_t> triangles_;
  ContractionRecorder* recorder_ = nullptr;  // during contract()
};

template <typename Mode>
template <typename Visit>
void Rounds<Mode>::forEachPriceInLine(Visit visit) const {
  for (size_t i = next_; i < order_.size(); ++i) visit(costOf(order_[i]));
  for (uint64_t entry : later_) visit(costOf(entry));
}

}  // namespace rlod
