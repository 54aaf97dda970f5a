// Modified (Craig) DH against independent references: Orocos KDL chains built from
// Frame::DH_Craig1989 (tool pose, frame poses, Jacobians of the tool and of points on links,
// Jdot in KDL's three representations), central differences of J for Jdot, and closed forms
// written by hand for robot files with `convention: modified`.
#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jntarrayvel.hpp>
#include <random>
#include <string>

#include "../src/singularity_detail.hpp"  // geometric_facts: internal, tested here on a modified arm
#include "kdl_chain.hpp"
#include "moro/frames.hpp"
#include "moro/jacobian.hpp"
#include "moro/jacobian_dot.hpp"
#include "moro/kinematics.hpp"
#include "moro/robot_file.hpp"
#include "random_robot.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_modified_dh {

namespace {
using moro::JacobianFrame;
using moro::Robot;
using moro::Target;
using moro::test::kdl_chain;
using moro::test::kdl_representation;
using moro::test::to_kdl;

moro::test::RandomRobotOptions modified_options() {
  moro::test::RandomRobotOptions o;
  o.min_joints = 2;
  o.max_joints = 8;
  o.prismatic_probability = 0.35;
  o.base_probability = 0.7;
  o.tool_probability = 0.7;
  o.convention = moro::Convention::Modified;
  return o;
}

KDL::JntArray kdl_q(const Eigen::VectorXd& q, int k) {
  KDL::JntArray out(static_cast<unsigned>(k));
  for (int i = 0; i < k; ++i) out(static_cast<unsigned>(i)) = q(i);
  return out;
}

Eigen::Matrix4d kdl_pose(const KDL::Chain& chain, const KDL::JntArray& q) {
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::Frame F;
  EXPECT_GE(fk.JntToCart(q, F), 0);
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T(r, c) = F.M(r, c);
    T(r, 3) = F.p(r);
  }
  return T;
}

// KDL's Jacobian at the chain tip, world axes; zero columns after joint k.
Eigen::MatrixXd kdl_jacobian(const KDL::Chain& chain, const KDL::JntArray& q, int n) {
  KDL::ChainJntToJacSolver solver(chain);
  KDL::Jacobian J(q.rows());
  EXPECT_GE(solver.JntToJac(q, J), 0);
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(6, n);
  out.leftCols(q.rows()) = J.data;
  return out;
}

KDL::Frame tip_of(const Robot& r, const Target& t) {
  return t.is_tool ? to_kdl(r.tool())
                   : KDL::Frame(KDL::Vector(t.point.x(), t.point.y(), t.point.z()));
}

double max_abs(const Eigen::MatrixXd& M) {
  return M.cwiseAbs().maxCoeff();
}

TEST(ModifiedDH, FramesToolPoseAndJacobiansMatchKdl) {
  std::mt19937_64 rng(91);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int prismatic = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Robot r = moro::test::random_robot(rng, modified_options());
    const int n = r.dof();
    for (int j = 1; j <= n; ++j) prismatic += !r.is_revolute(j);
    const Eigen::VectorXd q = moro::test::random_q(r, rng);
    const moro::Frames f = moro::forward(r, q);
    for (int k = 1; k <= n; ++k)
      EXPECT_LE(max_abs(f.T_wi(k).matrix() - kdl_pose(kdl_chain(r, k, KDL::Frame()), kdl_q(q, k))),
                1e-12 * (1 + k))
          << "trial " << trial << ", frame " << k;
    const KDL::Chain tool_chain = kdl_chain(r, n, to_kdl(r.tool()));
    EXPECT_LE(max_abs(f.T_tool().matrix() - kdl_pose(tool_chain, kdl_q(q, n))), 1e-11)
        << "trial " << trial;
    const Eigen::MatrixXd kdl_J = kdl_jacobian(tool_chain, kdl_q(q, n), n);
    EXPECT_LE(max_abs(moro::jacobian(r, f) - kdl_J), 1e-11) << "trial " << trial;

    const int k = std::uniform_int_distribution<int>(1, n)(rng);
    const Eigen::Vector3d point(u(rng), u(rng), u(rng));
    const Eigen::MatrixXd kdl_Jp = kdl_jacobian(
        kdl_chain(r, k, KDL::Frame(KDL::Vector(point.x(), point.y(), point.z()))), kdl_q(q, k), n);
    EXPECT_LE(max_abs(moro::J_point(r, f, point, k) - kdl_Jp), 1e-11)
        << "trial " << trial << ", link " << k;
  }
  EXPECT_GT(prismatic, 10);  // the prismatic columns are exercised
}

