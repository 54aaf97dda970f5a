// The CLI's error kinds; main() maps each to its exit code (docs/cli.md, "Exit status").
#pragma once

#include <stdexcept>

namespace moro::cli {

// Exit 2: unknown option, missing or malformed option value.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// Exit 4: a configuration (in --q or on stdin) that is not valid for the robot.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// Exit 1: a check the user asked for (e.g. --fail-if-singular) did not hold.
struct CheckFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace moro::cli
