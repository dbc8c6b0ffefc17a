// Rounds of independent contractions on one planar triangulation outside a build: the step-by-step
// API (the JavaScript Triangulation.round()).
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "base/options.h"
#include "mesh/triangulation.h"
#include "rounds/round_mode.h"

namespace rlod {

class PlanarMode;
template <typename Mode>
class Rounds;

// Consecutive rounds of independent contractions on one planar triangulation outside a build (the
// JavaScript Triangulation.round()): what a round learns of its candidates is kept for the next
// while the options stay the same.
class TriangulationRounds {
 public:
  explicit TriangulationRounds(Triangulation& t);
  ~TriangulationRounds();
  TriangulationRounds(const TriangulationRounds&) = delete;
  TriangulationRounds& operator=(const TriangulationRounds&) = delete;

  // Chooses an independent set of candidates (the options' maxDegree, maxSteps, keepBoundary,
  // priority, roundFraction, minVertices) without changing the triangulation; `chosen` (when given)
  // lists them.
  uint32_t select(const Options& options, std::vector<uint32_t>* chosen = nullptr);
  // Contracts the vertices the last select() chose.
  void contract(std::vector<Contraction>& done);
  // Under priority kError with heights: the current level's largest vertical error.
  double levelMaxError() const;
  // Triangulation::compact(), keeping the rounds' per-triangle data in step.
  void compact();

 private:
  std::unique_ptr<Rounds<PlanarMode>> rounds_;
  std::vector<uint32_t> steps_;
};

}  // namespace rlod