moro::Jacobian jacobian_in(const Robot& r, const Eigen::VectorXd& q, const Target& t,
                           JacobianFrame frame) {
  moro::Jacobian J;
  moro::jacobian(r, moro::forward(r, q), t, frame, J);
  return J;
}

// Jdot of the tool and of a point on a random link: KDL's JacDot solver, and the central
// difference of J along q + s qd.
TEST(ModifiedDH, JacobianDotMatchesKdlAndDifferencesOfJ) {
  std::mt19937_64 rng(92);
  std::uniform_real_distribution<double> u(-1.0, 1.0), rate(-2.0, 2.0);
  const double h = 1e-5;
  for (int trial = 0; trial < 15; ++trial) {
    const Robot r = moro::test::random_robot(rng, modified_options());
    const int n = r.dof();
    const Eigen::VectorXd q = moro::test::random_q(r, rng);
    Eigen::VectorXd qd(n);
    for (int i = 0; i < n; ++i) qd(i) = rate(rng);
    const moro::Frames f = moro::forward(r, q);
    const int link = std::uniform_int_distribution<int>(1, n)(rng);
    for (const Target& t :
         {Target::tool(), Target::on_link(link, Eigen::Vector3d(u(rng), u(rng), u(rng)))}) {
      const int k = t.is_tool ? n : t.link;
      for (const JacobianFrame frame :
           {JacobianFrame::World, JacobianFrame::Local, JacobianFrame::Spatial}) {
        const moro::Jacobian ours = moro::jacobian_dot(r, f, qd, t, frame);
        const KDL::Chain chain = kdl_chain(r, k, tip_of(r, t));  // the solver keeps a reference
        KDL::ChainJntToJacDotSolver solver(chain);
        solver.setRepresentation(kdl_representation(frame));
        KDL::JntArrayVel qv(kdl_q(q, k), kdl_q(qd, k));
        KDL::Jacobian Jd(static_cast<unsigned>(k));
        ASSERT_GE(solver.JntToJacDot(qv, Jd), 0);
        Eigen::MatrixXd kdl = Eigen::MatrixXd::Zero(6, n);
        kdl.leftCols(k) = Jd.data;
        EXPECT_LE(max_abs(ours - kdl), 1e-10 * (1 + max_abs(kdl)))
            << "trial " << trial << ", " << moro::frame_name(frame) << ", link " << k;
        const Eigen::MatrixXd fd =
            (jacobian_in(r, q + h * qd, t, frame) - jacobian_in(r, q - h * qd, t, frame)) / (2 * h);
        EXPECT_LE(max_abs(ours - fd), 1e-6 * (1 + max_abs(fd))) << "trial " << trial;
      }
    }
  }
}

Eigen::Matrix4d Rx(double t) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = Eigen::AngleAxisd(t, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return M;
}
Eigen::Matrix4d Rz(double t) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return M;
}
Eigen::Matrix4d T(double x, double y, double z) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topRightCorner<3, 1>() << x, y, z;
  return M;
}

