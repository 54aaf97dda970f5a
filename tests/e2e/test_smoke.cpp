// A first end-to-end check: the 2R Jacobian through the real executable, against the closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_smoke {

using moro::test::run_cli;

TEST(CliSmoke, Planar2RJacobianMatchesClosedForm) {
  const double q1 = 0.3, q2 = -1.1;
  const auto r = run_cli({"jacobian", moro::test::robot("planar_2r.yaml"), "--format=json",
                          "--q=" + std::to_string(q1) + "," + std::to_string(q2)});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& J = j.at("J");
  // a1 = a2 = 1
  EXPECT_NEAR(J[0][0].get<double>(), -std::sin(q1) - std::sin(q1 + q2), 1e-12);
  EXPECT_NEAR(J[0][1].get<double>(), -std::sin(q1 + q2), 1e-12);
  EXPECT_NEAR(J[1][0].get<double>(), std::cos(q1) + std::cos(q1 + q2), 1e-12);
  EXPECT_NEAR(J[1][1].get<double>(), std::cos(q1 + q2), 1e-12);
}

TEST(CliSmoke, MissingRobotFileIsExit3WithEmptyStdout) {
  const auto r = run_cli({"jacobian", "/nonexistent/robot.yaml", "--q=0,0"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err.rfind("moro-cli: error: /nonexistent/robot.yaml", 0), 0u) << r.err;
}

// `--version` alone is answered before any option is set up; it must print what the version flag
// prints elsewhere on the command line: the project version of CMakeLists.txt.
TEST(CliSmoke, VersionIsTheProjectVersion) {
  std::ifstream in(MORO_SOURCE_DIR "/CMakeLists.txt");
  std::stringstream text;
  text << in.rdbuf();
  const std::string cmake = text.str(), mark = "project(moro-cli VERSION ";
  const size_t at = cmake.find(mark);
  ASSERT_NE(at, std::string::npos);
  const size_t from = at + mark.size();
  const std::string version = cmake.substr(from, cmake.find_first_of(" )", from) - from);
  ASSERT_FALSE(version.empty());
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--version"}, {"--version", "--help"}, {"--help", "--version"}}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << args[0];
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_EQ(r.out, version + "\n") << args[0];
  }
}

}  // namespace unity_test_smoke
