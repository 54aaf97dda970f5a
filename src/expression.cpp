#include <algorithm>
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
// Control bytes (a NUL would end the message) are shown as '?'.
std::string shown(const std::string& text) {
  std::string out = text.size() <= 60 ? text : text.substr(0, 57) + "...";
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return out;
}

// One character of the text for a message: printable ASCII as itself, other bytes (a line
// break, a byte of a UTF-8 sequence) as \xNN.
std::string char_shown(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7f) return std::string(1, c);
  static const char* const hex = "0123456789abcdef";
  return std::string("\\x") + hex[u >> 4] + hex[u & 15];
}

// Whitespace between tokens, as muparser took it: every byte from 0x01 to 0x20, so that a YAML
// block scalar's line break or a CR of a CRLF file is a space.
bool is_blank(char c) {
  return c > 0 && static_cast<unsigned char>(c) <= 0x20;
}

// The documented names (docs/robot-file.md): constants and functions.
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

// The names ([A-Za-z_][A-Za-z0-9_]*) of `text`, outside number literals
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
        i = j;  // an exponent without digits ("1e+") is the parser's to report, not a name
        while (i < n && is_digit(text[i])) ++i;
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

// How many comma-separated values `text` holds outside parentheses ("1,2" is two, "atan2(1,2)"
// one): a setting is one value, and a list option splits at commas before it gets here.
int top_level_values(const std::string& text) {
  int depth = 0, values = 1;
  for (char c : text) {
    if (c == '(') ++depth;
    if (c == ')' && depth > 0) --depth;
    if (c == ',' && depth == 0) ++values;
  }
  return values;
}

// A fault in the text, at a 1-based column.
struct ParseError : std::runtime_error {
  ParseError(size_t col, const std::string& what) : std::runtime_error(what), column(col) {}
  size_t column;
};

