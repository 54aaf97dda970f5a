// --frame through the executable: every Jacobian command says "frame" and a bad value is a usage
// error naming --frame; the local Jacobian of the 2R arm in closed form; rank's inverse condition
// and ellipsoid axes against an eigen-decomposition of J J^T.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_frames_cli {

namespace {
using moro::test::run_cli;
using nlohmann::json;

const char* kArm23 =
    "name: arm23\njoints:\n  - {type: revolute, a: 2}\n  - {type: revolute, a: 3}\n";

json one(const moro::test::CliResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);
}

const std::vector<std::vector<std::string>>& commands() {
  static const std::vector<std::vector<std::string>> c = {
      {"jacobian", "--q=0,pi/2"},
      {"point-jacobian", "--q=0,pi/2", "--link=2", "--point=1,0,0"},
      {"rank", "--q=0,pi/2", "--task=vx,vy"},
      {"nullspace", "--q=0,pi/2"},
      {"velocity", "--q=0,pi/2", "--qd=1,0"},
      {"velocity-ik", "--q=0,pi/2", "--task=vx,vy", "--v=1,0"},
      {"singularities", "--q=0,pi/2", "--task=vx,vy"},
      {"singularities", "--search", "--task=vx,vy", "--samples=20"},
  };
  return c;
}

TEST(FrameCli, EveryJacobianCommandSaysItsFrame) {
  const std::string arm = moro::test::temp_file(kArm23);
  for (const std::string frame : {"local", "spatial"})
    for (std::vector<std::string> args : commands()) {
      args.insert(args.begin() + 1, arm);
      args.push_back("--frame=" + frame);
      args.push_back("--format=json");
      EXPECT_EQ(one(run_cli(args))["frame"], frame) << args[0];
      args.pop_back();  // the table says it too
      const moro::test::CliResult t = run_cli(args);
      EXPECT_EQ(t.exit_code, 0) << args[0] << t.err;
      EXPECT_NE(t.out.find(frame), std::string::npos) << args[0] << "\n" << t.out;
    }
}

TEST(FrameCli, BadFrameIsAUsageErrorNamingTheOption) {
  const std::string arm = moro::test::temp_file(kArm23);
  for (std::vector<std::string> args : commands()) {
    args.insert(args.begin() + 1, arm);
    args.push_back("--frame=body");
    const moro::test::CliResult r = run_cli(args);
    EXPECT_EQ(moro::test::error_problems(r, 2, {"--frame", "body"}), "") << args[0];
  }
}

TEST(FrameCli, LocalJacobianOfTheTwoLinkArm) {
  // Tool axes (x along link 2): v = [a1 sin q2, 0; a1 cos q2 + a2, a2], w_z = [1, 1].
  const json j = one(run_cli(
      {"jacobian", moro::test::temp_file(kArm23), "--q=0.3,0.7", "--frame=local", "-f", "json"}));
  const double expected[6][2] = {
      {2 * std::sin(0.7), 0}, {2 * std::cos(0.7) + 3, 3}, {0, 0}, {0, 0}, {0, 0}, {1, 1}};
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 2; ++c) EXPECT_NEAR(j["J"][r][c].get<double>(), expected[r][c], 1e-14);
}

TEST(FrameCli, RankInverseConditionAndEllipsoids) {
  const std::string arm = moro::test::temp_file(kArm23);
  const json j =
      one(run_cli({"rank", arm, "--q=0,pi/2", "--task=vx,vy", "--ellipsoid", "--format=json"}));
  Eigen::Matrix2d J;
  J << -3, -3, 2, 0;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(J * J.transpose());  // ascending
  EXPECT_NEAR(j["inverse_condition"].get<double>(),
              std::sqrt(es.eigenvalues()(0) / es.eigenvalues()(1)), 1e-13);
  ASSERT_EQ(j["velocity_ellipsoid"].size(), 2u);
  ASSERT_EQ(j["force_ellipsoid"].size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const double lambda = es.eigenvalues()(1 - i);
    const Eigen::Vector2d e = es.eigenvectors().col(1 - i);
    const Eigen::Vector2d v(j["velocity_ellipsoid"][i][0], j["velocity_ellipsoid"][i][1]);
    const Eigen::Vector2d f(j["force_ellipsoid"][i][0], j["force_ellipsoid"][i][1]);
    EXPECT_LT(std::min((v - e * std::sqrt(lambda)).norm(), (v + e * std::sqrt(lambda)).norm()),
              1e-12);
    EXPECT_LT(std::min((f - e / std::sqrt(lambda)).norm(), (f + e / std::sqrt(lambda)).norm()),
              1e-12);
  }
  // Stretched: rank 1, inverse condition 0, the second force axis unbounded.
  const json s =
      one(run_cli({"rank", arm, "--q=0,0", "--task=vx,vy", "--ellipsoid", "--format=json"}));
  EXPECT_EQ(s["inverse_condition"], 0);
  EXPECT_TRUE(s["force_ellipsoid"][1].is_null());
  EXPECT_EQ(s["velocity_ellipsoid"][1], json({0, 0}));
  EXPECT_NEAR(std::hypot(s["force_ellipsoid"][0][0].get<double>(),
                         s["force_ellipsoid"][0][1].get<double>()),
              1 / std::sqrt(34.0), 1e-14);  // J = [0 0; 5 3]
}

}  // namespace

}  // namespace unity_test_frames_cli
