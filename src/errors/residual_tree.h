// A static spatial index of a terrain's samples for exact maximum-error queries by branch and bound
// (docs/DESIGN.md, "The residual tree").
//
// The samples (input vertices) are put in Morton order and split in halves down to leaves of at
// most kLeafSize. Every node keeps the box of its samples, a plane Q fitted to them and bounds of the
// residual h - Q over them (exact at the leaves, from the children's above). For any plane P,
// h - P = (h - Q) + (Q - P) and Q - P is linear, so its extremes over the box are at the corners:
// the node's samples are all within planeBound() of P. A query walks the tree depth first, the
// likelier node first, and skips every node that cannot beat the largest error found so far; only
// leaves that can are scanned, sample by sample, with the caller's exact test of which samples
// count and its own expression of their error. The result is the same maximum a scan of every
// sample would give, bit for bit: a node is skipped only when its bound, widened by far more than
// any rounding, is no more than that maximum.
//
// Built once in O(n) after an O(n) radix sort; about 15 bytes per sample.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "base/coordinates.h"

namespace rlod {

class ResidualTree {
 public:
  static constexpr uint32_t kLeafSize = 16;
  struct Node {
    double x0, y0, x1, y1;  // the box of its samples
    double q0, qx, qy;      // Q(x, y) = q0 + qx (x - x0) + qy (y - y0)
    double rMin, rMax;      // h - Q lies in [rMin, rMax] for each of its samples
    uint32_t first, count;  // its samples: order()[first, first + count)
    uint32_t second;        // the second child (the first is the next node); 0 at a leaf
  };
  // A plane z = bz + gx (x - bx) + gy (y - by), as the callers measure errors against.
  struct Plane {
    double bx, by, bz, gx, gy;
    bool flat;  // rounding left it without a gradient: nothing is bounded against it
  };

  // Over the samples `vertices` of `xyz` (which must have heights).
  ResidualTree(const Coordinates& xyz, const std::vector<uint32_t>& vertices);

  const Node& node(uint32_t i) const { return nodes_[i]; }
  bool isLeaf(const Node& n) const { return n.second == 0; }
  uint32_t sample(uint32_t i) const { return order_[i]; }
  size_t memoryBytes() const { return nodes_.capacity() * sizeof(Node) + order_.capacity() * sizeof(uint32_t); }

  // An upper bound of |h - P| over the node's samples, widened by far more than the rounding of
  // either side (so that a caller's own floating-point error of a sample never exceeds it).
  double planeBound(const Node& n, const Plane& p) const {
    if (p.flat) return std::numeric_limits<double>::infinity();
    const double dx = p.gx, dy = p.gy;
    // Q - P at the corner (x0, y0) and its slopes.
    const double d0 = n.q0 - p.bz - dx * (n.x0 - p.bx) - dy * (n.y0 - p.by);
    const double sx = (n.qx - dx) * (n.x1 - n.x0), sy = (n.qy - dy) * (n.y1 - n.y0);
    const double lo = d0 + std::min(0.0, sx) + std::min(0.0, sy), hi = d0 + std::max(0.0, sx) + std::max(0.0, sy);
    const double bound = std::max(hi + n.rMax, -(lo + n.rMin));
    const double slopes = std::fabs(dx) + std::fabs(dy) + std::fabs(n.qx) + std::fabs(n.qy);
    return bound + kSlack * (zScale_ + slopes * xyScale_);
  }

  // A margin far above the rounding of a height difference measured against planes of these slopes.
  double slack(double slopes) const { return kSlack * (zScale_ + slopes * xyScale_); }
  // The same over the node's samples in the (counter-clockwise) triangle `corners` (x, y three
  // times) or within `reach` of it: Q - P is bounded over the box cut to the triangle's box;
  // -infinity when the cut is empty. A bound no more than `known` may come back as any value <= known.
  double planeBoundIn(const Node& n, const Plane& p, const double* corners, double reach,
                      double known = -std::numeric_limits<double>::infinity()) const;

