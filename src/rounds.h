// Rounds of independent contractions (the paper, section 4; docs/DESIGN.md).
//
// A round picks a maximal independent set of candidates -- no two adjacent -- and contracts each.
// Independent stars do not overlap, so the contractions do not interact and their order does not
// matter (docs/DESIGN.md, fact 3). Candidate status is cached per vertex and re-examined only where a
// contraction changed the star: the link vertices of each contracted vertex.
#pragma once
#include <cstdint>
#include <vector>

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

class RoundRunner {
 public:
  // The triangulation's heights, if it has them, measure vertical error for Priority::kError.
  explicit RoundRunner(Triangulation& t);

  // Chooses the round's independent set without changing the triangulation, keeping each chosen
  // vertex's plan for contract(). The round reads the options' maxDegree, maxSteps, keepBoundary
  // and priority (kIndex: by vertex id; kError: smallest vertical error first, ties by id).
  void select(const Options& options, std::vector<uint32_t>& chosen);
  // The same, returning only how many were chosen.
  uint32_t select(const Options& options);
  // Contracts the vertices chosen by the last select() and reports each contraction.
  void contract(std::vector<Contraction>& done, StarListener* listener);
  // The same without the report (it would cost 16 bytes per contraction at the largest round);
  // `steps[k]` counts the contractions that took k steps.
  void contract(StarListener* listener, std::vector<uint32_t>& steps);

 private:
  enum State : uint8_t { kUnknown = 0, kCandidate = 1, kRejected = 2 };
  bool isCandidate(uint32_t v, const Options& options);
  // Heights steer the planner's choice of target only under Priority::kError.
  bool heightsFor(const Options& options) const {
    return options.priority == Priority::kError && heights_;
  }
  void keepPlan(uint32_t v, bool justPlanned);
  template <typename Report>
  void contractKept(StarListener* listener, Report report);
  void blockNeighbours(uint32_t v);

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
  std::vector<float> error_;       // per vertex, allocated for Priority::kError only
  std::vector<uint8_t> blocked_;   // == stamp_: chosen or next to a chosen vertex this round
  uint8_t stamp_ = 0;
  Options cachedFor_;
  bool cacheValid_ = false;
  Contractor contractor_;
  // Plans of the chosen vertices, kept between select() and contract(). Independent stars do not
  // change each other, so a plan made at selection is still valid when it is carried out.
  // 1-step plans (most of them) keep no triangles: the fan is made again from the target. The others'
  // triangles follow each other in keptTriangles_, deg - 2 of them per plan, in the order kept.
  struct KeptPlan {
    uint32_t vertex;
    uint32_t target;     // link position
    uint16_t k, flips;   // below the degree, which the planner's O(d^3) tables keep far under 2^16
  };
  std::vector<KeptPlan> kept_;
  std::vector<int32_t> keptTriangles_, triangles_;
  Star star_;
};

}  // namespace rlod
