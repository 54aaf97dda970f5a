// --frame: the local Jacobian against finite differences of the tool pose in the tool frame and
// the planar 2R closed form; world and local give the same rank analysis; the rank measures of
// TaskAnalysis (inverse condition, U for the ellipsoids) on the 2R arm in closed form.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "fd_reference.hpp"
#include "moro/frames.hpp"
#include "moro/kinematics.hpp"
#include "moro/task_analysis.hpp"
#include "random_robot.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_frames {

namespace {
using moro::JacobianFrame;
using moro::Robot;

Robot arm23() {
  std::vector<moro::DHJoint> js(2);
  js[0].a = 2;
  js[1].a = 3;
  return Robot(js, "arm23");
}

moro::Jacobian jacobian_in(const Robot& robot, const Eigen::VectorXd& q, JacobianFrame frame,
                           const moro::Target& t = moro::Target::tool()) {
  moro::Frames f(robot.dof());
  moro::forward(robot, q, f);
  moro::Jacobian J(6, robot.dof());
  moro::jacobian(robot, f, t, frame, J);
  return J;
}

// Rows 0..2: R^T dp/dq_i, rows 3..5: vee(R^T dR/dq_i), central differences of the tool pose.
Eigen::MatrixXd fd_body_jacobian(const Robot& robot, const Eigen::VectorXd& q, double h = 1e-6) {
  const Eigen::Matrix4d T = moro::test::reference_T_tool(robot, q);
  const Eigen::Matrix3d Rt = T.topLeftCorner<3, 3>().transpose();
  Eigen::MatrixXd J(6, q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp(i) += h;
    qm(i) -= h;
    const Eigen::Matrix4d Tp = moro::test::reference_T_tool(robot, qp);
    const Eigen::Matrix4d Tm = moro::test::reference_T_tool(robot, qm);
    J.col(i).head<3>() = Rt * (Tp - Tm).topRightCorner<3, 1>() / (2 * h);
    J.col(i).tail<3>() = moro::test::vee(Rt * (Tp - Tm).topLeftCorner<3, 3>() / (2 * h));
  }
  return J;
}

TEST(Frames, LocalIsTheToolPoseDerivativeInToolAxes) {
  std::mt19937_64 rng(81);
  for (int k = 0; k < 8; ++k) {
    const Robot robot = moro::test::random_robot(rng);
    const Eigen::VectorXd q = moro::test::random_q(robot, rng);
    const double scale = moro::test::length_scale(robot, q);
    const Eigen::MatrixXd J = jacobian_in(robot, q, JacobianFrame::Local);
    EXPECT_LT((J - fd_body_jacobian(robot, q)).cwiseAbs().maxCoeff(), 1e-7 * scale)
        << "robot " << k;
  }
}

TEST(Frames, PlanarTwoLinkBodyJacobianClosedForm) {
  const Robot robot = arm23();
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(0, M_PI / 2), Eigen::Vector2d(0.3, -1.1)}) {
    // In tool axes (x along link 2): v = [a1 sin q2, 0; a1 cos q2 + a2, a2], w_z = [1, 1].
    Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(6, 2);
    expected << 2 * std::sin(q(1)), 0, 2 * std::cos(q(1)) + 3, 3, 0, 0, 0, 0, 0, 0, 1, 1;
    EXPECT_LT((jacobian_in(robot, q, JacobianFrame::Local) - expected).cwiseAbs().maxCoeff(),
              1e-14);
  }
}

TEST(Frames, WorldAndLocalHaveTheSameRankAnalysis) {
  std::mt19937_64 rng(82);
  const moro::Task tasks[] = {moro::Task::full(), moro::parse_task("position")};
  for (int k = 0; k < 6; ++k) {
    const Robot robot = moro::test::random_robot(rng);
    const Eigen::VectorXd q = moro::test::random_q(robot, rng);
    for (const moro::Task& task : tasks) {
      moro::TaskAnalysis world(robot, task, moro::Target::tool(), {}, 16);
      moro::TaskAnalysis local(robot, task, moro::Target::tool(), JacobianFrame::Local, {}, 16);
      world.compute(q);
      local.compute(q);
      EXPECT_EQ(local.frame(), JacobianFrame::Local);
      EXPECT_EQ(world.rank(), local.rank()) << "robot " << k;
      EXPECT_EQ(world.rank_max(), local.rank_max()) << "robot " << k;
      EXPECT_LT((world.singular_values() - local.singular_values()).cwiseAbs().maxCoeff(),
                1e-12 * (1 + world.singular_values()(0)))
          << "robot " << k;
    }
  }
}

TEST(Frames, SpatialScaleIsSampledInTheSpatialFrame) {
  // A planar 2R far from the world origin: the spatial linear columns carry the 100 m lever arm.
  std::vector<moro::DHJoint> js(2);
  js[0].a = 2;
  js[1].a = 3;
  const Robot robot(js, "far", Eigen::Isometry3d(Eigen::Translation3d(100, 0, 0)));
  const moro::Task task = moro::parse_task("vx,vy");
  moro::TaskAnalysis spatial(robot, task, moro::Target::tool(), JacobianFrame::Spatial, {}, 16);
  const moro::TaskScale s =
      moro::task_scale(robot, task, moro::Target::tool(), 16, 0x5eed, JacobianFrame::Spatial);
  EXPECT_EQ(spatial.scale().linear, s.linear);
  EXPECT_GT(s.linear, 90);  // the longest column |p x z| about the world origin
  EXPECT_EQ(spatial.rank_max(), 2);
  // v_s = v + p x w: at q = (0, pi/2) the tool is at (102, 3, 0).
  spatial.compute(Eigen::Vector2d(0, M_PI / 2));
  Eigen::MatrixXd expected(2, 2);
  expected << -3 + 3, -3 + 3, 2 - 102, 0 - 102;
  EXPECT_LT((spatial.Jt() - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(RankMeasures, TwoLinkInverseConditionAndEllipsoidAxes) {
  const Robot robot = arm23();
  moro::TaskAnalysis a(robot, moro::parse_task("vx,vy"), moro::Target::tool());
  a.compute(Eigen::Vector2d(0, M_PI / 2), moro::TaskAnalysis::Needs::Vectors);
  Eigen::Matrix2d J;
  J << -3, -3, 2, 0;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(J * J.transpose());  // ascending
  const Eigen::Vector2d sigma(std::sqrt(es.eigenvalues()(1)), std::sqrt(es.eigenvalues()(0)));
  EXPECT_NEAR(sigma(0), 4.4966, 1e-4);
  EXPECT_NEAR(sigma(1), 1.3344, 1e-4);
  EXPECT_LT((a.singular_values() - sigma).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_NEAR(a.inverse_condition(), sigma(1) / sigma(0), 1e-13);
  EXPECT_NEAR(a.inverse_condition(), 0.29674, 1e-5);
  // Velocity ellipsoid axes u_i sigma_i: the eigenvectors of J J^T times sqrt(eigenvalue).
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector2d axis = a.U().col(i) * a.singular_values()(i);
    const Eigen::Vector2d expected = es.eigenvectors().col(1 - i) * sigma(i);
    EXPECT_LT(std::min((axis - expected).norm(), (axis + expected).norm()), 1e-12) << i;
  }
  a.compute(Eigen::Vector2d(0.4, 0), moro::TaskAnalysis::Needs::Values);
  EXPECT_EQ(a.rank(), 1);
  EXPECT_EQ(a.inverse_condition(), 0);
}

}  // namespace

}  // namespace unity_test_frames
