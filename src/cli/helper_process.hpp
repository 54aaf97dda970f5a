// Runs a helper executable with all of its input given at once, collecting what it writes.
#pragma once

#include <string>
#include <vector>

namespace moro::cli {

struct HelperRun {
  int exit_code = -1;  // its exit status, or 128 + the signal that ended it
  std::string out;
  std::string err;
};

// posix_spawn(exe, args) with `input` on its stdin (then EOF), stdout and stderr captured.
// Writing and reading are interleaved (poll), so neither side can block on a full pipe, and a
// helper that exits before reading everything ends the writing, not moro-cli (no SIGPIPE).
// Throws std::runtime_error if it cannot be started.
HelperRun run_helper(const std::string& exe, const std::vector<std::string>& args,
                     const std::string& input);

// The path of helper executable `name` (e.g. "moro-cli-urdf"): in $MORO_CLI_HELPER_DIR alone if
// that is set, else next to the running moro-cli, then in <its dir>/../libexec/moro-cli (an
// install). Empty if it is in none; `searched` (if given) then lists the directories looked in.
std::string find_helper(const std::string& name, std::string* searched = nullptr);

}  // namespace moro::cli
