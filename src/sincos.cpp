// Two angles per SSE2 register, four per AVX register: a branch-free reduction to [-pi/4, pi/4] and
// Taylor kernels (polynomials by Estrin's scheme: a shorter dependency chain than Horner's).
// glibc's sincos costs about 120 instructions and a mispredicted range branch per call; the
// forward pass needs the sine and cosine of every joint angle, and those are independent, so
// they are computed here side by side before the serial chain of frame updates.
//
// Accuracy: x = n pi/2 + y with y as a double-double (hi + lo) exact to 2^-100 relative for
// |n| < 2^20 (pi/2 in three 33-bit parts, so n * part is exact, plus a fourth for the tail);
// Taylor series to x^17 / x^18, whose truncation is below 2^-63 relative on |y| <= pi/4; the
// first-order correction for lo; cos's 1 - y^2/2 with y^2 as an exact product (Dekker) and the
// rounding error of 1 - hz recovered. Each result is the rounding of hi plus a small sum, so
// its error stays just above half an ulp (0.86 measured). No fused multiply-add (neither the
// default x86-64 flags nor target("avx") enable it), so the bits are the same on every machine.
#include "sincos.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__x86_64__) && defined(__GNUC__)
#define MORO_SINCOS_AVX 1
// Vectors of 4 doubles are passed only between inlined functions: no ABI is involved.
#pragma GCC diagnostic ignored "-Wpsabi"
#else
#define MORO_SINCOS_AVX 0
#endif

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
__attribute__((always_inline)) inline void two_sum(const D& a, const D& b, D& s, D& e) {
  s = a + b;
  const D bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}

// c0 + c1 z + ... + c7 z^7 by Estrin's scheme (depth 3 instead of Horner's 7), z2 = z^2.
template <class D>
__attribute__((always_inline)) inline D poly8(const D& z, const D& z2, const double (&c)[8]) {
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
__attribute__((always_inline)) inline void sincos_lanes(const typename Lanes<L>::D& x,
                                                        typename Lanes<L>::D& s_out,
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

// Up to L angles from x[0..m): vector path, then std::sin/std::cos for lanes out of its range
// (|x| >= kSincosVectorBound, inf, NaN: the comparison is false for NaN). Tiny and subnormal x
// need no case of their own (y = x, z rounds or underflows away: sin x = x, cos x = 1), except
// the sign of sin(-0), which hi = b + tail loses.
template <int L>
__attribute__((always_inline)) inline void sincos_block(const double* x, double* s, double* c,
                                                        int m) {
  using D = typename Lanes<L>::D;
  using I = typename Lanes<L>::I;
  D xv;
  if (m == L)
    std::memcpy(&xv, x, sizeof xv);
  else
    for (int k = 0; k < L; ++k) xv[k] = k < m ? x[k] : 0.0;
  D sv, cv;
  sincos_lanes<L>(xv, sv, cv);
  const I in_range = (D)((I)xv & kAbsMask) < kSincosVectorBound;
  for (int k = 0; k < m; ++k) {
    if (in_range[k]) {
      s[k] = x[k] == 0 ? x[k] : sv[k];
      c[k] = cv[k];
    } else {
      s[k] = std::sin(x[k]);
      c[k] = std::cos(x[k]);
    }
  }
}
}  // namespace

void sincos_batch_sse2(const double* x, double* s, double* c, int n) {
  // Pairs: measured faster than 4 or 8 lanes per call on SSE2 (those spill registers).
  for (int i = 0; i < n; i += 2) sincos_block<2>(x + i, s + i, c + i, n - i < 2 ? n - i : 2);
}

#if MORO_SINCOS_AVX
// The same operations four lanes at a time in AVX registers (no FMA: each lane's result is
// the same IEEE operations, so the same bits as the SSE2 path).
__attribute__((target("avx"))) void sincos_batch_avx(const double* x, double* s, double* c, int n) {
  int i = 0;
  for (; n - i > 2; i += 4) sincos_block<4>(x + i, s + i, c + i, n - i < 4 ? n - i : 4);
  if (i < n) sincos_block<2>(x + i, s + i, c + i, n - i);
}
#endif

void sincos_batch(const double* x, double* s, double* c, int n) {
#if MORO_SINCOS_AVX
  static const bool has_avx = __builtin_cpu_supports("avx");
  if (has_avx) return sincos_batch_avx(x, s, c, n);
#endif
  sincos_batch_sse2(x, s, c, n);
}

}  // namespace moro::detail
