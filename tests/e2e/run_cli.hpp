// Runs the built moro-cli as a user would: arguments, stdin text, captured stdout/stderr/status.
#pragma once

#include <string>
#include <vector>

namespace moro::test {

struct CliResult {
  int exit_code = -1;  // 128 + signal number if killed by a signal
  std::string out;
  std::string err;
};

// The moro-cli under test: $MORO_TEST_CLI when set (scripts/test.sh runs these tests a second
// time against the sanitizer build's binary, without building them twice), else MORO_CLI, the
// binary of the build this test program belongs to. Its helpers are looked up beside it.
const std::string& cli_path();

// Runs cli_path() with args; stdin gets `input` (then EOF). Kills the child after timeout_s.
CliResult run_cli(const std::vector<std::string>& args, const std::string& input = "",
                  double timeout_s = 60);

// Runs cli_path() with a pseudo-terminal as stdin (stdout and stderr captured as pipes), as when
// a user types the command without --q and without piping anything in.
CliResult run_cli_tty(const std::vector<std::string>& args, double timeout_s = 10);

// What is wrong with `r` as the contract's error outcome: exit `code`, stdout equal to
// `expected_out` (empty, or the complete records before a bad stdin line), and stderr exactly one
// line starting "moro-cli: error: " that contains every one of `mentions`. Empty when all hold.
std::string error_problems(const CliResult& r, int code, const std::vector<std::string>& mentions,
                           const std::string& expected_out = "");

// Absolute path of a file under the source tree's robots/ folder.
std::string robot(const std::string& file);

// Writes `content` to a fresh temporary file and returns its path (removed at process exit).
std::string temp_file(const std::string& content, const std::string& suffix = ".yaml");

// Splits output into lines (without the newlines).
std::vector<std::string> lines(const std::string& text);

}  // namespace moro::test
