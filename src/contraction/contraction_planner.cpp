#include "contraction/contraction_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/predicates.h"

namespace rlod {

namespace {
constexpr int kInfinite = 1 << 24;
constexpr int8_t kUnknown = 2;

enum ClearHow : int16_t { kNone = 0, kAdjacent = 1, kSingle = 2, kPairAroundFirst = 3, kPairAroundLast = 4 };
}  // namespace

void ContractionPlanner::load(const Coordinates& xy, const Star& star) {
  L_ = star.size();
  closed_ = star.closed;
  cx_ = xy.x(star.center);
  cy_ = xy.y(star.center);
  px_.resize(L_);
  py_.resize(L_);
  for (int i = 0; i < L_; ++i) {
    px_[i] = xy.x(star.link[i]);
    py_[i] = xy.y(star.link[i]);
  }
}

// A fan from `target` over the link is valid when every link edge not incident to the target makes a
// strictly counter-clockwise triangle with it (docs/DESIGN.md, fact 1). Direct predicates: no cache, as
// this runs for every candidate of every round.
bool ContractionPlanner::fanValid(int target) {
  const int edges = closed_ ? L_ : L_ - 1;
  const double tx = px_[target], ty = py_[target];
  for (int i = 0; i < edges; ++i) {
    const int j = i + 1 == L_ ? 0 : i + 1;
    if (i == target || j == target) continue;
    if (orient2d(tx, ty, px_[i], py_[i], px_[j], py_[j]) <= 0) return false;
  }
  return true;
}

void ContractionPlanner::fanTriangles(int target, const std::vector<int32_t>& members,
                                      std::vector<int32_t>& triangles) const {
  for (size_t s = 0; s + 1 < members.size(); ++s) {
    const int a = mod(members[s]), b = mod(members[s + 1]);
    if (a == target || b == target) continue;
    triangles.insert(triangles.end(), {target, a, b});
  }
}

void ContractionPlanner::oneStepTargets(const Coordinates& xy, const Star& star, std::vector<int32_t>& positions) {
  positions.clear();
  load(xy, star);
  if (closed_) {
    for (int t = 0; t < L_; ++t)
      if (fanValid(t)) positions.push_back(t);
  } else {
    for (int t : {0, L_ - 1})
      if (L_ >= 3 && fanValid(t)) positions.push_back(t);
  }
}

void ContractionPlanner::oneStepTriangles(const Star& star, int target, std::vector<int32_t>& triangles) {
  // The fan plan() makes for a 1-step target, in the same order.
  const int L = star.size();
  triangles.resize(3 * static_cast<size_t>(L - 2));
  int32_t* out = triangles.data();
  if (star.closed) {
    for (int s = 1; s + 1 < L; ++s, out += 3) {
      out[0] = target;
      out[1] = (target + s) % L;
      out[2] = (target + s + 1) % L;
    }
  } else {
    for (int p = 0; p + 1 < L; ++p) {
      if (p == target || p + 1 == target) continue;
      out[0] = target;
      out[1] = p;
      out[2] = p + 1;
      out += 3;
    }
    triangles.resize(static_cast<size_t>(out - triangles.data()));  // L - 2 for a boundary target
  }
}

void ContractionPlanner::loadPoints(double cx, double cy, const std::vector<double>& px, const std::vector<double>& py,
                                    bool closed) {
  L_ = static_cast<int>(px.size());
  closed_ = closed;
  cx_ = cx;
  cy_ = cy;
  px_ = px;
  py_ = py;
}

bool ContractionPlanner::plan(const Coordinates& xy, const Star& star, int maxSteps, ContractionPlan& out) {
  load(xy, star);
  return planLoaded(star, maxSteps, out);
}

bool ContractionPlanner::planLoaded(const Star& star, int maxSteps, ContractionPlan& out) {
  out.k = 0;
  out.target = -1;
  out.oneStepTargets.clear();
  out.flipped.clear();
  out.triangles.clear();
  if (maxSteps < 1 || star.size() < 3) return false;

  // 1-step first: it is the common case and needs no tables.
  for (int t = 0; t < L_; ++t) {
    if (!closed_ && t != 0 && t != L_ - 1) continue;
    if (fanValid(t)) out.oneStepTargets.push_back(t);
  }
  if (!out.oneStepTargets.empty()) {
    out.k = 1;
    out.target = out.oneStepTargets[0];
    oneStepTriangles(star, out.target, out.triangles);
    return true;
  }
  if (maxSteps < 2 || L_ > kMaxKStepLink) return false;

  // k >= 2: the exact search described in the header.
  orientCache_.assign(static_cast<size_t>(L_) * L_ * L_, kUnknown);
  centerCache_.assign(static_cast<size_t>(L_) * L_, kUnknown);
  solveIntervals();
  int bestCost = kInfinite, bestTarget = -1;
  std::vector<int32_t>& members = members_;
  std::vector<int32_t>& bestMembers = bestMembers_;
  for (int t = 0; t < L_; ++t) {
    if (!closed_ && t != 0 && t != L_ - 1) continue;
    const int cost = bestPath(t, members);
    if (cost < bestCost) {
      bestCost = cost;
      bestTarget = t;
      bestMembers = members;
    }
  }
  if (bestTarget < 0 || bestCost + 1 > maxSteps) return false;
  out.k = bestCost + 1;
  out.target = bestTarget;
  for (size_t s = 0; s + 1 < bestMembers.size(); ++s) emitInterval(bestMembers[s], bestMembers[s + 1], out);
  fanTriangles(bestTarget, bestMembers, out.triangles);
  return true;
}

int ContractionPlanner::orientLink(int a, int b, int c) {
  a = mod(a), b = mod(b), c = mod(c);
  int8_t& cached = orientCache_[(static_cast<size_t>(a) * L_ + b) * L_ + c];
  if (cached == kUnknown) cached = static_cast<int8_t>(orientSign(px_[a], py_[a], px_[b], py_[b], px_[c], py_[c]));
  return cached;
}

int ContractionPlanner::orientCenter(int a, int b) {
  a = mod(a), b = mod(b);
  int8_t& cached = centerCache_[static_cast<size_t>(a) * L_ + b];
  if (cached == kUnknown) cached = static_cast<int8_t>(orientSign(cx_, cy_, px_[a], py_[a], px_[b], py_[b]));
  return cached;
}

void ContractionPlanner::solveIntervals() {
  const size_t cells = static_cast<size_t>(L_) * L_;
  clear_.assign(cells, kInfinite);
  fold_.assign(cells, kInfinite);
  clearHow_.assign(cells, kNone);
  clearAt_.assign(cells, -1);
  foldAt_.assign(cells, -1);
  auto C = [&](int a, int b) -> int& { return clear_[cell(mod(a), mod(a) + (b - a))]; };
  auto F = [&](int a, int b) -> int& { return fold_[cell(mod(a), mod(a) + (b - a))]; };
  const int starts = closed_ ? L_ : L_ - 1;
  for (int i = 0; i < starts; ++i) {
    clear_[cell(i, i + 1)] = 0;
    clearHow_[cell(i, i + 1)] = kAdjacent;
  }
  for (int len = 2; len < L_; ++len) {
    const int lastStart = closed_ ? L_ - 1 : L_ - 1 - len;
    for (int i = 0; i <= lastStart; ++i) {
      const int j = i + len;
      const int c = cell(i, j);
      // fold: one vertex m left between i and j, with the ear (i, m, j) strictly convex.
      for (int m = i + 1; m < j; ++m) {
        if (orientLink(i, m, j) <= 0) continue;
        const int cost = C(i, m) + C(m, j);
        if (cost < fold_[c]) {
          fold_[c] = cost;
          foldAt_[c] = static_cast<int16_t>(m);
        }
      }
      // The last operation creates edge (i, j) at v, so v must see it strictly.
      if (orientCenter(i, j) <= 0) continue;
      if (fold_[c] + 1 < clear_[c]) {
        clear_[c] = fold_[c] + 1;
        clearHow_[c] = kSingle;
        clearAt_[c] = foldAt_[c];
      }
      // Two flips around pivot i: (v, m) then (v, m2), giving triangles (i, m, m2) and (i, m2, j).
      for (int m2 = i + 2; m2 < j; ++m2) {
        if (orientLink(i, m2, j) <= 0 || orientCenter(i, m2) <= 0) continue;
        const int cost = F(i, m2) + C(m2, j) + 1;
        if (cost < clear_[c]) {
          clear_[c] = cost;
          clearHow_[c] = kPairAroundFirst;
          clearAt_[c] = static_cast<int16_t>(m2);
        }
      }
      // Two flips around pivot j: (v, m2) then (v, m), giving triangles (m, m2, j) and (i, m, j).
      for (int m = i + 1; m + 1 < j; ++m) {
        if (orientLink(i, m, j) <= 0 || orientCenter(m, j) <= 0) continue;
        const int cost = C(i, m) + F(m, j) + 1;
        if (cost < clear_[c]) {
          clear_[c] = cost;
          clearHow_[c] = kPairAroundLast;
          clearAt_[c] = static_cast<int16_t>(m);
        }
      }
    }
  }
}

// The cheapest subsequence S of the link, from the target round to the target (closed) or from the
// first to the last boundary neighbour (open), whose fan from the target is valid. Returns its cost
// in operations and fills `members` with S as unrolled positions.
int ContractionPlanner::bestPath(int target, std::vector<int32_t>& members) {
  members.clear();
  auto C = [&](int a, int b) { return clear_[cell(mod(a), mod(a) + (b - a))]; };
  const int first = closed_ ? target : 0;
  const int last = closed_ ? target + L_ : L_ - 1;
  // A step a -> b is a fan edge unless it touches the target; fan edges must turn left at the target.
  auto stepAllowed = [&](int a, int b) {
    if (mod(a) == target || mod(b) == target) return true;
    return orientLink(target, a, b) > 0;
  };
  // S needs at least three members, so the path first -> ... -> last has at least two steps. Two
  // states per position: reached in exactly one step (oneStep_) or in two or more (pathCost_).
  const int span = last - first;
  oneStep_.assign(span + 1, kInfinite);
  pathCost_.assign(span + 1, kInfinite);
  pathFrom_.assign(span + 1, -1);
  pathFromOneStep_.assign(span + 1, 0);
  for (int b = first + 1; b < last; ++b)
    if (stepAllowed(first, b)) oneStep_[b - first] = C(first, b);
  for (int b = first + 2; b <= last; ++b) {
    for (int a = first + 1; a < b; ++a) {
      const int viaOne = oneStep_[a - first], viaMany = pathCost_[a - first];
      if (std::min(viaOne, viaMany) >= kInfinite) continue;
      const int cab = C(a, b);
      if (cab >= kInfinite || !stepAllowed(a, b)) continue;
      // Closing a cycle back onto the target after one step would leave S = {target, a}.
      const bool fromOne = viaOne <= viaMany && !(closed_ && b == last);
      const int base = fromOne ? viaOne : viaMany;
      if (base >= kInfinite) continue;
      if (base + cab < pathCost_[b - first]) {
        pathCost_[b - first] = base + cab;
        pathFrom_[b - first] = a;
        pathFromOneStep_[b - first] = fromOne;
      }
    }
  }
  const int cost = pathCost_[span];
  if (cost >= kInfinite) return kInfinite;
  int p = last;
  bool oneStep = false;
  while (true) {
    members.push_back(p);
    if (oneStep) break;
    const int a = pathFrom_[p - first];
    oneStep = pathFromOneStep_[p - first] != 0;
    p = a;
  }
  members.push_back(first);
  std::reverse(members.begin(), members.end());
  return cost;
}

void ContractionPlanner::emitInterval(int i, int j, ContractionPlan& out) const {
  const int c = cell(mod(i), mod(i) + (j - i));
  const int how = clearHow_[c];
  if (how == kAdjacent) return;
  // clearAt_ is stored relative to the interval's own start, so shift it to this unrolling.
  const int shift = i - mod(i);
  auto tri = [&](int a, int b, int d) { out.triangles.insert(out.triangles.end(), {mod(a), mod(b), mod(d)}); };
  if (how == kSingle) {
    const int m = clearAt_[c] + shift;
    emitInterval(i, m, out);
    emitInterval(m, j, out);
    out.flipped.push_back(mod(m));
    tri(i, m, j);
  } else if (how == kPairAroundFirst) {
    const int m2 = clearAt_[c] + shift;
    const int m = foldAt_[cell(mod(i), mod(i) + (m2 - i))] + shift;
    emitInterval(i, m, out);
    emitInterval(m, m2, out);
    emitInterval(m2, j, out);
    out.flipped.push_back(mod(m));
    out.flipped.push_back(mod(m2));
    tri(i, m, m2);
    tri(i, m2, j);
  } else if (how == kPairAroundLast) {
    const int m = clearAt_[c] + shift;
    const int mShift = m - mod(m);
    const int m2 = foldAt_[cell(mod(m), mod(m) + (j - m))] + mShift;
    emitInterval(i, m, out);
    emitInterval(m, m2, out);
    emitInterval(m2, j, out);
    out.flipped.push_back(mod(m2));
    out.flipped.push_back(mod(m));
    tri(m, m2, j);
    tri(i, m, j);
  }
}

}  // namespace rlod
