// The robots/ library: every file loads, has the published joint structure, and its forward
// kinematics matches values published or derived by hand from the source's DH table.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <string>

#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "moro/robot_file.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_robots {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

const std::string kRobots = MORO_SOURCE_DIR "/robots";
constexpr double kTol = 1e-12;  // hand formulas and the DH product differ by round-off only
constexpr double kDeg = M_PI / 180.0;

moro::Robot load(const std::string& file) {
  return moro::load_robot(kRobots + "/" + file);
}

std::string type_letters(const moro::Robot& robot) {
  std::string s;
  for (const auto& j : robot.joints()) s += j.type == moro::JointType::Revolute ? 'R' : 'P';
  return s;
}

// Seeded random configurations inside [-pi, pi] (revolute) or the joint's limits (prismatic).
std::vector<VectorXd> sample_configurations(const moro::Robot& robot, int count) {
  std::mt19937 rng(20240611);
  std::vector<VectorXd> out;
  for (int k = 0; k < count; ++k) {
    VectorXd q(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) {
      const auto& j = robot.joints()[static_cast<size_t>(i)];
      double lo = -M_PI, hi = M_PI;
      if (j.type == moro::JointType::Prismatic) {
        lo = j.limits ? j.limits->lo : 0.0;
        hi = j.limits ? j.limits->hi : 1.0;
      }
      q(i) = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    out.push_back(q);
  }
  return out;
}

void expect_near(const Vector3d& actual, const Vector3d& expected, double tol, const char* what) {
  EXPECT_LT((actual - expected).cwiseAbs().maxCoeff(), tol)
      << what << "\n  actual   " << actual.transpose() << "\n  expected " << expected.transpose();
}

TEST(RobotLibrary, EveryFileLoadsAndStartsWithItsSource) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kRobots)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".yaml" && ext != ".yml") continue;
    SCOPED_TRACE(entry.path().string());
    ++count;
    std::optional<moro::Robot> loaded;
    try {
      loaded.emplace(moro::load_robot(entry.path().string()));
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    const moro::Robot& robot = *loaded;
    EXPECT_GT(robot.dof(), 0);
    EXPECT_EQ(robot.name(), entry.path().stem().string()) << "name: should match the file name";
    // Each file opens with a comment naming its source.
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first.rfind("# ", 0), 0u) << "first line: " << first;
    // One forward pass anywhere in the joint space gives finite poses.
    for (const VectorXd& q : sample_configurations(robot, 3)) {
      const auto f = moro::forward(robot, q);
      EXPECT_TRUE(f.T_tool().p.allFinite());
      EXPECT_TRUE(f.T_tool().R.allFinite());
    }
  }
  EXPECT_GE(count, 18);
}

TEST(RobotLibrary, JointCountsAndTypes) {
  const std::map<std::string, std::string> expected = {
      {"puma560.yaml", "RRRRRR"},
      {"stanford_arm.yaml", "RRPRRR"},
      {"ur3.yaml", "RRRRRR"},
      {"ur5.yaml", "RRRRRR"},
      {"ur10.yaml", "RRRRRR"},
      {"kuka_kr5.yaml", "RRRRRR"},
      {"abb_irb140.yaml", "RRRRRR"},
      {"kinova_jaco.yaml", "RRRRRR"},
      {"kuka_lwr4.yaml", "RRRRRRR"},
      {"rethink_sawyer.yaml", "RRRRRRR"},
      {"adept_cobra600.yaml", "RRPR"},
      {"scara.yaml", "RRPR"},
      {"planar_2r.yaml", "RR"},
      {"planar_3r.yaml", "RRR"},
      {"anthropomorphic_3r.yaml", "RRR"},
      {"anthropomorphic_spherical_wrist.yaml", "RRRRRR"},
      {"cartesian_ppp.yaml", "PPP"},
      {"cylindrical_rpp.yaml", "RPP"},
  };
  for (const auto& [file, types] : expected) {
    SCOPED_TRACE(file);
    EXPECT_EQ(type_letters(load(file)), types);
  }
}

