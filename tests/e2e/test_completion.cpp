// moro-cli completion: the bash script, loaded in bash, completes what the contract lists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "e2e/run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_completion {

namespace {

using moro::test::lines;
using moro::test::run_cli;

// What the script's function offers for the words typed (the last one being completed), one
// reply per line, sorted; run in the source tree so that robots/ is there.
std::vector<std::string> bash_complete(const std::string& script, const std::string& words) {
  const std::string cmd = "cd '" MORO_SOURCE_DIR "' && bash -c 'source \"$0\"; COMP_WORDS=(" +
                          words +
                          "); COMP_CWORD=$((${#COMP_WORDS[@]} - 1)); _moro_cli; printf \"%s\\n\" "
                          "\"${COMPREPLY[@]}\"' " +
                          script;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("popen failed");
  std::string out;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  EXPECT_EQ(pclose(p), 0) << cmd;
  std::vector<std::string> replies;
  for (const std::string& l : lines(out))
    if (!l.empty()) replies.push_back(l);
  std::sort(replies.begin(), replies.end());
  return replies;
}

using Words = std::vector<std::string>;

TEST(Completion, BashCompletesSubcommandsChoicesAndRobotFiles) {
  const auto r = run_cli({"completion", "bash"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string script = moro::test::temp_file(r.out, ".bash");
  EXPECT_EQ(bash_complete(script, "moro-cli jac"), (Words{"jacobian", "jacobian-dot"}));
  // "--frame=" reaches the function as "--frame" "=" "" (COMP_WORDBREAKS); the words are
  // inside a single-quoted bash -c argument, hence \"\" for an empty word.
  EXPECT_EQ(bash_complete(script, "moro-cli jacobian x.yaml --frame = \"\""),
            (Words{"local", "spatial", "world"}));
  EXPECT_EQ(bash_complete(script, "moro-cli rank x.yaml --task \"\""),
            (Words{"full", "orientation", "position", "vx", "vy", "vz", "wx", "wy", "wz"}));
  EXPECT_EQ(bash_complete(script, "moro-cli convert x.yaml --to = m"), (Words{"modified"}));
  EXPECT_EQ(bash_complete(script, "moro-cli fk x.yaml -f \"\""), (Words{"csv", "json", "table"}));
  EXPECT_EQ(bash_complete(script, "moro-cli jacobian x.yaml --orientation \"\""),
            (Words{"exp", "rpy", "zyz"}));
  EXPECT_EQ(bash_complete(script, "moro-cli completion \"\""), (Words{"bash", "fish", "zsh"}));
  Words robots;
  for (const auto& e : std::filesystem::directory_iterator(MORO_SOURCE_DIR "/robots")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("planar_2r", 0) == 0 &&
        (e.path().extension() == ".yaml" || e.path().extension() == ".urdf"))
      robots.push_back("robots/" + name);
  }
  ASSERT_GE(robots.size(), 2u);
  std::sort(robots.begin(), robots.end());
  EXPECT_EQ(bash_complete(script, "moro-cli fk robots/planar_2r"), robots);
}

TEST(Completion, UnknownShellIsAUsageError) {
  const auto r = run_cli({"completion", "tcsh"});
  EXPECT_EQ(moro::test::error_problems(r, 2, {"expected bash, zsh or fish, got 'tcsh'"}), "");
}

}  // namespace

}  // namespace unity_test_completion
