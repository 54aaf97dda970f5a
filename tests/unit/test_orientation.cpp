// Orientation representations and the analytical Jacobian: φ(R) reproduces R (also at the
// representation singularities), E(φ) against its textbook columns and against vee(Ṙ Rᵀ) = E φ̇
// by differentiating R(φ(t)) numerically, and J_A against central differences of φ(q(t)).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "moro/orientation.hpp"
#include "unit/fd_reference.hpp"
#include "unit/random_robot.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_orientation {

namespace {

using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using moro::Orientation;

constexpr Orientation kAll[3] = {Orientation::Rpy, Orientation::Zyz, Orientation::Exp};

Matrix3d rot(double t, const Vector3d& axis) {
  return AngleAxisd(t, axis).toRotationMatrix();
}
Matrix3d rx(double t) {
  return rot(t, Vector3d::UnitX());
}
Matrix3d ry(double t) {
  return rot(t, Vector3d::UnitY());
}
Matrix3d rz(double t) {
  return rot(t, Vector3d::UnitZ());
}

// R(φ) as the definitions in docs/conventions.md write it, independently of the library.
Matrix3d reference_R(const Vector3d& phi, Orientation o) {
  switch (o) {
    case Orientation::Rpy:
      return rz(phi(2)) * ry(phi(1)) * rx(phi(0));
    case Orientation::Zyz:
      return rz(phi(0)) * ry(phi(1)) * rz(phi(2));
    case Orientation::Exp:
      break;
  }
  return phi.norm() == 0 ? Matrix3d::Identity() : rot(phi.norm(), phi.normalized());
}

Matrix3d random_rotation(std::mt19937_64& rng) {
  return moro::test::random_rigid(rng).linear();
}

double max_abs(const Eigen::MatrixXd& M) {
  return M.cwiseAbs().maxCoeff();
}

void expect_round_trip(const Matrix3d& R, Orientation o, const char* what) {
  const Vector3d phi = moro::orientation_angles(R, o);
  EXPECT_LT(max_abs(reference_R(phi, o) - R), 1e-14)
      << moro::orientation_name(o) << " " << what << ": phi = " << phi.transpose();
  EXPECT_LT(max_abs(moro::orientation_matrix(phi, o) - R), 1e-14) << moro::orientation_name(o);
  switch (o) {
    case Orientation::Rpy:
      EXPECT_LE(std::abs(phi(1)), M_PI / 2 + 1e-15);
      break;
    case Orientation::Zyz:
      EXPECT_GE(phi(1), 0.0);
      EXPECT_LE(phi(1), M_PI);
      break;
    case Orientation::Exp:
      EXPECT_LE(phi.norm(), M_PI + 1e-15);
      break;
  }
}

TEST(Orientation, NamesRoundTrip) {
  for (Orientation o : kAll) EXPECT_EQ(moro::parse_orientation(moro::orientation_name(o)), o);
  EXPECT_THROW(moro::parse_orientation("xyz"), std::invalid_argument);
}

TEST(Orientation, AnglesReproduceRandomRotations) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 200; ++i) {
    const Matrix3d R = random_rotation(rng);
    for (Orientation o : kAll) expect_round_trip(R, o, "random");
  }
}

