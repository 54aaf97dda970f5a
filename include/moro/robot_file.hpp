// Robot files: the YAML DH schema of docs/robot-file.md, loaded into a validated Robot.
#pragma once

#include <stdexcept>
#include <string>

#include "moro/robot.hpp"

namespace moro {

// A robot file that cannot be read or breaks the schema. what() is one line:
// "FILE:LINE:COL: what is wrong" (line and column where known).
class RobotFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads and validates a robot file. Throws RobotFileError.
Robot load_robot(const std::string& path);
// Parses robot-file text; `source` names it in messages. Throws RobotFileError.
Robot parse_robot(const std::string& text, const std::string& source);

// Evaluates an arithmetic expression such as "pi/2", "-2*pi/3", "0.1+0.05", "sqrt(2)/2"
// (muparser syntax; pi is M_PI exactly). Throws std::invalid_argument
// "expected a number or an expression, got '...' (reason)".
double evaluate_expression(const std::string& text);

}  // namespace moro
