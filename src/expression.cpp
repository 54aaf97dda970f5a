#include <muParser.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "moro/robot_file.hpp"

namespace moro {

namespace {
// The text as quoted in a message, shortened if long.
std::string shown(const std::string& text) {
  return text.size() <= 60 ? text : text.substr(0, 57) + "...";
}
}  // namespace

double evaluate_expression(const std::string& text) {
  // Plain numbers take the fast, exact path; anything else goes to muparser.
  double value = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  // A leading '+' is a sign only before a digit ("+-1" is not a number).
  if (last - first > 1 && *first == '+' &&
      (std::isdigit(static_cast<unsigned char>(first[1])) || first[1] == '.'))
    ++first;
  const auto res = std::from_chars(first, last, value);
  if (res.ec == std::errc::result_out_of_range && res.ptr == last) {
    // Underflow rounds to 0 or a subnormal (strtod says which); overflow is an error.
    const std::string digits(first, last);
    value = std::strtod(digits.c_str(), nullptr);
    if (!std::isfinite(value))
      throw std::invalid_argument("expected a finite number, got '" + shown(text) +
                                  "' (beyond the double range)");
    return value;
  }
  if (res.ec == std::errc() && res.ptr == last && first != last) {
    if (!std::isfinite(value))
      throw std::invalid_argument("expected a finite number, got '" + shown(text) + "'");
    return value;
  }
  if (text.find_first_not_of(" \t") == std::string::npos)
    throw std::invalid_argument("expected a number or an expression, got an empty value");
  try {
    mu::Parser parser;
    parser.DefineConst("pi", M_PI);
    parser.DefineConst("e", M_E);
    parser.SetExpr(text);
    value = parser.Eval();
    // muparser evaluates "1,2" as two expressions and returns the last: one value only.
    if (parser.GetNumResults() != 1)
      throw std::invalid_argument("expected one number or expression, got '" + shown(text) + "' (" +
                                  std::to_string(parser.GetNumResults()) +
                                  " comma-separated values)");
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument("expected a number or an expression, got '" + shown(text) + "' (" +
                                e.GetMsg() + ")");
  }
  if (!std::isfinite(value))
    throw std::invalid_argument("expected a finite number, got '" + shown(text) +
                                "' = " + std::to_string(value));
  return value;
}

}  // namespace moro