TEST(RobotLibrary, LimitsAreReadInTheFilesAngleUnit) {
  const moro::Robot puma = load("puma560.yaml");  // Corke's qlim(2) = [-45, 225] deg
  ASSERT_TRUE(puma.joint(2).limits);
  EXPECT_NEAR(puma.joint(2).limits->lo, -45 * kDeg, 1e-15);
  EXPECT_NEAR(puma.joint(2).limits->hi, 225 * kDeg, 1e-15);
  for (int i = 1; i <= 6; ++i) EXPECT_TRUE(puma.joint(i).com) << "Puma link " << i;
  const moro::Robot stanford = load("stanford_arm.yaml");  // boom 12 in .. 50 in
  ASSERT_TRUE(stanford.joint(3).limits);
  EXPECT_NEAR(stanford.joint(3).limits->lo, 0.3048, 1e-15);
  EXPECT_NEAR(stanford.joint(3).limits->hi, 1.27, 1e-15);
  const moro::Robot ur5 = load("ur5.yaml");
  for (int i = 1; i <= 6; ++i) {
    ASSERT_TRUE(ur5.joint(i).limits);
    EXPECT_DOUBLE_EQ(ur5.joint(i).limits->hi, 2 * M_PI);
  }
}

// Corke, Robotics Toolbox wiki "Arm robot examples": p560.fkine(qz) = [I, (0.4521, -0.15, 0.4318)]
// (printed to 4 digits); by hand from the table, (a2 + a3, -d3, d4) = (0.4521, -0.15005, 0.4318).
TEST(RobotLibrary, Puma560AtQzMatchesCorke) {
  const auto f = moro::forward(load("puma560.yaml"), VectorXd::Zero(6));
  expect_near(f.T_tool().p, Vector3d(0.4521, -0.15, 0.4318), 1e-4, "published");
  expect_near(f.T_tool().p, Vector3d(0.4318 + 0.0203, -0.15005, 0.4318), kTol, "hand");
  EXPECT_LT((f.T_tool().R - Matrix3d::Identity()).cwiseAbs().maxCoeff(), kTol);
}

// Wrist centre of the Puma (Paul & Zhang 1986 / Craig Sec. 3.7 form, derived for Corke's frames):
// p = [c1 r + d3 s1, s1 r - d3 c1, a2 s2 + a3 s23 + d4 c23], r = a2 c2 + a3 c23 - d4 s23.
TEST(RobotLibrary, Puma560WristCentreClosedForm) {
  const moro::Robot puma = load("puma560.yaml");
  const double a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318;
  for (const VectorXd& q : sample_configurations(puma, 20)) {
    const double c1 = std::cos(q(0)), s1 = std::sin(q(0)), c2 = std::cos(q(1)), s2 = std::sin(q(1)),
                 c23 = std::cos(q(1) + q(2)), s23 = std::sin(q(1) + q(2));
    const double r = a2 * c2 + a3 * c23 - d4 * s23;
    const Vector3d p(c1 * r + d3 * s1, s1 * r - d3 * c1, a2 * s2 + a3 * s23 + d4 * c23);
    const auto f = moro::forward(puma, q);
    expect_near(f.T_tool().p, p, kTol, "tool (= wrist centre)");
    expect_near(f.r_o(4), p, kTol, "o4");
  }
}

// Universal Robots' DH page: the zero configuration is the arm stretched horizontally; from the
// table by hand, p = (a2 + a3, -(d4 + d6), d1 - d5), R = [x0 z0 -y0].
TEST(RobotLibrary, URZeroConfigurationFromPublishedTable) {
  struct UR {
    const char* file;
    double d1, a2, a3, d4, d5, d6;
  };
  const UR robots[] = {{"ur3.yaml", 0.1519, -0.24365, -0.21325, 0.11235, 0.08535, 0.0819},
                       {"ur5.yaml", 0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823},
                       {"ur10.yaml", 0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922}};
  Matrix3d R;
  R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  for (const UR& ur : robots) {
    SCOPED_TRACE(ur.file);
    const auto f = moro::forward(load(ur.file), VectorXd::Zero(6));
    expect_near(f.T_tool().p, Vector3d(ur.a2 + ur.a3, -(ur.d4 + ur.d6), ur.d1 - ur.d5), kTol, "p");
    EXPECT_LT((f.T_tool().R - R).cwiseAbs().maxCoeff(), kTol);
  }
  // UR5 at zero, as usually quoted: (-0.81725, -0.19145, -0.005491) m.
  const auto f = moro::forward(load("ur5.yaml"), VectorXd::Zero(6));
  expect_near(f.T_tool().p, Vector3d(-0.81725, -0.19145, -0.005491), 1e-9, "UR5 zero");
}

