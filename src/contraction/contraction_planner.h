// Plans k-step contractions: the smallest k, the flips, the merge target and the triangles that result.
//
// A k-step contraction of v is k-1 split-and-merge operations followed by a merge (the paper, section 2;
// docs/DESIGN.md). A split-and-merge removes one or two consecutive neighbours w (w') of v by flipping the edges (v, w)
// (then (v, w')) around one pivot neighbour (docs/DESIGN.md, fact 2); each flip must sit in a strictly
// convex quadrilateral. The final merge moves v onto a neighbour u that sees the whole remaining link:
// every triangle (u, a, b) over a remaining link edge (a, b) not incident to u is strictly
// counter-clockwise.
//
// How the smallest k is found (exactly, not greedily): the neighbours still adjacent to v at the merge
// form a subsequence S of the link that contains u. Between two consecutive members of S lies a
// "pocket" of removed neighbours, and pockets are independent: an operation's validity depends only on
// v and the pocket's own vertices. So k - 1 is the sum over pockets of the fewest operations that clear
// a pocket, minimised over u and S. Clearing a pocket (i, j) is an interval dynamic programme over its
// last operation (one flip at m, or two flips around pivot i or pivot j), and choosing S is a shortest
// path around the link. Cost O(d^3) orientation look-ups for degree d; O(d^2) when a 1-step target
// exists.
#pragma once
#include <cstdint>
#include <vector>

#include "base/coordinates.h"
#include "mesh/star.h"

namespace rlod {

struct ContractionPlan {
  int k = 0;        // 0: no plan
  int target = -1;  // link position of the neighbour v is merged onto
  // For k == 1: every link position v is 1-step contractible onto, in link order (target is the first).
  std::vector<int32_t> oneStepTargets;
  // Link positions of the neighbours whose edge to v is flipped away, in the order of the flips.
  std::vector<int32_t> flipped;
  // The triangles that replace the star, as link positions, three per triangle, counter-clockwise.
  std::vector<int32_t> triangles;
};

class ContractionPlanner {
 public:
  // The longest link a k >= 2 plan is searched for: the search's tables are L^3 bytes (16 MiB here),
  // and past a few thousand neighbours they outgrow wasm32's memory and its 32-bit sizes. A longer
  // star (only with an unlimited maxDegree) is planned for 1-step contractions alone.
  static constexpr int kMaxKStepLink = 256;

  // The smallest-k plan with k <= maxSteps (k = 1 only past kMaxKStepLink), or false. For a boundary star (star.closed
  // == false) the target must be one of the two boundary neighbours; the caller decides whether the centre may move at
  // all (it must lie on the straight segment between them). With several 1-step targets the first in link order is
  // chosen; all of them are listed in out.oneStepTargets for a caller that chooses by another measure.
  bool plan(const Coordinates& xy, const Star& star, int maxSteps, ContractionPlan& out);

  // All link positions onto which the centre is 1-step contractible.
  void oneStepTargets(const Coordinates& xy, const Star& star, std::vector<int32_t>& positions);
  // The same for a star whose points the caller has placed in a plane (surface mode projects a star
  // in space): loadPoints() with the centre and the link's points in link order, then planLoaded().
  void loadPoints(double cx, double cy, const std::vector<double>& px, const std::vector<double>& py, bool closed);
  bool planLoaded(const Star& star, int maxSteps, ContractionPlan& out);

  // One at a time: load() the star, then ask whether a fan from link position `target` is valid (a
  // boundary star's target must be one of its two boundary neighbours).
  void load(const Coordinates& xy, const Star& star);
  bool isOneStepTarget(int target) {
    return (closed_ || target == 0 || target == L_ - 1) && L_ >= 3 && fanValid(target);
  }

  // The triangles of the 1-step contraction onto link position `target` (a fan from it), exactly as
  // plan() lists them, so that a caller keeping many plans need not store them.
  static void oneStepTriangles(const Star& star, int target, std::vector<int32_t>& triangles);

 private:
  bool fanValid(int target);
  int orientLink(int a, int b, int c);  // sign of orient(link a, link b, link c), cached
  int orientCenter(int a, int b);       // sign of orient(v, link a, link b), cached
  void fanTriangles(int target, const std::vector<int32_t>& members, std::vector<int32_t>& triangles) const;
  void solveIntervals();
  int bestPath(int target, std::vector<int32_t>& members);
  void emitInterval(int i, int j, ContractionPlan& out) const;

  // Positions are unrolled: for a closed link, position p means link[p % L]; an interval (i, j) has
  // 0 <= i < L and i < j < i + L. For an open link, 0 <= i < j < L.
  int mod(int p) const { return p >= L_ ? p - L_ : p; }
  int cell(int i, int j) const { return i * L_ + (j - i); }

  int L_ = 0;
  bool closed_ = true;
  double cx_ = 0, cy_ = 0;
  std::vector<double> px_, py_;
  std::vector<int8_t> orientCache_;  // L^3, 2 = unknown
  std::vector<int8_t> centerCache_;  // L^2
  // clear_[cell(i, j)]: fewest operations that leave i and j consecutive neighbours of v.
  // fold_[cell(i, j)]: fewest operations that clear (i, j) except one vertex m with (i, m, j) strictly
  // counter-clockwise -- the state one flip (or the first flip of a pair) away from clearing it.
  std::vector<int> clear_, fold_;
  std::vector<int16_t> clearHow_, clearAt_, foldAt_;
  std::vector<int> oneStep_, pathCost_, pathFrom_;
  std::vector<int32_t> members_, bestMembers_;  // scratch, kept to avoid allocations
  std::vector<uint8_t> pathFromOneStep_;
};

}  // namespace rlod
