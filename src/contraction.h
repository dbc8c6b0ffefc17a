// Which vertices may move, and performing a planned contraction.
#pragma once
#include <cstdint>

#include "contraction_planner.h"
#include "triangulation.h"

namespace rlod {

struct ContractionRules {
  // true: no boundary vertex moves (terrain tiles that must stitch with their neighbours).
  // false: a boundary vertex lying exactly on the straight segment between its two boundary
  // neighbours may contract along the boundary onto one of them; the domain stays the same.
  bool keepBoundary = false;
  int maxSteps = 2;
  int maxDegree = 1 << 30;
};

// Why a vertex has no plan; kNoPlan covers "no plan with k <= maxSteps".
enum class Immovable { kMovable, kRemoved, kPinned, kBoundaryCorner, kKeptBoundary, kTooHighDegree, kNoPlan };

class Contractor {
 public:
  // Plans the contraction of v into plan() (the star into star()). `heights` (the triangulation's
  // coordinates must have them) makes the planner prefer the 1-step target with the smallest
  // vertical error.
  Immovable plan(const Triangulation& t, uint32_t v, const ContractionRules& rules, bool heights = false);
  // Performs the last successful plan. Returns the vertex v was merged onto.
  uint32_t apply(Triangulation& t, StarListener* listener);

  const Star& star() const { return star_; }
  const ContractionPlan& plan() const { return plan_; }

 private:
  ContractionPlanner planner_;
  Star star_;
  ContractionPlan plan_;
};

// True when boundary vertex v lies exactly on the segment between its two boundary neighbours.
bool onStraightBoundary(const Triangulation& t, const Star& star);

}  // namespace rlod
