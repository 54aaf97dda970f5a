// moro's own expression evaluator against muparser, the library it replaced: on a generated
// corpus of expressions in the documented grammar, the same double to the bit (or both not a
// finite number). muparser is linked into the tests only, as the oracle.
#include <gtest/gtest.h>
#include <muParser.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>

#include "moro/robot_file.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_expression_corpus {

namespace {

// A random expression of the documented grammar: literals in every written form, pi and e, the
// four operations and '^' with and without spaces, one sign, parentheses and the functions.
class Generator {
 public:
  explicit Generator(uint64_t seed) : rng_(seed) {}

  std::string expression(int depth) {
    const int pick = depth <= 0 ? static_cast<int>(below(3)) : static_cast<int>(below(11));
    switch (pick) {
      case 0:
      case 1:
        return literal();
      case 2:
        return below(2) ? "pi" : "e";
      case 3:
      case 4:
      case 5: {
        static const char* const ops[] = {"+", "-", "*", "/"};
        return expression(depth - 1) + space() + ops[below(4)] + space() + expression(depth - 1);
      }
      case 6:
        return "(" + space() + expression(depth - 1) + space() + ")";
      case 7:
        return std::string(below(2) ? "-" : "+") + operand(depth - 1);
      case 8:
        // Small exponents keep most powers finite; a sign on either side tests precedence.
        return operand(depth - 1) + space() + "^" + space() + (below(3) == 0 ? "-" : "") +
               (below(2) ? literal_small() : operand(depth - 1));
      case 9: {
        static const char* const f[] = {"sqrt", "sin", "cos", "tan", "asin", "acos",
                                        "atan", "abs", "exp", "ln",  "log"};
        return std::string(f[below(11)]) + "(" + space() + expression(depth - 1) + ")";
      }
      default:
        return "atan2(" + expression(depth - 1) + "," + space() + expression(depth - 1) + ")";
    }
  }

 private:
  // An operand of '^' or of a sign: an atom or a parenthesised expression.
  std::string operand(int depth) {
    switch (below(4)) {
      case 0:
        return literal();
      case 1:
        return below(2) ? "pi" : "e";
      case 2:
        return "(" + expression(depth) + ")";
      default:
        return "sqrt(" + expression(depth) + ")";
    }
  }
  std::string literal_small() { return std::to_string(below(5)); }
  std::string literal() {
    switch (below(6)) {
      case 0:
        return std::to_string(below(1000));
      case 1:
        return std::to_string(below(100)) + "." + std::to_string(below(100000));
      case 2:
        return "." + std::to_string(1 + below(999));
      case 3:
        return std::to_string(1 + below(9)) + (below(2) ? "e" : "E") + (below(2) ? "-" : "+") +
               std::to_string(below(30));
      case 4:
        return std::to_string(below(10)) + "." + std::to_string(below(10)) + "e" +
               std::to_string(below(5));
      default:
        return "0.1";
    }
  }
  std::string space() {
    static const char* const blanks[] = {" ", " ", " ", "\t", "\n", "\r"};
    return below(3) == 0 ? blanks[below(6)] : "";
  }
  uint64_t below(uint64_t n) { return std::uniform_int_distribution<uint64_t>(0, n - 1)(rng_); }

  std::mt19937_64 rng_;
};

// muparser's value of `text`, as moro configured it: pi and e as M_PI and M_E.
double muparser_value(const std::string& text) {
  mu::Parser parser;
  parser.DefineConst("pi", M_PI);
  parser.DefineConst("e", M_E);
  parser.SetExpr(text);
  return parser.Eval();
}

uint64_t bits(double v) {
  uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

TEST(ExpressionCorpus, SameValuesAsMuparserToTheBit) {
  Generator gen(20261221);
  int finite = 0;
  for (int k = 0; k < 6000; ++k) {
    const std::string text = gen.expression(1 + k % 5);
    double want = 0;
    try {
      want = muparser_value(text);
    } catch (const mu::Parser::exception_type& e) {
      ADD_FAILURE() << "muparser rejects '" << text << "': " << e.GetMsg();
      continue;
    }
    if (!std::isfinite(want)) {
      EXPECT_THROW(moro::evaluate_expression(text), std::invalid_argument) << text;
      continue;
    }
    ++finite;
    try {
      const double got = moro::evaluate_expression(text);
      EXPECT_EQ(bits(got), bits(want)) << text << ": " << got << " vs muparser " << want;
    } catch (const std::invalid_argument& e) {
      ADD_FAILURE() << "'" << text << "' = " << want << " for muparser, rejected: " << e.what();
    }
  }
  EXPECT_GT(finite, 3000);  // the corpus is mostly finite values, not only error paths
}

TEST(ExpressionCorpus, PrecedenceAndAssociativityAsMuparser) {
  for (const char* text : {"-2^2",      "2^-2",   "2^3^2",     "-2^-2",      "2*-3",
                           "2/-4*3",    "-3-2",   "1-2-3",     "2^-1^2",     "(-2)^2",
                           "-(2)^3",    "8/2/2",  "2^0.5^2",   "+2^2",       "-pi^2",
                           "2*3^2",     "-e*-e",  "2^(1+1)^2", "abs(-0)",    "atan2(abs(-0),-1)",
                           "0.5+0.5\n", "pi/2\r", "1\v+\f2",   "\n(1\t+2)\n"}) {
    const double want = muparser_value(text);
    EXPECT_EQ(bits(moro::evaluate_expression(text)), bits(want)) << text << " vs " << want;
  }
}

}  // namespace

}  // namespace unity_test_expression_corpus