// Recursive descent over the documented grammar, with muparser's precedence, so that every
// expression a robot file held keeps its value to the bit:
//   sum     := product (('+' | '-') product)*     left to right
//   product := signed (('*' | '/') signed)*       left to right
//   signed  := ('+' | '-') power | power          a sign binds looser than '^': -2^2 = -4
//   power   := atom ('^' signed)?                 '^' groups to the right: 2^3^2 = 2^9
//   atom    := number | pi | e | name '(' sum (',' sum)* ')' | '(' sum ')'
// Every step is one IEEE operation or one libm call on doubles, in the order written, so the
// value is the one the same C++ expression gives.
class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}

  double parse() {
    const double v = sum();
    skip_spaces();
    if (i_ < s_.size())
      fail(s_[i_] == ')' ? "expected an operator or the end, got ')' without '('"
                         : "expected an operator or the end, got '" + char_shown(s_[i_]) + "'");
    return v;
  }

 private:
  // Deep enough for any hand-written expression; a guard against stack exhaustion on junk input.
  static constexpr int kMaxDepth = 100;

  [[noreturn]] void fail(const std::string& what) const { throw ParseError(i_ + 1, what); }

  void skip_spaces() {
    while (i_ < s_.size() && is_blank(s_[i_])) ++i_;
  }
  bool take(char c) {
    skip_spaces();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }

  double sum() {
    double v = product();
    for (;;) {
      if (take('+'))
        v = v + product();
      else if (take('-'))
        v = v - product();
      else
        return v;
    }
  }

  double product() {
    double v = signed_value();
    for (;;) {
      if (take('*'))
        v = v * signed_value();
      else if (take('/'))
        v = v / signed_value();
      else
        return v;
    }
  }

  double signed_value() {
    skip_spaces();
    if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) {
      const bool minus = s_[i_] == '-';
      ++i_;
      skip_spaces();
      // One sign, as muparser: "+-1" and "--1" are typos more often than intent.
      if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-'))
        fail("expected a value, got a second sign");
      const double v = power();
      return minus ? -v : v;
    }
    return power();
  }

  double power() {
    const double base = atom();
    if (!take('^')) return base;
    Depth guard(*this);
    return std::pow(base, signed_value());
  }

  double atom() {
    skip_spaces();
    if (i_ >= s_.size()) fail("expected a value, got the end of the expression");
    const char c = s_[i_];
    if (c == '(') {
      ++i_;
      Depth guard(*this);
      const double v = sum();
      if (!take(')'))
        fail(i_ < s_.size() ? "expected ')', got '" + char_shown(s_[i_]) + "'"
                            : "expected ')', got the end of the expression");
      return v;
    }
    if (is_digit(c) || c == '.') return number();
    if (is_name_start(c)) return named();
    fail("expected a value, got '" + char_shown(c) + "'");
  }

  double number() {
    // Digits, at most one '.', then an optional exponent: the literal from_chars reads.
    const size_t b = i_;
    while (i_ < s_.size() && (is_digit(s_[i_]) || s_[i_] == '.')) ++i_;
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      size_t j = i_ + 1;
      if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
      if (j >= s_.size() || !is_digit(s_[j])) {
        const std::string literal = s_.substr(b, j - b);
        i_ = j;
        fail("expected digits in the exponent of '" + shown(literal) + "'");
      }
      i_ = j;
      while (i_ < s_.size() && is_digit(s_[i_])) ++i_;
    }
    double v = 0;
    const auto r = std::from_chars(s_.data() + b, s_.data() + i_, v);
    if (r.ptr != s_.data() + i_ && r.ec != std::errc::result_out_of_range) {
      const std::string literal = s_.substr(b, i_ - b);
      i_ = b;
      fail("expected a number, got '" + shown(literal) + "'");
    }
    if (r.ec == std::errc::result_out_of_range) {
      // Underflow is a (tiny) number; overflow is caught as a non-finite value by the caller.
      v = std::strtod(s_.substr(b, i_ - b).c_str(), nullptr);
    }
    if (i_ < s_.size() && (is_name_start(s_[i_]) || s_[i_] == '.'))
      fail("expected an operator after the number, got '" + char_shown(s_[i_]) + "'");
    return v;
  }

  double named() {
    const size_t b = i_;
    while (i_ < s_.size() && is_name_char(s_[i_])) ++i_;
    const std::string name = s_.substr(b, i_ - b);
    if (name == "pi") return M_PI;
    if (name == "e") return M_E;
    if (!take('(')) fail("expected '(' after " + name);
    Depth guard(*this);
    std::vector<double> args{sum()};
    while (take(',')) args.push_back(sum());
    if (!take(')'))
      fail(i_ < s_.size() ? "expected ')' or ',', got '" + char_shown(s_[i_]) + "'"
                          : "expected ')', got the end of the expression");
    const size_t want = name == "atan2" ? 2 : 1;
    if (args.size() != want) {
      i_ = b;
      fail(name + " takes " + std::to_string(want) + " argument" + (want == 1 ? "" : "s") +
           ", got " + std::to_string(args.size()));
    }
    const double x = args[0];
    if (name == "sqrt") return std::sqrt(x);
    if (name == "sin") return std::sin(x);
    if (name == "cos") return std::cos(x);
    if (name == "tan") return std::tan(x);
    if (name == "asin") return std::asin(x);
    if (name == "acos") return std::acos(x);
    if (name == "atan") return std::atan(x);
    if (name == "atan2") return std::atan2(x, args[1]);
    if (name == "abs") return x >= 0 ? x : -x;  // muparser's: abs(-0) is -0
    if (name == "exp") return std::exp(x);
    if (name == "ln" || name == "log") return std::log(x);
    i_ = b;  // unreachable for checked names; kept so that a new name cannot go unhandled
    fail("expected a known function, got '" + name + "'");
  }

  struct Depth {
    explicit Depth(Parser& p) : p_(p) {
      if (++p_.depth_ > kMaxDepth)
        p_.fail("expected at most " + std::to_string(kMaxDepth) + " nested levels");
    }
    ~Depth() { --p_.depth_; }
    Parser& p_;
  };

  const std::string& s_;
  size_t i_ = 0;
  int depth_ = 0;
};
}  // namespace

double evaluate_expression(const std::string& text) {
  // Plain numbers take the fast, exact path; anything else goes to the expression parser.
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
  if (std::all_of(text.begin(), text.end(), is_blank))
    throw std::invalid_argument("expected a number or an expression, got an empty value");
  for (const std::string& name : names_in(text))
    if (!known(name))
      throw std::invalid_argument("expected a number or an expression, got '" + shown(text) +
                                  "' (unknown name '" + shown(name) + "'; known: " + known_list() +
                                  ")");
  const int values = top_level_values(text);
  if (values > 1)
    throw std::invalid_argument("expected one number or expression, got '" + shown(text) + "' (" +
                                std::to_string(values) + " comma-separated values)");
  try {
    value = Parser(text).parse();
  } catch (const ParseError& e) {
    throw std::invalid_argument("expected a number or an expression, got '" + shown(text) +
                                "' (column " + std::to_string(e.column) + ": " + e.what() + ")");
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
