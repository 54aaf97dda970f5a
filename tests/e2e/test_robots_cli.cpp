// The robots/ library through the real executable: every file is accepted, and the Puma 560 and
// UR5 give their published zero-configuration poses.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "moro/robot_file.hpp"
#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_robots_cli {

using moro::test::run_cli;

namespace {

std::string zeros(int n) {
  std::string q;
  for (int i = 0; i < n; ++i) q += i ? ",0" : "0";
  return q;
}

TEST(RobotsCli, EveryRobotFileRunsFk) {
  for (const auto& entry : std::filesystem::directory_iterator(MORO_SOURCE_DIR "/robots")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const int n = moro::load_robot(entry.path().string()).dof();
    const auto r = run_cli({"fk", entry.path().string(), "--format=json", "--q=" + zeros(n)});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("q").size(), static_cast<size_t>(n));
    EXPECT_EQ(j.at("position").size(), 3u);
  }
}

// Corke's Robotics Toolbox wiki, "Arm robot examples": p560.fkine(qz) translation
// (0.4521, -0.15, 0.4318), rotation identity.
TEST(RobotsCli, Puma560QzMatchesCorke) {
  const auto r =
      run_cli({"fk", moro::test::robot("puma560.yaml"), "--format=json", "--q=" + zeros(6)});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double expected[3] = {0.4521, -0.15, 0.4318};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(j["position"][i].get<double>(), expected[i], 1e-4);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(j["rotation"][i][k].get<double>(), i == k ? 1.0 : 0.0, 1e-12);
}

// UR5 from UR's DH table: q = 0 stretches the arm along -x0; p = (a2 + a3, -(d4 + d6), d1 - d5).
// With --deg, q1 = 90 turns that pose a quarter turn about z0: p -> (d4 + d6, a2 + a3, d1 - d5).
TEST(RobotsCli, Ur5ZeroAndQuarterTurnInDegrees) {
  const double x = -0.425 - 0.39225, y = -(0.10915 + 0.0823), z = 0.089159 - 0.09465;
  const auto r = run_cli({"fk", moro::test::robot("ur5.yaml"), "--format=json", "--deg"},
                         "0 0 0 0 0 0\n90 0 0 0 0 0\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto out = moro::test::lines(r.out);
  ASSERT_EQ(out.size(), 2u) << r.out;
  const auto j0 = nlohmann::json::parse(out[0]), j1 = nlohmann::json::parse(out[1]);
  const double p0[3] = {x, y, z}, p1[3] = {-y, x, z};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(j0["position"][i].get<double>(), p0[i], 1e-12);
    EXPECT_NEAR(j1["position"][i].get<double>(), p1[i], 1e-12);
  }
}

}  // namespace

}  // namespace unity_test_robots_cli
