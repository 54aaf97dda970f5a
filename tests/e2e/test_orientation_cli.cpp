// --orientation on jacobian, velocity and velocity-ik through the real executable, against
// closed forms: the planar 2R arm (R = Rz(q1 + q2), so rpy φ = (0, 0, q1 + q2) and zyz at its
// singularity φ2 = 0) and the anthropomorphic 3R arm, whose tool rotation Rz(q1) Rx(π/2)
// Rz(q2 + q3) has pitch ∓π/2 at q2 + q3 = ±π/2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <utility>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_orientation_cli {

namespace {
using moro::test::run_cli;
using nlohmann::json;

const std::string k2R = moro::test::robot("planar_2r.yaml");
const char* kAnthro3R =
    "name: anthropomorphic\n"
    "joints:\n"
    "  - {type: revolute, alpha: pi/2}\n"
    "  - {type: revolute, a: 0.4}\n"
    "  - {type: revolute, a: 0.3}\n";

json one(const moro::test::CliResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);
}

TEST(OrientationCli, JacobianAtPitchPlusMinusHalfPiIsRepresentationSingular) {
  const std::string robot = moro::test::temp_file(kAnthro3R);
  // Pitch = -(q2 + q3) for |q2 + q3| <= pi/2.
  for (const auto& [q, pitch] :
       {std::pair<const char*, double>{"0.3,pi/2,0", -M_PI / 2}, {"0.3,-pi/4,-pi/4", M_PI / 2}}) {
    const json j = one(
        run_cli({"jacobian", robot, std::string("--q=") + q, "--orientation=rpy", "-f", "json"}));
    EXPECT_EQ(j["orientation"], "rpy");
    EXPECT_EQ(j["representation_singular"], true) << q;
    EXPECT_TRUE(j["J_A"].is_null());
    EXPECT_EQ(j["J"].size(), 6u);  // the geometric Jacobian is still there
    EXPECT_NEAR(j["phi"][1].get<double>(), pitch, 1e-12) << q;
  }
  // Away from it: J_A exists, and its linear rows are J's.
  const json j =
      one(run_cli({"jacobian", robot, "--q=0.3,0.2,0.1", "--orientation=rpy", "-f", "json"}));
  EXPECT_EQ(j["representation_singular"], false);
  ASSERT_EQ(j["J_A"].size(), 6u);
  for (int r = 0; r < 3; ++r) EXPECT_EQ(j["J_A"][r], j["J"][r]);
}

TEST(OrientationCli, PlanarArmRatesAreTheSumOfTheJointRates) {
  // rpy and exp: φ3 = q1 + q2 (in (-π, π]), so φ̇ = (0, 0, q̇1 + q̇2); zyz: φ2 = 0, singular.
  for (const char* o : {"rpy", "exp"}) {
    const json j = one(run_cli({"velocity", k2R, "--q=0.4,0.5", "--qd=1,2",
                                std::string("--orientation=") + o, "-f", "json"}));
    EXPECT_EQ(j["representation_singular"], false);
    EXPECT_NEAR(j["phi"][2].get<double>(), 0.9, 1e-15) << o;
    const std::vector<double> v = j["v"];
    ASSERT_EQ(v.size(), 6u);
    const double s1 = std::sin(0.4), c1 = std::cos(0.4), s12 = std::sin(0.9), c12 = std::cos(0.9);
    EXPECT_NEAR(v[0], -s1 * 1 - s12 * 3, 1e-14);
    EXPECT_NEAR(v[1], c1 * 1 + c12 * 3, 1e-14);
    EXPECT_NEAR(v[3], 0, 1e-15);
    EXPECT_NEAR(v[4], 0, 1e-15);
    EXPECT_NEAR(v[5], 3, 1e-14) << o;
  }
  const json z =
      one(run_cli({"velocity", k2R, "--q=0.4,0.5", "--qd=1,2", "--orientation=zyz", "-f", "json"}));
  EXPECT_EQ(z["representation_singular"], true);
  EXPECT_TRUE(z["v"].is_null());
  // velocity-ik solves J_A qd = v: the (vx, vy, dphi3) of qd = (1, 2) above give it back.
  const double s1 = std::sin(0.4), c1 = std::cos(0.4), s12 = std::sin(0.9), c12 = std::cos(0.9);
  char v[160];
  std::snprintf(v, sizeof v, "--v=%.17g,%.17g,3", -s1 - 3 * s12, c1 + 3 * c12);
  const json ik = one(run_cli({"velocity-ik", k2R, "--q=0.4,0.5", "--task=vx,vy,wz", v,
                               "--orientation=rpy", "-f", "json"}));
  const std::vector<double> qd = ik["qd"];
  EXPECT_NEAR(qd[0], 1, 1e-12);
  EXPECT_NEAR(qd[1], 2, 1e-12);
  EXPECT_EQ(ik["within_tol"], true);
}

TEST(OrientationCli, VelocityIkAtARepresentationSingularityGivesNullResults) {
  const json j = one(run_cli({"velocity-ik", k2R, "--q=0.4,0.5", "--v=0,0,0,0,0,1",
                              "--orientation=zyz", "--fail-if-unreachable", "-f", "json"}));
  EXPECT_EQ(j["representation_singular"], true);
  EXPECT_TRUE(j["qd"].is_null());
  EXPECT_TRUE(j["achieved"].is_null());
  EXPECT_TRUE(j["residual"].is_null());
}

TEST(OrientationCli, OnlyTheToolTarget) {
  for (const char* cmd : {"velocity", "velocity-ik"}) {
    const auto p = run_cli({cmd, k2R, "--q=0,0",
                            std::string(cmd) == "velocity" ? "--qd=1,0" : "--v=0,0,0,0,0,1",
                            "--link=1", "--point=0,0,0", "--orientation=rpy"});
    EXPECT_EQ(moro::test::error_problems(p, 2, {"--orientation", "tool"}), "") << cmd;
  }
  const auto bad = run_cli({"jacobian", k2R, "--q=0,0", "--orientation=xyz"});
  EXPECT_EQ(bad.exit_code, 2);
}

}  // namespace

}  // namespace unity_test_orientation_cli
