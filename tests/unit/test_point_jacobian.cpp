// Jacobians of points fixed to link k, against finite differences of the point's world position
// base * A_1 ... A_k * p_k and of the rotation of link k.
#include <gtest/gtest.h>

#include "fd_reference.hpp"
#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "random_robot.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_point_jacobian {

namespace {
using namespace moro::test;

TEST(PointJacobian, EqualsFiniteDifferencesOfThePointAndZeroAfterLinkK) {
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int r = 0; r < 150; ++r) {
    const moro::Robot robot = random_robot(rng);
    const int n = robot.dof();
    const int k = std::uniform_int_distribution<int>(1, n)(rng);
    const Eigen::Vector3d p_k(u(rng), u(rng), u(rng));
    const Eigen::VectorXd q = random_q(robot, rng);
    const double scale = length_scale(robot, q) + p_k.norm();
    const moro::Frames f = moro::forward(robot, q);
    const moro::Jacobian J = moro::J_point(robot, f, p_k, k);
    ASSERT_EQ(J.cols(), n);

    // The point as a frame with the orientation of {k}: FD gives v of the point and w of link k.
    auto point_pose = [&](const Eigen::VectorXd& x) {
      Eigen::Matrix4d T = reference_T_wk(robot, x, k);
      T.topRightCorner<3, 1>() += T.topLeftCorner<3, 3>() * p_k;
      return T;
    };
    const auto J_fd = fd_jacobian(point_pose, q);
    EXPECT_LT((J.topRows<3>() - J_fd.topRows<3>()).cwiseAbs().maxCoeff(), 1e-7 * scale)
        << "robot " << r;
    EXPECT_LT((J.bottomRows<3>() - J_fd.bottomRows<3>()).cwiseAbs().maxCoeff(), 1e-7)
        << "robot " << r;
    for (int i = k; i < n; ++i) EXPECT_EQ(J.col(i).cwiseAbs().maxCoeff(), 0.0) << "joint " << i + 1;

    const Eigen::Vector3d p_world = point_pose(q).topRightCorner<3, 1>();
    EXPECT_LT((moro::point_position(f, p_k, k) - p_world).norm(), 1e-13 * scale);
  }
}

TEST(PointJacobian, OriginOfLastFrameIsTheToolJacobianWithoutTool) {
  std::mt19937_64 rng(31);
  RandomRobotOptions o;
  o.tool_probability = 0;
  for (int r = 0; r < 50; ++r) {
    const moro::Robot robot = random_robot(rng, o);
    const Eigen::VectorXd q = random_q(robot, rng);
    const moro::Frames f = moro::forward(robot, q);
    const moro::Jacobian J_tool = moro::jacobian(robot, f);
    const moro::Jacobian J_n = moro::J_point(robot, f, Eigen::Vector3d::Zero(), robot.dof());
    EXPECT_LT((J_tool - J_n).cwiseAbs().maxCoeff(), 1e-15) << "robot " << r;
  }
}

TEST(PointJacobian, CentreOfMassJacobiansAreBlocksOfJPointAtCom) {
  std::mt19937_64 rng(8);
  for (int r = 0; r < 50; ++r) {
    const moro::Robot robot = random_robot(rng);
    const Eigen::VectorXd q = random_q(robot, rng);
    const moro::Frames f = moro::forward(robot, q);
    for (int k = 1; k <= robot.dof(); ++k) {
      const moro::Jacobian J = moro::J_point(robot, f, *robot.joint(k).com, k);
      EXPECT_EQ(moro::J_cm(robot, f, k), J);
      EXPECT_EQ(moro::Jv_cm(robot, f, k), J.topRows<3>());
      EXPECT_EQ(moro::Jw_cm(robot, f, k), J.bottomRows<3>());
      const moro::Target t = moro::Target::com_of(robot, k);
      moro::Jacobian J_t;
      moro::jacobian(robot, f, t, J_t);
      EXPECT_EQ(J_t, J);
      EXPECT_EQ(moro::target_position(f, t), moro::point_position(f, *robot.joint(k).com, k));
    }
  }
}

void expect_invalid(const std::function<void()>& fn, const std::string& expected_text) {
  try {
    fn();
    ADD_FAILURE() << "no exception, expected one saying: " << expected_text;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(expected_text), std::string::npos) << e.what();
  }
}

TEST(PointJacobian, InvalidLinkIsRejectedWithExpectedGot) {
  std::mt19937_64 rng(3);
  const moro::Robot robot = random_robot(rng, {4, 4});
  const moro::Frames f = moro::forward(robot, Eigen::VectorXd::Zero(4));
  const Eigen::Vector3d p(0.1, 0.2, 0.3);
  for (int k : {0, 5, -1}) {
    const std::string msg = "expected a link in 1..4, got " + std::to_string(k);
    expect_invalid([&] { moro::J_point(robot, f, p, k); }, msg);
    expect_invalid([&] { moro::J_cm(robot, f, k); }, msg);
    expect_invalid([&] { moro::Jv_cm(robot, f, k); }, msg);
    expect_invalid([&] { moro::Jw_cm(robot, f, k); }, msg);
    expect_invalid([&] { moro::Target::com_of(robot, k); }, msg);
  }
}

TEST(PointJacobian, MissingCentreOfMassIsRejected) {
  std::mt19937_64 rng(3);
  RandomRobotOptions o{3, 3};
  o.with_com = false;
  const moro::Robot robot = random_robot(rng, o);
  const moro::Frames f = moro::forward(robot, Eigen::VectorXd::Zero(3));
  const std::string msg = "expected a centre of mass (com) for link 2";
  expect_invalid([&] { moro::J_cm(robot, f, 2); }, msg);
  expect_invalid([&] { moro::Jv_cm(robot, f, 2); }, msg);
  expect_invalid([&] { moro::Jw_cm(robot, f, 2); }, msg);
  expect_invalid([&] { moro::Target::com_of(robot, 2); }, msg);
}

}  // namespace

}  // namespace unity_test_point_jacobian
