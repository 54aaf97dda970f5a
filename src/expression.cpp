#include <muParser.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "moro/number_text.hpp"
#include "moro/robot_file.hpp"

namespace moro {

namespace {
// The text as quoted in a message, shortened if long.
std::string shown(const std::string& text) {
  return text.size() <= 60 ? text : text.substr(0, 57) + "...";
}

// The documented names (docs/robot-file.md); muparser knows more (_pi, _e, sinh, rint, sum, ...)
// that must not be accepted silently.
const char* const kKnownNames[] = {"pi",   "e",    "sqrt",  "sin", "cos", "tan", "asin",
                                   "acos", "atan", "atan2", "abs", "exp", "ln",  "log"};

bool is_name_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
bool is_digit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

// The names (muparser identifiers: [A-Za-z_][A-Za-z0-9_]*) of `text`, outside number literals
// such as 1e-3 or .5E+2.
std::vector<std::string> names_in(const std::string& text) {
  std::vector<std::string> names;
  const size_t n = text.size();
  size_t i = 0;
  while (i < n) {
    const char c = text[i];
    if (is_digit(c) || (c == '.' && i + 1 < n && is_digit(text[i + 1]))) {
      while (i < n && (is_digit(text[i]) || text[i] == '.')) ++i;
      if (i < n && (text[i] == 'e' || text[i] == 'E')) {
        size_t j = i + 1;
        if (j < n && (text[j] == '+' || text[j] == '-')) ++j;
        if (j < n && is_digit(text[j])) {
          i = j;
          while (i < n && is_digit(text[i])) ++i;
        }
      }
    } else if (is_name_start(c)) {
      const size_t b = i;
      while (i < n && is_name_char(text[i])) ++i;
      names.push_back(text.substr(b, i - b));
    } else {
      ++i;
    }
  }
  return names;
}

bool known(const std::string& name) {
  for (const char* k : kKnownNames)
    if (name == k) return true;
  return false;
}

std::string known_list() {
  std::string list;
  for (const char* k : kKnownNames) list += list.empty() ? k : std::string(", ") + k;
  return list;
}

// Why `name` has no place in an angle written in degrees, or "" if it has.
std::string radian_quantity(const std::string& name) {
  if (name == "pi") return "uses pi (a radian quantity)";
  if (name == "asin" || name == "acos" || name == "atan" || name == "atan2")
    return "uses " + name + " (its result is in radians)";
  return "";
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
  for (const std::string& name : names_in(text))
    if (!known(name))
      throw std::invalid_argument("expected a number or an expression, got '" + shown(text) +
                                  "' (unknown name '" + shown(name) + "'; known: " + known_list() +
                                  ")");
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
                                "' = " + number_text(value));
  return value;
}

double evaluate_expression(const std::string& text, ExpressionUnits units,
                           const std::string& unit_setting) {
  const double value = evaluate_expression(text);
  if (units != ExpressionUnits::Degrees) return value;
  for (const std::string& name : names_in(text)) {
    const std::string why = radian_quantity(name);
    if (why.empty()) continue;
    // The value read as radians, in degrees, to 12 digits: pi/2 -> 90, not 90.00000000000001.
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, value * (180.0 / M_PI),
                                 std::chars_format::general, 12);
    const std::string setting = unit_setting.empty() ? "" : " (" + unit_setting + ")";
    throw std::invalid_argument("expected an angle in degrees" + setting + ", got '" + shown(text) +
                                "', which " + why + "; write " + std::string(buf, r.ptr) +
                                (unit_setting.empty() ? "" : ", or drop " + unit_setting));
  }
  return value;
}

}  // namespace moro
