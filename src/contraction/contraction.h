// Which vertices may move, and performing a planned contraction.
#pragma once
#include <cstdint>
#include <string>

#include "base/options.h"
#include "contraction/contraction_planner.h"
#include "mesh/triangulation.h"

namespace rlod {

// What may move in one contraction: a build's limits, or none for step-by-step work. It has no
// defaults of its own (those are Options'); make one with of() or unlimited().
struct ContractionRules {
  bool keepBoundary;  // see Options::keepBoundary
  int maxSteps;
  int maxDegree;

  // The limits a build's rounds use.
  static ContractionRules of(const Options& options) {
    return {options.keepBoundary, options.maxSteps, options.maxDegree};
  }
  // Any degree and any number of steps, so that a plan is found whenever one exists (the planner's
  // tables are O(d^2) memory and O(d^3) time for degree d): the step-by-step Triangulation API.
  static ContractionRules unlimited(bool keepBoundary) { return {keepBoundary, 1 << 20, 1 << 30}; }
};

// Why a vertex has no plan; kNoPlan covers "no plan with k <= maxSteps".
enum class Immovable { kMovable, kRemoved, kPinned, kBoundaryCorner, kKeptBoundary, kTooHighDegree, kNoPlan };
// Why vertex v cannot move, as a sentence for an error message ("vertex 7 is pinned").
std::string immovableReason(uint32_t v, Immovable why);

class Contractor {
 public:
  // Plans the contraction of v into plan() (the star into star()).
  Immovable plan(const Triangulation& t, uint32_t v, const ContractionRules& rules);
  // Only the checks that need no plan (removed, pinned, degree, boundary), reading the star into
  // star(); then planner() tells which 1-step targets are valid, and setOneStepPlan() keeps one.
  Immovable check(const Triangulation& t, uint32_t v, const ContractionRules& rules);
  ContractionPlanner& planner() { return planner_; }
  void setOneStepPlan(int target);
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
