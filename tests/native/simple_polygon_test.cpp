// findSelfIntersection against an O(n^2) brute force, plus hand-made cases.
//
// Most polygons have small integer coordinates, which makes collinear runs, touching vertices and
// overlaps common, and lets the brute force use exact 64-bit integer arithmetic (independent of
// orient2d). Polygons with general double coordinates use a brute force over rlod::orientSign.
#include "geometry/simple_polygon.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "geometry/predicates.h"

namespace {

struct Polygon {
  std::vector<double> xy;      // interleaved coordinates of the vertex ids
  std::vector<uint32_t> loop;  // the polygon as vertex ids

  size_t size() const { return loop.size(); }
  double x(size_t pos) const { return xy[2 * loop[pos]]; }
  double y(size_t pos) const { return xy[2 * loop[pos] + 1]; }
  rlod::PolygonIntersection check() const { return rlod::findSelfIntersection(xy.data(), loop.data(), loop.size()); }
};

// Polygon whose vertex ids are simply 0..n-1 in order.
Polygon fromPoints(const std::vector<std::pair<double, double>>& pts) {
  Polygon p;
  for (const auto& q : pts) {
    p.loop.push_back(static_cast<uint32_t>(p.xy.size() / 2));
    p.xy.push_back(q.first);
    p.xy.push_back(q.second);
  }
  return p;
}

// ---- Brute force: is the pair of edges (i, j) a violation of simplicity? ----

using OrientFn = std::function<int(double, double, double, double, double, double)>;

// Exact for integer coordinates below 2^30: the products fit easily in 64 bits.
int integerOrient(double ax, double ay, double bx, double by, double cx, double cy) {
  const int64_t d =
      (static_cast<int64_t>(bx) - static_cast<int64_t>(ax)) * (static_cast<int64_t>(cy) - static_cast<int64_t>(ay)) -
      (static_cast<int64_t>(by) - static_cast<int64_t>(ay)) * (static_cast<int64_t>(cx) - static_cast<int64_t>(ax));
  return (d > 0) - (d < 0);
}

int exactOrient(double ax, double ay, double bx, double by, double cx, double cy) {
  return rlod::orientSign(ax, ay, bx, by, cx, cy);
}

struct Brute {
  const Polygon& p;
  OrientFn orient;

  size_t n() const { return p.size(); }
  size_t nxt(size_t i) const { return (i + 1) % n(); }
  bool same(size_t a, size_t b) const { return p.x(a) == p.x(b) && p.y(a) == p.y(b); }
  int o(size_t a, size_t b, size_t c) const { return orient(p.x(a), p.y(a), p.x(b), p.y(b), p.x(c), p.y(c)); }
  // For c collinear with segment ab: is c within its closed bounding box?
  bool within(size_t a, size_t b, size_t c) const {
    return std::min(p.x(a), p.x(b)) <= p.x(c) && p.x(c) <= std::max(p.x(a), p.x(b)) &&
           std::min(p.y(a), p.y(b)) <= p.y(c) && p.y(c) <= std::max(p.y(a), p.y(b));
  }
  bool closedSegmentsMeet(size_t a, size_t b, size_t c, size_t d) const {
    const int o1 = o(a, b, c), o2 = o(a, b, d), o3 = o(c, d, a), o4 = o(c, d, b);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) || (o3 == 0 && within(c, d, a)) ||
           (o4 == 0 && within(c, d, b));
  }
  bool zeroLength(size_t i) const { return same(i, nxt(i)); }
  // Edges i and j (i != j) violate simplicity.
  bool badPair(size_t i, size_t j) const {
    if (zeroLength(i) || zeroLength(j)) return true;
    if (nxt(i) == j || nxt(j) == i) {
      // Consecutive: they share vertex v and may meet nowhere else (not fold back along each other).
      const size_t v = nxt(i) == j ? j : i;
      const size_t a = v == j ? i : j;  // start of the edge ending at v
      const size_t c = nxt(v);          // end of the edge starting at v
      if (same(a, c)) return true;
      return o(a, v, c) == 0 && (p.x(v) - p.x(a)) * (p.x(c) - p.x(v)) + (p.y(v) - p.y(a)) * (p.y(c) - p.y(v)) < 0;
    }
    return closedSegmentsMeet(i, nxt(i), j, nxt(j));
  }
  bool simple() const {
    if (n() < 3) return false;
    for (size_t i = 0; i < n(); ++i) {
      if (zeroLength(i)) return false;
      for (size_t j = i + 1; j < n(); ++j) {
        if (badPair(i, j)) return false;
      }
    }
    return true;
  }
  // The reported witness must be a real violation: a zero-length edge (i, i) or a bad pair.
  bool validWitness(const rlod::PolygonIntersection& r) const {
    if (r.edgeA >= n() || r.edgeB >= n()) return false;
    if (r.edgeA == r.edgeB) return zeroLength(r.edgeA);
    return badPair(r.edgeA, r.edgeB);
  }
};

