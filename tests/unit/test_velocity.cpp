// Velocity kinematics: J qd against finite differences of the forward pass, velocity IK against
// the closed forms J^T (J J^T)^-1 v (minimum norm) and J^T (J J^T + lambda^2 I)^-1 v (damped).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "moro/analysis.hpp"
#include "moro/kinematics.hpp"
#include "moro/velocity.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_velocity {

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

// Hostile magnitudes. The matrices are small and written by hand; every expectation is derived
// on paper, not printed by the code.
Eigen::MatrixXd mat2(double a, double b, double c, double d) {
  return (Eigen::MatrixXd(2, 2) << a, b, c, d).finished();
}

bool no_nan(const moro::VelocityIk& ik) {
  return !ik.qd.hasNaN() && !ik.achieved.hasNaN() && !std::isnan(ik.residual);
}

TEST(VelocityIkNumerics, TinyDampingIsThePseudoInverse) {
  // J = [[-3, -3], [2, 0]], det = 6, J^-1 = [[0, 1/2], [-1/3, -1/2]]: J^-1 (1, 1) = (1/2, -5/6).
  // With lambda = 1e-300, lambda^2 / sigma^2 ~ 1e-600: DLS equals J^+ v up to round-off.
  moro::VelocityIkOptions o;
  o.damping = 1e-300;
  const moro::VelocityIk ik = moro::velocity_ik(mat2(-3, -3, 2, 0), Eigen::Vector2d(1, 1), o);
  EXPECT_NEAR(ik.qd(0), 0.5, 1e-15);
  EXPECT_NEAR(ik.qd(1), -5.0 / 6.0, 1e-15);
  EXPECT_LT(ik.residual, 1e-15);
  // Wide 1 x 2: J = [5, 3], J^+ = J^T / 34, so J^+ 1 = (5, 3) / 34 (the minimum-norm solution).
  const Eigen::MatrixXd wide = (Eigen::MatrixXd(1, 2) << 5, 3).finished();
  const moro::VelocityIk w = moro::velocity_ik(wide, Eigen::VectorXd::Ones(1), o);
  EXPECT_LT((w.qd - Eigen::Vector2d(5, 3) / 34.0).norm(), 1e-16);
  // A singular value exactly 0 (J = diag(1, 0)): its gain is 0 (not 0/0), as in J^+ = diag(1, 0).
  for (double lambda :
       {1e-300, std::numeric_limits<double>::min(), std::numeric_limits<double>::denorm_min()}) {
    o.damping = lambda;
    const moro::VelocityIk z = moro::velocity_ik(mat2(1, 0, 0, 0), Eigen::Vector2d(1, 1), o);
    EXPECT_EQ(z.qd(0), 1.0) << lambda;
    EXPECT_EQ(z.qd(1), 0.0) << lambda;
    EXPECT_EQ(z.residual, 1.0) << lambda;
  }
  // Tall 3 x 2, J = [[1, 0], [0, 2], [0, 0]]: J^+ (1, 1, 1) = (1, 1/2), residual 1 (the vz row).
  const Eigen::MatrixXd tall = (Eigen::MatrixXd(3, 2) << 1, 0, 0, 2, 0, 0).finished();
  o.damping = 1e-300;
  const moro::VelocityIk t = moro::velocity_ik(tall, Eigen::Vector3d(1, 1, 1), o);
  EXPECT_NEAR(t.qd(0), 1.0, 1e-15);
  EXPECT_NEAR(t.qd(1), 0.5, 1e-15);
  EXPECT_NEAR(t.residual, 1.0, 1e-15);
}

