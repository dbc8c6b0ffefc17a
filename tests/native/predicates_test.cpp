// orient2d against an independent exact evaluation.
//
// The reference converts each double to an integer multiple of the smallest power of two among the
// six coordinates (from the IEEE bit pattern, not frexp), then forms the differences and the
// determinant (bx-ax)(cy-ay) - (by-ay)(cx-ax) in a small signed big-integer type. Nothing is shared
// with the library's expansion arithmetic or its fixed-point fallback.
#include "geometry/predicates.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace {

// ---- Reference: sign-magnitude big integers, base 2^32 ----

struct BigInt {
  bool negative = false;
  std::vector<uint32_t> mag;  // little-endian limbs, no leading zero limbs; zero is empty
};

void trim(BigInt& a) {
  while (!a.mag.empty() && a.mag.back() == 0) a.mag.pop_back();
  if (a.mag.empty()) a.negative = false;
}

int compareMagnitude(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
  if (a.size() != b.size()) return a.size() < b.size() ? -1 : 1;
  for (size_t k = a.size(); k-- > 0;) {
    if (a[k] != b[k]) return a[k] < b[k] ? -1 : 1;
  }
  return 0;
}

std::vector<uint32_t> addMagnitude(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
  std::vector<uint32_t> r(std::max(a.size(), b.size()) + 1, 0);
  uint64_t carry = 0;
  for (size_t k = 0; k < r.size(); ++k) {
    const uint64_t s = carry + (k < a.size() ? a[k] : 0) + (k < b.size() ? b[k] : 0);
    r[k] = static_cast<uint32_t>(s);
    carry = s >> 32;
  }
  return r;
}

// a - b for |a| >= |b|.
std::vector<uint32_t> subMagnitude(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
  std::vector<uint32_t> r(a.size(), 0);
  uint64_t borrow = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    const uint64_t sub = static_cast<uint64_t>(k < b.size() ? b[k] : 0) + borrow;
    borrow = a[k] < sub;
    r[k] = static_cast<uint32_t>((static_cast<uint64_t>(a[k]) + (borrow << 32)) - sub);
  }
  return r;
}

BigInt subtract(const BigInt& a, const BigInt& b) {
  BigInt r;
  if (a.negative != b.negative) {  // a - b = a + |b| with a's sign
    r.negative = a.negative;
    r.mag = addMagnitude(a.mag, b.mag);
  } else if (compareMagnitude(a.mag, b.mag) >= 0) {
    r.negative = a.negative;
    r.mag = subMagnitude(a.mag, b.mag);
  } else {
    r.negative = !a.negative;
    r.mag = subMagnitude(b.mag, a.mag);
  }
  trim(r);
  return r;
}

BigInt multiply(const BigInt& a, const BigInt& b) {
  BigInt r;
  if (a.mag.empty() || b.mag.empty()) return r;
  r.mag.assign(a.mag.size() + b.mag.size(), 0);
  for (size_t i = 0; i < a.mag.size(); ++i) {
    uint64_t carry = 0;
    for (size_t j = 0; j < b.mag.size(); ++j) {
      const uint64_t t = static_cast<uint64_t>(a.mag[i]) * b.mag[j] + r.mag[i + j] + carry;
      r.mag[i + j] = static_cast<uint32_t>(t);
      carry = t >> 32;
    }
    r.mag[i + b.mag.size()] = static_cast<uint32_t>(carry);
  }
  r.negative = a.negative != b.negative;
  trim(r);
  return r;
}

// A finite double as sign, integer significand and exponent, read from its bits.
struct Parts {
  bool negative;
  uint64_t significand;
  int exponent;  // value = +-significand * 2^exponent
};

Parts parts(double x) {
  uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  const uint64_t fraction = bits & ((uint64_t{1} << 52) - 1);
  Parts p{(bits >> 63) != 0, fraction, -1074};
  if (biased != 0) {
    p.significand = fraction | (uint64_t{1} << 52);
    p.exponent = biased - 1075;
  }
  return p;
}