// Compares the sweep with the brute force; returns whether the polygon is simple.
bool expectAgrees(const Polygon& p, const OrientFn& orient, const char* what) {
  const Brute brute{p, orient};
  const bool simple = brute.simple();
  const rlod::PolygonIntersection r = p.check();
  EXPECT_EQ(!r.found, simple) << what << " n=" << p.size();
  if (r.found && p.size() >= 3) {
    EXPECT_TRUE(brute.validWitness(r)) << what << ": edges " << r.edgeA << ", " << r.edgeB;
  }
  return simple;
}

// ---- Generators (integer coordinates) ----

int uniformInt(std::mt19937_64& rng, int lo, int hi) {
  return lo + static_cast<int>(rng() % static_cast<uint64_t>(hi - lo + 1));
}

Polygon randomGridPolygon(std::mt19937_64& rng, int n, int grid) {
  std::vector<std::pair<double, double>> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(uniformInt(rng, 0, grid - 1), uniformInt(rng, 0, grid - 1));
  return fromPoints(pts);
}

// Points sorted by angle around a centre: star-shaped and mostly simple, with many collinear
// triples on a coarse grid.
Polygon starPolygon(std::mt19937_64& rng, int n, int grid) {
  std::vector<std::pair<double, double>> pts;
  const double c = grid / 2.0 + 0.25;
  for (int i = 0; i < n; ++i) pts.emplace_back(uniformInt(rng, 0, grid), uniformInt(rng, 0, grid));
  std::sort(pts.begin(), pts.end(), [c](const auto& a, const auto& b) {
    return std::atan2(a.second - c, a.first - c) < std::atan2(b.second - c, b.first - c);
  });
  return fromPoints(pts);
}

