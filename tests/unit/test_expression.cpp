// Numbers and arithmetic expressions in robot files: pi to full precision, finite values only.
#include <gtest/gtest.h>

#include <cmath>

#include "moro/robot_file.hpp"

namespace {
using moro::evaluate_expression;

TEST(Expression, PiIsExactlyTheDoubleNearestPi) {
  EXPECT_EQ(evaluate_expression("pi"), M_PI);
  EXPECT_EQ(evaluate_expression("pi/2"), M_PI / 2);
  EXPECT_EQ(evaluate_expression("-pi/4"), -M_PI / 4);
  EXPECT_EQ(evaluate_expression("2*pi/3"), 2 * M_PI / 3);
  // cos of the double nearest pi/2 is 6.12e-17, the size of the rounding of pi itself.
  const double c = std::cos(evaluate_expression("pi/2"));
  EXPECT_GT(c, 6.1e-17);
  EXPECT_LT(c, 6.2e-17);
  EXPECT_NEAR(evaluate_expression("cos(pi/2)"), 6.123233995736766e-17, 1e-30);
}

TEST(Expression, ArithmeticAndPlainNumbers) {
  EXPECT_EQ(evaluate_expression("0.1+0.05"), 0.1 + 0.05);
  EXPECT_EQ(evaluate_expression("sqrt(2)/2"), std::sqrt(2.0) / 2);
  EXPECT_EQ(evaluate_expression(" 3 * (1 - 0.5) "), 1.5);
  EXPECT_EQ(evaluate_expression("0.1"), 0.1);
  EXPECT_EQ(evaluate_expression("-0.3"), -0.3);
  EXPECT_EQ(evaluate_expression("+2.5"), 2.5);
  EXPECT_EQ(evaluate_expression("1e-3"), 0.001);
  EXPECT_EQ(evaluate_expression("42"), 42.0);
  // Underflow is a (tiny) number, not an error.
  EXPECT_EQ(evaluate_expression("1e-400"), 0.0);
}

void expect_rejected(const std::string& text, const std::string& expected_text) {
  try {
    const double v = evaluate_expression(text);
    ADD_FAILURE() << "'" << text << "' accepted as " << v;
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("expected ", 0), 0u) << what;
    EXPECT_NE(what.find(expected_text), std::string::npos) << what;
  }
}

TEST(Expression, GarbageEmptyAndNonFiniteAreRejected) {
  expect_rejected("", "got an empty value");
  expect_rejected("   ", "got an empty value");
  expect_rejected("abc", "got 'abc'");
  expect_rejected("1.2.3", "got '1.2.3'");
  expect_rejected("sin(1", "got 'sin(1'");
  expect_rejected("3 4", "got '3 4'");
  expect_rejected("+-1", "got '+-1'");
  expect_rejected("1/0", "expected a finite number, got '1/0'");
  expect_rejected("-1/0", "expected a finite number");
  expect_rejected("sqrt(-1)", "expected a finite number");
  expect_rejected("log(0)", "expected a finite number");
  expect_rejected("nan", "expected a finite number, got 'nan'");
  expect_rejected("NaN", "expected a finite number");
  expect_rejected("inf", "expected a finite number, got 'inf'");
  expect_rejected("-inf", "expected a finite number");
  expect_rejected("+inf", "got '+inf'");
  expect_rejected("infinity", "expected a finite number");
  expect_rejected("1e400", "expected a finite number, got '1e400'");
  expect_rejected("-1e999", "expected a finite number");
  expect_rejected("1e200*1e200", "expected a finite number");
}

TEST(Expression, SeveralValuesAreNotOne) {
  // muparser reads "1,2" as two expressions; a DH parameter is one.
  expect_rejected("1,2", "expected one number or expression, got '1,2'");
  expect_rejected("pi, 0", "got 'pi, 0'");
}

}  // namespace