// x / 2^base as an exact big integer (base <= every exponent in use).
BigInt toBig(double x, int base) {
  const Parts p = parts(x);
  BigInt r;
  if (p.significand == 0) return r;
  const int shift = p.exponent - base;
  r.mag.assign(shift / 32 + 3, 0);
  const unsigned bit = static_cast<unsigned>(shift % 32);
  const size_t limb = static_cast<size_t>(shift / 32);
  const uint64_t lo = p.significand << bit;  // significand < 2^53, so the top part is separate
  const uint64_t hi = bit == 0 ? 0 : (p.significand >> (64 - bit));
  r.mag[limb] = static_cast<uint32_t>(lo);
  r.mag[limb + 1] = static_cast<uint32_t>(lo >> 32);
  r.mag[limb + 2] = static_cast<uint32_t>(hi);
  r.negative = p.negative;
  trim(r);
  return r;
}

int exactOrientSign(double ax, double ay, double bx, double by, double cx, double cy) {
  const double v[6] = {ax, ay, bx, by, cx, cy};
  int base = std::numeric_limits<int>::max();
  for (double x : v) {
    const Parts p = parts(x);
    if (p.significand != 0 && p.exponent < base) base = p.exponent;
  }
  if (base == std::numeric_limits<int>::max()) return 0;
  const BigInt Ax = toBig(ax, base), Ay = toBig(ay, base), Bx = toBig(bx, base), By = toBig(by, base),
               Cx = toBig(cx, base), Cy = toBig(cy, base);
  const BigInt det =
      subtract(multiply(subtract(Bx, Ax), subtract(Cy, Ay)), multiply(subtract(By, Ay), subtract(Cx, Ax)));
  if (det.mag.empty()) return 0;
  return det.negative ? -1 : 1;
}

// ---- Harness ----

int sgn(double d) { return (d > 0) - (d < 0); }

// Checks one triangle against the reference, and all six vertex orders plus a mirror image against
// the permutation rules. Counts mismatches and prints the first few.
struct Checker {
  long cases = 0;
  long failures = 0;

  void check(double ax, double ay, double bx, double by, double cx, double cy) {
    ++cases;
    const int expected = exactOrientSign(ax, ay, bx, by, cx, cy);
    const double value = rlod::orient2d(ax, ay, bx, by, cx, cy);
    const int got[7] = {
        sgn(value),
        sgn(rlod::orient2d(bx, by, cx, cy, ax, ay)),  // even permutations keep the sign
        sgn(rlod::orient2d(cx, cy, ax, ay, bx, by)),
        -sgn(rlod::orient2d(bx, by, ax, ay, cx, cy)),  // odd ones flip it
        -sgn(rlod::orient2d(ax, ay, cx, cy, bx, by)),
        -sgn(rlod::orient2d(cx, cy, bx, by, ax, ay)),
        -sgn(rlod::orient2d(ay, ax, by, bx, cy, cx)),  // swapping x and y mirrors the plane
    };
    bool ok = std::isfinite(value) && rlod::orientSign(ax, ay, bx, by, cx, cy) == expected;
    for (int g : got) ok = ok && g == expected;
    if (!ok && ++failures <= 10) {
      ADD_FAILURE() << std::hexfloat << "orient2d(" << ax << ", " << ay << ", " << bx << ", " << by << ", " << cx
                    << ", " << cy << ") = " << value << ", exact sign " << expected << ", permuted signs " << got[1]
                    << got[2] << got[3] << got[4] << got[5] << got[6];
    }
  }
};

double uniform(std::mt19937_64& rng, double lo, double hi) {
  const double u = static_cast<double>(rng() >> 11) * 0x1p-53;
  return lo + (hi - lo) * u;
}

int uniformInt(std::mt19937_64& rng, int lo, int hi) {
  return lo + static_cast<int>(rng() % static_cast<uint64_t>(hi - lo + 1));
}

// x moved by k ulps (k < 0: downwards).
double nudge(double x, int k) {
  const double dir = k < 0 ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  for (int i = 0; i < std::abs(k); ++i) x = std::nextafter(x, dir);
  return x;
}

// A point on the line through a and c (rounded), each coordinate then moved by up to `ulps`.
void pointNearLine(std::mt19937_64& rng, double ax, double ay, double cx, double cy, int ulps, double& bx, double& by) {
  const double t = uniformInt(rng, 0, 3) == 0 ? uniform(rng, -2.0, 3.0) : uniform(rng, 0.0, 1.0);
  bx = nudge(ax + t * (cx - ax), uniformInt(rng, -ulps, ulps));
  by = nudge(ay + t * (cy - ay), uniformInt(rng, -ulps, ulps));
}