// Joints 2-4 of a UR are parallel, so the tool's offset from the arm plane is d4 + d6 c5 for every
// q (the relation behind Hawkins' analytic UR inverse kinematics): p . z1 = d4 + d6 c5, with
// z1 = (s1, -c1, 0).
TEST(RobotLibrary, UROffsetFromArmPlane) {
  const moro::Robot ur10 = load("ur10.yaml");
  for (const VectorXd& q : sample_configurations(ur10, 20)) {
    const Vector3d z1(std::sin(q(0)), -std::cos(q(0)), 0);
    const auto f = moro::forward(ur10, q);
    EXPECT_NEAR(f.T_tool().p.dot(z1), 0.163941 + 0.0922 * std::cos(q(4)), kTol);
  }
}

// Stanford arm. Position: Spong et al. (2006), Stanford manipulator, d = [c1 s2 d3 - s1 d2,
// s1 s2 d3 + c1 d2, c2 d3] with d6 = 0; Corke's table adds d1 = 0.412 and a3 = 0.0203 along
// x3 = -y2 (theta3 = -90 deg), so d2 becomes 0.154 - 0.0203. Approach vector: Spong's
// a = c4 s5 x2 + s4 s5 y2 + c5 z2 with q4 -> q4 - 90 deg for Corke's theta3 = -90 deg.
TEST(RobotLibrary, StanfordArmClosedForm) {
  const moro::Robot stanford = load("stanford_arm.yaml");
  const double d1 = 0.412, d2 = 0.154 - 0.0203;
  for (const VectorXd& q : sample_configurations(stanford, 20)) {
    const double c1 = std::cos(q(0)), s1 = std::sin(q(0)), c2 = std::cos(q(1)), s2 = std::sin(q(1)),
                 d3 = q(2), c4 = std::cos(q(3)), s4 = std::sin(q(3)), c5 = std::cos(q(4)),
                 s5 = std::sin(q(4));
    const Vector3d p(c1 * s2 * d3 - s1 * d2, s1 * s2 * d3 + c1 * d2, d1 + c2 * d3);
    const Vector3d x2(c1 * c2, s1 * c2, -s2), y2(-s1, c1, 0), z2(c1 * s2, s1 * s2, c2);
    const Vector3d a = s4 * s5 * x2 - c4 * s5 * y2 + c5 * z2;
    const auto f = moro::forward(stanford, q);
    expect_near(f.T_tool().p, p, kTol, "p");
    expect_near(f.T_tool().R.col(2), a, kTol, "approach");
  }
}

// Siciliano et al. (2009) eq. (2.66), anthropomorphic arm:
// p = [c1 (a2 c2 + a3 c23), s1 (a2 c2 + a3 c23), a2 s2 + a3 s23].
TEST(RobotLibrary, AnthropomorphicArmClosedForm) {
  const moro::Robot arm = load("anthropomorphic_3r.yaml");
  const double a2 = 0.5, a3 = 0.4;
  for (const VectorXd& q : sample_configurations(arm, 20)) {
    const double c1 = std::cos(q(0)), s1 = std::sin(q(0)), c2 = std::cos(q(1)), s2 = std::sin(q(1)),
                 c23 = std::cos(q(1) + q(2)), s23 = std::sin(q(1) + q(2));
    const double r = a2 * c2 + a3 * c23;
    expect_near(moro::forward(arm, q).T_tool().p, Vector3d(c1 * r, s1 * r, a2 * s2 + a3 * s23),
                kTol, "p");
  }
}