TEST(VelocityIkNumerics, HugeDampingIsJTransposeOverLambdaSquared) {
  // For lambda >> sigma, (J^T J + lambda^2 I)^-1 J^T v = J^T v / lambda^2 (1 +
  // O(sigma^2/lambda^2)). J = [[-3, -3], [2, 0]] (sigma^2 <= 22), v = (1, 1) * 1e300: J^T v = (-1,
  // -3) * 1e300.
  moro::VelocityIkOptions o;
  const Eigen::MatrixXd J = mat2(-3, -3, 2, 0);
  const Eigen::Vector2d big(1e300, 1e300);
  o.damping = 1e300;  // lambda^2 = 1e600 overflows if formed: qd = (-1, -3) * 1e-300
  moro::VelocityIk ik = moro::velocity_ik(J, big, o);
  EXPECT_NEAR(ik.qd(0) / -1e-300, 1.0, 1e-14);
  EXPECT_NEAR(ik.qd(1) / -3e-300, 1.0, 1e-14);
  // achieved = J qd = (12, -2) * 1e-300, negligible against v: residual = |v| = sqrt(2) 1e300.
  EXPECT_NEAR(ik.achieved(0) / 12e-300, 1.0, 1e-14);
  EXPECT_NEAR(ik.achieved(1) / -2e-300, 1.0, 1e-14);
  EXPECT_NEAR(ik.residual / (std::sqrt(2.0) * 1e300), 1.0, 1e-15);
  o.damping = 1e200;  // qd = (-1, -3) * 1e-100
  ik = moro::velocity_ik(J, big, o);
  EXPECT_NEAR(ik.qd(0) / -1e-100, 1.0, 1e-14);
  EXPECT_NEAR(ik.qd(1) / -3e-100, 1.0, 1e-14);
  // v = (1, 1), lambda = 1e300: the exact qd = (-1, -3) * 1e-600 is below the smallest subnormal
  // (4.9e-324), so the correctly rounded result is exactly 0, and the residual |v| = sqrt(2).
  o.damping = 1e300;
  ik = moro::velocity_ik(J, Eigen::Vector2d(1, 1), o);
  EXPECT_EQ(ik.qd, Eigen::Vector2d::Zero());
  EXPECT_EQ(ik.achieved, Eigen::Vector2d::Zero());
  EXPECT_NEAR(ik.residual, std::sqrt(2.0), 1e-15);
  // The largest finite lambda still gives a finite 0, not 0 * inf.
  o.damping = std::numeric_limits<double>::max();
  ik = moro::velocity_ik(J, big, o);
  EXPECT_TRUE(ik.qd.allFinite());
  EXPECT_NEAR(ik.residual / (std::sqrt(2.0) * 1e300), 1.0, 1e-15);
}

TEST(VelocityIkNumerics, HugeTaskVelocitiesGiveFiniteResults) {
  const Eigen::Vector2d big(1e300, 1e300);
  for (const bool damped : {false, true}) {
    moro::VelocityIkOptions o;
    if (damped) o.damping = 1e-3;
    // Identity: qd = v (damped: v / (1 + 1e-6)), residual 0 (damped: 1e-6/(1+1e-6) |v|).
    moro::VelocityIk ik = moro::velocity_ik(Eigen::MatrixXd::Identity(2, 2), big, o);
    const double g = damped ? 1.0 / (1.0 + 1e-6) : 1.0;
    EXPECT_NEAR(ik.qd(0) / 1e300, g, 1e-15);
    EXPECT_NEAR(ik.qd(1) / 1e300, g, 1e-15);
    EXPECT_NEAR(ik.residual / 1e300, std::sqrt(2.0) * (1 - g), 1e-15);
    // J = diag(1, 0): the vy row is unreachable, qd = (g 1e300, 0), residual ~ 1e300 (its
    // square, 1e600, is not representable; the norm is).
    ik = moro::velocity_ik(mat2(1, 0, 0, 0), big, o);
    EXPECT_NEAR(ik.qd(0) / 1e300, g, 1e-15);
    EXPECT_EQ(ik.qd(1), 0.0);
    EXPECT_NEAR(ik.residual / 1e300, std::sqrt(1 + (1 - g) * (1 - g)), 1e-15);
    EXPECT_TRUE(no_nan(ik));
  }
  // Near the top of the range: J = [[1, 1], [-1, 1]] (sqrt(2) times a rotation), v = (1e308,
  // 1e308): J^-1 = [[1, -1], [1, 1]] / 2 gives qd = (0, 1e308), exactly reachable.
  const moro::VelocityIk top =
      moro::velocity_ik(mat2(1, 1, -1, 1), Eigen::Vector2d(1e308, 1e308), {});
  EXPECT_NEAR(top.qd(0) / 1e308, 0.0, 1e-15);
  EXPECT_NEAR(top.qd(1) / 1e308, 1.0, 1e-15);
  EXPECT_TRUE(top.achieved.allFinite());
  EXPECT_LT(top.residual / 1e308, 1e-15);
  // Tiny v on a tiny Jacobian: J = 1e-300 I, v = (1e-300, 2e-300): qd = (1, 2).
  const moro::VelocityIk tiny = moro::velocity_ik(1e-300 * Eigen::MatrixXd::Identity(2, 2),
                                                  Eigen::Vector2d(1e-300, 2e-300), {});
  EXPECT_NEAR(tiny.qd(0), 1.0, 1e-15);
  EXPECT_NEAR(tiny.qd(1), 2.0, 1e-15);
}