// Fully random double: random sign, significand bits and exponent in [minExp, maxExp].
double randomDouble(std::mt19937_64& rng, int minExp, int maxExp) {
  const double m = 1.0 + static_cast<double>(rng() >> 12) * 0x1p-52;
  const double x = std::ldexp(m, uniformInt(rng, minExp, maxExp));
  return (rng() & 1) ? -x : x;
}

TEST(ReferenceTest, SmallKnownValues) {
  EXPECT_EQ(exactOrientSign(0, 0, 1, 0, 0, 1), 1);
  EXPECT_EQ(exactOrientSign(0, 0, 0, 1, 1, 0), -1);
  EXPECT_EQ(exactOrientSign(0, 0, 1, 1, 2, 2), 0);
  EXPECT_EQ(exactOrientSign(0.1, 0.3, 0.2, 0.6, 0.3, 0.9), 1);  // decimals: not exactly collinear
  EXPECT_EQ(exactOrientSign(DBL_MAX, DBL_MAX, -DBL_MAX, -DBL_MAX, 0, 0), 0);
  const double t = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(exactOrientSign(0, 0, t, 0, DBL_MAX, t), 1);
  EXPECT_EQ(exactOrientSign(0, 0, 3 * t, 3 * t, 5 * t, 5 * t), 0);
}

TEST(Orient2dTest, BasicSigns) {
  EXPECT_GT(rlod::orient2d(0, 0, 1, 0, 0, 1), 0);
  EXPECT_LT(rlod::orient2d(0, 0, 0, 1, 1, 0), 0);
  EXPECT_EQ(rlod::orient2d(0, 0, 1, 1, 2, 2), 0);
  EXPECT_EQ(rlod::orient2d(1, 1, 1, 1, 1, 1), 0);
  EXPECT_EQ(rlod::orient2d(0, 0, 0, 0, 0, 0), 0);
  EXPECT_EQ(rlod::orientSign(0, 0, 1, 0, 0, 1), 1);
  EXPECT_EQ(rlod::orientSign(0.1, 0.3, 0.2, 0.6, 0.3, 0.9), 1);
  EXPECT_NEAR(rlod::orient2d(0, 0, 2, 0, 0, 3), 6.0, 0.0);
}

TEST(Orient2dTest, SpecialValues) {
  const double t = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(rlod::orientSign(DBL_MAX, DBL_MAX, -DBL_MAX, -DBL_MAX, 0, 0), 0);
  EXPECT_EQ(rlod::orientSign(DBL_MAX, -DBL_MAX, -DBL_MAX, DBL_MAX, t, t), -1);  // -4 * DBL_MAX * t
  EXPECT_EQ(rlod::orientSign(0, 0, t, 0, 0, t), 1);
  EXPECT_EQ(rlod::orientSign(0, 0, t, t, 2 * t, 2 * t), 0);
  EXPECT_EQ(rlod::orientSign(-0.0, 0.0, 0.0, -0.0, 1.0, 1.0), 0);
}

// Shewchuk's classic picture: a moved over a 256 x 256 grid of ulps near the line through b and c.
TEST(Orient2dTest, UlpGridNearDiagonal) {
  Checker ch;
  const double bases[][6] = {{0.5, 0.5, 12, 12, 24, 24}, {0.5, 0.5, 17.3, 17.3, 24.00000000001, 24.00000000001}};
  for (const auto& p : bases) {
    for (int i = 0; i < 256; ++i) {
      for (int j = 0; j < 256; ++j) {
        ch.check(nudge(p[0], i - 128), nudge(p[1], j - 128), p[2], p[3], p[4], p[5]);
      }
    }
  }
  EXPECT_EQ(ch.failures, 0);
  EXPECT_EQ(ch.cases, 2 * 65536);
}

TEST(Orient2dTest, NearLinesWithRandomSlopes) {
  std::mt19937_64 rng(12345);
  Checker ch;
  for (int n = 0; n < 300000; ++n) {
    const int scale = uniformInt(rng, -30, 30);
    const double ax = std::ldexp(uniform(rng, -1, 1), scale), ay = std::ldexp(uniform(rng, -1, 1), scale);
    double cx, cy;
    if (n % 4 == 0) {  // long, thin: c far away in a random direction
      const double angle = uniform(rng, 0, 6.283185307179586);
      const double len = std::ldexp(1.0, uniformInt(rng, -10, 40));
      cx = ax + len * std::cos(angle);
      cy = ay + len * std::sin(angle);
    } else {
      cx = std::ldexp(uniform(rng, -1, 1), scale);
      cy = std::ldexp(uniform(rng, -1, 1), scale);
    }
    double bx, by;
    pointNearLine(rng, ax, ay, cx, cy, n % 3 == 0 ? 0 : 4, bx, by);
    ch.check(ax, ay, bx, by, cx, cy);
  }
  EXPECT_EQ(ch.failures, 0);
}

