// The lanes of sincos_batch (src/sincos.cpp), for the forward pass to inline into its AVX2 copy.
// Two angles per SSE2 register, four per AVX2 register: a branch-free reduction to [-pi/4, pi/4]
// and Taylor kernels (polynomials by Estrin's scheme: a shorter dependency chain than Horner's).
// glibc's sincos costs about 120 instructions and a mispredicted range branch per call; the
// forward pass needs the sine and cosine of every joint angle, and those are independent, so
// they are computed here side by side before the serial chain of frame updates.
//
// Accuracy: x = n pi/2 + y with y as a double-double (hi + lo) exact to 2^-100 relative for
// |n| < 2^20 (pi/2 in three 33-bit parts, so n * part is exact, plus a fourth for the tail);
// Taylor series to x^17 / x^18, whose truncation is below 2^-63 relative on |y| <= pi/4; the
// first-order correction for lo; cos's 1 - y^2/2 with y^2 as an exact product (Dekker) and the
// rounding error of 1 - hz recovered. Each result is the rounding of hi plus a small sum, so
// its error stays just above half an ulp (0.86 measured). No fused multiply-add (the library is
// compiled with -ffp-contract=off), so the bits are the same on every machine.
//
// Everything here has internal linkage: the AVX2 copies inline it, and the linker must never
// pick an AVX2 instance for the baseline code.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "sincos.hpp"
#include "vec3_lanes.hpp"  // MORO_LANES_INLINE

