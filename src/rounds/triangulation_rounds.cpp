#include "rounds/triangulation_rounds.h"

#include "rounds/planar_mode.h"
#include "rounds/rounds.h"

namespace rlod {

TriangulationRounds::TriangulationRounds(Triangulation& t)
    : rounds_(std::make_unique<Rounds<PlanarMode>>(t, Options{})) {}

TriangulationRounds::~TriangulationRounds() = default;

uint32_t TriangulationRounds::select(const Options& options, std::vector<uint32_t>* chosen) {
  const uint32_t count = rounds_->select(options);
  if (chosen) {
    chosen->clear();
    for (const ChosenVertex& c : rounds_->chosen()) chosen->push_back(c.vertex);
  }
  return count;
}

void TriangulationRounds::contract(std::vector<Contraction>& done) { rounds_->contract(nullptr, steps_, &done); }

double TriangulationRounds::levelMaxError() const { return rounds_->levelMaxError(); }

void TriangulationRounds::compact() { rounds_->compact(); }

}  // namespace rlod
