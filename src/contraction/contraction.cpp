#include "contraction/contraction.h"

#include "geometry/predicates.h"

namespace rlod {

bool onStraightBoundary(const Triangulation& t, const Star& star) {
  // The boundary runs link.back() -> center -> link.front() with the domain on its left; in a simple
  // boundary, collinear means straight (a fold back would overlap the two boundary edges).
  const uint32_t before = star.link.back(), after = star.link.front(), v = star.center;
  return orient2d(t.x(before), t.y(before), t.x(v), t.y(v), t.x(after), t.y(after)) == 0;
}

std::string immovableReason(uint32_t v, Immovable why) {
  const std::string name = "vertex " + std::to_string(v);
  switch (why) {
    case Immovable::kMovable:
      return name + " can move";
    case Immovable::kRemoved:
      return name + " is not in the triangulation (removed or unused)";
    case Immovable::kPinned:
      return name + " is pinned";
    case Immovable::kBoundaryCorner:
      return name + " is a boundary corner";
    case Immovable::kKeptBoundary:
      return name + " is on the boundary and keepBoundary is set";
    case Immovable::kTooHighDegree:
      return name + " has too high a degree";
    case Immovable::kNoPlan:
      break;
  }
  return name + " has no contraction plan";
}

Immovable Contractor::check(const Triangulation& t, uint32_t v, const ContractionRules& rules) {
  plan_.k = 0;
  if (!t.isAlive(v)) return Immovable::kRemoved;
  if (t.isLocked(v)) return Immovable::kPinned;
  t.star(v, star_);
  if (star_.size() > rules.maxDegree) return Immovable::kTooHighDegree;
  if (!star_.closed) {
    if (rules.keepBoundary) return Immovable::kKeptBoundary;
    if (!onStraightBoundary(t, star_)) return Immovable::kBoundaryCorner;
  }
  return Immovable::kMovable;
}

Immovable Contractor::plan(const Triangulation& t, uint32_t v, const ContractionRules& rules) {
  const Immovable why = check(t, v, rules);
  if (why != Immovable::kMovable) return why;
  return planner_.plan(t.coordinates(), star_, rules.maxSteps, plan_) ? Immovable::kMovable : Immovable::kNoPlan;
}

void Contractor::setOneStepPlan(int target) {
  plan_.k = 1;
  plan_.target = target;
  plan_.oneStepTargets.assign(1, target);
  plan_.flipped.clear();
  ContractionPlanner::oneStepTriangles(star_, target, plan_.triangles);
}

uint32_t Contractor::apply(Triangulation& t, StarListener* listener) {
  const uint32_t target = star_.link[plan_.target];
  t.replaceStar(star_, plan_.triangles, listener);
  plan_.k = 0;
  return target;
}

}  // namespace rlod