  // The largest region.error(v, part) over the samples v that region counts, or some value >= stop
  // once one reaches stop; `worst` seeds it (returned when nothing beats it). The region says, per
  // node, where it lies -- region.classify(node) gives kOutside, kMixed or the part (>= 0) that holds
  // the whole box strictly inside -- and bounds it: region.bound(node, part, worst) (part kMixed:
  // anywhere; a bound no more than `worst` may come back as any value no more than it).
  // region.error(v, part) is the error of sample v, or a negative value when v does not count;
  // part kMixed asks the region to locate v itself.
  // region.meets(node) is a cheap test (the region's box against the node's) that may answer true
  // for a node with no counted sample, never false for one with some: the walk starts at the deepest
  // node that alone meets the region.
  static constexpr int kOutside = -2, kMixed = -1;
  // `at` (when given) gets the sample that reached the result, left alone when none beat `worst`.
  template <typename Region>
  double maxError(Region& region, double worst, double stop, uint32_t* at = nullptr) const;
  // Whether the region counts at least `most` samples, counting no further (most <= 255).
  template <typename Region>
  uint32_t countUpTo(Region& region, uint32_t most) const;

 private:
  static constexpr double kSlack = 1e-9;
  uint32_t build(const Coordinates& xyz, uint32_t first, uint32_t count);
  struct Moments;
  std::vector<Node> nodes_;
  std::vector<uint32_t> order_;
  double zScale_ = 0, xyScale_ = 0;  // the largest |z| and |x|, |y| of a sample
  struct Entry {
    uint32_t node;
    int part;
    double bound;
  };
  mutable std::vector<Entry> stack_;
  template <typename Region>
  uint32_t start(const Region& region) const {
    uint32_t at = 0;
    while (!isLeaf(nodes_[at])) {
      const bool first = region.meets(nodes_[at + 1]), second = region.meets(nodes_[nodes_[at].second]);
      if (first == second) break;
      at = first ? at + 1 : nodes_[at].second;
    }
    return at;
  }
};

template <typename Region>
double ResidualTree::maxError(Region& region, double worst, double stop, uint32_t* at) const {
  if (nodes_.empty() || worst >= stop) return worst;
  stack_.clear();
  {
    const uint32_t root = start(region);
    const int part = region.classify(nodes_[root]);
    if (part == kOutside) return worst;
    stack_.push_back({root, part, region.bound(nodes_[root], part, worst)});
  }
  while (!stack_.empty()) {
    const Entry e = stack_.back();
    stack_.pop_back();
    if (e.bound <= worst) continue;  // worst rose since it was pushed
    const Node& n = nodes_[e.node];
    if (isLeaf(n)) {
      for (uint32_t i = n.first; i < n.first + n.count; ++i) {
        const double error = region.error(order_[i], e.part);
        if (error > worst) {
          worst = error;
          if (at) *at = order_[i];
          if (worst >= stop) return worst;
        }
      }
      continue;
    }
    Entry child[2];
    int pushed = 0;
    for (uint32_t c : {e.node + 1, n.second}) {
      const int part = e.part >= 0 ? e.part : region.classify(nodes_[c]);
      if (part == kOutside) continue;
      const double bound = region.bound(nodes_[c], part, worst);
      if (bound > worst) child[pushed++] = {c, part, bound};
    }
    // The likelier child last, to be walked first.
    if (pushed == 2 && child[0].bound > child[1].bound) std::swap(child[0], child[1]);
    for (int i = 0; i < pushed; ++i) stack_.push_back(child[i]);
  }
  return worst;
}

template <typename Region>
uint32_t ResidualTree::countUpTo(Region& region, uint32_t most) const {
  uint32_t count = 0;
  if (nodes_.empty() || most == 0) return 0;
  stack_.clear();
  {
    const uint32_t root = start(region);
    const int part = region.classify(nodes_[root]);
    if (part == kOutside) return 0;
    stack_.push_back({root, part, 0});
  }
  while (!stack_.empty()) {
    const Entry e = stack_.back();
    stack_.pop_back();
    const Node& n = nodes_[e.node];
    // A box strictly inside a part holds only samples that count (they are no corner of it).
    if (e.part >= 0) {
      count += std::min(n.count, most - count);
      if (count >= most) return count;
      continue;
    }
    if (isLeaf(n)) {
      for (uint32_t i = n.first; i < n.first + n.count; ++i)
        if (region.error(order_[i], kMixed) >= 0 && ++count >= most) return count;
      continue;
    }
    for (uint32_t c : {n.second, e.node + 1}) {
      const int part = region.classify(nodes_[c]);
      if (part != kOutside) stack_.push_back({c, part, 0});
    }
  }
  return count;
}

}  // namespace rlod