namespace moro::detail {
namespace {

// GCC/Clang generic vectors of L doubles and of L int64 (casts between them reinterpret the
// bits; a scalar operand is broadcast). L = 2 is one SSE2 register.
template <int L>
struct Lanes {
  typedef double D __attribute__((vector_size(8 * L)));
  typedef std::int64_t I __attribute__((vector_size(8 * L)));
};

// pi/2 = kP1 + kP2 + kP3 + kP3t: the first three with 33 significant bits each.
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
constexpr double kP1 = 0x1.921fb544p+0;
constexpr double kP2 = 0x1.0b4611a6p-34;
constexpr double kP3 = 0x1.3198a2ep-69;
constexpr double kP3t = 0x1.b839a252049c1p-104;
// Adding 1.5 * 2^52 rounds |v| < 2^51 to an integer held in the low mantissa bits.
constexpr double kRoundMagic = 0x1.8p52;
constexpr double kSplit = 134217729.0;  // 2^27 + 1, Dekker's split of a double into halves
constexpr std::int64_t kAbsMask = INT64_MAX;

// a + b = s + e exactly (Knuth's two-sum, no assumption on magnitudes).
template <class D>
MORO_LANES_INLINE void two_sum(const D& a, const D& b, D& s, D& e) {
  s = a + b;
  const D bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}

// c0 + c1 z + ... + c7 z^7 by Estrin's scheme (depth 3 instead of Horner's 7), z2 = z^2.
template <class D>
MORO_LANES_INLINE D poly8(const D& z, const D& z2, const double (&c)[8]) {
  const D z4 = z2 * z2;
  const D p01 = c[0] + c[1] * z, p23 = c[2] + c[3] * z;
  const D p45 = c[4] + c[5] * z, p67 = c[6] + c[7] * z;
  return (p01 + z2 * p23) + z4 * (p45 + z2 * p67);
}

// Taylor coefficients: sin y = y + y z S(z), cos y = 1 - z/2 + z^2 C(z), z = y^2.
constexpr double kSin[8] = {
    -1.0 / 6.0,        1.0 / 120.0,        -1.0 / 5040.0,          1.0 / 362880.0,
    -1.0 / 39916800.0, 1.0 / 6227020800.0, -1.0 / 1307674368000.0, 1.0 / 355687428096000.0};
constexpr double kCos[8] = {
    1.0 / 24.0,        -1.0 / 720.0,         1.0 / 40320.0,          -1.0 / 3628800.0,
    1.0 / 479001600.0, -1.0 / 87178291200.0, 1.0 / 20922789888000.0, -1.0 / 6402373705728000.0};

// sin and cos of L angles with |x| < kSincosVectorBound.
template <int L>
MORO_LANES_INLINE void sincos_lanes(const typename Lanes<L>::D& x, typename Lanes<L>::D& s_out,
                                    typename Lanes<L>::D& c_out) {
  using D = typename Lanes<L>::D;
  using I = typename Lanes<L>::I;
  const D t = x * kTwoOverPi + kRoundMagic;
  const I quadrant = (I)t & 3;
  const D n = t - kRoundMagic;

  // y = x - n pi/2 as hi + lo: x - n kP1 and both two-sums are exact, the tail far below.
  D a, ea, b, eb;
  two_sum<D>(x - n * kP1, -(n * kP2), a, ea);
  two_sum<D>(a, -(n * kP3), b, eb);
  const D tail = (ea + eb) - n * kP3t;
  const D hi = b + tail;
  const D lo = tail - (hi - b);

  // z + zl = hi^2 exactly.
  const D p = hi * kSplit;
  const D hh = (hi - p) + p;
  const D hl = hi - hh;
  const D z = hi * hi;
  const D zl = ((hh * hh - z) + 2.0 * hh * hl) + hl * hl;
  const D z2 = z * z;

  // sin(hi + lo) = hi + hi z S(z) + lo (1 - z/2).
  const D sin_y = hi + ((hi * z) * poly8<D>(z, z2, kSin) + (lo - 0.5 * z * lo));
  // cos(hi + lo) = (1 - hz) + z^2 C(z) - hi lo, hz = (z + zl)/2; (1 - w) - hz is the rounding
  // error of w = 1 - hz, exactly.
  const D hz = 0.5 * z;
  const D w = 1.0 - hz;
  const D cos_y = w + ((((1.0 - w) - hz) - 0.5 * zl) + (z2 * poly8<D>(z, z2, kCos) - hi * lo));

  // Quadrant q: sin x = sin y, cos y, -sin y, -cos y; cos x = cos y, -sin y, -cos y, sin y.
  // Bit operations only: SSE2 has no 64-bit integer comparison, GCC would go scalar.
  const I swap = -(quadrant & 1);  // all ones where q is odd
  const I sin_sign = (quadrant & 2) << 62;
  const I cos_sign = ((quadrant + 1) & 2) << 62;
  const I s = (((I)cos_y & swap) | ((I)sin_y & ~swap)) ^ sin_sign;
  const I c = (((I)sin_y & swap) | ((I)cos_y & ~swap)) ^ cos_sign;

  s_out = (D)s;
  c_out = (D)c;
}

// True if any lane of v is not zero (an OR fold, no lane extraction).
template <int L>
MORO_LANES_INLINE bool any_lane(const typename Lanes<L>::I& v) {
  if constexpr (L == 2) {
    return (v[0] | v[1]) != 0;
  } else {
    static_assert(L == 4, "2 or 4 lanes");
    typename Lanes<L / 2>::I lo, hi;
    std::memcpy(&lo, &v, sizeof lo);
    std::memcpy(&hi, reinterpret_cast<const char*>(&v) + sizeof lo, sizeof hi);
    return any_lane<L / 2>(lo | hi);
  }
}

// x[0..m) in the first m of L lanes, zeros in the rest (never reads x[m] or beyond). One case
// per m: the compiler builds each vector from whole loads, where a loop over the lanes would
// go through the stack.
template <int L>
MORO_LANES_INLINE typename Lanes<L>::D load_lanes(const double* x, int m) {
  using D = typename Lanes<L>::D;
  D v;
  if (m == L) {
    std::memcpy(&v, x, sizeof v);
    return v;
  }
  if constexpr (L == 2) {
    return D{x[0], 0.0};
  } else {
    static_assert(L == 4, "2 or 4 lanes");
    switch (m) {
      case 1:
        return D{x[0], 0.0, 0.0, 0.0};
      case 2:
        return D{x[0], x[1], 0.0, 0.0};
      default:
        return D{x[0], x[1], x[2], 0.0};
    }
  }
}

// sin and cos of x[0..m), m <= L, into s[0..L) and c[0..L) (lanes from m on: sin 0 and cos 0).
// Lanes out of the vector path's range (|x| >= kSincosVectorBound, inf, NaN: the comparison is
// false for NaN) take std::sin/std::cos. Tiny and subnormal x need no case of their own (y = x,
// z rounds or underflows away: sin x = x, cos x = 1), except the sign of sin(-0), which
// hi = b + tail loses: where x is +-0 its sine is x itself.
template <int L>
MORO_LANES_INLINE void sincos_block(const double* x, double* s, double* c, int m) {
  using D = typename Lanes<L>::D;
  using I = typename Lanes<L>::I;
  D xv = load_lanes<L>(x, m);
  D sv, cv;
  sincos_lanes<L>(xv, sv, cv);
  const I zero = xv == 0.0;  // all ones where x is +-0
  sv = (D)(((I)xv & zero) | ((I)sv & ~zero));
  std::memcpy(s, &sv, sizeof sv);
  std::memcpy(c, &cv, sizeof cv);
  const I in_range = (D)((I)xv & kAbsMask) < kSincosVectorBound;
  if (any_lane<L>(~in_range)) {
    for (int k = 0; k < m; ++k) {
      if (!in_range[k]) {
        s[k] = std::sin(x[k]);
        c[k] = std::cos(x[k]);
      }
    }
  }
}

}  // namespace
}  // namespace moro::detail
