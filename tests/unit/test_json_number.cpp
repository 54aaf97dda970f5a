// The JSON writer's shortest-number text must be exactly std::to_chars's (the independent
// reference): same digits, same fixed/scientific choice, on every kind of double.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "json_writer.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_json_number {

namespace {

std::string reference(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v + 0.0).ptr);
}

std::string ours(double v) {
  std::string s;
  moro::cli::append_number(s, v, 0);
  return s;
}

TEST(JsonNumber, EdgeValuesMatchToChars) {
  const double values[] = {0.0,
                           -0.0,
                           1.0,
                           -1.0,
                           0.5,
                           0.1,
                           1e-4,
                           1e-5,
                           1e-3,
                           0.001234,
                           1234.5,
                           10000.0,
                           100000.0,
                           1e15,
                           1e16,
                           1e21,
                           1e22,
                           1e23,
                           123456.0,
                           1e100,
                           1e-100,
                           1e-300,
                           5e-324,
                           2.2250738585072014e-308,
                           1.7976931348623157e308,
                           0x1p53,
                           0x1p53 - 1,
                           -0x1p53 + 1,
                           0x1p60,
                           9007199254740993.0,
                           3.14159265358979323846,
                           6.123233995736766e-17,
                           0.3,
                           2.0 / 3.0};
  for (double v : values) EXPECT_EQ(ours(v), reference(v)) << v;
}

TEST(JsonNumber, RandomDoublesMatchToChars) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> e10(-30, 30);
  for (int i = 0; i < 100000; ++i) {
    // Arbitrary bit patterns (every exponent), Jacobian-like entries, and scaled values.
    const std::uint64_t bits = rng();
    double any;
    std::memcpy(&any, &bits, sizeof any);
    if (std::isfinite(any)) {
      ASSERT_EQ(ours(any), reference(any)) << any;
    }
    const double u = unit(rng);
    ASSERT_EQ(ours(u), reference(u)) << u;
    const double s = u * std::pow(10.0, e10(rng));
    ASSERT_EQ(ours(s), reference(s)) << s;
    const double k = std::round(s);
    ASSERT_EQ(ours(k), reference(k)) << k;
  }
}

// Rows go out a chunk of 16 numbers at a time, their digits found before they are laid out:
// long rows, strided matrix rows and the numbers that take the other paths (0, -0, null, beyond
// 2^53) must still give the numbers' own texts, comma-separated.
TEST(JsonNumber, LongRowsMatchToChars) {
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> e10(-30, 30);
  auto value = [&](int k) {
    switch (k % 9) {
      case 0:
        return 0.0;
      case 1:
        return -0.0;
      case 2:
        return std::numeric_limits<double>::quiet_NaN();
      case 3:
        return 1e300 * unit(rng);
      default:
        return unit(rng) * std::pow(10.0, e10(rng));
    }
  };
  auto text = [](double v, int precision) {
    if (!std::isfinite(v)) return std::string("null");
    char buf[64];
    const auto r = precision > 0 ? std::to_chars(buf, buf + sizeof buf, v + 0.0,
                                                 std::chars_format::general, precision)
                                 : std::to_chars(buf, buf + sizeof buf, v + 0.0);
    return std::string(buf, r.ptr);
  };
  for (const int precision : {0, 5}) {
    for (const int n : {1, 15, 16, 17, 33, 40}) {
      Eigen::VectorXd v(n);
      for (int k = 0; k < n; ++k) v[k] = value(k + n);
      Eigen::MatrixXd M(3, n);
      for (Eigen::Index k = 0; k < M.size(); ++k) M(k) = value(static_cast<int>(k) * 7 + 1);
      std::string expected_v = "[", expected_m = "[";
      for (int k = 0; k < n; ++k) expected_v += (k ? "," : "") + text(v[k], precision);
      for (int r = 0; r < 3; ++r) {
        expected_m += r ? ",[" : "[";
        for (int c = 0; c < n; ++c) expected_m += (c ? "," : "") + text(M(r, c), precision);
        expected_m += "]";
      }
      std::string out;
      moro::cli::JsonWriter(out, precision).vector(v);
      EXPECT_EQ(out, expected_v + "]") << n << " numbers, precision " << precision;
      out.clear();
      moro::cli::JsonWriter(out, precision).matrix(M);
      EXPECT_EQ(out, expected_m + "]") << "3 x " << n << ", precision " << precision;
    }
  }
}

TEST(JsonNumber, NonFinitePrintsNull) {
  EXPECT_EQ(ours(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(ours(-std::numeric_limits<double>::infinity()), "null");
}

TEST(JsonNumber, PrecisionUsesGeneralFormat) {
  std::string s;
  moro::cli::append_number(s, 2.0 / 3.0, 6);
  EXPECT_EQ(s, "0.666667");
}

}  // namespace

}  // namespace unity_test_json_number
