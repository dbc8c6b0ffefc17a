#include "errors/residual_tree.h"

#include <algorithm>
#include <limits>

#include "base/radix_sort.h"

namespace rlod {

namespace {

// Spreads the low 16 bits of v to the even bits.
uint32_t spread(uint32_t v) {
  v &= 0xFFFF;
  v = (v | (v << 8)) & 0x00FF00FF;
  v = (v | (v << 4)) & 0x0F0F0F0F;
  v = (v | (v << 2)) & 0x33333333;
  v = (v | (v << 1)) & 0x55555555;
  return v;
}

// The least-squares plane of some samples from their sums, relative to a common origin: z = mz +
// a (x - mx) + b (y - my); level when the samples do not span the plane (only a guess then -- the
// residual bounds are measured against whatever plane this gives, so they hold regardless).
struct Fit {
  double mx, my, mz, a, b;
};

}  // namespace

struct ResidualTree::Moments {
  double n = 0, x = 0, y = 0, z = 0, xx = 0, xy = 0, yy = 0, xz = 0, yz = 0;
  void add(double px, double py, double pz) {
    n += 1, x += px, y += py, z += pz;
    xx += px * px, xy += px * py, yy += py * py, xz += px * pz, yz += py * pz;
  }
  Fit fit() const {
    const double mx = x / n, my = y / n, mz = z / n;
    const double cxx = xx / n - mx * mx, cxy = xy / n - mx * my, cyy = yy / n - my * my;
    const double cxz = xz / n - mx * mz, cyz = yz / n - my * mz;
    const double det = cxx * cyy - cxy * cxy;
    double a = 0, b = 0;
    if (det > 1e-12 * (cxx * cyy) && det > 0) {
      a = (cxz * cyy - cyz * cxy) / det;
      b = (cyz * cxx - cxz * cxy) / det;
    }
    if (!std::isfinite(a) || !std::isfinite(b)) a = b = 0;
    return {mx, my, mz, a, b};
  }
};

ResidualTree::ResidualTree(const Coordinates& xyz, const std::vector<uint32_t>& vertices) {
  if (vertices.empty()) return;
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (uint32_t v : vertices) {
    x0 = std::min(x0, xyz.x(v)), x1 = std::max(x1, xyz.x(v));
    y0 = std::min(y0, xyz.y(v)), y1 = std::max(y1, xyz.y(v));
    zScale_ = std::max(zScale_, std::fabs(xyz.z(v)));
  }
  xyScale_ = std::max(std::max(std::fabs(x0), std::fabs(x1)), std::max(std::fabs(y0), std::fabs(y1)));
  // Morton order on a 2^16 grid over the box: nearby samples end up in the same subtrees.
  const double sx = x1 > x0 ? 65535.0 / (x1 - x0) : 0, sy = y1 > y0 ? 65535.0 / (y1 - y0) : 0;
  std::vector<uint64_t> keyed(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i) {
    const uint32_t v = vertices[i];
    const uint32_t qx = static_cast<uint32_t>(std::min(65535.0, (xyz.x(v) - x0) * sx));
    const uint32_t qy = static_cast<uint32_t>(std::min(65535.0, (xyz.y(v) - y0) * sy));
    keyed[i] = (static_cast<uint64_t>(spread(qx) | (spread(qy) << 1)) << 32) | v;
  }
  // By the code alone (samples with one code may come in any order).
  radixSort(
      keyed.data(), keyed.data() + keyed.size(), [](uint64_t k) { return static_cast<uint32_t>(k >> 32); }, 4);
  order_.resize(keyed.size());
  for (size_t i = 0; i < keyed.size(); ++i) order_[i] = static_cast<uint32_t>(keyed[i]);
  std::vector<uint64_t>().swap(keyed);
  // Two nodes per leaf, about.
  nodes_.reserve(2 * (order_.size() / kLeafSize + 1));
  build(xyz, 0, static_cast<uint32_t>(order_.size()));
}

double ResidualTree::planeBoundIn(const Node& n, const Plane& p, const double* corners, double reach,
                                  double /*known*/) const {
  // Boxes apart first (the common case for a small node and a fan's many cones).
  const double tx0 = std::min(corners[0], std::min(corners[2], corners[4])) - reach,
               tx1 = std::max(corners[0], std::max(corners[2], corners[4])) + reach,
               ty0 = std::min(corners[1], std::min(corners[3], corners[5])) - reach,
               ty1 = std::max(corners[1], std::max(corners[3], corners[5])) + reach;
  if (n.x1 < tx0 || n.x0 > tx1 || n.y1 < ty0 || n.y0 > ty1) return -std::numeric_limits<double>::infinity();
  // Q - P over the box cut to the triangle's box: at the cut's corners.
  Node cut = n;
  cut.x0 = std::max(n.x0, tx0), cut.y0 = std::max(n.y0, ty0), cut.x1 = std::min(n.x1, tx1),
  cut.y1 = std::min(n.y1, ty1);
  cut.q0 = n.q0 + n.qx * (cut.x0 - n.x0) + n.qy * (cut.y0 - n.y0);
  return planeBound(cut, p);
}

uint32_t ResidualTree::build(const Coordinates& xyz, uint32_t first, uint32_t count) {
  const uint32_t at = static_cast<uint32_t>(nodes_.size());
  nodes_.push_back({});
  Node n{};
  n.first = first, n.count = count;
  if (count <= kLeafSize) {
    n.x0 = n.y0 = std::numeric_limits<double>::infinity(), n.x1 = n.y1 = -n.x0;
    Moments m;
    const double ox = xyz.x(order_[first]), oy = xyz.y(order_[first]);
    for (uint32_t i = first; i < first + count; ++i) {
      const uint32_t v = order_[i];
      const double x = xyz.x(v), y = xyz.y(v);
      n.x0 = std::min(n.x0, x), n.x1 = std::max(n.x1, x), n.y0 = std::min(n.y0, y), n.y1 = std::max(n.y1, y);
      m.add(x - ox, y - oy, xyz.z(v));
    }
    const Fit f = m.fit();
    n.qx = f.a, n.qy = f.b;
    n.q0 = f.mz + f.a * (n.x0 - ox - f.mx) + f.b * (n.y0 - oy - f.my);
    n.rMin = std::numeric_limits<double>::infinity(), n.rMax = -n.rMin;
    for (uint32_t i = first; i < first + count; ++i) {
      const uint32_t v = order_[i];
      const double r = xyz.z(v) - (n.q0 + n.qx * (xyz.x(v) - n.x0) + n.qy * (xyz.y(v) - n.y0));
      n.rMin = std::min(n.rMin, r), n.rMax = std::max(n.rMax, r);
    }
    nodes_[at] = n;
    return at;
  }
  // Halves on a multiple of the leaf size: full leaves.
  uint32_t half = (count / 2 + kLeafSize - 1) / kLeafSize * kLeafSize;
  if (half >= count) half = count / 2;
  const uint32_t a = build(xyz, first, half);
  const uint32_t b = build(xyz, first + half, count - half);
  const Node &l = nodes_[a], &r = nodes_[b];
  n.second = b;
  n.x0 = std::min(l.x0, r.x0), n.y0 = std::min(l.y0, r.y0), n.x1 = std::max(l.x1, r.x1), n.y1 = std::max(l.y1, r.y1);
  // The parent's plane: the mean of its children's, weighted by their samples (a plane through
  // their middle heights and slopes); its residual bounds from theirs, as Q_child - Q is linear over
  // each child's box.
  const double wl = static_cast<double>(l.count) / count, wr = 1.0 - wl;
  auto middle = [](const Node& c) { return c.q0 + 0.5 * (c.qx * (c.x1 - c.x0) + c.qy * (c.y1 - c.y0)); };
  const double lx = 0.5 * (l.x0 + l.x1), ly = 0.5 * (l.y0 + l.y1), rx = 0.5 * (r.x0 + r.x1), ry = 0.5 * (r.y0 + r.y1);
  n.qx = wl * l.qx + wr * r.qx, n.qy = wl * l.qy + wr * r.qy;
  const double mx = wl * lx + wr * rx, my = wl * ly + wr * ry, mz = wl * middle(l) + wr * middle(r);
  n.q0 = mz + n.qx * (n.x0 - mx) + n.qy * (n.y0 - my);
  n.rMin = std::numeric_limits<double>::infinity(), n.rMax = -n.rMin;
  for (const Node* c : {&l, &r}) {
    // (Q_c - Q) at the child's corner (x0, y0), and along its box.
    const double d0 = c->q0 - (n.q0 + n.qx * (c->x0 - n.x0) + n.qy * (c->y0 - n.y0));
    const double ex = (c->qx - n.qx) * (c->x1 - c->x0), ey = (c->qy - n.qy) * (c->y1 - c->y0);
    const double lo = d0 + std::min(0.0, ex) + std::min(0.0, ey), hi = d0 + std::max(0.0, ex) + std::max(0.0, ey);
    // Widened by the rounding of these few operations (planeBound's slack covers the rest).
    const double slack = 1e-12 * (std::fabs(c->q0) + std::fabs(n.q0) + std::fabs(d0) + std::fabs(ex) + std::fabs(ey) +
                                  (std::fabs(n.qx) + std::fabs(n.qy)) * (n.x1 - n.x0 + n.y1 - n.y0));
    n.rMin = std::min(n.rMin, c->rMin + lo - slack);
    n.rMax = std::max(n.rMax, c->rMax + hi + slack);
  }
  nodes_[at] = n;
  return at;
}

}  // namespace rlod
