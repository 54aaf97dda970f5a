// Numbers and arithmetic expressions in robot files: pi to full precision, finite values only.
#include <gtest/gtest.h>

#include <cmath>

#include "moro/robot_file.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_expression {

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

// Whitespace is every byte up to 0x20, as muparser had it: a YAML block scalar ends in a line
// break, a CRLF file's values in a CR.
TEST(Expression, LineBreaksAndControlBytesAreSpaces) {
  EXPECT_EQ(evaluate_expression("0.5+0.5\n"), 1.0);
  EXPECT_EQ(evaluate_expression("pi/2\r"), M_PI / 2);
  EXPECT_EQ(evaluate_expression("\n2 *\v3\f"), 6.0);
  expect_rejected("\n\r\t ", "got an empty value");
}

// muparser's abs is v >= 0 ? v : -v, which keeps the sign of -0 (and so atan2's branch).
TEST(Expression, AbsKeepsTheSignOfZeroAsMuparser) {
  EXPECT_TRUE(std::signbit(evaluate_expression("abs(-0)")));
  EXPECT_EQ(evaluate_expression("atan2(abs(-0), -1)"), -M_PI);
  EXPECT_EQ(evaluate_expression("abs(-2)"), 2.0);
}

TEST(Expression, SeveralValuesAreNotOne) {
  // muparser reads "1,2" as two expressions; a DH parameter is one.
  expect_rejected("1,2", "expected one number or expression, got '1,2'");
  expect_rejected("pi, 0", "got 'pi, 0'");
}

TEST(Expression, OnlyTheDocumentedNames) {
  // Every documented name works, with its textbook value.
  EXPECT_EQ(evaluate_expression("e"), M_E);
  EXPECT_EQ(evaluate_expression("2*e"), 2 * M_E);
  EXPECT_EQ(evaluate_expression("sin(pi/6)"), std::sin(M_PI / 6));
  EXPECT_EQ(evaluate_expression("cos(0)"), 1.0);
  EXPECT_EQ(evaluate_expression("tan(0)"), 0.0);
  EXPECT_EQ(evaluate_expression("asin(1)"), std::asin(1.0));
  EXPECT_EQ(evaluate_expression("acos(0)"), std::acos(0.0));
  EXPECT_EQ(evaluate_expression("atan(1)"), std::atan(1.0));
  EXPECT_EQ(evaluate_expression("atan2(1, -1)"), 3 * M_PI / 4);
  EXPECT_EQ(evaluate_expression("abs(-2.5)"), 2.5);
  EXPECT_EQ(evaluate_expression("exp(0)"), 1.0);
  EXPECT_EQ(evaluate_expression("ln(e)"), 1.0);
  EXPECT_EQ(evaluate_expression("log(e)"), 1.0);  // log is the natural logarithm, as ln
  EXPECT_EQ(evaluate_expression("sqrt(16)"), 4.0);
  // Exponents of number literals are not names.
  EXPECT_EQ(evaluate_expression("2e-3*pi"), 2e-3 * M_PI);
  EXPECT_EQ(evaluate_expression(".5E+1 + 1e2"), 105.0);
  // muparser's own extras are not: _pi is 7.9e-13 off pi.
  const std::string known =
      "; known: pi, e, sqrt, sin, cos, tan, asin, acos, atan, atan2, abs, exp, ln, log)";
  expect_rejected("_pi",
                  "expected a number or an expression, got '_pi' (unknown name '_pi'" + known);
  expect_rejected("2*_e", "got '2*_e' (unknown name '_e'" + known);
  for (const char* extra : {"sinh(1)", "rint(2.5)", "sum(1,2)", "min(1, 2)", "log10(100)",
                            "sign(-1)", "PI", "Pi/2", "deg(90)"})
    expect_rejected(extra, "(unknown name '");
  expect_rejected("1+foo", "got '1+foo' (unknown name 'foo'");
}

