// Generated triangulations for the fuzz targets contract_sequence and hierarchy_adversarial, chosen
// and shaped by a few input bytes: grids, jittered Delaunay-like meshes and near-collinear sets
// (tests/native/test_meshes.h), the paper's configurations (a degree-6 vertex with no 1-step target,
// Figure 5; pinwheels of any degree needing k-step contractions) wrapped in rings of further
// vertices, high-degree stars, random flips and point insertions, and coordinates scaled near 1e30
// or 1e-30 (by powers of two, which keep every orientation, or by decimals, which may not).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "fuzz_common.h"
#include "restricted_lod_internal.h"
#include "test_meshes.h"

namespace rlod::fuzz {

using testing::Mesh;

inline bool positive(const Mesh& m, uint32_t a, uint32_t b, uint32_t c) {
  return orient2d(m.xy[2 * a], m.xy[2 * a + 1], m.xy[2 * b], m.xy[2 * b + 1], m.xy[2 * c], m.xy[2 * c + 1]) > 0;
}

// A star of degree d around vertex 0 (a pinwheel when `pinwheel`: d/2 tips on the unit circle, each
// followed by a concave corner -- no neighbour sees the whole link, Figure 5 for d = 6), wrapped in
// `rings` rings of d vertices each on circles of growing radius (radially over the link vertices,
// turned by `twist`), each ring joined to the one inside by two triangles per sector.
inline Mesh pinwheelMesh(int d, bool pinwheel, int rings, double twist, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  Mesh m;
  m.xy = {0, 0};
  m.z = {0};
  std::vector<double> angles(d);
  for (int i = 0; i < d; ++i) {
    double angle, radius;
    if (pinwheel && d % 2 == 0) {
      const int tips = d / 2;
      angle = 2 * M_PI * (i / 2 + (i % 2 ? 0.05 + 0.3 * u(rng) : 0)) / tips;
      radius = i % 2 ? 0.3 + 0.5 * u(rng) : 1;
    } else {
      angle = 2 * M_PI * (i + 0.4 * u(rng)) / d;
      radius = i % 2 ? 0.25 + 0.5 * u(rng) : 1 + u(rng);
    }
    angles[i] = angle;
    m.xy.push_back(radius * std::cos(angle));
    m.xy.push_back(radius * std::sin(angle));
    m.z.push_back(10 * u(rng));
  }
  for (int i = 0; i < d; ++i) m.indices.insert(m.indices.end(), {0u, 1u + i, 1u + (i + 1) % d});
  uint32_t inner = 1;
  for (int r = 1; r <= rings; ++r) {
    const uint32_t outer = m.vertexCount();
    const double radius = 1.5 + 1.5 * r;
    for (int i = 0; i < d; ++i) {
      const double angle = angles[i] + twist * r * (2 * M_PI / d);
      m.xy.push_back(radius * std::cos(angle));
      m.xy.push_back(radius * std::sin(angle));
      m.z.push_back(10 * u(rng));
    }
    for (int i = 0; i < d; ++i) {
      const uint32_t a = inner + i, b = inner + (i + 1) % d, c = outer + (i + 1) % d, e = outer + i;
      // The quadrilateral a, e, c, b (outer side counter-clockwise): one of its diagonals splits it.
      if (positive(m, a, e, c) && positive(m, a, c, b))
        m.indices.insert(m.indices.end(), {a, e, c, a, c, b});
      else
        m.indices.insert(m.indices.end(), {a, e, b, e, c, b});
    }
    inner = outer;
  }
  return m;
}

// Inserts `count` points, each strictly inside a random triangle (split into three), keeping the
// mesh valid: a point that rounding puts on or outside an edge is not inserted.
inline void insertPoints(Mesh& m, int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.05, 0.95);
  for (int k = 0; k < count && m.triangleCount(); ++k) {
    const uint32_t t = rng() % m.triangleCount();
    const uint32_t a = m.indices[3 * t], b = m.indices[3 * t + 1], c = m.indices[3 * t + 2];
    double wa = u(rng), wb = u(rng) * (1 - wa);
    const double wc = 1 - wa - wb;
    const uint32_t p = m.vertexCount();
    m.xy.push_back(wa * m.xy[2 * a] + wb * m.xy[2 * b] + wc * m.xy[2 * c]);
    m.xy.push_back(wa * m.xy[2 * a + 1] + wb * m.xy[2 * b + 1] + wc * m.xy[2 * c + 1]);
    m.z.push_back(m.z.empty() ? 0 : wa * m.z[a] + wb * m.z[b] + wc * m.z[c] + (u(rng) - 0.5));
    if (!positive(m, a, b, p) || !positive(m, b, c, p) || !positive(m, c, a, p)) {
      m.xy.resize(m.xy.size() - 2);
      m.z.resize(m.z.size() - 1);
      continue;
    }
    m.indices[3 * t + 2] = p;
    m.indices.insert(m.indices.end(), {b, c, p, c, a, p});
  }
}

