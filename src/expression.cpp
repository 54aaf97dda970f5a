#include <muParser.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "moro/robot_file.hpp"

namespace moro {

double evaluate_expression(const std::string& text) {
  // Plain numbers take the fast, exact path; anything else goes to muparser.
  double value = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  const auto res = std::from_chars(first, last, value);
  if (res.ec == std::errc() && res.ptr == last && first != last) {
    if (!std::isfinite(value))
      throw std::invalid_argument("expected a finite number, got '" + text + "'");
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
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument("expected a number or an expression, got '" + text + "' (" +
                                e.GetMsg() + ")");
  }
  if (!std::isfinite(value))
    throw std::invalid_argument("expected a finite number, got '" + text + "' = " +
                                std::to_string(value));
  return value;
}

}  // namespace moro
