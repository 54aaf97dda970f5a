// Closed-form checks: values derived by hand from the DH geometry, not from the code.
#include <gtest/gtest.h>

#include <cmath>

#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_closed_forms {

namespace {
using moro::DHJoint;
using moro::JointType;

moro::Robot planar_2r(double a1, double a2) {
  DHJoint j1, j2;
  j1.a = a1;
  j2.a = a2;
  return moro::Robot({j1, j2}, "2r");
}

TEST(ClosedForm, Planar2RPositionAndJacobian) {
  const double a1 = 2, a2 = 3;
  const moro::Robot robot = planar_2r(a1, a2);
  for (double q1 : {-2.0, -0.3, 0.0, 0.7, 2.5})
    for (double q2 : {-1.5, 0.0, 0.4, M_PI / 2, 3.0}) {
      const Eigen::Vector2d q(q1, q2);
      const auto f = moro::forward(robot, q);
      EXPECT_NEAR(f.T_tool().p.x(), a1 * std::cos(q1) + a2 * std::cos(q1 + q2), 1e-14);
      EXPECT_NEAR(f.T_tool().p.y(), a1 * std::sin(q1) + a2 * std::sin(q1 + q2), 1e-14);
      const moro::Jacobian J = moro::jacobian(robot, f);
      Eigen::Matrix2d Jv_expected;
      Jv_expected << -a1 * std::sin(q1) - a2 * std::sin(q1 + q2), -a2 * std::sin(q1 + q2),
          a1 * std::cos(q1) + a2 * std::cos(q1 + q2), a2 * std::cos(q1 + q2);
      EXPECT_LT((J.block(0, 0, 2, 2) - Jv_expected).cwiseAbs().maxCoeff(), 1e-14);
      EXPECT_NEAR(J.block(0, 0, 2, 2).determinant(), a1 * a2 * std::sin(q2), 1e-13);
      // Planar: no vz, wx, wy; wz = q1' + q2'.
      EXPECT_EQ(J.row(2).cwiseAbs().maxCoeff(), 0.0);
      EXPECT_EQ(J.row(3).cwiseAbs().maxCoeff(), 0.0);
      EXPECT_EQ(J.row(4).cwiseAbs().maxCoeff(), 0.0);
      EXPECT_DOUBLE_EQ(J(5, 0), 1.0);
      EXPECT_DOUBLE_EQ(J(5, 1), 1.0);
    }
}

}  // namespace

}  // namespace unity_test_closed_forms
