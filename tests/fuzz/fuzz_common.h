// Shared by the libFuzzer targets in tests/fuzz: a byte reader, and the checks every hierarchy the
// fuzzers build must pass -- every level valid by the independent validator (tests/native/
// level_validator.h), level counts consistent, locate() agreeing with brute force, cuts (by error
// and by view, from scratch and incremental) valid and within their criterion.
//
// A failed check prints what failed and aborts, which libFuzzer reports as a crash with the input.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "level_validator.h"
#include "restricted_lod_internal.h"
#include "surface_validator.h"

namespace rlod::fuzz {

[[noreturn]] inline void fail(const char* file, int line, const std::string& what) {
  std::fprintf(stderr, "\n*** fuzz check failed at %s:%d: %s\n", file, line, what.c_str());
  std::fflush(stderr);
  std::abort();
}
#define FUZZ_CHECK(condition, what)                                   \
  do {                                                                \
    if (!(condition)) ::rlod::fuzz::fail(__FILE__, __LINE__, (what)); \
  } while (0)

// Reads little-endian values from the front of the input; past its end every read gives zero, so
// any byte string is a valid input.
class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : p_(data), end_(data + size) {}
  size_t left() const { return static_cast<size_t>(end_ - p_); }
  bool empty() const { return p_ >= end_; }
  template <typename T>
  T read() {
    T value{};
    const size_t n = std::min(sizeof(T), left());
    if (n) std::memcpy(&value, p_, n);
    p_ += n;
    return value;
  }
  uint8_t byte() { return read<uint8_t>(); }
  bool flag() { return byte() & 1; }
  // One of `count` choices.
  uint32_t choice(uint32_t count) { return count ? byte() % count : 0; }

 private:
  const uint8_t* p_;
  const uint8_t* end_;
};

// Option values worth trying: the defaults, the ends of the ranges, and some out of range (the
// build must refuse those with a Status, not misbehave).
inline Options readOptions(Bytes& in) {
  Options o;
  static const int kDegrees[] = {6, 3, 4, 5, 7, 8, 12, 40, 2, 0, -1, 1 << 30};
  static const int kSteps[] = {2, 1, 3, 4, 8, 1000, 0, -5};
  static const double kRoundFractions[] = {0.2, 1, 0.05, 0.5, 1e-9, 0.25, 0, -1, 2, NAN};
  static const double kStopFractions[] = {1.0 / 28, 0, 0.5, 1, 1e-6, -0.1, 1.5, NAN};
  static const uint32_t kMinVertices[] = {0, 3, 10, 100, 0xFFFFFFFFu};
  static const uint32_t kMaxLevels[] = {Options::kUnlimited, 1, 2, 3, 5, 0};
  const uint8_t which = in.byte();
  if (which & 1) o.maxDegree = kDegrees[in.choice(sizeof kDegrees / sizeof *kDegrees)];
  if (which & 2) o.maxSteps = kSteps[in.choice(sizeof kSteps / sizeof *kSteps)];
  if (which & 4) o.keepBoundary = true;
  if (which & 8) o.priority = Priority::kIndex;
  if (which & 16) o.roundFraction = kRoundFractions[in.choice(sizeof kRoundFractions / sizeof *kRoundFractions)];
  if (which & 32) o.stopFraction = kStopFractions[in.choice(sizeof kStopFractions / sizeof *kStopFractions)];
  if (which & 64) o.minVertices = kMinVertices[in.choice(sizeof kMinVertices / sizeof *kMinVertices)];
  if (which & 128) o.maxLevels = kMaxLevels[in.choice(sizeof kMaxLevels / sizeof *kMaxLevels)];
  return o;
}

// What a build was given, in doubles (floats widen exactly), for the validator.
struct Expected {
  std::vector<double> xy;
  std::vector<uint32_t> level0;  // the input triangles
  std::vector<uint32_t> pinned, pinnedEdges;
  bool keepBoundary = false;
};

inline std::array<uint32_t, 3> rotated(const uint32_t* c) {
  std::array<uint32_t, 3> t = {c[0], c[1], c[2]};
  std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  return t;
}

inline std::multiset<std::array<uint32_t, 3>> triangleSet(const std::vector<uint32_t>& indices) {
  std::multiset<std::array<uint32_t, 3>> out;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) out.insert(rotated(&indices[t]));
  return out;
}

