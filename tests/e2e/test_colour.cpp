// Colour in tables: on a terminal only, never with NO_COLOR (non-empty) or --color=never, and
// the text is otherwise the same as on a pipe.
#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

#include "e2e/run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_colour {

namespace {

using moro::test::robot;
using moro::test::run_cli;

struct TtyResult {
  int exit_code = -1;
  std::string text;  // stdout and stderr as the terminal got them, "\r\n" back to "\n"
};

// cli_path() with a pseudo-terminal as stdin, stdout and stderr; NO_COLOR set to `no_color`
// unless it is null (then unset).
TtyResult run_on_tty(const std::vector<std::string>& args, const char* no_color) {
  int master = -1;
  const pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
  if (pid < 0) throw std::runtime_error("forkpty failed");
  if (pid == 0) {
    no_color ? setenv("NO_COLOR", no_color, 1) : unsetenv("NO_COLOR");
    std::vector<std::string> copy = args;
    std::string exe = moro::test::cli_path();
    std::vector<char*> argv{exe.data()};
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  TtyResult r;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  char buf[4096];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    pollfd fd{master, POLLIN, 0};
    if (left <= 0 || poll(&fd, 1, static_cast<int>(left)) <= 0) {
      kill(pid, SIGKILL);
      break;
    }
    const ssize_t n = read(master, buf, sizeof buf);
    if (n <= 0) break;  // EIO once the child has closed the terminal
    r.text.append(buf, static_cast<size_t>(n));
  }
  close(master);
  int status = 0;
  waitpid(pid, &status, 0);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.text = std::regex_replace(r.text, std::regex("\r\n"), "\n");
  return r;
}

std::string without_escapes(const std::string& s) {
  return std::regex_replace(s, std::regex("\033\\[[0-9;]*m"), "");
}

const std::string kEsc = "\033[";

TEST(Colour, OnATerminalHeadersAreBoldAndTheTextIsThatOfAPipe) {
  const std::vector<std::string> args = {"jacobian", robot("planar_2r.yaml"), "--q=0,0"};
  const TtyResult tty = run_on_tty(args, nullptr);
  const auto pipe = run_cli(args);
  ASSERT_EQ(tty.exit_code, 0) << tty.text;
  ASSERT_EQ(pipe.exit_code, 0) << pipe.err;
  EXPECT_NE(tty.text.find("\033[1m"), std::string::npos) << tty.text;
  EXPECT_EQ(without_escapes(tty.text), pipe.out);
  EXPECT_EQ(pipe.out.find(kEsc), std::string::npos) << pipe.out;
}

TEST(Colour, SingularIsHighlightedOnATerminal) {
  // q2 = 0: the planar 2R arm stretched out, singular.
  const TtyResult r =
      run_on_tty({"rank", robot("planar_2r.yaml"), "--q=0.4,0", "--task=vx,vy"}, nullptr);
  ASSERT_EQ(r.exit_code, 0) << r.text;
  EXPECT_NE(r.text.find("singular: \033[33myes\033[0m"), std::string::npos) << r.text;
}

TEST(Colour, NeverWithNoColorOrColorNever) {
  const std::vector<std::string> args = {"jacobian", robot("planar_2r.yaml"), "--q=0,0"};
  for (const char* value : {"1", "0", "anything"}) {
    const TtyResult r = run_on_tty(args, value);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.text.find(kEsc), std::string::npos) << "NO_COLOR=" << value << ": " << r.text;
  }
  std::vector<std::string> never = args;
  never.push_back("--color=never");
  const TtyResult r = run_on_tty(never, nullptr);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.text.find(kEsc), std::string::npos) << r.text;
  // An empty NO_COLOR is not set (no-color.org).
  EXPECT_NE(run_on_tty(args, "").text.find("\033[1m"), std::string::npos);
}

TEST(Colour, AlwaysColoursAPipeAndJsonNever) {
  const auto always = run_cli({"jacobian", robot("planar_2r.yaml"), "--q=0,0", "--color=always"});
  EXPECT_NE(always.out.find("\033[1m"), std::string::npos) << always.out;
  const TtyResult json =
      run_on_tty({"jacobian", robot("planar_2r.yaml"), "--q=0,0", "--format=json"}, nullptr);
  EXPECT_EQ(json.text.find(kEsc), std::string::npos) << json.text;
  const auto bad = run_cli({"jacobian", robot("planar_2r.yaml"), "--q=0,0", "--color=blue"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("expected auto, always or never, got 'blue'"), std::string::npos)
      << bad.err;
}

}  // namespace

namespace {

// The search's progress line: on a terminal's stderr only, redrawn in place and wiped at the end.
TEST(Progress, SearchShowsAProgressLineOnATerminalOnly) {
  const std::vector<std::string> args = {"singularities", robot("planar_2r.yaml"), "--search",
                                         "--samples=40"};
  const TtyResult tty = run_on_tty(args, nullptr);
  ASSERT_EQ(tty.exit_code, 0) << tty.text;
  const size_t first = tty.text.find("\rsearching [");
  const size_t wiped = tty.text.find("\r\033[K");
  EXPECT_NE(first, std::string::npos) << tty.text;
  EXPECT_NE(wiped, std::string::npos) << tty.text;
  EXPECT_LT(first, wiped);
  EXPECT_EQ(tty.text.find("searching [", wiped), std::string::npos) << "drawn after the wipe";
  const auto pipe = run_cli(args);
  ASSERT_EQ(pipe.exit_code, 0) << pipe.err;
  EXPECT_EQ(pipe.err.find("searching"), std::string::npos) << pipe.err;
}

}  // namespace

}  // namespace unity_test_colour
