// Base and tool frames: a base moves every frame rigidly and rotates J's rows; a tool offset t
// transfers the velocity, v_tool = v_flange + w x (R_n t); both against finite differences.
#include <gtest/gtest.h>

#include "fd_reference.hpp"
#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "random_robot.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_base_tool {

namespace {
using namespace moro::test;

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

moro::Robot with_frames(const moro::Robot& r, const Eigen::Isometry3d& base,
                        const Eigen::Isometry3d& tool) {
  return moro::Robot(r.joints(), r.name(), base, tool);
}

TEST(BaseTool, BaseMovesEveryFrameAndRotatesJacobianRows) {
  std::mt19937_64 rng(1001);
  RandomRobotOptions o;
  o.base_probability = 0;
  for (int r = 0; r < 100; ++r) {
    const moro::Robot robot0 = random_robot(rng, o);
    const Eigen::Isometry3d B = random_rigid(rng);
    const moro::Robot robotB = with_frames(robot0, B, robot0.tool());
    ASSERT_TRUE(robotB.has_base());
    const Eigen::VectorXd q = random_q(robot0, rng);
    const double scale = length_scale(robotB, q);
    const moro::Frames f0 = moro::forward(robot0, q), fB = moro::forward(robotB, q);
    for (int i = 0; i <= robot0.dof(); ++i) {
      const Eigen::Matrix4d expected = B.matrix() * f0.T_wi(i).matrix();
      EXPECT_LT((fB.T_wi(i).matrix() - expected).cwiseAbs().maxCoeff(), 1e-13 * scale)
          << "frame " << i;
    }
    const Eigen::Matrix4d tool_expected = B.matrix() * f0.T_tool().matrix();
    EXPECT_LT((fB.T_tool().matrix() - tool_expected).cwiseAbs().maxCoeff(), 1e-13 * scale);

    Eigen::Matrix<double, 6, 6> R6 = Eigen::Matrix<double, 6, 6>::Zero();
    R6.topLeftCorner<3, 3>() = B.linear();
    R6.bottomRightCorner<3, 3>() = B.linear();
    const moro::Jacobian J0 = moro::jacobian(robot0, f0), JB = moro::jacobian(robotB, fB);
    EXPECT_LT((JB - R6 * J0).cwiseAbs().maxCoeff(), 1e-12 * scale) << "robot " << r;
  }
}

TEST(BaseTool, ToolOffsetTransfersTheVelocity) {
  std::mt19937_64 rng(2002);
  RandomRobotOptions o;
  o.tool_probability = 0;
  for (int r = 0; r < 100; ++r) {
    const moro::Robot flange = random_robot(rng, o);
    const Eigen::Isometry3d tool = random_rigid(rng);
    const moro::Robot robot = with_frames(flange, flange.base(), tool);
    const Eigen::VectorXd q = random_q(robot, rng);
    const double scale = length_scale(robot, q);
    const moro::Frames ff = moro::forward(flange, q), ft = moro::forward(robot, q);
    const moro::Jacobian Jf = moro::jacobian(flange, ff), Jt = moro::jacobian(robot, ft);

    const Eigen::Vector3d offset =
        ff.T_wi(flange.dof()).R * tool.translation();  // R_n t, world axes
    const Eigen::MatrixXd Jv_expected = Jf.topRows<3>() - skew(offset) * Jf.bottomRows<3>();
    EXPECT_LT((Jt.topRows<3>() - Jv_expected).cwiseAbs().maxCoeff(), 1e-12 * scale)
        << "robot " << r;
    // The tool rotates with link n: same angular block.
    EXPECT_LT((Jt.bottomRows<3>() - Jf.bottomRows<3>()).cwiseAbs().maxCoeff(), 1e-15)
        << "robot " << r;

    const auto J_fd =
        fd_jacobian([&](const Eigen::VectorXd& x) { return reference_T_tool(robot, x); }, q);
    EXPECT_LT((Jt - J_fd).cwiseAbs().maxCoeff(), 1e-7 * scale) << "robot " << r;
  }
}

void expect_rejected(const Eigen::Matrix4d& M, const std::string& expected_text) {
  const moro::DHJoint j;
  Eigen::Isometry3d T;
  T.matrix() = M;
  for (const bool as_base : {true, false}) {
    try {
      if (as_base)
        moro::Robot({j}, "", T, Eigen::Isometry3d::Identity());
      else
        moro::Robot({j}, "", Eigen::Isometry3d::Identity(), T);
      ADD_FAILURE() << "accepted " << (as_base ? "base" : "tool") << "\n" << M;
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(as_base ? "base: " : "tool: ", 0), 0u) << what;
      EXPECT_NE(what.find(expected_text), std::string::npos) << what;
    }
  }
}

TEST(BaseTool, NonRigidBaseOrToolIsRejected) {
  Eigen::Matrix4d scaled = Eigen::Matrix4d::Identity();
  scaled.topLeftCorner<3, 3>() *= 1.01;
  expect_rejected(scaled, "expected an orthonormal rotation");

  Eigen::Matrix4d sheared = Eigen::Matrix4d::Identity();
  sheared(0, 1) = 1e-6;
  expect_rejected(sheared, "expected an orthonormal rotation");

  Eigen::Matrix4d mirrored = Eigen::Matrix4d::Identity();
  mirrored(2, 2) = -1;
  expect_rejected(mirrored, "expected a rotation with determinant +1");

  Eigen::Matrix4d projective = Eigen::Matrix4d::Identity();
  projective(3, 0) = 0.5;
  expect_rejected(projective, "expected last row [0, 0, 0, 1]");

  Eigen::Matrix4d not_finite = Eigen::Matrix4d::Identity();
  not_finite(1, 3) = std::nan("");
  expect_rejected(not_finite, "expected finite entries");
}

TEST(BaseTool, RotationWithinToleranceIsAccepted) {
  // Entries rounded to 12 digits, as a file would write them: still rigid within 1e-9.
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  const double c = 0.707106781187;
  T.topLeftCorner<2, 2>() << c, -c, c, c;
  Eigen::Isometry3d iso;
  iso.matrix() = T;
  EXPECT_NO_THROW(moro::Robot({moro::DHJoint{}}, "", iso, iso));
}

}  // namespace

}  // namespace unity_test_base_tool
