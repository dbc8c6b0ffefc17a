// Rounds of independent contractions (the paper, section 4; docs/DESIGN.md).
//
// A round picks an independent set of candidates -- no two adjacent -- and contracts each.
// Independent stars do not overlap, so the contractions do not interact and their order does not
// matter (docs/DESIGN.md, fact 3). Candidate status is cached per vertex and re-examined only where a
// contraction changed the star: the link vertices of each contracted vertex.
//
// Two orders (Options::priority):
//   kIndex  visits candidates by vertex id and takes a maximal independent set: geometry only.
//   kError  carries the true vertical error (carried_error.h). Each candidate's cost is the error
//           its contraction would leave, minimised over its 1-step targets; a round admits
//           candidates cheapest first until Options::roundFraction of the level is removed, so the
//           expensive ones wait for later rounds. Costs of changed stars are refreshed lazily, when
//           they come up (a candidate whose refreshed cost is higher goes back in line).
// Without heights there is no error to order by, and kError rounds are kIndex rounds.
#pragma once
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "candidate_line.h"
#include "carried_error.h"
#include "contraction.h"
#include "options.h"
#include "triangulation.h"

namespace rlod {

struct Contraction {
  uint32_t vertex;
  uint32_t target;
  int k;
  int flips;
};

class RoundRunner : private StarListener {
 public:
  explicit RoundRunner(Triangulation& t);

  // Chooses the round's independent set without changing the triangulation, keeping each chosen
  // vertex's plan for contract(). The round reads the options' maxDegree, maxSteps, keepBoundary,
  // priority, roundFraction and minVertices.
  void select(const Options& options, std::vector<uint32_t>& chosen);
  // The same, returning only how many were chosen.
  uint32_t select(const Options& options);
  // Contracts the vertices chosen by the last select() and reports each contraction.
  void contract(std::vector<Contraction>& done, StarListener* listener);
  // The same without the report (it would cost 16 bytes per contraction at the largest round);
  // `steps[k]` counts the contractions that took k steps.
  void contract(StarListener* listener, std::vector<uint32_t>& steps);

  // Whether the rounds carry the vertical error (priority kError on a triangulation with heights).
  bool carriesError() const { return errors_ != nullptr; }
  // With carriesError(): the current level's largest vertical error against the input, and that of
  // the triangles the contraction being reported to the listener has made.
  double levelMaxError() const { return errors_->maxError(); }
  double contractionError() const { return contractionError_; }
  // The errors the star's triangles carried (per sector), for the contraction being reported, and
  // the error a live triangle carries.
  const std::vector<float>& starErrors() const { return starErrors_; }
  double triangleError(uint32_t slot) const { return errors_->triangleError(slot); }

  // Triangulation::compact(), keeping the per-triangle data in step.
  void compact();

 private:
  enum State : uint8_t { kUnknown = 0, kCandidate = 1, kRejected = 2 };
  static constexpr uint8_t kReplan = 0xFF;  // no kept 1-step target: plan again when chosen

  bool isCandidate(uint32_t v, const Options& options);
  bool mayMove(uint32_t v, const Options& options) const;
  uint32_t selectByIndex(const Options& options);
  uint32_t selectByError(const Options& options);
  // Plans v and measures its cheapest plan into cost_[v] and target_[v]; false if v cannot move.
  bool evaluate(uint32_t v, const Options& options);
  void keepPlan(uint32_t v, bool justPlanned);
  void keepChosenTarget(uint32_t v);
  template <typename Report>
  void contractKept(StarListener* listener, Report report);
  void blockNeighbours(uint32_t v);
  void onStarReplaced(const Star& star, const std::vector<int32_t>& triangles,
                      const std::vector<int32_t>& newSlots) override;

  Triangulation& t_;
  const bool heights_;
  // Alive vertex ids in increasing order, compacted after each round. Listed only when the second
  // round starts (the first walks all ids): by then a quarter of the vertices are gone and the
  // triangulation has given memory back, so the list does not add to the peak.
  std::vector<uint32_t> alive_;
  bool aliveListed_ = false, contracted_ = false;
  template <typename Visit>
  void forEachAlive(Visit visit);
  std::vector<uint8_t> state_;
  std::vector<uint8_t> blocked_;   // == stamp_: chosen or next to a chosen vertex this round
  uint8_t stamp_ = 0;
  Options cachedFor_;
  bool cacheValid_ = false;
  Contractor contractor_;
  // Priority kError only: the carried error, and per vertex the cost of its cheapest plan (-1 before
  // the first evaluation; stale while the vertex is kUnknown) and that plan's 1-step target.
  std::unique_ptr<CarriedError> errors_;
  std::vector<float> cost_;
  std::vector<uint8_t> target_;
  std::vector<uint64_t> heap_, deferred_;  // line entries (candidate_line.h)
  // Vertices further along the line are touched (Triangulation::touch) this many entries ahead: the
  // line runs in cost order, all over the mesh, so the next star's data is seldom in cache.
  static constexpr ptrdiff_t kAhead = 4;
  void touch(uint32_t v) {
    touched_ ^= state_[v] ^ blocked_[v];
    const int32_t h = t_.touch(v, touched_);
    if (h >= 0 && errors_) touched_ ^= errors_->touch(static_cast<uint32_t>(h) / 3);
  }
  int32_t touched_ = 0;  // what touch() read, kept so that the reads are not optimised away
  std::vector<std::pair<double, int32_t>> byCentre_;  // scratch of evaluate()
  StarListener* forward_ = nullptr;  // the caller's listener, told after the error is dealt
  double contractionError_ = 0;
  std::vector<float> starErrors_;
  // Plans of the chosen vertices, kept between select() and contract(). Independent stars do not
  // change each other, so a plan made at selection is still valid when it is carried out.
  // 1-step plans (most of them) keep no triangles: the fan is made again from the target. The others
  // keep their deg - 2 triangles in keptTriangles_.
  struct KeptPlan {
    uint32_t vertex;
    uint32_t target;     // link position
    uint16_t k, flips;   // below the degree, which the planner's O(d^3) tables keep far under 2^16
    uint32_t triangles;  // k > 1: where its triangles start in keptTriangles_
  };
  std::vector<KeptPlan> kept_;
  std::vector<int32_t> keptTriangles_, triangles_;
  Star star_;
};

}  // namespace rlod
