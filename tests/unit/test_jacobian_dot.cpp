// Jdot (moro/jacobian_dot.hpp) against two independent references: Orocos KDL's
// ChainJntToJacDotSolver on its own chain of DH frames, and central differences of moro's
// Jacobian along q(t) = q + t qd in each frame; Jdot qd against the second difference of the
// target's position. Random DH robots with prismatic joints, base and tool.
//
// KDL's representations (reference frame, reference point) against moro's JacobianFrame:
//   HYBRID    (base axes, end-effector point)       = World:   [v of the target; w], world axes
//   BODYFIXED (end-effector axes, end-effector point) = Local:  [R^T v; R^T w]
//   INERTIAL  (base axes, base origin)              = Spatial: [v + p x w; w]
// where KDL's base is the chain root (our world: the chain starts with the robot's base as a
// fixed segment) and its end-effector the chain tip (our tool frame, or the point with the axes
// of frame {k}, as target_rotation has it).
#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/jntarrayvel.hpp>
#include <random>

#include "kdl_chain.hpp"
#include "moro/frames.hpp"
#include "moro/jacobian.hpp"
#include "moro/jacobian_dot.hpp"
#include "moro/kinematics.hpp"
#include "random_robot.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_jacobian_dot {

namespace {
using moro::JacobianFrame;
using moro::Robot;
using moro::Target;

using moro::test::kdl_chain;
using moro::test::kdl_representation;
using moro::test::to_kdl;

// KDL's Jdot of the target, 6 x n (zero columns after the target's link).
Eigen::MatrixXd kdl_jdot(const Robot& r, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                         const Target& t, JacobianFrame frame) {
  const int k = t.is_tool ? r.dof() : t.link;
  const KDL::Frame tip =
      t.is_tool ? to_kdl(r.tool()) : KDL::Frame(KDL::Vector(t.point.x(), t.point.y(), t.point.z()));
  const KDL::Chain chain = kdl_chain(r, k, tip);
  KDL::ChainJntToJacDotSolver solver(chain);
  solver.setRepresentation(kdl_representation(frame));
  KDL::JntArrayVel qv(static_cast<unsigned>(k));
  for (int i = 0; i < k; ++i) {
    qv.q(static_cast<unsigned>(i)) = q(i);
    qv.qdot(static_cast<unsigned>(i)) = qd(i);
  }
  KDL::Jacobian Jdot(static_cast<unsigned>(k));
  EXPECT_GE(solver.JntToJacDot(qv, Jdot), 0);
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(6, r.dof());
  out.leftCols(k) = Jdot.data;
  return out;
}

Eigen::VectorXd random_rates(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Eigen::VectorXd qd(n);
  for (int i = 0; i < n; ++i) qd(i) = u(rng);
  return qd;
}

// The tool and a random point on a random link.
std::vector<Target> targets(const Robot& r, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int k = std::uniform_int_distribution<int>(1, r.dof())(rng);
  return {Target::tool(), Target::on_link(k, Eigen::Vector3d(u(rng), u(rng), u(rng)))};
}

moro::Jacobian jacobian_in(const Robot& r, const Eigen::VectorXd& q, const Target& t,
                           JacobianFrame frame) {
  moro::Jacobian J;
  moro::jacobian(r, moro::forward(r, q), t, frame, J);
  return J;
}

const JacobianFrame kFrames[] = {JacobianFrame::World, JacobianFrame::Local,
                                 JacobianFrame::Spatial};

moro::test::RandomRobotOptions options() {
  moro::test::RandomRobotOptions o;
  o.min_joints = 2;
  o.max_joints = 8;
  o.prismatic_probability = 0.35;
  o.base_probability = 0.7;
  o.tool_probability = 0.7;
  return o;
}

TEST(JacobianDot, MatchesKdlInEveryRepresentation) {
  std::mt19937_64 rng(8);
  int prismatic = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Robot r = moro::test::random_robot(rng, options());
    for (int j = 1; j <= r.dof(); ++j) prismatic += !r.is_revolute(j);
    const Eigen::VectorXd q = moro::test::random_q(r, rng), qd = random_rates(r.dof(), rng);
    const moro::Frames f = moro::forward(r, q);
    for (const Target& t : targets(r, rng))
      for (const JacobianFrame frame : kFrames) {
        const moro::Jacobian ours = moro::jacobian_dot(r, f, qd, t, frame);
        const Eigen::MatrixXd kdl = kdl_jdot(r, q, qd, t, frame);
        EXPECT_LE((ours - kdl).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + kdl.cwiseAbs().maxCoeff()))
            << "trial " << trial << ", frame " << moro::frame_name(frame) << ", "
            << (t.is_tool ? "tool" : "point on link " + std::to_string(t.link)) << "\nours\n"
            << ours << "\nKDL\n"
            << kdl;
      }
  }
  EXPECT_GT(prismatic, 5);  // the prismatic columns are exercised
}