TEST(Orientation, AnglesReproduceRotationsAtTheRepresentationSingularities) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  for (int i = 0; i < 20; ++i) {
    const double a = u(rng), b = u(rng);
    for (double s : {1.0, -1.0}) {
      // rpy: pitch ±π/2 (with cos(π/2) = 6e-17 and, below, exactly 0).
      const Matrix3d R = rz(a) * ry(s * M_PI / 2) * rx(b);
      expect_round_trip(R, Orientation::Rpy, "pitch +-pi/2");
      EXPECT_TRUE(moro::representation_singular(moro::orientation_angles(R, Orientation::Rpy),
                                                Orientation::Rpy));
      Matrix3d exact = R;
      exact(0, 0) = exact(1, 0) = exact(2, 1) = exact(2, 2) = 0;
      exact(2, 0) = -s;
      const Vector3d phi = moro::orientation_angles(exact, Orientation::Rpy);
      EXPECT_EQ(phi(2), 0.0) << "yaw = 0 at an exact gimbal lock";
      EXPECT_EQ(phi(1), s * M_PI / 2);
      expect_round_trip(exact, Orientation::Rpy, "exact pitch +-pi/2");
    }
    for (double beta : {0.0, M_PI}) {  // zyz: the two z rotations align
      const Matrix3d R = rz(a) * ry(beta) * rz(b);
      expect_round_trip(R, Orientation::Zyz, "phi2 = 0 or pi");
      const Vector3d phi = moro::orientation_angles(R, Orientation::Zyz);
      EXPECT_TRUE(moro::representation_singular(phi, Orientation::Zyz));
      EXPECT_EQ(phi(0), 0.0);
    }
    // exp: θ = π (φ and -φ both valid), just below it and near 0.
    const Vector3d axis = random_rotation(rng).col(0);
    for (double t : {M_PI, M_PI - 1e-9, M_PI - 1e-4, 1e-3, 1e-9, 1e-300, 0.0}) {
      const Matrix3d R = rot(t, axis);
      expect_round_trip(R, Orientation::Exp, "theta near 0 or pi");
      const Vector3d phi = moro::orientation_angles(R, Orientation::Exp);
      EXPECT_NEAR(phi.norm(), t, 1e-15 + 1e-12 * t);
      EXPECT_FALSE(moro::representation_singular(phi, Orientation::Exp));
    }
  }
  EXPECT_TRUE(moro::representation_singular(Vector3d(0, 2 * M_PI, 0), Orientation::Exp));
  EXPECT_FALSE(moro::representation_singular(Vector3d(0, 0.5, 0), Orientation::Rpy));
}

// E's columns as the textbook writes them (docs/conventions.md).
Matrix3d textbook_E(const Vector3d& phi, Orientation o) {
  Matrix3d E;
  if (o == Orientation::Rpy) {
    E << rz(phi(2)) * ry(phi(1)) * Vector3d::UnitX(), rz(phi(2)) * Vector3d::UnitY(),
        Vector3d::UnitZ();
  } else if (o == Orientation::Zyz) {
    E << Vector3d::UnitZ(), rz(phi(0)) * Vector3d::UnitY(),
        rz(phi(0)) * ry(phi(1)) * Vector3d::UnitZ();
  } else {
    const double t = phi.norm();
    Matrix3d S;
    S << 0, -phi.z(), phi.y(), phi.z(), 0, -phi.x(), -phi.y(), phi.x(), 0;
    E = Matrix3d::Identity() + (1 - std::cos(t)) / (t * t) * S +
        (t - std::sin(t)) / (t * t * t) * S * S;
  }
  return E;
}

TEST(Orientation, RateMatrixIsTheTextbookOneAndMapsPhiRatesToOmega) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  std::normal_distribution<double> g(0, 1);
  for (int i = 0; i < 50; ++i) {
    for (Orientation o : kAll) {
      Vector3d phi = moro::orientation_angles(random_rotation(rng), o);
      if (o == Orientation::Exp && i % 5 == 0) phi *= std::pow(10.0, -1 - i / 10);  // series
      const Matrix3d E = moro::orientation_rate_matrix(phi, o);
      if (!(o == Orientation::Exp && phi.norm() < 1e-2)) {  // textbook form loses digits there
        EXPECT_LT(max_abs(E - textbook_E(phi, o)), 1e-12) << moro::orientation_name(o);
      }
      // vee(Ṙ Rᵀ) = E φ̇ along φ(t) = φ + t φ̇, Ṙ by central differences of R(φ(t)).
      const Vector3d rate(g(rng), g(rng), g(rng));
      const double h = 1e-6;
      const Matrix3d dR =
          (reference_R(phi + h * rate, o) - reference_R(phi - h * rate, o)) / (2 * h);
      const Vector3d omega = moro::test::vee(dR * reference_R(phi, o).transpose());
      EXPECT_LT((omega - E * rate).norm(), 1e-8 * (1 + rate.norm()))
          << moro::orientation_name(o) << " phi = " << phi.transpose();
    }
  }
}