// Siciliano et al. (2009) Sec. 2.9.7: wrist centre p_w = [c1 (a2 c2 + d4 s23),
// s1 (a2 c2 + d4 s23), a2 s2 - d4 c23]; the tool is d6 further along the approach vector.
TEST(RobotLibrary, AnthropomorphicSphericalWristClosedForm) {
  const moro::Robot arm = load("anthropomorphic_spherical_wrist.yaml");
  const double a2 = 0.5, d4 = 0.4, d6 = 0.1;
  for (const VectorXd& q : sample_configurations(arm, 20)) {
    const double c1 = std::cos(q(0)), s1 = std::sin(q(0)), c2 = std::cos(q(1)), s2 = std::sin(q(1)),
                 c23 = std::cos(q(1) + q(2)), s23 = std::sin(q(1) + q(2));
    const double r = a2 * c2 + d4 * s23;
    const Vector3d p_w(c1 * r, s1 * r, a2 * s2 - d4 * c23);
    const auto f = moro::forward(arm, q);
    expect_near(f.r_o(4), p_w, kTol, "o4");
    expect_near(f.r_o(5), p_w, kTol, "o5");
    expect_near(f.T_tool().p, p_w + d6 * f.T_tool().R.col(2), kTol, "tool");
  }
}

// Siciliano et al. (2009) Sec. 2.9.1, three-link planar arm.
TEST(RobotLibrary, Planar3RClosedForm) {
  const moro::Robot arm = load("planar_3r.yaml");
  for (const VectorXd& q : sample_configurations(arm, 20)) {
    const double t1 = q(0), t12 = q(0) + q(1), t123 = q(0) + q(1) + q(2);
    const Vector3d p(std::cos(t1) + 0.8 * std::cos(t12) + 0.5 * std::cos(t123),
                     std::sin(t1) + 0.8 * std::sin(t12) + 0.5 * std::sin(t123), 0);
    const auto f = moro::forward(arm, q);
    expect_near(f.T_tool().p, p, kTol, "p");
    expect_near(f.T_tool().R.col(0), Vector3d(std::cos(t123), std::sin(t123), 0), kTol, "x3");
  }
}

// SCARA arms: p = [a1 c1 + a2 c12, a1 s1 + a2 s12, h - q3], z_tool = -z0, x_tool at angle
// q1 + q2 - q4 (Spong et al. 2006, SCARA example; the Cobra's h = d1 = 0.387, the textbook
// SCARA's h = -d4).
TEST(RobotLibrary, ScaraClosedForms) {
  struct Scara {
    const char* file;
    double a1, a2, h;
  };
  for (const Scara& s :
       {Scara{"adept_cobra600.yaml", 0.325, 0.275, 0.387}, Scara{"scara.yaml", 0.4, 0.3, -0.1}}) {
    SCOPED_TRACE(s.file);
    const moro::Robot arm = load(s.file);
    for (const VectorXd& q : sample_configurations(arm, 20)) {
      const double t12 = q(0) + q(1), yaw = q(0) + q(1) - q(3);
      const Vector3d p(s.a1 * std::cos(q(0)) + s.a2 * std::cos(t12),
                       s.a1 * std::sin(q(0)) + s.a2 * std::sin(t12), s.h - q(2));
      const auto f = moro::forward(arm, q);
      expect_near(f.T_tool().p, p, kTol, "p");
      expect_near(f.T_tool().R.col(2), Vector3d(0, 0, -1), kTol, "z");
      expect_near(f.T_tool().R.col(0), Vector3d(std::cos(yaw), std::sin(yaw), 0), kTol, "x");
    }
  }
  // Cobra 600 at zero: stretched along x0 at the data-sheet reach of 600 mm.
  expect_near(moro::forward(load("adept_cobra600.yaml"), VectorXd::Zero(4)).T_tool().p,
              Vector3d(0.6, 0, 0.387), kTol, "Cobra zero");
}

// KR 5 arc at q = 0 by hand from Corke's table: o3 = (a1 + a2 + a3, 0, d1) (the two 0.135 m d's
// cancel), the forearm d4 points down, the 0.115 m tool continues down: (0.9, 0, 0.4 - 0.735).
TEST(RobotLibrary, KukaKR5AtZero) {
  const auto f = moro::forward(load("kuka_kr5.yaml"), VectorXd::Zero(6));
  expect_near(f.r_o(3), Vector3d(0.9, 0, 0.4), kTol, "o3");
  expect_near(f.T_tool().p, Vector3d(0.9, 0, -0.335), kTol, "tool");
  EXPECT_LT((f.T_tool().R - Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()).cwiseAbs().maxCoeff(),
            kTol);
}

