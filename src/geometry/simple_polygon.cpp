// Simple-polygon test: O(b log b) Shamos-Hoey sweep, every decision by exact predicates.
//
// Two cheap pre-passes remove the degeneracies that make sweeps fragile:
//   1. Sorting the vertices lexicographically finds repeated coordinates (a repeated vertex id, a
//      zero-length edge, or two vertices touching). Afterwards each point is the endpoint of exactly
//      the two edges of its own vertex, so only consecutive edges share endpoints.
//   2. At each vertex, the two edges must not fold back onto each other (collinear, pointing the same
//      way). Afterwards consecutive edges meet only at their shared vertex, so the sweep may ignore
//      consecutive pairs and look only for non-consecutive edges that meet at all (cross, touch, or
//      overlap).
// The sweep visits vertices in (x, y) order, which is a sweep by a line tilted by an infinitesimal
// angle: vertical edges need no special case and "above a segment" is just orient2d > 0 for the
// segment directed from its lexicographically smaller endpoint. At each vertex it
//   a. removes the edges ending there and tests their two former neighbours against each other,
//   b. looks up the vertex among the remaining segments: if one of them contains it, that segment
//      meets the vertex's edges (this catches every touching at a vertex),
//   c. inserts the edges starting there and tests each against its new neighbours.
// If two edges meet, let p be the lexicographically first such point. If p is a vertex, step b at p
// finds it. Otherwise two segments cross properly at p; they were neighbours in the sweep order
// just before p and were tested when they became neighbours. Before p no active segments cross, so
// the order used by the tree is consistent. (Step b and the fold-back pass are partly redundant
// with the neighbour tests; they keep this argument short and cost little.) Every report comes from
// exact predicates, so a reported pair really violates simplicity.
//
// Assumes finite coordinates and fewer than 2^32 loop entries.
#include "geometry/simple_polygon.h"

#include <algorithm>
#include <numeric>
#include <set>
#include <vector>

#include "geometry/predicates.h"

namespace rlod {
namespace {

class Sweep {
 public:
  Sweep(const double* xy, const uint32_t* loop, size_t count) : xy_(xy), loop_(loop), n_(count) {}

  PolygonIntersection run() {
    if (n_ < 3) {  // a "polygon" of 0-2 vertices is degenerate: edges coincide or have zero length
      return hit(0, n_ == 2 ? 1 : 0);
    }
    std::vector<uint32_t> order(n_);
    std::iota(order.begin(), order.end(), 0u);
    // Merge sort: boundary loops consist of long sorted runs, which it exploits and on which
    // introsort's pivots degrade.
    std::stable_sort(order.begin(), order.end(), [this](uint32_t a, uint32_t b) { return lexLess(a, b); });

    PolygonIntersection r = findRepeatedPoint(order);
    if (!r.found) r = findFoldBack();
    if (!r.found) r = sweep(order);
    return r;
  }

 private:
  // A vertex position is an index into loop; edge i runs from position i to position i + 1.
  double x(uint32_t pos) const { return xy_[2 * size_t{loop_[pos]}]; }
  double y(uint32_t pos) const { return xy_[2 * size_t{loop_[pos]} + 1]; }
  uint32_t next(uint32_t pos) const { return pos + 1 == n_ ? 0 : pos + 1; }
  uint32_t prev(uint32_t pos) const { return pos == 0 ? static_cast<uint32_t>(n_ - 1) : pos - 1; }

  bool lexLess(uint32_t a, uint32_t b) const { return x(a) < x(b) || (x(a) == x(b) && y(a) < y(b)); }
  bool samePoint(uint32_t a, uint32_t b) const { return x(a) == x(b) && y(a) == y(b); }
  int orient(uint32_t a, uint32_t b, uint32_t c) const { return orientSign(x(a), y(a), x(b), y(b), x(c), y(c)); }

  static PolygonIntersection hit(size_t a, size_t b) {
    PolygonIntersection r;
    r.found = true;
    r.edgeA = std::min(a, b);
    r.edgeB = std::max(a, b);
    return r;
  }

  // Two positions with the same coordinates. Neighbouring positions make a zero-length edge,
  // reported as that edge twice; otherwise the two edges leaving the shared point touch there.
  PolygonIntersection findRepeatedPoint(const std::vector<uint32_t>& order) const {
    for (size_t k = 1; k < n_; ++k) {
      const uint32_t a = std::min(order[k - 1], order[k]), b = std::max(order[k - 1], order[k]);
      if (!samePoint(a, b)) continue;
      if (b == a + 1) return hit(a, a);
      if (a == 0 && b + 1 == n_) return hit(b, b);
      return hit(a, b);
    }
    return {};
  }

  // Consecutive edges that run back along each other: collinear with both far ends on the same
  // side of the shared vertex. (With three vertices this is exactly "collinear".)
  PolygonIntersection findFoldBack() const {
    for (uint32_t v = 0; v < n_; ++v) {
      const uint32_t p = prev(v), q = next(v);
      if (orient(p, v, q) == 0 && lexLess(p, v) == lexLess(q, v)) return hit(p, v);
    }
    return {};
  }