TEST(Expression, DegreeContextRejectsRadianQuantities) {
  using moro::ExpressionUnits;
  EXPECT_EQ(evaluate_expression("90", ExpressionUnits::Degrees), 90.0);
  EXPECT_EQ(evaluate_expression("45+45", ExpressionUnits::Degrees, "--deg"), 90.0);
  EXPECT_EQ(evaluate_expression("sqrt(2)*e", ExpressionUnits::Degrees), std::sqrt(2.0) * M_E);
  EXPECT_EQ(evaluate_expression("pi/2", ExpressionUnits::Plain), M_PI / 2);
  EXPECT_EQ(evaluate_expression("pi/2"), M_PI / 2);  // the one-argument form is unchanged
  auto message = [](const std::string& text, const std::string& setting) {
    try {
      evaluate_expression(text, ExpressionUnits::Degrees, setting);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("pi/2", "--deg"),
            "expected an angle in degrees (--deg), got 'pi/2', which uses pi (a radian quantity); "
            "write 90, or drop --deg");
  EXPECT_EQ(message("-pi/3", ""),
            "expected an angle in degrees, got '-pi/3', which uses pi (a radian quantity); write "
            "-60");
  EXPECT_EQ(message("2*acos(0)", "angle_unit: deg"),
            "expected an angle in degrees (angle_unit: deg), got '2*acos(0)', which uses acos "
            "(its result is in radians); write 180, or drop angle_unit: deg");
  EXPECT_EQ(message("atan2(1, 1)", ""),
            "expected an angle in degrees, got 'atan2(1, 1)', which uses atan2 (its result is in "
            "radians); write 45");
  // Errors of the expression itself come first.
  EXPECT_EQ(message("_pi", "--deg").rfind("expected a number or an expression, got '_pi'", 0), 0u);
}

// The parser's own messages: what was expected, what was found, and the 1-based column.
TEST(Expression, SyntaxErrorsNameTheColumn) {
  auto message = [](const std::string& text) {
    try {
      evaluate_expression(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("sin(1"),
            "expected a number or an expression, got 'sin(1' (column 6: "
            "expected ')', got the end of the expression)");
  EXPECT_EQ(message("1+*2"),
            "expected a number or an expression, got '1+*2' (column 3: expected a value, got '*')");
  EXPECT_EQ(message("(1+2"),
            "expected a number or an expression, got '(1+2' (column 5: "
            "expected ')', got the end of the expression)");
  EXPECT_EQ(message("1+2)"),
            "expected a number or an expression, got '1+2)' (column 4: "
            "expected an operator or the end, got ')' without '(')");
  EXPECT_EQ(message("2pi"),
            "expected a number or an expression, got '2pi' (column 2: "
            "expected an operator after the number, got 'p')");
  EXPECT_EQ(message("1.2.3"),
            "expected a number or an expression, got '1.2.3' (column 1: "
            "expected a number, got '1.2.3')");
  EXPECT_EQ(message("2*--1"),
            "expected a number or an expression, got '2*--1' (column 4: "
            "expected a value, got a second sign)");
  EXPECT_EQ(message("atan2(1)"),
            "expected a number or an expression, got 'atan2(1)' (column 1: "
            "atan2 takes 2 arguments, got 1)");
  EXPECT_EQ(message("2 * sqrt(4, 1)"),
            "expected a number or an expression, got '2 * sqrt(4, "
            "1)' (column 5: sqrt takes 1 argument, got 2)");
  EXPECT_EQ(message("cos 1"),
            "expected a number or an expression, got 'cos 1' (column 5: "
            "expected '(' after cos)");
  EXPECT_EQ(message("1 ^"),
            "expected a number or an expression, got '1 ^' (column 4: expected "
            "a value, got the end of the expression)");
  EXPECT_EQ(message("1 < 2"),
            "expected a number or an expression, got '1 < 2' (column 3: "
            "expected an operator or the end, got '<')");
  EXPECT_EQ(message("1e+"),
            "expected a number or an expression, got '1e+' (column 4: "
            "expected digits in the exponent of '1e+')");
  EXPECT_EQ(message("2*1E"),
            "expected a number or an expression, got '2*1E' (column 5: "
            "expected digits in the exponent of '1E')");
  // Bytes that are not printable ASCII are shown as \xNN; control bytes never cut the message.
  EXPECT_EQ(message("1\xc3\xa9"),
            "expected a number or an expression, got '1\xc3\xa9' (column "
            "2: expected an operator or the end, got '\\xc3')");
  EXPECT_EQ(message(std::string("1+\0", 3)),
            "expected a number or an expression, got '1+?' "
            "(column 3: expected a value, got '\\x00')");
  // Deep nesting is an error, not a stack overflow.
  const std::string deep = std::string(150, '(') + "1" + std::string(150, ')');
  EXPECT_NE(message(deep).find("expected at most 100 nested levels"), std::string::npos);
  EXPECT_EQ(evaluate_expression(std::string(90, '(') + "1" + std::string(90, ')')), 1.0);
  EXPECT_NE(message(std::string(5000, '-') + "1").find("a second sign"), std::string::npos);
  std::string powers = "1";
  for (int k = 0; k < 200; ++k) powers += "^1";
  EXPECT_NE(message(powers).find("nested levels"), std::string::npos);
}

}  // namespace

}  // namespace unity_test_expression