// Craig's planar 2R (Craig, Introduction to Robotics, example 3.3) with a tool at the end of
// link 2, and the same arm as a classic table: the tool is at (L1 c1 + L2 c12, L1 s1 + L2 s12).
TEST(ModifiedDH, RobotFileConventionKeyGivesCraigsPlanarArm) {
  const Robot craig = moro::parse_robot(
      "convention: modified\n"
      "joints:\n  - {type: r}\n  - {type: r, a: 0.7}\n"
      "tool: {xyz: [0.4, 0, 0]}\n",
      "craig.yaml");
  const Robot classic = moro::parse_robot(
      "convention: classic\njoints:\n  - {type: r, a: 0.7}\n  - {type: r, a: 0.4}\n", "c.yaml");
  EXPECT_EQ(craig.convention(), moro::Convention::Modified);
  EXPECT_EQ(classic.convention(), moro::Convention::Classic);
  EXPECT_EQ(moro::parse_robot("joints:\n  - {type: r}\n", "d.yaml").convention(),
            moro::Convention::Classic);
  const double q1 = 0.3, q2 = -1.1;
  const Eigen::Vector3d p(0.7 * std::cos(q1) + 0.4 * std::cos(q1 + q2),
                          0.7 * std::sin(q1) + 0.4 * std::sin(q1 + q2), 0);
  for (const Robot* r : {&craig, &classic}) {
    const moro::Frames f = moro::forward(*r, Eigen::Vector2d(q1, q2));
    EXPECT_LE((f.T_tool().p - p).norm(), 1e-15);
    // Both joints turn about world z through the base origin and the elbow.
    EXPECT_EQ(f.joint_axis(2), Eigen::Vector3d::UnitZ());
    EXPECT_LE(
        (f.joint_origin(2) - Eigen::Vector3d(0.7 * std::cos(q1), 0.7 * std::sin(q1), 0)).norm(),
        1e-15);
    // vx, vy columns of the planar closed form.
    const moro::Jacobian J = moro::jacobian(*r, f);
    EXPECT_NEAR(J(0, 0), -p.y(), 1e-15);
    EXPECT_NEAR(J(1, 1), 0.4 * std::cos(q1 + q2), 1e-15);
  }
}

// A modified row with every parameter non-zero: the file's A_i is Rx(alpha) Tx(a) Rz(theta_i)
// Tz(d_i) multiplied here, for a revolute and a prismatic joint.
TEST(ModifiedDH, RowTransformIsRxTxRzTz) {
  const Robot r = moro::parse_robot(
      "convention: modified\nangle_unit: deg\n"
      "joints:\n  - {type: r, a: 0.2, alpha: 30, d: 0.5, theta: 10}\n"
      "  - {type: p, a: -0.3, alpha: -70, d: 0.1, theta: 40}\n",
      "m.yaml");
  const double deg = M_PI / 180, q1 = 0.4, q2 = 0.25;
  const Eigen::Matrix4d A1 = Rx(30 * deg) * T(0.2, 0, 0) * Rz(q1 + 10 * deg) * T(0, 0, 0.5);
  const Eigen::Matrix4d A2 = Rx(-70 * deg) * T(-0.3, 0, 0) * Rz(40 * deg) * T(0, 0, q2 + 0.1);
  EXPECT_LE(max_abs(moro::dh_transform(r, 1, q1) - A1), 1e-15);
  EXPECT_LE(max_abs(moro::dh_transform(r, 2, q2) - A2), 1e-15);
  EXPECT_LE(max_abs(moro::forward(r, Eigen::Vector2d(q1, q2)).T_tool().matrix() - A1 * A2), 1e-15);
}