TEST(JacobianDot, CentralDifferenceOfTheJacobianInEachFrame) {
  std::mt19937_64 rng(9);
  const double h = 1e-5;
  for (int trial = 0; trial < 20; ++trial) {
    const Robot r = moro::test::random_robot(rng, options());
    const Eigen::VectorXd q = moro::test::random_q(r, rng), qd = random_rates(r.dof(), rng);
    const moro::Frames f = moro::forward(r, q);
    for (const Target& t : targets(r, rng))
      for (const JacobianFrame frame : kFrames) {
        const Eigen::MatrixXd fd =
            (jacobian_in(r, q + h * qd, t, frame) - jacobian_in(r, q - h * qd, t, frame)) / (2 * h);
        const moro::Jacobian ours = moro::jacobian_dot(r, f, qd, t, frame);
        EXPECT_LE((ours - fd).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + fd.cwiseAbs().maxCoeff()))
            << "trial " << trial << ", frame " << moro::frame_name(frame);
      }
  }
}

// Along q(t) = q + t qd (qdd = 0): d^2 p/dt^2 = Jdot_v qd and dw/dt = Jdot_w qd, world frame.
TEST(JacobianDot, BiasIsTheTargetsAccelerationAtZeroJointAcceleration) {
  std::mt19937_64 rng(10);
  const double h = 1e-3;
  for (int trial = 0; trial < 20; ++trial) {
    const Robot r = moro::test::random_robot(rng, options());
    const Eigen::VectorXd q = moro::test::random_q(r, rng), qd = random_rates(r.dof(), rng);
    for (const Target& t : targets(r, rng)) {
      auto position = [&](double s) {
        return moro::target_position(moro::forward(r, q + s * qd), t);
      };
      auto omega = [&](double s) {
        return Eigen::Vector3d(jacobian_in(r, q + s * qd, t, JacobianFrame::World).bottomRows<3>() *
                               qd);
      };
      const Eigen::Vector3d a = (position(h) - 2 * position(0) + position(-h)) / (h * h);
      const Eigen::Vector3d alpha = (omega(h) - omega(-h)) / (2 * h);
      const Eigen::Matrix<double, 6, 1> bias = moro::jacobian_dot_qd(
          moro::jacobian_dot(r, moro::forward(r, q), qd, t, JacobianFrame::World), qd);
      EXPECT_LE((bias.head<3>() - a).norm(), 1e-4 * (1.0 + a.norm())) << "trial " << trial;
      EXPECT_LE((bias.tail<3>() - alpha).norm(), 1e-4 * (1.0 + alpha.norm())) << "trial " << trial;
    }
  }
}

TEST(JacobianDot, ZeroAtRestAndChecksSizes) {
  std::mt19937_64 rng(11);
  const Robot r = moro::test::random_robot(rng, options());
  const moro::Frames f = moro::forward(r, moro::test::random_q(r, rng));
  for (const JacobianFrame frame : kFrames)
    EXPECT_EQ(moro::jacobian_dot(r, f, Eigen::VectorXd::Zero(r.dof()), Target::tool(), frame)
                  .cwiseAbs()
                  .maxCoeff(),
              0.0);
  EXPECT_THROW(moro::jacobian_dot(r, f, Eigen::VectorXd::Zero(r.dof() + 1), Target::tool(),
                                  JacobianFrame::World),
               std::invalid_argument);
  EXPECT_THROW(moro::jacobian_dot(r, f, Eigen::VectorXd::Zero(r.dof()),
                                  Target::on_link(r.dof() + 1, Eigen::Vector3d::Zero()),
                                  JacobianFrame::World),
               std::invalid_argument);
}

}  // namespace

}  // namespace unity_test_jacobian_dot
