// The forward pass's vectorised sine and cosine against long double sinl/cosl (64-bit
// significands: 11 bits beyond a double, so the reference's own error is below 0.001 ulp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "../src/sincos.hpp"  // internal to the library, tested here

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_sincos {

namespace {

using moro::detail::kSincosVectorBound;
using moro::detail::sincos_batch;

// |r - ref| in units of the last place of a double of ref's magnitude.
double ulp_error(double r, long double ref) {
  if (ref == 0) return r == 0 ? 0 : std::numeric_limits<double>::infinity();
  int e = 0;
  std::frexp(static_cast<double>(ref), &e);  // ref = m 2^e, 0.5 <= |m| < 1
  return static_cast<double>(std::fabs(static_cast<long double>(r) - ref) /
                             std::ldexp(1.0L, e - 53));
}

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// Max ulp error of sin and cos over `count` angles uniform in [-range, range], in batches of 6
// (the common arm) and 7 (an odd tail).
void expect_within(double range, int count, double bound) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(range * 1000) + 17);
  std::uniform_real_distribution<double> u(-range, range);
  double worst_s = 0, worst_c = 0;
  std::vector<double> x(7), s(7), c(7);
  for (int k = 0; k < count;) {
    const int n = (k / 6) % 2 ? 7 : 6;
    for (int i = 0; i < n; ++i) x[static_cast<size_t>(i)] = u(rng);
    sincos_batch(x.data(), s.data(), c.data(), n);
    for (size_t i = 0; i < static_cast<size_t>(n); ++i, ++k) {
      const long double xl = x[i];
      worst_s = std::max(worst_s, ulp_error(s[i], std::sin(xl)));
      worst_c = std::max(worst_c, ulp_error(c[i], std::cos(xl)));
    }
  }
  EXPECT_LE(worst_s, bound) << "sin, |x| <= " << range;
  EXPECT_LE(worst_c, bound) << "cos, |x| <= " << range;
}

TEST(Sincos, WithinTheDocumentedUlpBound) {
  expect_within(M_PI, 300000, 0.9);
  expect_within(100, 60000, 0.9);
  expect_within(1e4, 60000, 0.9);
  expect_within(kSincosVectorBound, 60000, 0.9);
}

TEST(Sincos, EdgeAngles) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  const std::vector<double> x = {0.0,
                                 -0.0,
                                 tiny,
                                 -tiny,
                                 1e-300,
                                 0x1p-28,
                                 -0x1p-27,
                                 0x1.0p-26,
                                 M_PI / 2,
                                 -M_PI / 2,
                                 M_PI,
                                 -M_PI,
                                 M_PI / 4,
                                 3 * M_PI / 4,
                                 2 * M_PI,
                                 1e5 * M_PI,
                                 0.7853981633974483,
                                 2.356194490192345};
  std::vector<double> s(x.size()), c(x.size());
  sincos_batch(x.data(), s.data(), c.data(), static_cast<int>(x.size()));
  for (size_t i = 0; i < x.size(); ++i) {
    const long double xl = x[i];
    EXPECT_LE(ulp_error(s[i], std::sin(xl)), 0.9) << "sin " << x[i];
    EXPECT_LE(ulp_error(c[i], std::cos(xl)), 0.9) << "cos " << x[i];
  }
  EXPECT_EQ(bits(s[0]), bits(0.0));
  EXPECT_EQ(bits(s[1]), bits(-0.0));  // sin(-0) = -0
  EXPECT_EQ(c[0], 1.0);
  EXPECT_EQ(c[1], 1.0);
  for (size_t i = 2; i < 7; ++i) {  // |x| < 2^-27: sin x = x, cos x = 1 (correctly rounded)
    EXPECT_EQ(bits(s[i]), bits(x[i])) << x[i];
    EXPECT_EQ(c[i], 1.0) << x[i];
  }
}

// At and beyond the vector path's bound, and for inf/NaN, the values are std::sin/std::cos's.
TEST(Sincos, LargeAndNonFiniteAnglesAreTheLibrarys) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> x = {
      kSincosVectorBound, -kSincosVectorBound, 1.5e6, -7.25e8, 1e22, 1e100, -1e100, inf, -inf,
      std::nan("")};
  std::vector<double> s(x.size()), c(x.size());
  sincos_batch(x.data(), s.data(), c.data(), static_cast<int>(x.size()));
  for (size_t i = 0; i < x.size(); ++i) {
    if (std::isnan(std::sin(x[i]))) {
      EXPECT_TRUE(std::isnan(s[i]) && std::isnan(c[i])) << x[i];
      continue;
    }
    EXPECT_EQ(bits(s[i]), bits(std::sin(x[i]))) << x[i];
    EXPECT_EQ(bits(c[i]), bits(std::cos(x[i]))) << x[i];
  }
}

// A value does not depend on its neighbours or its place in the batch.
TEST(Sincos, IndependentOfBatchLayout) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-10, 10);
  std::vector<double> x(9), s(9), c(9);
  for (double& v : x) v = u(rng);
  x[4] = 2e6;  // a fallback lane beside a vector one
  sincos_batch(x.data(), s.data(), c.data(), 9);
  for (size_t i = 0; i < x.size(); ++i) {
    double s1, c1;
    sincos_batch(&x[i], &s1, &c1, 1);
    EXPECT_EQ(bits(s1), bits(s[i])) << i;
    EXPECT_EQ(bits(c1), bits(c[i])) << i;
  }
}

// The AVX2 path (where the CPU has it) and the SSE2 path give the same bits, so moro's output
// does not depend on the machine.
TEST(Sincos, SameBitsOnEveryPath) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-20, 20);
  for (int n = 1; n <= 9; ++n) {
    std::vector<double> x(static_cast<size_t>(n)), s(x.size()), c(x.size()), s2(x.size()),
        c2(x.size());
    for (int rep = 0; rep < 2000; ++rep) {
      for (double& v : x) v = u(rng);
      sincos_batch(x.data(), s.data(), c.data(), n);
      moro::detail::sincos_batch_sse2(x.data(), s2.data(), c2.data(), n);
      for (size_t i = 0; i < x.size(); ++i) {
        ASSERT_EQ(bits(s[i]), bits(s2[i])) << x[i];
        ASSERT_EQ(bits(c[i]), bits(c2[i])) << x[i];
      }
    }
  }
}

}  // namespace

}  // namespace unity_test_sincos