// Franka's table at q = 0, by hand: alpha_1..7 compose to Rx(pi); the offsets a4 = 0.0825 and
// a5 = -0.0825 cancel along x, a7 = 0.088 remains; d1, d3, d5 stack up along z and the flange's
// d = 0.107 points down.
TEST(ModifiedDH, FrankaPandaFlangeAtZero) {
  const Robot panda = moro::load_robot(MORO_SOURCE_DIR "/robots/franka_panda.yaml");
  ASSERT_EQ(panda.convention(), moro::Convention::Modified);
  ASSERT_EQ(panda.dof(), 7);
  const moro::Frames f = moro::forward(panda, Eigen::VectorXd::Zero(7));
  EXPECT_LE((f.T_tool().p - Eigen::Vector3d(0.088, 0, 0.333 + 0.316 + 0.384 - 0.107)).norm(),
            1e-15);
  EXPECT_EQ(f.T_tool().R, Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix());
  // Joint i turns about z_i: joint 2 about world y (z_2 = Rx(-pi/2) z), through o_1 = (0, 0, d1).
  EXPECT_EQ(f.joint_axis(2), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(f.joint_origin(2), Eigen::Vector3d(0, 0, 0.333));
  ASSERT_TRUE(panda.joint(4).limits);  // "Limits for Panda": q4 in [-3.0718, -0.0698]
  EXPECT_EQ(panda.joint(4).limits->lo, -3.0718);
  EXPECT_EQ(panda.joint(4).limits->hi, -0.0698);
}

// Armstrong-Khatib-Burdick's table at q = 0, by hand: z_2 = +y carries the shoulder offset
// d2 + d3, x along a2 + a3, z up by d4; alpha_2..6 compose to the identity.
TEST(ModifiedDH, CraigPumaWristCentreAtZero) {
  const Robot puma = moro::load_robot(MORO_SOURCE_DIR "/robots/puma560_craig.yaml");
  ASSERT_EQ(puma.convention(), moro::Convention::Modified);
  const moro::Frames f = moro::forward(puma, Eigen::VectorXd::Zero(6));
  EXPECT_LE((f.T_tool().p - Eigen::Vector3d(0.4318 - 0.0203, 0.2435 - 0.0934, 0.4331)).norm(),
            1e-15);
  EXPECT_LE(max_abs(f.T_tool().R - Eigen::Matrix3d::Identity()), 1e-15);
}

// The singularity geometry reads joint i's axis as z_i: at q5 = 0 the Craig Puma's axes 4 and 6
// (z_4 and z_6, both through the wrist centre) are one line, as on the classic Puma.
TEST(ModifiedDH, SingularityGeometryUsesTheJointAxes) {
  const Robot puma = moro::load_robot(MORO_SOURCE_DIR "/robots/puma560_craig.yaml");
  moro::detail::Evaluator ev(puma, moro::SingularityOptions{}, -1);
  Eigen::VectorXd q(6);
  q << 0.3, -0.5, 0.7, 0.2, 0, -1;
  const moro::Frames f = moro::forward(puma, q);
  EXPECT_LE((f.joint_axis(4) - f.joint_axis(6)).norm(), 1e-15);
  bool collinear = false;
  for (const moro::GeometricFact& g : moro::detail::geometric_facts(ev, q, 1))
    collinear = collinear || (g.kind == moro::GeometricFact::Kind::AxesCollinear &&
                              g.joints == std::vector<int>{4, 6});
  EXPECT_TRUE(collinear);
}

TEST(ModifiedDH, WrongConventionIsAnErrorAtItsPlace) {
  auto error = [](const std::string& text) {
    try {
      moro::parse_robot(text, "r.yaml");
    } catch (const moro::RobotFileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("name: x\nconvention: modifed\njoints:\n  - {type: r}\n"),
            "r.yaml:2:13: convention: expected classic or modified, got 'modifed' (did you mean "
            "'modified'?)");
  EXPECT_EQ(error("convention: craig\njoints:\n  - {type: r}\n"),
            "r.yaml:1:13: convention: expected classic or modified, got 'craig'");
  EXPECT_NE(
      error("conventoin: modified\njoints:\n  - {type: r}\n").find("did you mean 'convention'"),
      std::string::npos);
}

}  // namespace

}  // namespace unity_test_modified_dh