// ABB IRB 140 data sheet, calibration pose: wrist centre 352 + 360 = 712 mm high and
// 70 + 380 = 450 mm forward, flange 65 mm further forward (515 mm).
TEST(RobotLibrary, AbbIrb140CalibrationPose) {
  const auto f = moro::forward(load("abb_irb140.yaml"), VectorXd::Zero(6));
  expect_near(f.r_o(4), Vector3d(0.45, 0, 0.712), kTol, "wrist centre");
  expect_near(f.T_tool().p, Vector3d(0.515, 0, 0.712), kTol, "flange");
  expect_near(f.T_tool().R.col(2), Vector3d(1, 0, 0), kTol, "approach");
}

// Kinova's Jaco: the wrist axes meet at 60 deg (alpha4 = alpha5 = 2 aa = 60 deg) and the upper
// arm is D2 = 0.41 m long, in every configuration.
TEST(RobotLibrary, KinovaJacoWristAngles) {
  const moro::Robot jaco = load("kinova_jaco.yaml");
  for (const VectorXd& q : sample_configurations(jaco, 20)) {
    const auto f = moro::forward(jaco, q);
    EXPECT_NEAR(f.z(3).dot(f.z(4)), 0.5, kTol);
    EXPECT_NEAR(f.z(4).dot(f.z(5)), 0.5, kTol);
    EXPECT_NEAR((f.r_o(2) - f.r_o(1)).norm(), 0.41, kTol);
  }
}

// KUKA LWR 4 (De Luca's frames): straight up at q = 0; the elbow sits on a sphere of radius d3,
// elbow = d3 (-c1 s2, -s1 s2, c2), and by the law of cosines |wrist|^2 = d3^2 + d5^2 + 2 d3 d5 c4.
TEST(RobotLibrary, KukaLwr4Geometry) {
  const moro::Robot lwr = load("kuka_lwr4.yaml");
  const double d3 = 0.40, d5 = 0.39;
  expect_near(moro::forward(lwr, VectorXd::Zero(7)).T_tool().p, Vector3d(0, 0, d3 + d5), kTol,
              "zero");
  for (const VectorXd& q : sample_configurations(lwr, 20)) {
    const auto f = moro::forward(lwr, q);
    const Vector3d elbow = d3 * Vector3d(-std::cos(q(0)) * std::sin(q(1)),
                                         -std::sin(q(0)) * std::sin(q(1)), std::cos(q(1)));
    expect_near(f.r_o(3), elbow, kTol, "elbow");
    EXPECT_NEAR(f.r_o(5).squaredNorm(), d3 * d3 + d5 * d5 + 2 * d3 * d5 * std::cos(q(3)), kTol);
  }
}

// Sawyer at q = 0, by hand from Layeghi's table (every alpha = -90 deg swaps z between y0 and z0):
// x = a1, y = d2 - d4 + d6, z = d1 - d3 + d5 - d7.
TEST(RobotLibrary, SawyerAtZero) {
  const auto f = moro::forward(load("rethink_sawyer.yaml"), VectorXd::Zero(7));
  expect_near(f.T_tool().p,
              Vector3d(0.081, 0.1925 - 0.1685 + 0.1363, 0.317 - 0.400 + 0.400 - 0.13375), kTol,
              "tool");
}

// Cartesian PPP: p = (q3, q2, q1), R = [z0 -y0 x0]. Cylindrical RPP (Spong et al. 2006):
// T = [c1 0 -s1 -s1 q3; s1 0 c1 c1 q3; 0 -1 0 d1 + q2].
TEST(RobotLibrary, CartesianAndCylindricalClosedForms) {
  const moro::Robot cart = load("cartesian_ppp.yaml");
  Matrix3d R_cart;
  R_cart << 0, 0, 1, 0, -1, 0, 1, 0, 0;
  for (const VectorXd& q : sample_configurations(cart, 10)) {
    const auto f = moro::forward(cart, q);
    expect_near(f.T_tool().p, Vector3d(q(2), q(1), q(0)), kTol, "cartesian p");
    EXPECT_LT((f.T_tool().R - R_cart).cwiseAbs().maxCoeff(), kTol);
  }
  const moro::Robot cyl = load("cylindrical_rpp.yaml");
  for (const VectorXd& q : sample_configurations(cyl, 10)) {
    const double c1 = std::cos(q(0)), s1 = std::sin(q(0));
    Matrix3d R;
    R << c1, 0, -s1, s1, 0, c1, 0, -1, 0;
    const auto f = moro::forward(cyl, q);
    expect_near(f.T_tool().p, Vector3d(-s1 * q(2), c1 * q(2), 0.5 + q(1)), kTol, "cylindrical p");
    EXPECT_LT((f.T_tool().R - R).cwiseAbs().maxCoeff(), kTol);
  }
}