TEST(Orient2dTest, HugeCoordinates) {
  std::mt19937_64 rng(777);
  Checker ch;
  for (int n = 0; n < 150000; ++n) {
    // Built at unit scale, then scaled exactly by a power of two into 1e200..1e307.
    const int s = uniformInt(rng, 660, 1019);
    const double ax = uniform(rng, -1, 1), ay = uniform(rng, -1, 1);
    const double cx = uniform(rng, -1, 1), cy = uniform(rng, -1, 1);
    double bx, by;
    pointNearLine(rng, ax, ay, cx, cy, 0, bx, by);
    const int k = n % 3 == 0 ? 0 : 3;
    ch.check(nudge(std::ldexp(ax, s), uniformInt(rng, -k, k)), std::ldexp(ay, s),
             nudge(std::ldexp(bx, s), uniformInt(rng, -k, k)), nudge(std::ldexp(by, s), uniformInt(rng, -k, k)),
             std::ldexp(cx, s), std::ldexp(cy, s));
  }
  // Near the top of the range, where differences themselves overflow.
  for (int n = 0; n < 20000; ++n) {
    const double big = DBL_MAX * uniform(rng, 0.5, 1.0);
    const double u = uniform(rng, -1, 1);
    ch.check(nudge(big, uniformInt(rng, -2, 0)), nudge(-big, uniformInt(rng, 0, 2)), nudge(-big, uniformInt(rng, 0, 2)),
             nudge(big, uniformInt(rng, -2, 0)), nudge(u * big, uniformInt(rng, -2, 2)),
             nudge(-u * big, uniformInt(rng, -2, 2)));
  }
  EXPECT_EQ(ch.failures, 0);
}

TEST(Orient2dTest, TinyAndSubnormalCoordinates) {
  std::mt19937_64 rng(4242);
  Checker ch;
  for (int n = 0; n < 150000; ++n) {
    // Scaling into the subnormal range rounds, so the points are only roughly on a line.
    const int s = uniformInt(rng, -1100, -990);
    const double ax = uniform(rng, -1, 1), ay = uniform(rng, -1, 1);
    const double cx = uniform(rng, -1, 1), cy = uniform(rng, -1, 1);
    double bx, by;
    pointNearLine(rng, ax, ay, cx, cy, 0, bx, by);
    const int k = n % 2 ? 2 : 0;
    ch.check(std::ldexp(ax, s), std::ldexp(ay, s), nudge(std::ldexp(bx, s), uniformInt(rng, -k, k)),
             nudge(std::ldexp(by, s), uniformInt(rng, -k, k)), std::ldexp(cx, s), std::ldexp(cy, s));
  }
  // Small integer multiples of the smallest subnormal: many exactly collinear triples.
  const double t = std::numeric_limits<double>::denorm_min();
  for (int n = 0; n < 100000; ++n) {
    const int x0 = uniformInt(rng, -50, 50), y0 = uniformInt(rng, -50, 50);
    const int dx = uniformInt(rng, -20, 20), dy = uniformInt(rng, -20, 20);
    const int m = uniformInt(rng, -5, 5);
    const int e = n % 2 ? uniformInt(rng, -1, 1) : 0;
    ch.check(x0 * t, y0 * t, (x0 + dx) * t, (y0 + dy) * t, (x0 + m * dx + e) * t, (y0 + m * dy) * t);
  }
  EXPECT_EQ(ch.failures, 0);
}

