// Velocity kinematics: J qd against finite differences of the forward pass, velocity IK against
// the closed forms J^T (J J^T)^-1 v (minimum norm) and J^T (J J^T + lambda^2 I)^-1 v (damped).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "moro/analysis.hpp"
#include "moro/kinematics.hpp"
#include "moro/velocity.hpp"

namespace {
using moro::DHJoint;
using moro::Robot;

DHJoint rev(double a, double alpha, double d) {
  DHJoint j;
  j.a = a;
  j.alpha = alpha;
  j.d = d;
  return j;
}

Robot iiwa() {
  return Robot({rev(0, -M_PI / 2, 0.36), rev(0, M_PI / 2, 0), rev(0, M_PI / 2, 0.42),
                rev(0, -M_PI / 2, 0), rev(0, -M_PI / 2, 0.4), rev(0, M_PI / 2, 0),
                rev(0, 0, 0.126)});
}

Eigen::MatrixXd Jt_of(const Robot& r, const Eigen::VectorXd& q, const moro::Task& t) {
  return moro::task_jacobian(moro::jacobian(r, moro::forward(r, q)), t);
}

TEST(Velocity, TaskVelocityIsTheDerivativeOfTheToolPosition) {
  const Robot r = iiwa();
  const Eigen::VectorXd q = (Eigen::VectorXd(7) << 0.3, -0.4, 0.5, 1.1, -0.2, 0.6, 0.1).finished();
  const Eigen::VectorXd qd = (Eigen::VectorXd(7) << 1, -2, 0.5, 0.3, 0, 1.5, -1).finished();
  const Eigen::VectorXd v = moro::task_velocity(Jt_of(r, q, moro::parse_task("position")), qd);
  const double h = 1e-6;
  const Eigen::Vector3d fd =
      (moro::forward(r, q + h * qd).T_tool().p - moro::forward(r, q - h * qd).T_tool().p) / (2 * h);
  EXPECT_LT((v - fd).norm(), 1e-8);
  EXPECT_THROW(moro::task_velocity(Eigen::MatrixXd::Zero(3, 7), Eigen::VectorXd::Zero(6)),
               std::invalid_argument);
}

TEST(VelocityIk, MinimumNormForRedundantArm) {
  const Robot r = iiwa();
  std::mt19937_64 rng(5);
  for (int k = 0; k < 10; ++k) {
    const Eigen::MatrixXd J = Jt_of(r, moro::random_configuration(r, rng), moro::Task::full());
    const Eigen::VectorXd v = (Eigen::VectorXd(6) << 0.1, -0.2, 0.05, 0.3, 0.1, -0.4).finished();
    const moro::VelocityIk ik = moro::velocity_ik(J, v, {});
    const Eigen::VectorXd closed = J.transpose() * (J * J.transpose()).ldlt().solve(v);
    EXPECT_LT((ik.qd - closed).norm(), 1e-9 * closed.norm());
    EXPECT_LT(ik.residual, 1e-9);
    EXPECT_TRUE(ik.within_tol);
    EXPECT_EQ(ik.rank, 6);
    // Minimum norm: adding a null-space motion only makes it longer, and it is orthogonal to it.
    const moro::NullSpace ns = moro::null_space(J, 6);
    EXPECT_LT(std::abs(ns.basis.col(0).dot(ik.qd)), 1e-12);
  }
}

TEST(VelocityIk, UnreachableDirectionGivesLeastSquares) {
  // Planar 2R stretched along x (q = 0): only vy is reachable; v = (1, 1) leaves residual 1.
  const Robot r({rev(2, 0, 0), rev(3, 0, 0)});
  const Eigen::MatrixXd J = Jt_of(r, Eigen::Vector2d(0, 0), moro::parse_task("vx,vy"));
  const moro::VelocityIk ik = moro::velocity_ik(J, Eigen::Vector2d(1, 1), {});
  EXPECT_EQ(ik.rank, 1);
  EXPECT_NEAR(ik.residual, 1.0, 1e-12);
  EXPECT_FALSE(ik.within_tol);
  EXPECT_NEAR(ik.achieved(1), 1.0, 1e-12);
  // Minimum-norm solution of [2+3, 3] qd = 1 (the vy row): qd = [5, 3] / 34.
  EXPECT_LT((ik.qd - Eigen::Vector2d(5, 3) / 34.0).norm(), 1e-12);
}

TEST(VelocityIk, DampedLeastSquaresClosedForm) {
  const Robot r = iiwa();
  std::mt19937_64 rng(11);
  const Eigen::MatrixXd J =
      Jt_of(r, moro::random_configuration(r, rng), moro::parse_task("position"));
  const Eigen::Vector3d v(0.2, -0.1, 0.3);
  moro::VelocityIkOptions o;
  o.damping = 0.05;
  const moro::VelocityIk ik = moro::velocity_ik(J, v, o);
  const Eigen::VectorXd closed =
      J.transpose() * (J * J.transpose() + 0.0025 * Eigen::Matrix3d::Identity()).ldlt().solve(v);
  EXPECT_LT((ik.qd - closed).norm(), 1e-12 * closed.norm());
  EXPECT_GT(ik.residual, 0.0);
  o.damping = -1;
  EXPECT_THROW(moro::velocity_ik(J, v, o), std::invalid_argument);
}

TEST(VelocityIk, ClippingToJointRateLimits) {
  const Robot r({rev(2, 0, 0), rev(3, 0, 0)});
  const Eigen::MatrixXd J = Jt_of(r, Eigen::Vector2d(0, M_PI / 2), moro::parse_task("vx,vy"));
  // J = [[-3, -3], [2, 0]]: v = (-3, 2) needs qd = (1, 0).
  moro::VelocityIkOptions o;
  o.limits = moro::RateLimits{Eigen::Vector2d(-0.5, -1), Eigen::Vector2d(0.5, 1)};
  const moro::VelocityIk ik = moro::velocity_ik(J, Eigen::Vector2d(-3, 2), o);
  EXPECT_EQ(ik.clipped, std::vector<int>{1});
  EXPECT_NEAR(ik.qd(0), 0.5, 1e-15);
  EXPECT_NEAR(ik.qd(1), 0.0, 1e-12);
  EXPECT_LT((ik.achieved - Eigen::Vector2d(-1.5, 1)).norm(), 1e-12);
  EXPECT_FALSE(ik.within_tol);
  o.limits = moro::RateLimits{Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)};
  EXPECT_THROW(moro::velocity_ik(J, Eigen::Vector2d(-3, 2), o), std::invalid_argument);
}

}  // namespace
