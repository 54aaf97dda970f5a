// The forward pass against a plain product of 4x4 DH matrices, and the geometric Jacobian against
// central finite differences of that product, over seeded random robots.
#include <gtest/gtest.h>

#include "fd_reference.hpp"
#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "random_robot.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_finite_differences {

namespace {
using namespace moro::test;

constexpr int kRobots = 200;

TEST(FiniteDifferences, ForwardPassEqualsProductOfDHMatrices) {
  std::mt19937_64 rng(20240601);
  for (int r = 0; r < kRobots; ++r) {
    const moro::Robot robot = random_robot(rng);
    const Eigen::VectorXd q = random_q(robot, rng);
    const double scale = length_scale(robot, q);
    const moro::Frames f = moro::forward(robot, q);
    for (int k = 0; k <= robot.dof(); ++k) {
      const Eigen::Matrix4d T = reference_T_wk(robot, q, k);
      const moro::Pose& P = f.T_wi(k);
      EXPECT_LT((P.R - T.topLeftCorner<3, 3>()).cwiseAbs().maxCoeff(), 1e-13)
          << "robot " << r << " frame " << k;
      EXPECT_LT((P.p - T.topRightCorner<3, 1>()).cwiseAbs().maxCoeff(), 1e-13 * scale)
          << "robot " << r << " frame " << k;
      EXPECT_EQ(f.z(k), P.R.col(2));
      EXPECT_EQ(f.r_o(k), P.p);
    }
    for (int i = 1; i <= robot.dof(); ++i) {
      const Eigen::Matrix4d A = reference_A(robot, i, q(i - 1));
      EXPECT_LT((moro::dh_transform(robot, i, q(i - 1)) - A).cwiseAbs().maxCoeff(), 1e-14 * scale)
          << "robot " << r << " row " << i;
    }
    const Eigen::Matrix4d T_tool = reference_T_tool(robot, q);
    EXPECT_LT((f.T_tool().matrix() - T_tool).cwiseAbs().maxCoeff(), 1e-13 * scale) << "robot " << r;
  }
}

TEST(FiniteDifferences, JacobianEqualsCentralDifferencesOfToolPose) {
  std::mt19937_64 rng(777);
  int with_base = 0, with_tool = 0, prismatic = 0;
  for (int r = 0; r < kRobots; ++r) {
    const moro::Robot robot = random_robot(rng);
    with_base += robot.has_base();
    with_tool += robot.has_tool();
    for (int i = 1; i <= robot.dof(); ++i) prismatic += !robot.is_revolute(i);
    const Eigen::VectorXd q = random_q(robot, rng);
    const double scale = length_scale(robot, q);
    const moro::Jacobian J = moro::jacobian(robot, moro::forward(robot, q));
    ASSERT_EQ(J.cols(), robot.dof());
    const auto J_fd =
        fd_jacobian([&](const Eigen::VectorXd& x) { return reference_T_tool(robot, x); }, q);
    EXPECT_LT((J.topRows<3>() - J_fd.topRows<3>()).cwiseAbs().maxCoeff(), 1e-7 * scale)
        << "robot " << r;
    EXPECT_LT((J.bottomRows<3>() - J_fd.bottomRows<3>()).cwiseAbs().maxCoeff(), 1e-7)
        << "robot " << r;
  }
  // The sample really mixes the cases the test is about.
  EXPECT_GT(with_base, kRobots / 4);
  EXPECT_GT(with_tool, kRobots / 4);
  EXPECT_GT(prismatic, kRobots / 4);
}

TEST(FiniteDifferences, PrismaticColumnsAreAxesAndRotateNothing) {
  std::mt19937_64 rng(99);
  for (int r = 0; r < 50; ++r) {
    const moro::Robot robot = random_robot(rng);
    const Eigen::VectorXd q = random_q(robot, rng);
    const moro::Jacobian J = moro::jacobian(robot, moro::forward(robot, q));
    for (int i = 1; i <= robot.dof(); ++i) {
      if (robot.is_revolute(i)) continue;
      // Joint i slides along z_{i-1} of the reference chain.
      const Eigen::Vector3d z = reference_T_wk(robot, q, i - 1).block<3, 1>(0, 2);
      EXPECT_LT((J.col(i - 1).head<3>() - z).norm(), 1e-13);
      EXPECT_EQ(J.col(i - 1).tail<3>().norm(), 0.0);
    }
  }
}

TEST(FiniteDifferences, WrongConfigurationSizeIsRejected) {
  std::mt19937_64 rng(5);
  const moro::Robot robot = random_robot(rng, {3, 3});
  try {
    moro::forward(robot, Eigen::VectorXd::Zero(4));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "expected 3 joint values, got 4");
  }
}

}  // namespace

}  // namespace unity_test_finite_differences