TEST(Orient2dTest, MixedMagnitudes) {
  std::mt19937_64 rng(99);
  Checker ch;
  // Independent random exponents over the whole double range.
  for (int n = 0; n < 100000; ++n) {
    double v[6];
    for (double& x : v) x = (rng() % 8 == 0) ? 0.0 : randomDouble(rng, -1074, 1023);
    ch.check(v[0], v[1], v[2], v[3], v[4], v[5]);
  }
  // Near-degenerate across scales: a tiny, c huge (or the reverse), b near their line.
  for (int n = 0; n < 100000; ++n) {
    const double ax = randomDouble(rng, -1074, -900), ay = randomDouble(rng, -1074, -900);
    const double cx = randomDouble(rng, -300, 1000), cy = randomDouble(rng, -300, 1000);
    double bx, by;
    if (n % 2) {
      pointNearLine(rng, ax, ay, cx, cy, 2, bx, by);
    } else {  // exact scaling of c: (0,0), b, c exactly collinear unless b underflows
      const int k = uniformInt(rng, 1, 1500);
      bx = std::ldexp(cx, -k);
      by = std::ldexp(cy, -k);
    }
    if (n % 2) {
      ch.check(ax, ay, bx, by, cx, cy);
    } else {
      ch.check(0.0, 0.0, bx, by, cx, cy);
    }
  }
  // Moderate spreads that the scaled exact path handles (e.g. 1e-150 next to 1e+100).
  for (int n = 0; n < 50000; ++n) {
    const int lo = uniformInt(rng, -1074, 400);
    const int hi = std::min(1000, lo + uniformInt(rng, 0, 1000));
    const double ax = randomDouble(rng, lo, hi), ay = randomDouble(rng, lo, hi);
    const double cx = randomDouble(rng, lo, hi), cy = randomDouble(rng, lo, hi);
    double bx, by;
    pointNearLine(rng, ax, ay, cx, cy, 1, bx, by);
    ch.check(ax, ay, bx, by, cx, cy);
  }
  EXPECT_EQ(ch.failures, 0);
}

TEST(Orient2dTest, ExactlyCollinearIntegers) {
  std::mt19937_64 rng(2024);
  Checker ch;
  long zeros = 0;
  for (int n = 0; n < 150000; ++n) {
    // |coordinates| < 2^53 so every input is an exact integer; products are far beyond 2^53.
    const int64_t x0 = static_cast<int64_t>(rng() % (int64_t{1} << 50)) - (int64_t{1} << 49);
    const int64_t y0 = static_cast<int64_t>(rng() % (int64_t{1} << 50)) - (int64_t{1} << 49);
    const int64_t dx = static_cast<int64_t>(rng() % (1 << 24)) - (1 << 23);
    const int64_t dy = static_cast<int64_t>(rng() % (1 << 24)) - (1 << 23);
    const int64_t m = static_cast<int64_t>(rng() % 200) - 100, k = static_cast<int64_t>(rng() % 200) - 100;
    const int64_t off = n % 4 == 0 ? static_cast<int64_t>(rng() % 3) - 1 : 0;
    const double ax = static_cast<double>(x0 + k * dx), ay = static_cast<double>(y0 + k * dy);
    const double bx = static_cast<double>(x0), by = static_cast<double>(y0);
    const double cx = static_cast<double>(x0 + m * dx + off), cy = static_cast<double>(y0 + m * dy);
    ch.check(ax, ay, bx, by, cx, cy);
    zeros += off == 0 && rlod::orient2d(ax, ay, bx, by, cx, cy) == 0.0;
  }
  EXPECT_EQ(ch.failures, 0);
  EXPECT_GT(zeros, 100000);
}