TEST(VelocityIkNumerics, NoNanForAnyFiniteInput) {
  const double dmax = std::numeric_limits<double>::max();
  const double dmin = std::numeric_limits<double>::denorm_min();
  const std::vector<Eigen::MatrixXd> Js = {mat2(-3, -3, 2, 0),  mat2(1, 0, 0, 0),
                                           mat2(0, 0, 0, 0),    mat2(1e-300, 0, 0, 1e300),
                                           mat2(dmin, 0, 0, 1), mat2(1e154, 1e154, 0, 1e-154)};
  for (const Eigen::MatrixXd& J : Js)
    for (double vs : {0.0, dmin, 1e-300, 1.0, 1e300, dmax / 4})
      for (double lambda : {0.0, dmin, 1e-300, 1e-8, 1.0, 1e300, dmax}) {
        moro::VelocityIkOptions o;
        if (lambda > 0) o.damping = lambda;
        const moro::VelocityIk ik = moro::velocity_ik(J, Eigen::Vector2d(vs, -vs), o);
        EXPECT_TRUE(no_nan(ik)) << J << "\nv " << vs << " lambda " << lambda;
        // With damping, |qd| <= |v| / (2 lambda): finite whenever that bound is.
        if (lambda > 0 && std::isfinite(vs / (2 * lambda))) {
          EXPECT_TRUE(ik.qd.allFinite()) << J << "\nv " << vs << " lambda " << lambda;
        }
      }
}

TEST(VelocityIk, GivenRankReplacesTheCount) {
  // J = diag(1, 1e-12), v = (1, 1). Counted (tolerance 2 eps): rank 2, qd = (1, 1e12).
  const Eigen::MatrixXd J = mat2(1, 0, 0, 1e-12);
  const Eigen::Vector2d v(1, 1);
  moro::VelocityIkOptions o;
  moro::VelocityIk ik = moro::velocity_ik(J, v, o);
  EXPECT_EQ(ik.rank, 2);
  EXPECT_NEAR(ik.qd(1), 1e12, 1e-3);
  // Given rank 1: J^+ keeps sigma = 1 only, qd = (1, 0), residual 1, even though the tolerance
  // (here sv_tol = 1e-20) would count both.
  o.rank = 1;
  o.sv_tol = 1e-20;
  ik = moro::velocity_ik(J, v, o);
  EXPECT_EQ(ik.rank, 1);
  EXPECT_EQ(ik.qd, Eigen::Vector2d(1, 0));
  EXPECT_NEAR(ik.residual, 1.0, 1e-15);
  EXPECT_FALSE(ik.within_tol);
  EXPECT_EQ(ik.tolerance, 1e-20);
  // Given rank 2 against sv_tol = 1 and rank_max = 1, which would count 1: both sigmas used.
  o.rank = 2;
  o.sv_tol = 1.0;
  o.rank_max = 1;
  ik = moro::velocity_ik(J, v, o);
  EXPECT_EQ(ik.rank, 2);
  EXPECT_NEAR(ik.qd(0), 1.0, 1e-15);
  EXPECT_NEAR(ik.qd(1), 1e12, 1e-3);
  // Rank 0: qd = 0, achieved 0, residual |v|.
  o.rank = 0;
  ik = moro::velocity_ik(J, v, o);
  EXPECT_EQ(ik.qd, Eigen::Vector2d::Zero());
  EXPECT_NEAR(ik.residual, std::sqrt(2.0), 1e-15);
  // A given rank that reaches a sigma of exactly 0 (J = diag(1, 0)) does not divide by it.
  o.rank = 2;
  ik = moro::velocity_ik(mat2(1, 0, 0, 0), v, o);
  EXPECT_EQ(ik.qd, Eigen::Vector2d(1, 0));
  // With damping the rank is only reported; qd is DLS: diag(1, 1e-12), lambda = 1 gives gains
  // 1/2 and 1e-12 / (1 + 1e-24).
  o = {};
  o.rank = 1;
  o.damping = 1.0;
  ik = moro::velocity_ik(J, v, o);
  EXPECT_EQ(ik.rank, 1);
  EXPECT_NEAR(ik.qd(0), 0.5, 1e-16);
  EXPECT_NEAR(ik.qd(1), 1e-12, 1e-28);
  // Out of range: below 0 or above min(m, n) = 2.
  o.rank = -1;
  EXPECT_THROW(moro::velocity_ik(J, v, o), std::invalid_argument);
  o.rank = 3;
  EXPECT_THROW(moro::velocity_ik(J, v, o), std::invalid_argument);
}

}  // namespace

}  // namespace unity_test_velocity
