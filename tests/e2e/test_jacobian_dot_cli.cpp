// jacobian-dot through the real executable: the planar 2R arm's Jdot against its closed form
// (derived by hand below), the stdin forms of (q, qd), --deg, --frame and bad inputs.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_jacobian_dot_cli {

namespace {
using moro::test::error_problems;
using moro::test::lines;
using moro::test::run_cli;
using nlohmann::json;

// Planar 2R with a1 = 0.7, a2 = 0.4 (distinct, so that swapped lengths show).
const char* k2R =
    "name: two_r\n"
    "joints:\n"
    "  - {type: revolute, a: 0.7}\n"
    "  - {type: revolute, a: 0.4}\n";
constexpr double a1 = 0.7, a2 = 0.4;

// J = [[-a1 s1 - a2 s12, -a2 s12], [a1 c1 + a2 c12, a2 c12]] (rows vx, vy; wz = [1, 1]), so with
// t12 = t1' + t2':
//   d/dt J = [[-a1 c1 t1' - a2 c12 t12, -a2 c12 t12], [-a1 s1 t1' - a2 s12 t12, -a2 s12 t12]]
// and every other row of Jdot is zero (vz, wx, wy are 0 in J, wz is constant).
Eigen::Matrix<double, 6, 2> closed_form(double q1, double q2, double t1, double t2) {
  const double c1 = std::cos(q1), s1 = std::sin(q1), c12 = std::cos(q1 + q2),
               s12 = std::sin(q1 + q2), t12 = t1 + t2;
  Eigen::Matrix<double, 6, 2> Jd = Eigen::Matrix<double, 6, 2>::Zero();
  Jd(0, 0) = -a1 * c1 * t1 - a2 * c12 * t12;
  Jd(0, 1) = -a2 * c12 * t12;
  Jd(1, 0) = -a1 * s1 * t1 - a2 * s12 * t12;
  Jd(1, 1) = -a2 * s12 * t12;
  return Jd;
}

void expect_record(const json& j, double q1, double q2, double t1, double t2) {
  const Eigen::Matrix<double, 6, 2> Jd = closed_form(q1, q2, t1, t2);
  ASSERT_EQ(j.at("Jdot").size(), 6u);
  for (int r = 0; r < 6; ++r) {
    ASSERT_EQ(j["Jdot"][r].size(), 2u);
    for (int c = 0; c < 2; ++c) EXPECT_NEAR(j["Jdot"][r][c].get<double>(), Jd(r, c), 1e-14);
    EXPECT_NEAR(j.at("Jdot_qd")[r].get<double>(), Jd(r, 0) * t1 + Jd(r, 1) * t2, 1e-14);
  }
  // The tool's acceleration at qdd = 0 is centripetal: -(a1 t1^2 [c1, s1] + a2 t12^2 [c12, s12]).
  const double t12 = t1 + t2;
  EXPECT_NEAR(j["Jdot_qd"][0].get<double>(),
              -(a1 * t1 * t1 * std::cos(q1) + a2 * t12 * t12 * std::cos(q1 + q2)), 1e-14);
  EXPECT_NEAR(j["Jdot_qd"][1].get<double>(),
              -(a1 * t1 * t1 * std::sin(q1) + a2 * t12 * t12 * std::sin(q1 + q2)), 1e-14);
}

class JacobianDotCli : public ::testing::Test {
 protected:
  std::string robot = moro::test::temp_file(k2R);
};

TEST_F(JacobianDotCli, Planar2RClosedForm) {
  const auto r = run_cli({"jacobian-dot", robot, "--q=0.3,0.5", "--qd=1.2,-0.7", "--format=json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["q"], json({0.3, 0.5}));
  EXPECT_EQ(j["qd"], json({1.2, -0.7}));
  EXPECT_EQ(j["frame"], "world");
  EXPECT_FALSE(j.contains("link"));
  EXPECT_NEAR(j["position"][0].get<double>(), a1 * std::cos(0.3) + a2 * std::cos(0.8), 1e-15);
  expect_record(j, 0.3, 0.5, 1.2, -0.7);
}

TEST_F(JacobianDotCli, StdinFormsAgree) {
  const std::string input =
      "0.3 0.5 1.2 -0.7\n"
      "# a comment\n"
      "{\"q\": [0.3, 0.5], \"qd\": [1.2, -0.7]}\n"
      "[0.3, 0.5, 1.2, -0.7]\n"
      "0.3,0.5,1.2,-0.7\n";
  const auto r = run_cli({"jacobian-dot", robot, "--format=json"}, input);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 4u);
  for (const auto& l : ls) {
    const json j = json::parse(l);
    EXPECT_EQ(j["qd"], json({1.2, -0.7}));
    expect_record(j, 0.3, 0.5, 1.2, -0.7);
  }
  // n numbers take --qd; a line's own qd overrides it.
  const auto o =
      run_cli({"jacobian-dot", robot, "--qd=1.2,-0.7", "--format=json"}, "0.3 0.5\n0.3 0.5 2 1\n");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  ASSERT_EQ(lines(o.out).size(), 2u);
  expect_record(json::parse(lines(o.out)[0]), 0.3, 0.5, 1.2, -0.7);
  expect_record(json::parse(lines(o.out)[1]), 0.3, 0.5, 2, 1);
}

TEST_F(JacobianDotCli, DegreesConvertJointValuesAndRates) {
  const auto r =
      run_cli({"jacobian-dot", robot, "--q=30,45", "--deg", "--qd=90,-45", "--format=json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["q"], json({30, 45}));
  EXPECT_EQ(j["qd"], json({90, -45}));
  expect_record(j, M_PI / 6, M_PI / 4, M_PI / 2, -M_PI / 4);
}

TEST_F(JacobianDotCli, PointAndFrames) {
  // A point 0.5 along x1 from o1 = a1 [c1, s1]: p = b [c1, s1] with b = a1 + 0.5, J_v = b [-s1, c1]
  // for joint 1, so Jdot_v = -b t1 [c1, s1]; joint 2's column is zero. In frame {1}'s axes
  // (rotated by q1) that column is the constant [0, b], and in the spatial form J_v + p x z = 0:
  // both have a zero Jdot.
  const auto r = run_cli({"jacobian-dot", robot, "--q=0.3,0.5", "--qd=1.2,-0.7", "--link=1",
                          "--point=0.5,0,0", "--format=json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["link"], 1);
  EXPECT_EQ(j["point"], json({0.5, 0, 0}));
  const double b = a1 + 0.5;
  EXPECT_NEAR(j["Jdot"][0][0].get<double>(), -b * 1.2 * std::cos(0.3), 1e-15);
  EXPECT_NEAR(j["Jdot"][1][0].get<double>(), -b * 1.2 * std::sin(0.3), 1e-15);
  for (int row = 0; row < 6; ++row) EXPECT_EQ(j["Jdot"][row][1].get<double>(), 0.0);
  const auto l = run_cli({"jacobian-dot", robot, "--q=0.3,0.5", "--qd=1.2,-0.7", "--link=1",
                          "--point=0.5,0,0", "--frame=local", "--format=json"});
  ASSERT_EQ(l.exit_code, 0) << l.err;
  const json jl = json::parse(l.out);
  EXPECT_EQ(jl["frame"], "local");
  for (int row = 0; row < 6; ++row) EXPECT_NEAR(jl["Jdot"][row][0].get<double>(), 0.0, 1e-15);
  // Spatial: J_s,v = J_v + p x z = 0.5 [-s1, c1] + 0.5 [s1, -c1] = 0 for joint 1, so Jdot 0.
  const auto s = run_cli({"jacobian-dot", robot, "--q=0.3,0.5", "--qd=1.2,-0.7", "--link=1",
                          "--point=0.5,0,0", "--frame=spatial", "--format=json"});
  ASSERT_EQ(s.exit_code, 0) << s.err;
  for (int row = 0; row < 6; ++row)
    EXPECT_NEAR(json::parse(s.out)["Jdot"][row][0].get<double>(), 0.0, 1e-15);
}

TEST_F(JacobianDotCli, TableLabels) {
  const auto r = run_cli({"jacobian-dot", robot, "--q=0.3,0.5", "--qd=1.2,-0.7"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"q1", "q2", "vx", "wz", "Jdot qd"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST_F(JacobianDotCli, BadInputs) {
  const std::string first =
      run_cli({"jacobian-dot", robot, "--format=json"}, "0.3 0.5 1.2 -0.7\n").out;
  ASSERT_FALSE(first.empty());
  // Wrong count on line 2: the record of line 1 is flushed, exit 4 names the line.
  auto r = run_cli({"jacobian-dot", robot, "--format=json"}, "0.3 0.5 1.2 -0.7\n0.3 0.5 1\n");
  EXPECT_EQ(error_problems(r, 4, {"stdin:2", "expected 4 numbers", "got 3"}, first), "");
  // n numbers without --qd.
  r = run_cli({"jacobian-dot", robot, "--format=json"}, "0.3 0.5\n");
  EXPECT_EQ(error_problems(r, 4, {"stdin:1", "expected 4 numbers", "got 2"}), "");
  // A JSON object's "q" holds q only; "qd" of the wrong size.
  r = run_cli({"jacobian-dot", robot, "--qd=1,1"}, "{\"q\": [0.3, 0.5, 1.2, -0.7]}\n");
  EXPECT_EQ(error_problems(r, 4, {"stdin:1", "expected 2 joint values", "got 4"}), "");
  r = run_cli({"jacobian-dot", robot}, "{\"q\": [0.3, 0.5], \"qd\": [1]}\n");
  EXPECT_EQ(error_problems(r, 4, {"stdin:1", "qd", "got 1"}), "");
  r = run_cli({"jacobian-dot", robot}, "0.3 0.5 1e200 0\n");
  EXPECT_EQ(error_problems(r, 4, {"stdin:1", "qd1"}), "");
  // Usage errors.
  r = run_cli({"jacobian-dot", robot, "--q=0.3,0.5"});
  EXPECT_EQ(error_problems(r, 2, {"--qd"}), "");
  r = run_cli({"jacobian-dot", robot, "--q=0.3,0.5", "--qd=1"});
  EXPECT_EQ(error_problems(r, 2, {"--qd", "expected 2 joint rates"}), "");
  r = run_cli({"jacobian-dot", robot, "--q=0.3,0.5", "--qd=1,1", "--frame=body"});
  EXPECT_EQ(error_problems(r, 2, {"--frame", "expected world, local or spatial", "body"}), "");
  r = run_cli({"jacobian-dot", robot, "--q=0.3,0.5,1,1", "--qd=1,1"});
  EXPECT_EQ(error_problems(r, 4, {"--q", "expected 2 joint values"}), "");
}

}  // namespace

}  // namespace unity_test_jacobian_dot_cli