// Grid coordinates: integers up to just under 2^25 (the exact fallback's fast path for them) and
// past it (where products would round), exactly collinear and one unit off, with non-integers mixed in.
TEST(Orient2dTest, GridIntegersNearTheFastPathLimit) {
  std::mt19937_64 rng(77);
  Checker ch;
  long zeros = 0;
  const int64_t limits[] = {1 << 13,          1 << 24,          (1 << 25) - 1,   1 << 25,
                            int64_t{1} << 26, int64_t{1} << 28, int64_t{1} << 31};
  for (int n = 0; n < 280000; ++n) {
    const int64_t limit = limits[n % 7];
    auto coordinate = [&](int64_t base, int64_t step, int64_t k) {
      const int64_t v = base + k * step;
      return static_cast<double>(std::max(-limit + 1, std::min(limit - 1, v)));
    };
    const int64_t x0 = static_cast<int64_t>(rng() % static_cast<uint64_t>(limit)) - limit / 2;
    const int64_t y0 = static_cast<int64_t>(rng() % static_cast<uint64_t>(limit)) - limit / 2;
    // Steps up to limit / 2048, so that the points spread over the whole range.
    const uint64_t span = static_cast<uint64_t>(std::max<int64_t>(64, limit / 1024));
    const int64_t dx = static_cast<int64_t>(rng() % span) - static_cast<int64_t>(span / 2);
    const int64_t dy = static_cast<int64_t>(rng() % span) - static_cast<int64_t>(span / 2);
    const int64_t k = static_cast<int64_t>(rng() % 4096) - 2048, m = static_cast<int64_t>(rng() % 4096) - 2048;
    double ax = coordinate(x0, dx, k), ay = coordinate(y0, dy, k);
    const double bx = coordinate(x0, dx, 0), by = coordinate(y0, dy, 0);
    double cx = coordinate(x0, dx, m), cy = coordinate(y0, dy, m);
    if (n % 7 == 1) cx += 1;
    if (n % 7 == 2) cy -= 1;
    if (n % 11 == 3) ax += 0.5;  // not an integer: the general path
    if (n % 13 == 4) ay = -ay;
    ch.check(ax, ay, bx, by, cx, cy);
    zeros += rlod::orient2d(ax, ay, bx, by, cx, cy) == 0.0;
  }
  // Determinant +-1 with products far above it: (p, q) and (r, s) with p s - q r = 1 (extended
  // Euclid), spread over the whole range, so that a product that rounded would flip or zero it.
  for (int n = 0; n < 40000; ++n) {
    const int64_t limit = limits[n % 7];
    int64_t p = static_cast<int64_t>(rng() % static_cast<uint64_t>(limit / 2)) + 1;
    int64_t q = static_cast<int64_t>(rng() % static_cast<uint64_t>(limit / 2)) + 1;
    // Extended Euclid on (p, q): x p + y q = g; divide by g to make them coprime.
    int64_t a0 = p, b0 = q, x0 = 1, x1 = 0, y0 = 0, y1 = 1;
    while (b0 != 0) {
      const int64_t t = a0 / b0;
      int64_t r = a0 - t * b0;
      a0 = b0, b0 = r;
      r = x0 - t * x1, x0 = x1, x1 = r;
      r = y0 - t * y1, y0 = y1, y1 = r;
    }
    p /= a0, q /= a0;  // now x0 p + y0 q = 1, so p * x0 - q * (-y0) = 1: (r, s) = (-y0, x0)
    const int64_t r = -y0, sv = x0;
    const double ax = 0, ay = 0, bx = static_cast<double>(p), by = static_cast<double>(q);
    const double cx = static_cast<double>(r), cy = static_cast<double>(sv);
    if (std::fabs(cx) >= static_cast<double>(limit) || std::fabs(cy) >= static_cast<double>(limit)) continue;
    ch.check(ax, ay, bx, by, cx, cy);
    // Shifted by an integer: the same determinant, every coordinate nonzero.
    const double shift = static_cast<double>(limit / 4);
    ch.check(ax + shift, ay - shift, bx + shift, by - shift, cx + shift, cy - shift);
  }
  EXPECT_EQ(ch.failures, 0);
  EXPECT_GT(zeros, 30000);  // many cases are exactly collinear: the fallback is exercised
}

TEST(Orient2dTest, RandomPoints) {
  std::mt19937_64 rng(5);
  Checker ch;
  for (int n = 0; n < 100000; ++n) {
    ch.check(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1),
             uniform(rng, -1, 1));
  }
  EXPECT_EQ(ch.failures, 0);
}

// Every combination of six coordinates from a set of extreme values.
TEST(Orient2dTest, ExtremeValueCombinations) {
  const double t = std::numeric_limits<double>::denorm_min();
  const double values[] = {0.0, -t, 3 * t, DBL_MIN, -1.0, 1.0 + 0x1p-52, DBL_MAX, -DBL_MAX * 0.75};
  const int nv = sizeof(values) / sizeof(values[0]);
  Checker ch;
  for (int i = 0; i < nv * nv * nv * nv * nv * nv; ++i) {
    int r = i;
    double v[6];
    for (double& x : v) {
      x = values[r % nv];
      r /= nv;
    }
    ch.check(v[0], v[1], v[2], v[3], v[4], v[5]);
  }
  EXPECT_EQ(ch.failures, 0);
}

TEST(Orient2dTest, NaiveMatchesPlainFormula) {
  EXPECT_EQ(rlod::orient2dNaive(0, 0, 2, 0, 0, 3), 6.0);
  EXPECT_EQ(rlod::orient2dNaive(0, 0, 0, 3, 2, 0), -6.0);
}

}  // namespace
