// Exact orientation predicate: floating-point filter, adaptive expansion arithmetic, and two
// rare-case paths for inputs whose products would overflow or underflow.
//
// Layers, cheapest first:
//   1. orient2d: one rounded determinant and a rigorous forward error bound. Valid for every finite
//      input (overflow shows up as inf/NaN and fails the test; underflow is covered by kUnderflowSlack).
//   2. adaptiveOrient: Shewchuk-style stages B, C, D (two-term differences, two-products, expansion
//      sums). Exact, but only while no intermediate overflows or underflows, i.e. when every nonzero
//      coordinate lies in [kSafeMin, kSafeMax].
//   3. Outside that range all six coordinates are multiplied by one power of two (exact, and the
//      determinant's sign is unchanged) to bring them into the safe range.
//   4. If their magnitudes are too far apart for one scale factor (e.g. 1e300 next to 1e-300), the
//      determinant is summed exactly in a fixed-point big integer.
//
// Floating-point contraction (a*b+c fused into one fma) would break Dekker's splitting product.
// Compilers only contract into hardware FMA instructions, so when the target has them (the macros
// tested before twoProduct) the product's error is taken from an explicit fma instead, which is exact
// whatever the contraction mode; wasm and baseline x86-64 have no FMA, so nothing is ever fused
// there. The pragma below additionally switches contraction off in clang (except under
// -ffp-contract=fast, which ignores pragmas). All other multiplications feed approximations whose
// error bounds still hold under contraction: a fused operation merely skips one rounding.
#include "geometry/predicates.h"

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>

#if defined(__FAST_MATH__)
#error "predicates.cpp needs IEEE semantics: do not compile it with -ffast-math"
#endif
#if defined(FLT_EVAL_METHOD) && (FLT_EVAL_METHOD == 1 || FLT_EVAL_METHOD == 2)
#error "predicates.cpp needs double arithmetic evaluated in double precision (no x87 excess precision)"
#endif
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

#if defined(__GNUC__) || defined(__clang__)
#define RLOD_NOINLINE __attribute__((noinline))
#else
#define RLOD_NOINLINE
#endif