// A mesh chosen and shaped by the bytes (the first 12). Vertex counts stay in the hundreds so
// that a check after every step stays cheap.
inline Mesh generateMesh(Bytes& in) {
  // Every byte is read into a named value first, in this order (function arguments have none).
  const uint32_t kind = in.choice(8);
  const int w = 2 + in.choice(14), h = 2 + in.choice(12);
  const uint32_t seedLow = in.byte(), seedHigh = in.byte();
  const uint8_t a = in.byte(), b = in.byte(), c = in.byte();
  std::mt19937 rng(seedLow | (seedHigh << 8));
  Mesh m;
  switch (kind) {
    case 0:
      m = testing::grid(w, h, 1 + a % 3, 1 + b % 3, c & 1);
      break;
    case 1:
      m = testing::randomDelaunay(std::max(w, 3), std::max(h, 3), rng(), 0.1 + a / 640.0);
      break;
    case 2:
      m = testing::nearCollinear(std::max(w, 3), std::max(h, 3), rng());
      break;
    case 3:
      m = pinwheelMesh(6, true, a % 4, b / 255.0, rng);
      break;  // Figure 5
    case 4:
      m = pinwheelMesh(6 + 2 * (a % 18), true, b % 3, c / 255.0, rng);
      break;  // k-step pinwheels
    case 5:
      m = pinwheelMesh(3 + a % 60, b & 1, c % 2, w / 16.0, rng);
      break;  // high degree
    case 6:
      m = testing::grid(w, h, 1, 1, true);
      break;
    default:
      m = testing::randomDelaunay(std::max(w, 3), std::max(h, 3), rng(), 0.45);
      break;
  }
  const uint8_t shape = in.byte();
  const uint32_t insertions = in.choice(64), flips = 40 * in.choice(50);
  if (shape & 1) insertPoints(m, insertions, rng);
  if (shape & 2) m = testing::randomlyFlipped(m, flips, rng());
  // Coordinates: huge or tiny by powers of two (orientations unchanged), or by decimal factors
  // (rounding may fold a triangle: then the build refuses the mesh, which is fine too).
  static const int kExponents[] = {0, 100, -100, 99, -99, 1000, -1000, 1023, -1070};
  static const double kFactors[] = {1, 1e30, 1e-30, 3e29, 7e-31};
  const int exponent = kExponents[in.choice(sizeof kExponents / sizeof *kExponents)];
  const uint32_t factorChoice = in.choice(sizeof kFactors / sizeof *kFactors);
  const double factor = (shape & 4) ? kFactors[factorChoice] : 1;
  for (double& v : m.xy) v = std::ldexp(v, exponent) * factor;
  if (shape & 8)
    for (double& z : m.z) z = std::ldexp(z, exponent) * factor;
  if (shape & 16) m.z.clear();
  return m;
}

}  // namespace rlod::fuzz
