// Deterministic test inputs: grids, jittered Delaunay-like triangulations, randomly flipped ones with
// high-degree vertices, near-collinear point sets. Header-only, for the GoogleTest suites.
#pragma once
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "restricted_lod_internal.h"

namespace rlod::testing {

struct Mesh {
  std::vector<double> xy;         // interleaved x, y
  std::vector<double> z;          // heights (may be empty)
  std::vector<uint32_t> indices;  // three per triangle, counter-clockwise
  uint32_t vertexCount() const { return static_cast<uint32_t>(xy.size() / 2); }
  uint32_t triangleCount() const { return static_cast<uint32_t>(indices.size() / 3); }
};

// A w x h grid of points (x = column * sx, y = row * sy), two counter-clockwise triangles per cell.
// `alternate` flips the diagonal in a checkerboard, giving vertices of degree 4 and 8.
inline Mesh grid(int w, int h, double sx = 1, double sy = 1, bool alternate = false) {
  Mesh m;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      m.xy.push_back(c * sx);
      m.xy.push_back(r * sy);
      m.z.push_back(std::sin(c * 0.3) * std::cos(r * 0.2) * 10);
    }
  for (int r = 0; r + 1 < h; ++r)
    for (int c = 0; c + 1 < w; ++c) {
      const uint32_t a = r * w + c, b = a + 1, d = a + w, e = d + 1;
      if (alternate && (r + c) % 2) {
        m.indices.insert(m.indices.end(), {a, b, d, b, e, d});
      } else {
        m.indices.insert(m.indices.end(), {a, b, e, a, e, d});
      }
    }
  return m;
}

inline Mesh fromTriangulation(const Triangulation& t, const Mesh& like) {
  Mesh m;
  m.xy = like.xy;
  m.z = like.z;
  t.indices(m.indices);
  return m;
}

// Random valid flips (each guarded by strict convexity) of a triangulation: creates vertices of high
// degree and concave links.
inline Mesh randomlyFlipped(const Mesh& input, int flips, uint32_t seed) {
  Triangulation t;
  if (!t.build(input.xy.data(), input.vertexCount(), input.indices.data(), input.triangleCount()).ok) return input;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<uint32_t> half(0, 3 * t.slotCount() - 1);
  for (int i = 0; i < flips; ++i) {
    const uint32_t h = half(rng);
    if (!t.slotAlive(h / 3) || t.twin(h) < 0) continue;
    t.flip(t.corner(h), t.corner(Triangulation::next(h)));
  }
  return fromTriangulation(t, input);
}

// Flips every edge that is not locally Delaunay until none is left (Lawson), so jittered grid points
// become a Delaunay triangulation. The in-circle test here is plain floating point: it only steers
// the generator; each flip is still guarded by the exact convexity test.
inline void makeDelaunay(Triangulation& t, int passes = 50) {
  auto inCircle = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
    const long double adx = t.x(a) - t.x(d), ady = t.y(a) - t.y(d);
    const long double bdx = t.x(b) - t.x(d), bdy = t.y(b) - t.y(d);
    const long double cdx = t.x(c) - t.x(d), cdy = t.y(c) - t.y(d);
    const long double det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) -
                            (bdx * bdx + bdy * bdy) * (adx * cdy - cdx * ady) +
                            (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
    return det > 1e-12L;
  };
  for (int pass = 0; pass < passes; ++pass) {
    bool changed = false;
    for (uint32_t h = 0; h < 3 * t.slotCount(); ++h) {
      if (!t.slotAlive(h / 3) || t.twin(h) < 0) continue;
      const uint32_t g = static_cast<uint32_t>(t.twin(h));
      const uint32_t a = t.corner(h), b = t.corner(Triangulation::next(h)), c = t.corner(Triangulation::prev(h));
      const uint32_t d = t.corner(Triangulation::prev(g));
      if (inCircle(a, b, c, d) && t.flip(a, b)) changed = true;
    }
    if (!changed) break;
  }
}

// Points of a w x h grid jittered inside their cells (boundary points stay on the rectangle, so its
// sides are straight runs), made Delaunay. Heights are a smooth field plus noise. A jitter is kept
// only if every triangle at the point stays strictly counter-clockwise, so the mesh stays valid.
inline Mesh randomDelaunay(int w, int h, uint32_t seed, double jitter = 0.45) {
  Mesh m = grid(w, h);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<std::vector<uint32_t>> around(m.vertexCount());
  for (uint32_t t = 0; t < m.triangleCount(); ++t)
    for (int i = 0; i < 3; ++i) around[m.indices[3 * t + i]].push_back(t);
  auto positive = [&](uint32_t t) {
    const uint32_t* c = &m.indices[3 * t];
    return orient2d(m.xy[2 * c[0]], m.xy[2 * c[0] + 1], m.xy[2 * c[1]], m.xy[2 * c[1] + 1], m.xy[2 * c[2]],
                    m.xy[2 * c[2] + 1]) > 0;
  };
  for (int r = 1; r + 1 < h; ++r)
    for (int c = 1; c + 1 < w; ++c) {
      const uint32_t v = r * w + c;
      const double ox = m.xy[2 * v], oy = m.xy[2 * v + 1];
      m.xy[2 * v] += u(rng);
      m.xy[2 * v + 1] += u(rng);
      for (uint32_t t : around[v])
        if (!positive(t)) {
          m.xy[2 * v] = ox;
          m.xy[2 * v + 1] = oy;
          break;
        }
    }
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) m.z[r * w + c] += u(rng);
  Triangulation t;
  if (!t.build(m.xy.data(), m.vertexCount(), m.indices.data(), m.triangleCount()).ok) return grid(w, h);
  makeDelaunay(t);
  return fromTriangulation(t, m);
}

// Near-collinear: a grid squashed to a sliver (rows 1e-9 apart) with coordinates moved by a few ulps.
inline Mesh nearCollinear(int w, int h, uint32_t seed) {
  Mesh m = grid(w, h, 1.0, 1e-9);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> ulps(-3, 3);
  for (size_t i = 0; i < m.xy.size(); i += 2) {
    const int r = static_cast<int>(i / 2) / w, c = static_cast<int>(i / 2) % w;
    if (r == 0 || c == 0 || r == h - 1 || c == w - 1) continue;  // keep the rectangle exact
    for (int k = ulps(rng); k != 0; k += k > 0 ? -1 : 1) m.xy[i] = std::nextafter(m.xy[i], k > 0 ? 1e300 : -1e300);
  }
  return m;
}

}  // namespace rlod::testing