inline bool containsClosed(const std::vector<double>& xy, const uint32_t* c, double x, double y) {
  for (int i = 0; i < 3; ++i) {
    const uint32_t a = c[i], b = c[(i + 1) % 3];
    if (orient2d(xy[2 * a], xy[2 * a + 1], xy[2 * b], xy[2 * b + 1], x, y) < 0) return false;
  }
  return true;
}

inline uint32_t distinctVertices(const std::vector<uint32_t>& indices) {
  std::set<uint32_t> v(indices.begin(), indices.end());
  return static_cast<uint32_t>(v.size());
}

// Query points for locate(): each vertex, each level-0 triangle's centroid and edge midpoints (on
// edges: closed triangles must still be found), points outside, and points from the input bytes.
inline std::vector<std::array<double, 2>> queryPoints(const Expected& e, Bytes& in) {
  std::vector<std::array<double, 2>> q;
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (uint32_t v : e.level0)
    for (int i = 0; i < 2; ++i) lo[i] = std::min(lo[i], e.xy[2 * v + i]), hi[i] = std::max(hi[i], e.xy[2 * v + i]);
  for (size_t t = 0; t < e.level0.size() && q.size() < 64; t += 3) {
    const uint32_t a = e.level0[t], b = e.level0[t + 1], c = e.level0[t + 2];
    q.push_back({e.xy[2 * a], e.xy[2 * a + 1]});
    q.push_back(
        {(e.xy[2 * a] + e.xy[2 * b] + e.xy[2 * c]) / 3, (e.xy[2 * a + 1] + e.xy[2 * b + 1] + e.xy[2 * c + 1]) / 3});
    q.push_back({0.5 * e.xy[2 * a] + 0.5 * e.xy[2 * b], 0.5 * e.xy[2 * a + 1] + 0.5 * e.xy[2 * b + 1]});
  }
  const double w = hi[0] - lo[0], h = hi[1] - lo[1];
  q.push_back({lo[0] - 0.5 * w, lo[1]});
  q.push_back({hi[0] + w, hi[1] + h});
  q.push_back({lo[0], hi[1] + 1e-3 * h});
  q.push_back({lo[0], hi[1] + 1e-300});
  // Far from the domain (finding 1, tests/native/fuzz_regressions_test.cpp: the coarsest level's grid
  // converted the cell of such a point to int out of range).
  q.push_back({lo[0] - 1, lo[1]});
  q.push_back({1e30, -1e30});
  // Not finite: outside (finding 1, second part: contains() took orient2d's NaN for inside).
  q.push_back({NAN, lo[1]});
  q.push_back({lo[0], INFINITY});
  for (int k = 0; k < 8 && !in.empty(); ++k) {
    const double fx = in.byte() / 255.0 * 1.4 - 0.2, fy = in.byte() / 255.0 * 1.4 - 0.2;
    q.push_back({lo[0] + fx * w, lo[1] + fy * h});
  }
  return q;
}