  bool consecutive(uint32_t e, uint32_t f) const { return next(e) == f || next(f) == e; }

  // Whether closed edges e and f share a point. Consecutive edges are known to share only their
  // common vertex (after the pre-passes), which is allowed.
  bool edgesMeet(uint32_t e, uint32_t f) const {
    if (e == f || consecutive(e, f)) return false;
    const uint32_t p1 = e, p2 = next(e), q1 = f, q2 = next(f);
    const int o1 = orient(p1, p2, q1), o2 = orient(p1, p2, q2);
    if (o1 == 0 && o2 == 0) {  // on one line: do their (x, y) ranges overlap?
      const uint32_t pLo = left_[e], pHi = right_[e], qLo = left_[f], qHi = right_[f];
      return !lexLess(pHi, qLo) && !lexLess(qHi, pLo);
    }
    if ((o1 > 0 && o2 > 0) || (o1 < 0 && o2 < 0)) return false;
    const int o3 = orient(q1, q2, p1), o4 = orient(q1, q2, p2);
    return !((o3 > 0 && o4 > 0) || (o3 < 0 && o4 < 0));
  }

  // Order of the sweep status, bottom to top. Valid while active edges do not cross, which holds
  // until the first intersection; the final index comparison only keeps it a strict order anyway.
  struct Below {
    using is_transparent = void;
    struct Point {
      uint32_t pos;
    };
    const Sweep* s;

    bool operator()(uint32_t e, uint32_t f) const {
      if (e == f) return false;
      const uint32_t el = s->left_[e], fl = s->left_[f];
      int o;
      if (el == fl) {  // shared left end: compare directions (never collinear after fold-back check)
        o = s->orient(el, s->right_[e], s->right_[f]);
        if (o != 0) return o > 0;
      } else if (s->lexLess(fl, el)) {  // e starts later: which side of f is its start on?
        o = s->orient(fl, s->right_[f], el);
        if (o == 0) o = s->orient(fl, s->right_[f], s->right_[e]);
        if (o != 0) return o < 0;
      } else {
        o = s->orient(el, s->right_[e], fl);
        if (o == 0) o = s->orient(el, s->right_[e], s->right_[f]);
        if (o != 0) return o > 0;
      }
      return e < f;
    }
    // Edge strictly below the point / point strictly below the edge.
    bool operator()(uint32_t e, Point p) const { return s->orient(s->left_[e], s->right_[e], p.pos) > 0; }
    bool operator()(Point p, uint32_t e) const { return s->orient(s->left_[e], s->right_[e], p.pos) < 0; }
  };
  using Status = std::set<uint32_t, Below>;

  PolygonIntersection sweep(const std::vector<uint32_t>& order) {
    left_.resize(n_);
    right_.resize(n_);
    for (uint32_t e = 0; e < n_; ++e) {
      const bool forward = lexLess(e, next(e));
      left_[e] = forward ? e : next(e);
      right_[e] = forward ? next(e) : e;
    }
    Status status(Below{this});
    std::vector<Status::iterator> where(n_, status.end());

    for (const uint32_t v : order) {
      const uint32_t edges[2] = {prev(v), v};  // the two edges at vertex v

      // a. Edges ending at v leave; their neighbours become adjacent.
      for (const uint32_t e : edges) {
        if (right_[e] != v) continue;
        const auto it = where[e];
        const auto above = std::next(it);
        if (it != status.begin() && above != status.end()) {
          const uint32_t below = *std::prev(it);
          if (edgesMeet(below, *above)) return hit(below, *above);
        }
        status.erase(it);
      }

      // b. A remaining edge through v? The edges are ordered bottom to top, so the first one not
      // strictly below v is the only candidate.
      const auto at = status.lower_bound(Below::Point{v});
      if (at != status.end() && orient(left_[*at], right_[*at], v) == 0) return hit(*at, edges[0]);

      // c. Edges starting at v enter, each tested against its neighbours.
      for (const uint32_t e : edges) {
        if (left_[e] != v) continue;
        const auto it = status.insert(e).first;
        where[e] = it;
        if (it != status.begin() && edgesMeet(*std::prev(it), e)) return hit(*std::prev(it), e);
        const auto above = std::next(it);
        if (above != status.end() && edgesMeet(e, *above)) return hit(e, *above);
      }
    }
    return {};
  }

  const double* xy_;
  const uint32_t* loop_;
  size_t n_;
  std::vector<uint32_t> left_, right_;  // per edge: positions of its (x, y)-smaller / larger end
};

}  // namespace

PolygonIntersection findSelfIntersection(const double* xy, const uint32_t* loop, size_t count) {
  return Sweep(xy, loop, count).run();
}

}  // namespace rlod