// Random polygon made simple (usually) by 2-opt moves: reverse the chain between crossing edges.
Polygon untangledPolygon(std::mt19937_64& rng, int n, int grid) {
  Polygon p = randomGridPolygon(rng, n, grid);
  for (int round = 0; round < 4 * n; ++round) {
    const Brute brute{p, integerOrient};
    bool changed = false;
    for (size_t i = 0; i < p.size() && !changed; ++i) {
      for (size_t j = i + 2; j < p.size() && !changed; ++j) {
        if (i == 0 && j + 1 == p.size()) continue;
        if (brute.closedSegmentsMeet(i, i + 1, j, (j + 1) % p.size())) {
          std::reverse(p.loop.begin() + static_cast<long>(i) + 1, p.loop.begin() + static_cast<long>(j) + 1);
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
  return p;
}

// The boundary of a side x side square grid, counter-clockwise: 4 * side vertices, long straight
// runs of collinear vertices, vertical and horizontal edges.
Polygon gridBoundary(int side, double step = 1.0) {
  std::vector<std::pair<double, double>> pts;
  for (int i = 0; i < side; ++i) pts.emplace_back(i * step, 0);
  for (int i = 0; i < side; ++i) pts.emplace_back(side * step, i * step);
  for (int i = side; i > 0; --i) pts.emplace_back(i * step, side * step);
  for (int i = side; i > 0; --i) pts.emplace_back(0, i * step);
  return fromPoints(pts);
}

// ---- Hand cases ----

TEST(SimplePolygonTest, SquareBothOrientations) {
  Polygon ccw = fromPoints({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_FALSE(ccw.check().found);
  Polygon cw = fromPoints({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  EXPECT_FALSE(cw.check().found);
}

TEST(SimplePolygonTest, Triangles) {
  EXPECT_FALSE(fromPoints({{0, 0}, {1, 0}, {0, 1}}).check().found);
  EXPECT_TRUE(fromPoints({{0, 0}, {1, 1}, {2, 2}}).check().found);  // collinear
  EXPECT_TRUE(fromPoints({{0, 0}, {2, 2}, {1, 1}}).check().found);
  // Collinear only by a rounding-free exact test: (0.1, 0.1) (0.2, 0.2) (0.4, 0.4) lie on y = x.
  EXPECT_TRUE(fromPoints({{0.1, 0.1}, {0.2, 0.2}, {0.4, 0.4}}).check().found);
  EXPECT_FALSE(fromPoints({{0.1, 0.3}, {0.2, 0.6}, {0.3, 0.9}}).check().found);  // not exactly on one line
}

TEST(SimplePolygonTest, TooFewVertices) {
  EXPECT_TRUE(fromPoints({}).check().found);
  EXPECT_TRUE(fromPoints({{0, 0}}).check().found);
  EXPECT_TRUE(fromPoints({{0, 0}, {1, 0}}).check().found);
}

TEST(SimplePolygonTest, GridBoundaryWithCollinearRuns) {
  for (int side : {1, 2, 3, 17, 2048}) {
    const Polygon p = gridBoundary(side);
    EXPECT_FALSE(p.check().found) << "side " << side;
  }
  // Same shape with non-representable step: the runs are still exactly straight (x or y constant).
  EXPECT_FALSE(gridBoundary(500, 0.1).check().found);
}

TEST(SimplePolygonTest, Bowtie) {
  const rlod::PolygonIntersection r = fromPoints({{0, 0}, {1, 1}, {1, 0}, {0, 1}}).check();
  EXPECT_TRUE(r.found);
  EXPECT_EQ(r.edgeA, 0u);
  EXPECT_EQ(r.edgeB, 2u);
}

TEST(SimplePolygonTest, VertexTouchingAnotherEdge) {
  // The notch tip (2, 0) lies on the bottom edge.
  const Polygon p = fromPoints({{0, 0}, {4, 0}, {4, 4}, {3, 4}, {2, 0}, {1, 4}, {0, 4}});
  const rlod::PolygonIntersection r = p.check();
  EXPECT_TRUE(r.found);
  EXPECT_TRUE((Brute{p, integerOrient}.validWitness(r)));
  // Moved just off the edge it is simple.
  EXPECT_FALSE(fromPoints({{0, 0}, {4, 0}, {4, 4}, {3, 4}, {2, 0.001}, {1, 4}, {0, 4}}).check().found);
  EXPECT_TRUE(fromPoints({{0, 0}, {4, 0}, {4, 4}, {3, 4}, {2, -0.001}, {1, 4}, {0, 4}}).check().found);
  // A vertex touching a vertical edge from the side.
  EXPECT_TRUE(fromPoints({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 3}, {2, 2}, {0, 1}, {1, 1}, {0, 2}}).check().found);
}

TEST(SimplePolygonTest, CollinearOverlaps) {
  // Edge (3,0)-(1,0) runs along the bottom edge (0,0)-(4,0).
  EXPECT_TRUE(fromPoints({{0, 0}, {4, 0}, {4, 1}, {3, 1}, {3, 0}, {1, 0}, {1, -1}, {0, -1}}).check().found);
  // Consecutive edges folding back onto each other.
  const rlod::PolygonIntersection r = fromPoints({{0, 0}, {2, 0}, {1, 0}, {1, 1}}).check();
  EXPECT_TRUE(r.found);
  EXPECT_EQ(r.edgeA, 0u);
  EXPECT_EQ(r.edgeB, 1u);
  // Vertical overlap.
  EXPECT_TRUE(fromPoints({{0, 0}, {1, 0}, {1, 3}, {2, 3}, {2, 4}, {1, 4}, {1, 1}, {0, 1}}).check().found);
}

TEST(SimplePolygonTest, StarAndDoubleWinding) {
  // Pentagram: every edge crosses two others.
  std::vector<std::pair<double, double>> star;
  for (int k = 0; k < 5; ++k) star.emplace_back(std::cos(k * 4 * M_PI / 5), std::sin(k * 4 * M_PI / 5));
  EXPECT_TRUE(fromPoints(star).check().found);
  // Around a circle twice: the second lap retraces the first.
  std::vector<std::pair<double, double>> twice;
  for (int k = 0; k < 14; ++k) twice.emplace_back(std::cos(k * 4 * M_PI / 14), std::sin(k * 4 * M_PI / 14));
  EXPECT_TRUE(fromPoints(twice).check().found);
  // A fan whose angles advance 100 degrees per vertex with growing radius: it winds past 360
  // degrees around the origin, so it must cross itself.
  std::vector<std::pair<double, double>> fan;
  for (int k = 0; k < 6; ++k) {
    const double a = k * 100.0 * M_PI / 180.0, r = 1.0 + k;
    fan.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  EXPECT_TRUE(fromPoints(fan).check().found);
  // Integer version: a spiral of 9 quarter turns.
  EXPECT_TRUE(fromPoints({{1, 0}, {0, 2}, {-3, 0}, {0, -4}, {5, 0}, {0, 6}, {-7, 0}, {0, -8}, {9, 0}}).check().found);
}

TEST(SimplePolygonTest, RepeatedVertices) {
  Polygon p = fromPoints({{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}});
  p.loop = {0, 1, 2, 4, 3, 4};  // vertex id 4 twice, not consecutively
  EXPECT_TRUE(p.check().found);
  p.loop = {0, 1, 1, 2, 3};  // consecutive repeat: zero-length edge 1
  rlod::PolygonIntersection r = p.check();
  EXPECT_TRUE(r.found);
  EXPECT_EQ(r.edgeA, 1u);
  EXPECT_EQ(r.edgeB, 1u);
  p.loop = {0, 1, 2, 3, 0};  // first vertex again at the end: zero-length closing edge 4
  r = p.check();
  EXPECT_TRUE(r.found);
  EXPECT_EQ(r.edgeA, 4u);
  EXPECT_EQ(r.edgeB, 4u);
  // Different ids, same coordinates.
  EXPECT_TRUE(fromPoints({{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 1}}).check().found);
  EXPECT_TRUE(fromPoints({{0, 0}, {-0.0, 0}, {1, 0}, {0, 1}}).check().found);  // -0 == 0
}

// ---- Randomised against the brute force ----

TEST(SimplePolygonTest, RandomSmallGridPolygons) {
  std::mt19937_64 rng(31337);
  int simple = 0, total = 0;
  for (int n = 0; n < 20000; ++n) {
    const int grid = std::vector<int>{3, 4, 5, 8, 20}[n % 5];
    simple += expectAgrees(randomGridPolygon(rng, uniformInt(rng, 3, 8), grid), integerOrient, "random");
    ++total;
  }
  for (int n = 0; n < 20000; ++n) {
    const int grid = std::vector<int>{4, 6, 10, 30}[n % 4];
    simple += expectAgrees(starPolygon(rng, uniformInt(rng, 3, 25), grid), integerOrient, "star");
    ++total;
  }
  for (int n = 0; n < 5000; ++n) {
    const int grid = std::vector<int>{5, 8, 16, 100}[n % 4];
    Polygon p = untangledPolygon(rng, uniformInt(rng, 4, 30), grid);
    simple += expectAgrees(p, integerOrient, "untangled");
    ++total;
    // Move one vertex to a nearby grid point: creates touchings, overlaps and crossings.
    const size_t v = rng() % p.size();
    p.xy[2 * p.loop[v]] += uniformInt(rng, -2, 2);
    p.xy[2 * p.loop[v] + 1] += uniformInt(rng, -2, 2);
    simple += expectAgrees(p, integerOrient, "perturbed");
    ++total;
  }
  // Both outcomes must be well represented for the comparison to mean anything.
  EXPECT_GT(simple, total / 5);
  EXPECT_LT(simple, total * 4 / 5);
}

TEST(SimplePolygonTest, RandomDoublePolygons) {
  std::mt19937_64 rng(8080);
  for (int n = 0; n < 3000; ++n) {
    // Vertices near a circle, sorted by angle, then scaled by an awkward factor.
    const int count = uniformInt(rng, 3, 40);
    std::vector<std::pair<double, double>> pts;
    const double scale = std::ldexp(1.0 + (rng() % 1000) * 1e-3, uniformInt(rng, -40, 40)) / 3.0;
    for (int i = 0; i < count; ++i) {
      const double a = (rng() % 100000) * 2 * M_PI / 100000, r = 1.0 + (rng() % 7) * 0.25;
      pts.emplace_back(scale * r * std::cos(a), scale * r * std::sin(a));
    }
    std::sort(pts.begin(), pts.end(), [](const auto& p, const auto& q) {
      return std::atan2(p.second, p.first) < std::atan2(q.second, q.first);
    });
    if (n % 3 == 0 && count > 3) pts[rng() % count] = pts[rng() % count];  // a duplicate or a touch
    expectAgrees(fromPoints(pts), exactOrient, "double");
  }
}

TEST(SimplePolygonTest, LargeLoopsAgreeWithBruteForce) {
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 6; ++trial) {
    Polygon p = starPolygon(rng, 1500, trial % 2 ? 60 : 100000);
    expectAgrees(p, integerOrient, "large star");
    // One vertex moved far: likely crossings somewhere in the middle of the sweep.
    p.xy[2 * p.loop[rng() % p.size()]] += (trial % 3) * 50.0 - 50.0;
    expectAgrees(p, integerOrient, "large star perturbed");
  }
  // A comb: long vertical teeth with collinear bases; simple, then with one tooth bent onto its
  // neighbour.
  std::vector<std::pair<double, double>> comb;
  const int teeth = 300;
  for (int t = 0; t < teeth; ++t) {
    comb.emplace_back(2 * t, 0);
    comb.emplace_back(2 * t, 10);
    comb.emplace_back(2 * t + 1, 10);
    comb.emplace_back(2 * t + 1, 0);
  }
  comb.emplace_back(2 * teeth, 0);
  comb.emplace_back(2 * teeth, -1);
  comb.emplace_back(0, -1);
  EXPECT_TRUE(expectAgrees(fromPoints(comb), integerOrient, "comb"));
  comb[4 * 150 + 2] = {2 * 150 + 2, 5};  // a tooth corner pushed onto the next tooth's left side
  EXPECT_FALSE(expectAgrees(fromPoints(comb), integerOrient, "bent comb"));
}

TEST(SimplePolygonTest, LargeGridBoundaryIsFast) {
  const Polygon p = gridBoundary(2048);  // 8192 vertices
  ASSERT_EQ(p.size(), 8192u);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < 10; ++k) EXPECT_FALSE(p.check().found);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / 10;
  EXPECT_LT(ms, 50.0);  // O(b log b): a few milliseconds; a quadratic test would take far longer
  // A single defect is found: the last boundary vertex pushed onto the bottom edge.
  Polygon bad = p;
  bad.xy[2 * bad.loop.back() + 1] = 0.0;  // (0, 1) -> (0, 0), a repeated point
  EXPECT_TRUE(bad.check().found);
  bad = p;
  bad.xy[2 * bad.loop[5000]] = 0.0;  // a top-edge vertex moved onto the middle of a left edge
  bad.xy[2 * bad.loop[5000] + 1] = 1000.5;
  EXPECT_TRUE(bad.check().found);
  bad = p;
  bad.xy[2 * bad.loop[1000] + 1] = 3000.0;  // a bottom vertex pulled across the top edge
  EXPECT_TRUE(bad.check().found);
}

}  // namespace