// sigma_min / sigma_max of the selected Jacobian rows (all 6 if rows is empty).
double inverse_condition(const moro::Robot& robot, const VectorXd& q, std::vector<int> rows = {}) {
  const moro::Jacobian J = moro::jacobian(robot, moro::forward(robot, q));
  if (rows.empty()) rows = {0, 1, 2, 3, 4, 5};
  Eigen::MatrixXd Js(rows.size(), J.cols());
  for (size_t r = 0; r < rows.size(); ++r) Js.row(static_cast<Eigen::Index>(r)) = J.row(rows[r]);
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(Js).singularValues();
  return s(s.size() - 1) / s(0);
}

// The singular families the textbooks name (docs/robots.md), each checked against generic
// configurations of the same robot: singular means sigma_min / sigma_max at round-off level.
TEST(RobotLibrary, TextbookSingularFamilies) {
  constexpr double kSingular = 1e-10, kRegular = 1e-4;
  struct Family {
    const char* file;
    const char* what;
    std::function<void(VectorXd&)> impose;
    std::vector<int> rows;
  };
  const double puma_elbow = std::atan2(-0.4318, 0.0203);  // d4 c3 + a3 s3 = 0
  const std::vector<Family> families = {
      {"puma560.yaml", "wrist q5 = 0", [](VectorXd& q) { q(4) = 0; }, {}},
      {"puma560.yaml", "elbow d4 c3 + a3 s3 = 0", [&](VectorXd& q) { q(2) = puma_elbow; }, {}},
      {"stanford_arm.yaml", "boom along z0, q2 = 0", [](VectorXd& q) { q(1) = 0; }, {}},
      {"stanford_arm.yaml", "wrist q5 = 0", [](VectorXd& q) { q(4) = 0; }, {}},
      {"ur5.yaml", "elbow q3 = 0", [](VectorXd& q) { q(2) = 0; }, {}},
      {"ur5.yaml", "wrist q5 = 0", [](VectorXd& q) { q(4) = 0; }, {}},
      {"abb_irb140.yaml", "elbow q3 = 90 deg", [](VectorXd& q) { q(2) = M_PI / 2; }, {}},
      {"kuka_lwr4.yaml", "elbow stretched q4 = 0", [](VectorXd& q) { q(3) = 0; }, {}},
      {"anthropomorphic_spherical_wrist.yaml",
       "elbow c3 = 0",
       [](VectorXd& q) { q(2) = M_PI / 2; },
       {}},
      {"anthropomorphic_spherical_wrist.yaml", "wrist s5 = 0", [](VectorXd& q) { q(4) = 0; }, {}},
      {"anthropomorphic_3r.yaml", "elbow s3 = 0", [](VectorXd& q) { q(2) = 0; }, {0, 1, 2}},
      {"adept_cobra600.yaml", "arm stretched q2 = 0", [](VectorXd& q) { q(1) = 0; }, {0, 1, 2, 5}},
      {"scara.yaml", "arm folded q2 = pi", [](VectorXd& q) { q(1) = M_PI; }, {0, 1, 2, 5}},
      {"cylindrical_rpp.yaml", "on the axis q3 = 0", [](VectorXd& q) { q(2) = 0; }, {0, 1, 2}},
  };
  for (const Family& fam : families) {
    SCOPED_TRACE(std::string(fam.file) + ": " + fam.what);
    const moro::Robot robot = load(fam.file);
    for (VectorXd q : sample_configurations(robot, 5)) {
      EXPECT_GT(inverse_condition(robot, q, fam.rows), kRegular) << "generic q " << q.transpose();
      fam.impose(q);
      EXPECT_LT(inverse_condition(robot, q, fam.rows), kSingular) << "q " << q.transpose();
    }
  }
}

}  // namespace

}  // namespace unity_test_robots