// testing::validateLevel, except that its area comparison (long double sums, relative tolerance
// 1e-9) is taken as failed only beyond the rounding those sums can make: with coordinates far apart
// (1e170 next to 1) a sliver's determinant cancels terms 10^160 times its size, and the sums differ
// by rounding alone. The checks validateLevel makes after the area are then made here.
inline std::string validate(const testing::LevelCheck& check, const std::vector<uint32_t>& level,
                            const std::vector<uint32_t>* previous) {
  std::string error = testing::validateLevel(check, level, previous);
  if (error != "area differs from level 0") return error;
  const std::vector<double>& xy = *check.xy;
  auto sums = [&](const std::vector<uint32_t>& tris, long double& area, long double& magnitude) {
    area = magnitude = 0;
    for (size_t t = 0; t + 2 < tris.size(); t += 3) {
      const uint32_t a = tris[t], b = tris[t + 1], c = tris[t + 2];
      const long double l =
          (static_cast<long double>(xy[2 * b]) - xy[2 * a]) * (static_cast<long double>(xy[2 * c + 1]) - xy[2 * a + 1]);
      const long double r =
          (static_cast<long double>(xy[2 * b + 1]) - xy[2 * a + 1]) * (static_cast<long double>(xy[2 * c]) - xy[2 * a]);
      area += l - r;
      magnitude += std::fabs(l) + std::fabs(r);
    }
  };
  long double area, magnitude, area0, magnitude0;
  sums(level, area, magnitude);
  sums(*check.level0, area0, magnitude0);
  const long double bound = 64 * std::numeric_limits<long double>::epsilon() * (magnitude + magnitude0);
  if (std::fabs(area - area0) > bound) return error;
  std::set<uint32_t> vertices(level.begin(), level.end());
  if (previous) {
    const std::set<uint32_t> before(previous->begin(), previous->end());
    for (uint32_t v : vertices)
      if (!before.count(v)) return "vertex " + std::to_string(v) + " is not in the previous level";
  }
  for (uint32_t p : check.pinned)
    if (!vertices.count(p)) return "pinned vertex " + std::to_string(p) + " is missing";
  std::set<std::pair<uint32_t, uint32_t>> edges;
  for (size_t t = 0; t + 2 < level.size(); t += 3)
    for (int i = 0; i < 3; ++i) {
      const uint32_t a = level[t + i], b = level[t + (i + 1) % 3];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  for (size_t i = 0; i + 1 < check.pinnedEdges.size(); i += 2) {
    const uint32_t a = check.pinnedEdges[i], b = check.pinnedEdges[i + 1];
    if (!edges.count({std::min(a, b), std::max(a, b)}))
      return "pinned edge (" + std::to_string(a) + ", " + std::to_string(b) + ") is missing";
  }
  return "";
}

inline void checkLocate(const Hierarchy& h, const Expected& e, int level, const std::vector<uint32_t>& indices,
                        const std::vector<std::array<double, 2>>& points) {
  const std::multiset<std::array<uint32_t, 3>> triangles = triangleSet(indices);
  for (const auto& p : points) {
    uint32_t corners[3];
    const bool found = h.locate(p[0], p[1], level, corners);
    bool inside = false;
    const bool finite = std::isfinite(p[0]) && std::isfinite(p[1]);  // a non-finite point is nowhere
    for (size_t t = 0; t < indices.size() && !inside && finite; t += 3)
      inside = containsClosed(e.xy, &indices[t], p[0], p[1]);
    char what[200];
    std::snprintf(what, sizeof what, "locate(%.17g, %.17g, level %d): found %d, brute force %d", p[0], p[1], level,
                  found, inside);
    FUZZ_CHECK(found == inside, what);
    if (found) {
      FUZZ_CHECK(triangles.count(rotated(corners)) == 1, std::string(what) + ": not a triangle of the level");
      FUZZ_CHECK(containsClosed(e.xy, corners, p[0], p[1]), std::string(what) + ": triangle does not hold the point");
    }
  }
}

inline void checkCut(const Expected& e, const std::vector<uint32_t>& cut, const std::string& what) {
  const testing::LevelCheck check{&e.xy, &e.level0, e.pinned, e.pinnedEdges, e.keepBoundary};
  const std::string error = validate(check, cut, nullptr);
  FUZZ_CHECK(error.empty(), what + ": " + error);
}

// Cuts by error bounds and by views, from scratch and incrementally (the two must agree).
inline void checkCuts(const Hierarchy& h, const Expected& e, Bytes& in) {
  if (!h.supportsCuts()) return;
  const std::vector<double>& levelErrors = h.levelMaxErrors();
  std::vector<double> bounds = {0, INFINITY, 1e300};
  for (double err : levelErrors) bounds.push_back(err);
  // (a level's error can be infinite: errors are kept as floats, and heights may be beyond their range)
  const double top = levelErrors.empty() || !std::isfinite(levelErrors.back()) ? 1 : levelErrors.back() + 1e-300;
  for (int k = 0; k < 3; ++k) bounds.push_back(in.byte() / 16.0 * top);
  IncrementalCut incremental(h);
  for (size_t k = 0; k < bounds.size(); ++k) {
    const double bound = bounds[k];
    Cut cut;
    extractCut(h, CutCriterion::byError(bound), cut);
    const std::string what = "cut by error " + std::to_string(bound);
    checkCut(e, cut.indices, what);
    FUZZ_CHECK(cut.maxError <= bound, what + ": its max error " + std::to_string(cut.maxError) + " is above the bound");
    FUZZ_CHECK(cut.vertexCount == distinctVertices(cut.indices), what + ": vertex count");
    // (bound 0 still admits contractions of error exactly 0, on flat ground: no level-0 check)
    if (std::isinf(bound))
      FUZZ_CHECK(cut.indices.size() / 3 == h.levelTriangleCount(h.levelCount() - 1), what + ": not the coarsest level");
    if (k % 2 == 0 || k + 1 == bounds.size()) {
      incremental.update(CutCriterion::byError(bound));
      FUZZ_CHECK(triangleSet(incremental.indices()) == triangleSet(cut.indices),
                 what + ": incremental differs from scratch");
      FUZZ_CHECK(incremental.maxError() == cut.maxError, what + ": incremental max error differs");
      FUZZ_CHECK(incremental.vertexCount() == cut.vertexCount, what + ": incremental vertex count differs");
    }
  }
  // Views: eyes around and above the domain, from the bytes.
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  const Coordinates& c = h.coordinates();
  for (uint32_t v : e.level0) {
    const double p[3] = {c.x(v), c.y(v), c.z(v)};
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  }
  static const double kFov[] = {0.8, 1e-6, 3.1, 1.5};
  static const double kViewport[] = {600, 1, 1e6};
  static const double kPixel[] = {1, 0.01, 8, 1e6, 1e-9};
  for (int camera = 0; camera < 3 && !in.empty(); ++camera) {
    double eye[3];
    for (int i = 0; i < 3; ++i) {
      const double span = hi[i] - lo[i];
      eye[i] = lo[i] + (in.byte() / 255.0 * 3 - 1) * (span > 0 ? span : 1);
    }
    const double fovY = kFov[in.choice(4)], viewport = kViewport[in.choice(3)], pixel = kPixel[in.choice(5)];
    const CutCriterion view = CutCriterion::byView(eye, fovY, viewport, pixel);
    Cut cut;
    extractCut(h, view, cut);
    checkCut(e, cut.indices, "cut by view " + std::to_string(camera));
    incremental.update(view);
    FUZZ_CHECK(triangleSet(incremental.indices()) == triangleSet(cut.indices),
               "view cut " + std::to_string(camera) + ": incremental differs from scratch");
  }
}

// A surface-mode hierarchy (what mode kAuto makes of a mesh that is not a planar triangulation):
// level 0 is the input less its triangles with a repeated corner, every level passes the surface
// validator against level 0 (no new defect, same Euler characteristic, boundary loops, components),
// the levels are nested, and locate() finds nothing (it is planar only).
inline void checkSurfaceHierarchy(const Hierarchy& h, const Expected& e) {
  const size_t n = e.xy.size() / 2;
  std::vector<double> positions(3 * n);
  for (size_t v = 0; v < n; ++v) {
    const Coordinates& c = h.coordinates();
    positions[3 * v] = c.x(static_cast<uint32_t>(v));
    positions[3 * v + 1] = c.y(static_cast<uint32_t>(v));
    positions[3 * v + 2] = c.z(static_cast<uint32_t>(v));
  }
  std::vector<uint32_t> level0, previous, current;
  h.level(0, level0);
  std::multiset<std::array<uint32_t, 3>> given = triangleSet(e.level0);
  for (size_t t = 0; t < level0.size(); t += 3) {
    auto found = given.find(rotated(&level0[t]));
    FUZZ_CHECK(found != given.end(),
               "surface level 0: triangle " + std::to_string(t / 3) + " is not an input triangle");
    given.erase(found);
  }
  for (const auto& t : given)
    FUZZ_CHECK(t[0] == t[1] || t[1] == t[2] || t[0] == t[2], "surface level 0 left out a triangle with three corners");
  const testing::SurfaceSummary summary = testing::summarizeSurface(positions, level0);
  previous = level0;
  for (int i = 1; i < h.levelCount(); ++i) {
    h.level(i, current);
    FUZZ_CHECK(current.size() == 3 * static_cast<size_t>(h.levelTriangleCount(i)),
               "surface level " + std::to_string(i) + " triangle count");
    FUZZ_CHECK(h.levelVertexCount(i) < h.levelVertexCount(i - 1),
               "surface level " + std::to_string(i) + " removed nothing");
    const std::string error = testing::checkSurfaceLevel(positions, summary, current, e.pinned, e.pinnedEdges);
    FUZZ_CHECK(error.empty(), "surface level " + std::to_string(i) + ": " + error);
    const std::set<uint32_t> before(previous.begin(), previous.end());
    for (uint32_t v : current)
      FUZZ_CHECK(before.count(v), "surface level " + std::to_string(i) + ": vertex " + std::to_string(v) +
                                      " is not in the previous level");
    previous.swap(current);
  }
  uint32_t corners[3];
  if (!level0.empty())
    FUZZ_CHECK(!h.locate(positions[3 * level0[0]], positions[3 * level0[0] + 1], 0, corners),
               "locate() in surface mode");
  const std::vector<double>& errors = h.levelMaxErrors();
  FUZZ_CHECK(static_cast<int>(errors.size()) == h.levelCount(), "surface: one max error per level");
  for (double err : errors) FUZZ_CHECK(err >= 0 && !std::isnan(err), "surface: a level's max error is negative or NaN");
}

// Every level valid and nested, the counts right, locate() right on every level.
inline void checkHierarchy(const Hierarchy& h, const Expected& e, Bytes& in) {
  FUZZ_CHECK(h.levelCount() >= 1, "no levels");
  if (h.isSurface()) return checkSurfaceHierarchy(h, e);
  const testing::LevelCheck check{&e.xy, &e.level0, e.pinned, e.pinnedEdges, e.keepBoundary};
  std::vector<uint32_t> previous, current;
  h.level(0, previous);
  FUZZ_CHECK(triangleSet(previous) == triangleSet(e.level0) || previous.size() == e.level0.size(),
             "level 0 is not the input");
  FUZZ_CHECK(h.levelTriangleCount(0) * 3 == previous.size(), "level 0 triangle count");
  const std::string error0 = validate(check, previous, nullptr);
  FUZZ_CHECK(error0.empty(), "level 0: " + error0);
  const std::vector<std::array<double, 2>> points = queryPoints(e, in);
  checkLocate(h, e, 0, previous, points);
  for (int i = 1; i < h.levelCount(); ++i) {
    h.level(i, current);
    FUZZ_CHECK(current.size() == 3 * static_cast<size_t>(h.levelTriangleCount(i)),
               "level " + std::to_string(i) + " triangle count");
    FUZZ_CHECK(h.levelVertexCount(i) == distinctVertices(current), "level " + std::to_string(i) + " vertex count");
    FUZZ_CHECK(h.levelVertexCount(i) < h.levelVertexCount(i - 1), "level " + std::to_string(i) + " removed nothing");
    const std::string error = validate(check, current, &previous);
    FUZZ_CHECK(error.empty(), "level " + std::to_string(i) + ": " + error);
    checkLocate(h, e, i, current, points);
    previous.swap(current);
  }
  const std::vector<double>& errors = h.levelMaxErrors();
  if (std::getenv("RLOD_FUZZ_DEBUG")) {
    std::fprintf(stderr, "levels %d, cuts %d, vertices", h.levelCount(), h.supportsCuts());
    for (int i = 0; i < h.levelCount(); ++i) std::fprintf(stderr, " %u", h.levelVertexCount(i));
    std::fprintf(stderr, "\nmax errors");
    for (double err : errors) std::fprintf(stderr, " %.17g", err);
    std::fprintf(stderr, "\n");
  }
  if (h.coordinates().hasHeights()) {
    FUZZ_CHECK(static_cast<int>(errors.size()) == h.levelCount(), "one max error per level");
    FUZZ_CHECK(errors[0] == 0, "level 0 has an error");
    for (double err : errors) FUZZ_CHECK(err >= 0 && !std::isnan(err), "a level's max error is negative or NaN");
    const int byError = h.levelForError(errors.back());
    FUZZ_CHECK(byError >= 0 && byError < h.levelCount(), "levelForError out of range");
  }
  FUZZ_CHECK(h.levelForTriangles(0) >= 0 && h.levelForTriangles(~uint64_t{0}) == 0, "levelForTriangles");
  checkCuts(h, e, in);
}

}  // namespace rlod::fuzz