namespace rlod {
namespace {

// Half an ulp of 1: the relative rounding error of one round-to-nearest operation.
constexpr double kEps = 0x1p-53;
// Splits a double into two 26-bit halves (Dekker).
constexpr double kSplitter = 0x1p27 + 1.0;
// Error-bound coefficients of Shewchuk's orient2d analysis ("Adaptive Precision Floating-Point
// Arithmetic and Fast Robust Geometric Predicates", 1997), valid without overflow/underflow.
constexpr double kErrBoundA = (3.0 + 16.0 * kEps) * kEps;
static_assert(kErrBoundA == detail::kOrientErrorBound, "the inline filter uses this bound");
constexpr double kErrBoundB = (2.0 + 12.0 * kEps) * kEps;
constexpr double kErrBoundC = (9.0 + 64.0 * kEps) * kEps * kEps;
constexpr double kResultErrBound = (3.0 + 8.0 * kEps) * kEps;
// In the filter a product or the bound itself may underflow; each such rounding loses at most half a
// subnormal ulp (2^-1075) in absolute terms. A few of those are far below this slack. (Differences
// and sums are exact when their result is subnormal, so they add no absolute error.)
constexpr double kUnderflowSlack = 0x1p-1060;
static_assert(kUnderflowSlack == detail::kOrientUnderflowSlack, "the inline filter uses this slack");
// Coordinate range in which adaptiveOrient never overflows or underflows: nonzero coordinates have
// their lowest bit >= 2^-452, so every product of coordinates, differences and tails is either 0 or
// >= 2^-904 (normal, and its error bound kErrBoundC * detsum >= 2^-1007 is normal too); magnitudes
// stay below 2^502 before products and 2^1010 after.
constexpr double kSafeMin = 0x1p-400;
constexpr double kSafeMax = 0x1p500;
constexpr int kSafeMaxExp = 499;  // scale so that the largest coordinate lands in [2^499, 2^500)
constexpr int kSafeMinExp = -400;

// ---- Error-free transformations (round-to-nearest-even assumed) ----

// a + b == sum + err exactly.
inline void twoSum(double a, double b, double& sum, double& err) {
  sum = a + b;
  const double bVirtual = sum - a;
  const double aVirtual = sum - bVirtual;
  err = (a - aVirtual) + (b - bVirtual);
}

// a + b == sum + err exactly, given |a| >= |b| (or a == 0).
inline void fastTwoSum(double a, double b, double& sum, double& err) {
  sum = a + b;
  err = b - (sum - a);
}

// The rounding error of diff = fl(a - b): a - b == diff + err exactly.
inline double twoDiffTail(double a, double b, double diff) {
  const double bVirtual = a - diff;
  const double aVirtual = diff + bVirtual;
  return (a - aVirtual) + (bVirtual - b);
}

#if defined(__FP_FAST_FMA) || defined(FP_FAST_FMA) || defined(__FMA__) || defined(__ARM_FEATURE_FMA)
// a * b == prod + err exactly; the fma computes the rounding error in one exact step.
inline void twoProduct(double a, double b, double& prod, double& err) {
  prod = a * b;
  err = std::fma(a, b, -prod);
}
#else
// a == hi + lo with both halves of at most 26 significant bits, so their products are exact.
inline void split(double a, double& hi, double& lo) {
  const double c = kSplitter * a;
  const double big = c - a;
  hi = c - big;
  lo = a - hi;
}

// a * b == prod + err exactly (Dekker's product; no fma needed).
inline void twoProduct(double a, double b, double& prod, double& err) {
  prod = a * b;
  double aHi, aLo, bHi, bLo;
  split(a, aHi, aLo);
  split(b, bHi, bLo);
  const double e1 = prod - aHi * bHi;
  const double e2 = e1 - aLo * bHi;
  const double e3 = e2 - aHi * bLo;
  err = aLo * bLo - e3;
}
#endif

// ---- Expansions: arrays of doubles, increasing magnitude, nonoverlapping ----

// (a1 + a0) - (b1 + b0) as a 4-component expansion x[0..3]: subtract b0, then b1, each by a chain
// of twoSums from the small end (Shewchuk's Grow-Expansion).
inline void twoTwoDiff(double a1, double a0, double b1, double b0, double x[4]) {
  double q, mid, hi;
  twoSum(a0, -b0, q, x[0]);
  twoSum(a1, q, hi, mid);  // (hi, mid, x[0]) == a - b0
  twoSum(mid, -b1, q, x[1]);
  twoSum(hi, q, x[3], x[2]);
}

// h = e + f for nonoverlapping expansions, dropping zero components (Shewchuk's Fast-Expansion-Sum:
// merge by magnitude, then one running sum). Returns the length of h; h needs elen + flen slots.
int expansionSum(const double* e, int elen, const double* f, int flen, double* h) {
  double merged[32];
  int i = 0, j = 0, n = 0;
  while (i < elen && j < flen) {
    merged[n++] = (std::fabs(f[j]) < std::fabs(e[i])) ? f[j++] : e[i++];
  }
  while (i < elen) merged[n++] = e[i++];
  while (j < flen) merged[n++] = f[j++];
  if (n == 0) return 0;
  if (n == 1) {
    if (merged[0] == 0.0) return 0;
    h[0] = merged[0];
    return 1;
  }
  int hlen = 0;
  double q, err;
  fastTwoSum(merged[1], merged[0], q, err);
  if (err != 0.0) h[hlen++] = err;
  for (int k = 2; k < n; ++k) {
    twoSum(q, merged[k], q, err);
    if (err != 0.0) h[hlen++] = err;
  }
  if (q != 0.0 || hlen == 0) h[hlen++] = q;
  return hlen;
}

inline double estimate(const double* e, int n) {
  double s = 0.0;
  for (int k = 0; k < n; ++k) s += e[k];
  return s;
}

// Exact orientation for coordinates in the safe range; the result's sign is exact and its magnitude
// is within a few ulps of the true determinant.
double adaptiveOrient(double ax, double ay, double bx, double by, double cx, double cy) {
  const double acx = ax - cx, bcx = bx - cx, acy = ay - cy, bcy = by - cy;

  // Stage B: the rounded differences times each other, exactly.
  double l1, l0, r1, r0, B[4];
  twoProduct(acx, bcy, l1, l0);
  twoProduct(acy, bcx, r1, r0);
  twoTwoDiff(l1, l0, r1, r0, B);
  double det = estimate(B, 4);
  const double detsum = std::fabs(l1) + std::fabs(r1);
  double errbound = kErrBoundB * detsum;
  if (std::fabs(det) > errbound) return det;

  // The differences' rounding errors; if all are zero, B is the exact determinant.
  const double acxTail = twoDiffTail(ax, cx, acx);
  const double bcxTail = twoDiffTail(bx, cx, bcx);
  const double acyTail = twoDiffTail(ay, cy, acy);
  const double bcyTail = twoDiffTail(by, cy, bcy);
  if (acxTail == 0.0 && bcxTail == 0.0 && acyTail == 0.0 && bcyTail == 0.0) return det;

  // Stage C: first-order correction by the tails, with its own error bound.
  errbound = kErrBoundC * detsum + kResultErrBound * std::fabs(det);
  det += (acx * bcyTail + bcy * acxTail) - (acy * bcxTail + bcx * acyTail);
  if (std::fabs(det) > errbound) return det;

  // Stage D: every remaining term exactly.
  // det = B + (acxTail*bcy - acyTail*bcx) + (acx*bcyTail - acy*bcxTail) + (acxTail*bcyTail - acyTail*bcxTail)
  double u[4], c1[8], c2[12], d[16];
  twoProduct(acxTail, bcy, l1, l0);
  twoProduct(acyTail, bcx, r1, r0);
  twoTwoDiff(l1, l0, r1, r0, u);
  const int c1len = expansionSum(B, 4, u, 4, c1);
  twoProduct(acx, bcyTail, l1, l0);
  twoProduct(acy, bcxTail, r1, r0);
  twoTwoDiff(l1, l0, r1, r0, u);
  const int c2len = expansionSum(c1, c1len, u, 4, c2);
  twoProduct(acxTail, bcyTail, l1, l0);
  twoProduct(acyTail, bcxTail, r1, r0);
  twoTwoDiff(l1, l0, r1, r0, u);
  const int dlen = expansionSum(c2, c2len, u, 4, d);
  // The largest component carries the sign and approximates the whole sum.
  return dlen > 0 ? d[dlen - 1] : 0.0;
}

// x * 2^e, pushed to the nearest nonzero finite double if it overflows or underflows, so that the
// returned value always has the sign it was computed with.
double scaleKeepingSign(double x, int e) {
  if (x == 0.0) return 0.0;
  const double y = std::ldexp(x, e);
  if (y == 0.0) return std::copysign(std::numeric_limits<double>::denorm_min(), x);
  if (std::isinf(y)) return std::copysign(std::numeric_limits<double>::max(), x);
  return y;
}

// ---- Wide-range fallback: exact fixed-point sum of the six coordinate products ----

// Products of two doubles have 106-bit mantissas and exponents in [-2252, 1942] (with 53-bit
// mantissas, see decompose); shifted to a common base they span under 4300 bits.
constexpr int kWideLimbs = 140;  // 32-bit limbs, 4480 bits

struct Decomposed {
  bool negative;
  uint64_t mantissa;  // < 2^53
  int exponent;       // value = +-mantissa * 2^exponent
};

Decomposed decompose(double x) {
  int e = 0;
  const double f = std::frexp(std::fabs(x), &e);  // |x| = f * 2^e, f in [0.5, 1)
  return {x < 0, static_cast<uint64_t>(std::ldexp(f, 53)), e - 53};
}

// acc += v * 2^shift, where v is a 128-bit value given as four 32-bit limbs (low first).
void addShifted(uint32_t* acc, const uint32_t v[4], int shift) {
  const int limb = shift / 32, bit = shift % 32;
  uint32_t shifted[5];
  uint64_t spill = 0;
  for (int k = 0; k < 4; ++k) {
    const uint64_t w = (static_cast<uint64_t>(v[k]) << bit) | spill;
    shifted[k] = static_cast<uint32_t>(w);
    spill = w >> 32;
  }
  shifted[4] = static_cast<uint32_t>(spill);
  uint64_t carry = 0;
  for (int k = limb; k < kWideLimbs; ++k) {
    const int s = k - limb;
    const uint64_t sum = static_cast<uint64_t>(acc[k]) + (s < 5 ? shifted[s] : 0) + carry;
    acc[k] = static_cast<uint32_t>(sum);
    carry = sum >> 32;
    if (s >= 4 && carry == 0) break;
  }
}

RLOD_NOINLINE double wideOrient(double ax, double ay, double bx, double by, double cx, double cy) {
  // (bx-ax)(cy-ay) - (by-ay)(cx-ax), expanded; the ax*ay terms cancel.
  struct Term {
    double p, q;
    bool negate;
  };
  const Term terms[6] = {{bx, cy, false}, {bx, ay, true},  {ax, cy, true},
                         {by, cx, true},  {by, ax, false}, {ay, cx, false}};
  struct Product {
    bool negative;
    uint32_t limbs[4];
    int exponent;
  };
  Product prods[6];
  int count = 0, minExp = 0;
  for (const Term& t : terms) {
    if (t.p == 0.0 || t.q == 0.0) continue;
    const Decomposed p = decompose(t.p), q = decompose(t.q);
    // 53 x 53 bit product from 32-bit pieces (portable; no __int128).
    const uint64_t p0 = p.mantissa & 0xffffffffu, p1 = p.mantissa >> 32;
    const uint64_t q0 = q.mantissa & 0xffffffffu, q1 = q.mantissa >> 32;
    const uint64_t lo = p0 * q0, mid1 = p0 * q1, mid2 = p1 * q0, hi = p1 * q1;
    const uint64_t midSum = (lo >> 32) + (mid1 & 0xffffffffu) + (mid2 & 0xffffffffu);
    const uint64_t upper = hi + (mid1 >> 32) + (mid2 >> 32) + (midSum >> 32);
    Product& r = prods[count++];
    r.negative = (p.negative != q.negative) != t.negate;
    r.limbs[0] = static_cast<uint32_t>(lo);
    r.limbs[1] = static_cast<uint32_t>(midSum);
    r.limbs[2] = static_cast<uint32_t>(upper);
    r.limbs[3] = static_cast<uint32_t>(upper >> 32);
    r.exponent = p.exponent + q.exponent;
    if (count == 1 || r.exponent < minExp) minExp = r.exponent;
  }
  uint32_t pos[kWideLimbs] = {}, neg[kWideLimbs] = {};
  for (int k = 0; k < count; ++k) {
    addShifted(prods[k].negative ? neg : pos, prods[k].limbs, prods[k].exponent - minExp);
  }
  int top = kWideLimbs - 1;
  while (top >= 0 && pos[top] == neg[top]) --top;
  if (top < 0) return 0.0;
  const bool positive = pos[top] > neg[top];
  const uint32_t* big = positive ? pos : neg;
  const uint32_t* small = positive ? neg : pos;
  // |det| = big - small; its leading three limbs give a double accurate to ~2^-31 relative.
  uint32_t diff[kWideLimbs];
  int64_t borrow = 0;
  for (int k = 0; k <= top; ++k) {
    int64_t v = static_cast<int64_t>(big[k]) - small[k] - borrow;
    borrow = v < 0;
    diff[k] = static_cast<uint32_t>(v + (borrow << 32));
  }
  while (top > 0 && diff[top] == 0) --top;
  double approx = 0.0;
  for (int k = top; k >= 0 && k > top - 3; --k) approx = approx * 0x1p32 + diff[k];
  const int lowLimb = top >= 2 ? top - 2 : 0;
  return scaleKeepingSign(positive ? approx : -approx, 32 * lowLimb + minExp);
}

// An integer below 2^25 in magnitude.
inline bool smallInteger(double v) {
  return std::fabs(v) < 0x1p25 && static_cast<double>(static_cast<int32_t>(v)) == v;
}

}  // namespace

// Everything the filter (predicates.h) could not decide.
double detail::orient2dExact(double ax, double ay, double bx, double by, double cx, double cy) {
  // Grid coordinates, the common case here (exactly collinear points of a terrain grid): for
  // integers below 2^25 the differences (below 2^26), the products (below 2^52) and their
  // difference (below 2^53) are all exact, so the plain determinant is the determinant.
  if (smallInteger(ax) && smallInteger(ay) && smallInteger(bx) && smallInteger(by) && smallInteger(cx) &&
      smallInteger(cy))
    return (ax - cx) * (by - cy) - (ay - cy) * (bx - cx);
  const double c[6] = {ax, ay, bx, by, cx, cy};
  double maxAbs = 0.0, minAbs = std::numeric_limits<double>::infinity();
  for (double v : c) {
    const double a = std::fabs(v);
    if (a > maxAbs) maxAbs = a;
    if (a != 0.0 && a < minAbs) minAbs = a;
  }
  if (maxAbs == 0.0) return 0.0;
  if (maxAbs < kSafeMax && minAbs >= kSafeMin) return adaptiveOrient(ax, ay, bx, by, cx, cy);
  // One power of two for all coordinates: exact as long as nothing leaves the double range.
  const int maxExp = std::ilogb(maxAbs), minExp = std::ilogb(minAbs);
  if (maxExp - minExp <= kSafeMaxExp - kSafeMinExp) {
    const int k = kSafeMaxExp - maxExp;
    const double d = adaptiveOrient(std::ldexp(ax, k), std::ldexp(ay, k), std::ldexp(bx, k), std::ldexp(by, k),
                                    std::ldexp(cx, k), std::ldexp(cy, k));
    return scaleKeepingSign(d, -2 * k);  // the determinant scaled by 2^(2k)
  }
  return wideOrient(ax, ay, bx, by, cx, cy);
}

double orient2dNaive(double ax, double ay, double bx, double by, double cx, double cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

}  // namespace rlod