// Central difference of φ along q + t q̇, angle components unwrapped (rpy, zyz).
Vector3d fd_phi_rate(const moro::Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                     Orientation o, double h) {
  auto phi = [&](double t) {
    const Eigen::Matrix4d T = moro::test::reference_T_tool(robot, q + t * qd);
    return moro::orientation_angles(T.topLeftCorner<3, 3>(), o);
  };
  Vector3d d = phi(h) - phi(-h);
  if (o != Orientation::Exp)
    for (int k = 0; k < 3; ++k) d(k) = std::remainder(d(k), 2 * M_PI);
  return d / (2 * h);
}

TEST(Orientation, AnalyticalJacobianMatchesFiniteDifferencesOfPhi) {
  std::mt19937_64 rng(14);
  std::normal_distribution<double> g(0, 1);
  int compared[3] = {0, 0, 0};
  for (int r = 0; r < 10; ++r) {
    moro::test::RandomRobotOptions opt;
    opt.max_joints = 7;
    const moro::Robot robot = moro::test::random_robot(rng, opt);
    for (int s = 0; s < 4; ++s) {
      const Eigen::VectorXd q = moro::test::random_q(robot, rng);
      Eigen::VectorXd qd(robot.dof());
      for (int i = 0; i < robot.dof(); ++i) qd(i) = g(rng);
      const moro::Frames f = moro::forward(robot, q);
      const moro::Jacobian J = moro::jacobian(robot, f);
      for (int k = 0; k < 3; ++k) {
        const Orientation o = kAll[k];
        const moro::AnalyticalJacobian a = moro::analytical_jacobian(J, f.T_tool().R, o);
        EXPECT_EQ(a.representation_singular, moro::representation_singular(a.phi, o));
        // Away from the representation singularities (and from θ = π, where exp's φ flips).
        const double margin = o == Orientation::Rpy   ? std::abs(std::cos(a.phi(1)))
                              : o == Orientation::Zyz ? std::abs(std::sin(a.phi(1)))
                                                      : M_PI - a.phi.norm();
        if (margin < 0.05) continue;
        ASSERT_FALSE(a.representation_singular);
        ASSERT_EQ(a.J_A.cols(), robot.dof());
        const double h = 1e-6 / (1 + qd.norm());
        const Vector3d fd = fd_phi_rate(robot, q, qd, o, h);
        const Vector3d got = a.J_A.bottomRows<3>() * qd;
        EXPECT_LT((got - fd).norm(), 1e-6 * (1 + got.norm()))
            << moro::orientation_name(o) << " robot " << r << " sample " << s;
        EXPECT_EQ(a.J_A.topRows<3>(), J.topRows<3>());
        ++compared[k];
      }
    }
  }
  for (int k = 0; k < 3; ++k) EXPECT_GE(compared[k], 25) << moro::orientation_name(kAll[k]);
}

TEST(Orientation, GimbalLockIsARepresentationSingularityWithoutJA) {
  // One revolute joint about z0 with the tool's x axis along -z: R = Rz(q) Ry(π/2), pitch π/2.
  moro::DHJoint j;
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.linear() = ry(M_PI / 2);
  const moro::Robot robot({j}, "lock", Eigen::Isometry3d::Identity(), tool);
  const moro::Frames f = moro::forward(robot, Eigen::VectorXd::Constant(1, 0.3));
  const moro::AnalyticalJacobian a =
      moro::analytical_jacobian(moro::jacobian(robot, f), f.T_tool().R, Orientation::Rpy);
  EXPECT_TRUE(a.representation_singular);
  EXPECT_EQ(a.J_A.cols(), 0);
  EXPECT_NEAR(a.phi(1), M_PI / 2, 1e-12);
}

}  // namespace

}  // namespace unity_test_orientation
