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

// Runs MORO_CLI with args; stdin gets `input` (then EOF). Kills the child after timeout_s.
CliResult run_cli(const std::vector<std::string>& args, const std::string& input = "",
                  double timeout_s = 60);

// Absolute path of a file under the source tree's robots/ folder.
std::string robot(const std::string& file);

// Writes `content` to a fresh temporary file and returns its path (removed at process exit).
std::string temp_file(const std::string& content, const std::string& suffix = ".yaml");

// Splits output into lines (without the newlines).
std::vector<std::string> lines(const std::string& text);

}  // namespace moro::test
