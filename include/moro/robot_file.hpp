// Robot files: the YAML DH schema of docs/robot-file.md, loaded into a validated Robot.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "moro/robot.hpp"

namespace moro {

// A robot file that cannot be read or breaks the schema. what() is one line:
// "FILE:LINE:COL: what is wrong" (line and column where known).
class RobotFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads and validates a robot file. Throws RobotFileError. `path` may be any readable file:
// a regular file, a FIFO or process substitution (<(...)), /dev/stdin, or "-" for standard
// input (named "<stdin>" in messages). At most 16 MiB are read.
Robot load_robot(const std::string& path);
// As above; each warning (a legal but suspicious value, such as alpha = 90 in a radian file) is
// appended to *warnings (if not null) as one line "FILE:LINE:COL: warning: ...". Nothing is
// printed.
Robot load_robot(const std::string& path, std::vector<std::string>* warnings);
// Parses robot-file text; `source` names it in messages. Throws RobotFileError.
Robot parse_robot(const std::string& text, const std::string& source);
Robot parse_robot(const std::string& text, const std::string& source,
                  std::vector<std::string>* warnings);

// Evaluates an arithmetic expression such as "pi/2", "-2*pi/3", "0.1+0.05", "sqrt(2)/2"
// (+ - * / ^, parentheses; docs/robot-file.md gives the grammar; pi is M_PI exactly). Names other than the documented ones (pi, e, sqrt, sin,
// cos, tan, asin, acos, atan, atan2, abs, exp, ln, log) are rejected. Throws
// std::invalid_argument "expected a number or an expression, got '...' (reason)".
double evaluate_expression(const std::string& text);

// What an expression's value stands for.
enum class ExpressionUnits {
  Plain,    // a length, a rate, a radian angle: any expression
  Degrees,  // an angle in degrees: pi and asin/acos/atan/atan2 (radian quantities) are errors
};
// As evaluate_expression(text), and with ExpressionUnits::Degrees throws std::invalid_argument
// "expected an angle in degrees (SETTING), got 'pi/2', which uses pi (a radian quantity); write
// 90, or drop SETTING" when the text uses a radian quantity. `unit_setting` names what made the
// context degrees, e.g. "angle_unit: deg" or "--deg"; if empty, the parts naming it are left out.
double evaluate_expression(const std::string& text, ExpressionUnits units,
                           const std::string& unit_setting = "");

}  // namespace moro
