// Chains and DH conversions: every conversion must keep the tool pose, the Jacobian and the world
// centres of mass at every configuration. The oracle is the chain itself: its transforms
// multiplied directly, and its Jacobian from the world joint axes (u x (p_tip - p) | u).
#include <gtest/gtest.h>

#include <cmath>

#include "fd_reference.hpp"
#include "moro/chain.hpp"
#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "moro/robot_file.hpp"
#include "random_robot.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_chain {

namespace {
using namespace moro;
using namespace moro::test;
using Iso = Eigen::Isometry3d;

struct ChainState {
  std::vector<Iso> link;  // world pose of each joint's frame after its motion
  Iso tip;
};

ChainState chain_state(const Chain& c, const Eigen::VectorXd& q) {
  ChainState s;
  Iso T = Iso::Identity();
  for (size_t i = 0; i < c.joints.size(); ++i) {
    const ChainJoint& j = c.joints[i];
    const double qi = q(static_cast<Eigen::Index>(i));
    T = T * j.origin;
    T = j.type == JointType::Revolute ? T * Iso(Eigen::AngleAxisd(qi, j.axis.normalized()))
                                      : T * Iso(Eigen::Translation3d(qi * j.axis.normalized()));
    s.link.push_back(T);
  }
  s.tip = T * c.tip;
  return s;
}

// Geometric Jacobian of the chain's tip, world axes: joint i turns about its world axis u
// through its frame origin p (unchanged by its own motion).
Jacobian chain_jacobian(const Chain& c, const Eigen::VectorXd& q) {
  const ChainState s = chain_state(c, q);
  Jacobian J(6, static_cast<Eigen::Index>(c.joints.size()));
  for (size_t i = 0; i < c.joints.size(); ++i) {
    const Eigen::Vector3d u = s.link[i].linear() * c.joints[i].axis.normalized();
    const Eigen::Vector3d p = s.link[i].translation();
    const auto col = static_cast<Eigen::Index>(i);
    if (c.joints[i].type == JointType::Revolute)
      J.col(col) << u.cross(s.tip.translation() - p), u;
    else
      J.col(col) << u, Eigen::Vector3d::Zero();
  }
  return J;
}

double chain_size(const Chain& c) {
  double s = 1 + c.tip.translation().norm();
  for (const ChainJoint& j : c.joints) s += j.origin.translation().norm();
  return s;
}

Eigen::Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
}

// URDF-like chains: random origins with rotations, axes off z and negative, and on purpose
// axes parallel, anti-parallel, coincident with or intersecting the previous one.
Chain random_chain(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> count(1, 7), kind(0, 5), basis(0, 5);
  std::uniform_real_distribution<double> u(-1, 1);
  Chain c;
  c.name = "chain";
  const int n = count(rng);
  Eigen::Vector3d prev_axis = Eigen::Vector3d::UnitZ();  // in the previous joint's frame
  for (int i = 0; i < n; ++i) {
    ChainJoint j;
    j.name = "j" + std::to_string(i + 1);
    j.type = std::bernoulli_distribution(0.3)(rng) ? JointType::Prismatic : JointType::Revolute;
    j.origin = random_rigid(rng);
    const Eigen::Matrix3d Rt = j.origin.linear().transpose();
    const int k = i == 0 ? 0 : kind(rng);
    if (k == 0) {
      j.axis = random_unit(rng);
    } else if (k == 1) {
      const int b = basis(rng);
      j.axis = (b < 3 ? 1.0 : -1.0) * Eigen::Vector3d::Unit(b % 3);
    } else if (k == 2) {  // parallel
      j.axis = Rt * prev_axis;
    } else if (k == 3) {  // anti-parallel
      j.axis = -(Rt * prev_axis);
    } else if (k == 4) {  // coincident (same line, either sense)
      j.axis = (u(rng) < 0 ? -1.0 : 1.0) * (Rt * prev_axis);
      j.origin.translation() = u(rng) * prev_axis;
    } else {  // intersecting
      j.axis = random_unit(rng);
      j.origin.translation() = u(rng) * prev_axis;
    }
    if (std::bernoulli_distribution(0.5)(rng)) j.limits = Limits{-u(rng) - 1, u(rng) + 1};
    j.com = Eigen::Vector3d(u(rng), u(rng), u(rng));
    prev_axis = j.axis;
    c.joints.push_back(j);
  }
  c.tip = random_rigid(rng);
  if (std::bernoulli_distribution(0.3)(rng)) {  // tip on the last axis
    c.tip.translation() = u(rng) * prev_axis;
  }
  return c;
}

Eigen::VectorXd random_chain_q(const Chain& c, std::mt19937_64& rng) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(c.joints.size()));
  for (Eigen::Index i = 0; i < q.size(); ++i)
    q(i) = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
  return q;
}

// The robot reproduces the chain: tip pose, Jacobian and world centres of mass at 100 random
// configurations, names and limits carried.
void expect_same_as_chain(const Robot& r, const Chain& c, std::mt19937_64& rng) {
  ASSERT_EQ(r.dof(), static_cast<int>(c.joints.size()));
  const double tol = 1e-12 * chain_size(c);
  for (int i = 1; i <= r.dof(); ++i) {
    const ChainJoint& cj = c.joints[static_cast<size_t>(i - 1)];
    EXPECT_EQ(r.joint(i).name, cj.name);
    EXPECT_EQ(r.joint(i).type, cj.type);
    ASSERT_EQ(r.joint(i).limits.has_value(), cj.limits.has_value());
    if (cj.limits) {
      EXPECT_EQ(r.joint(i).limits->lo, cj.limits->lo);
      EXPECT_EQ(r.joint(i).limits->hi, cj.limits->hi);
    }
    ASSERT_EQ(r.joint(i).com.has_value(), cj.com.has_value());
  }
  for (int t = 0; t < 100; ++t) {
    const Eigen::VectorXd q = random_chain_q(c, rng);
    const Frames f = forward(r, q);
    const ChainState s = chain_state(c, q);
    ASSERT_LE((f.T_tool().matrix() - s.tip.matrix()).cwiseAbs().maxCoeff(), tol) << q.transpose();
    ASSERT_LE((jacobian(r, f) - chain_jacobian(c, q)).cwiseAbs().maxCoeff(), tol);
    for (int i = 1; i <= r.dof(); ++i) {
      const ChainJoint& cj = c.joints[static_cast<size_t>(i - 1)];
      if (!cj.com) continue;
      const Eigen::Vector3d world = s.link[static_cast<size_t>(i - 1)] * *cj.com;
      ASSERT_LE((f.T_wi(i).isometry() * *r.joint(i).com - world).cwiseAbs().maxCoeff(), tol);
    }
  }
}

TEST(Chain, TipPoseOfAPlanar2RIsTheClosedForm) {
  Chain c;
  c.joints.resize(2);
  c.joints[1].origin = Iso(Eigen::Translation3d(0.7, 0, 0));
  c.tip = Iso(Eigen::Translation3d(0.4, 0, 0));
  const Eigen::Vector2d q(0.3, -1.1);
  const Iso T = chain_tip_pose(c, q);
  EXPECT_NEAR(T.translation().x(), 0.7 * std::cos(0.3) + 0.4 * std::cos(0.3 - 1.1), 1e-15);
  EXPECT_NEAR(T.translation().y(), 0.7 * std::sin(0.3) + 0.4 * std::sin(0.3 - 1.1), 1e-15);
  EXPECT_NEAR(T.linear()(1, 0), std::sin(0.3 - 1.1), 1e-15);
  EXPECT_THROW(chain_tip_pose(c, Eigen::Vector3d::Zero()), std::invalid_argument);
}

// Parallel axes: the common normal through the previous origin (d = 0); the tip's z line acts
// as axis n+1. A planar 2R thus gets a = link lengths and nothing else.
TEST(Chain, ParallelAxesGiveTheTextbookPlanarTable) {
  Chain c;
  c.joints.resize(2);
  c.joints[1].origin = Iso(Eigen::Translation3d(0.7, 0, 0));
  c.tip = Iso(Eigen::Translation3d(0.4, 0, 0));
  const Robot r = robot_from_chain(c);
  EXPECT_FALSE(r.has_base());
  EXPECT_FALSE(r.has_tool());
  EXPECT_DOUBLE_EQ(r.joint(1).a, 0.7);
  EXPECT_DOUBLE_EQ(r.joint(2).a, 0.4);  // 1.1 - 0.7 in floating point
  for (int i = 1; i <= 2; ++i) {
    EXPECT_EQ(r.joint(i).alpha, 0);
    EXPECT_EQ(r.joint(i).d, 0);
    EXPECT_EQ(r.joint(i).theta, 0);
  }
}

// Intersecting axes z and y (met at height h): a = 0, x_1 = -(z x y) = x (theta = 0, not pi),
// alpha = -pi/2 takes z onto y; an axis opposite to the previous one gives alpha = pi; a
// prismatic joint along the last axis keeps its offset in d.
TEST(Chain, IntersectingAntiParallelAndPrismaticAxes) {
  Chain c;
  c.joints.resize(3);
  c.joints[1].origin = Iso(Eigen::Translation3d(0, 0, 0.3));
  c.joints[1].axis = Eigen::Vector3d::UnitY();
  c.joints[2].origin = Iso(Eigen::Translation3d(0, 0.5, 0.3));
  c.joints[2].axis = -Eigen::Vector3d::UnitY();
  c.joints[2].type = JointType::Prismatic;
  const Robot r = robot_from_chain(c);
  EXPECT_FALSE(r.has_base());
  EXPECT_EQ(r.joint(1).a, 0);
  EXPECT_NEAR(r.joint(1).d, 0.3, 1e-15);
  EXPECT_EQ(r.joint(1).theta, 0);
  EXPECT_NEAR(r.joint(1).alpha, -M_PI / 2, 1e-15);
  EXPECT_NEAR(std::abs(r.joint(2).alpha), M_PI, 1e-15);  // -y after +y
  EXPECT_NEAR(r.joint(2).a, 0.3, 1e-15);                 // the axes are 0.3 apart along z
  EXPECT_EQ(r.joint(3).type, JointType::Prismatic);
  std::mt19937_64 rng(7);
  expect_same_as_chain(r, c, rng);
}

// The Panda's URDF (franka_description: joint origins xyz + rpy, all axes z, flange 0.107 m
// along z7) gives the Craig table Franka publishes, theta = 0 throughout, flange as the tool.
TEST(Chain, PandaUrdfGivesThePublishedModifiedTable) {
  const double h = M_PI / 2;
  const double xyz[7][3] = {{0, 0, 0.333},       {0, 0, 0}, {0, -0.316, 0}, {0.0825, 0, 0},
                            {-0.0825, 0.384, 0}, {0, 0, 0}, {0.088, 0, 0}};
  const double roll[7] = {0, -h, h, h, -h, h, h};
  Chain c;
  for (int i = 0; i < 7; ++i) {
    ChainJoint j;
    j.origin = Eigen::Translation3d(xyz[i][0], xyz[i][1], xyz[i][2]) *
               Eigen::AngleAxisd(roll[i], Eigen::Vector3d::UnitX());
    c.joints.push_back(j);
  }
  c.tip = Eigen::Translation3d(0, 0, 0.107);
  const Robot r = robot_from_chain(c, Convention::Modified);
  const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[7] = {0, -h, h, h, -h, h, h};
  for (int i = 1; i <= 7; ++i) {
    EXPECT_NEAR(r.joint(i).a, a[i - 1], 1e-15) << i;
    EXPECT_NEAR(r.joint(i).d, d[i - 1], 1e-15) << i;
    EXPECT_NEAR(r.joint(i).alpha, alpha[i - 1], 1e-15) << i;
    EXPECT_NEAR(r.joint(i).theta, 0, 1e-15) << i;
  }
  EXPECT_FALSE(r.has_base());
  EXPECT_LE((r.tool().matrix() - c.tip.matrix()).cwiseAbs().maxCoeff(), 1e-15);
  std::mt19937_64 rng(8);
  expect_same_as_chain(r, c, rng);
}

// A textbook table placed by the DH rules (theta = 0, d = 0 where axes are parallel, the last
// frame on the last axis) comes back from its own chain: the Puma 560.
TEST(Chain, Puma560ThroughAChainGivesItsTableBack) {
  const Robot puma = load_robot(MORO_SOURCE_DIR "/robots/puma560.yaml");
  const Robot r = robot_from_chain(chain_from_robot(puma));
  for (int i = 1; i <= 6; ++i) {
    EXPECT_NEAR(r.joint(i).a, puma.joint(i).a, 1e-15) << i;
    EXPECT_NEAR(r.joint(i).d, puma.joint(i).d, 1e-15) << i;
    EXPECT_NEAR(r.joint(i).alpha, puma.joint(i).alpha, 1e-15) << i;
    EXPECT_NEAR(r.joint(i).theta, puma.joint(i).theta, 1e-15) << i;
    EXPECT_LE((*r.joint(i).com - *puma.joint(i).com).norm(), 1e-15) << i;
  }
  EXPECT_FALSE(r.has_base());
  EXPECT_LE((r.tool().matrix() - puma.tool().matrix()).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Chain, RandomChainsToClassicRobots) {
  std::mt19937_64 rng(2026);
  for (int k = 0; k < 200; ++k) {
    const Chain c = random_chain(rng);
    expect_same_as_chain(robot_from_chain(c, Convention::Classic), c, rng);
  }
}

TEST(Chain, RejectsAnEmptyChainAndAZeroAxis) {
  Chain c;
  EXPECT_THROW(robot_from_chain(c), std::invalid_argument);
  c.joints.resize(1);
  c.joints[0].axis = Eigen::Vector3d::Zero();
  EXPECT_THROW(robot_from_chain(c), std::invalid_argument);
}

// Only an axis's direction counts, however large or small its components: (1e300, 1e300, 0)
// has an infinite norm and (0, 1e-300, 0) a zero one (the squares overflow and underflow), which
// made the first NaN and refused the second as zero. The oracle is the chain with unit axes.
TEST(Chain, AxesOfExtremeMagnitudeAreDirections) {
  std::mt19937_64 rng(404);
  Chain unit;
  unit.name = "extreme";
  for (int i = 0; i < 3; ++i) {
    ChainJoint j;
    j.name = "j" + std::to_string(i + 1);
    j.type = i == 1 ? JointType::Prismatic : JointType::Revolute;
    j.origin = random_rigid(rng);
    unit.joints.push_back(j);
  }
  unit.tip = random_rigid(rng);
  unit.joints[0].axis = Eigen::Vector3d(1, 1, 0) / std::sqrt(2.0);
  unit.joints[1].axis = Eigen::Vector3d(0, 1, 0);
  unit.joints[2].axis = Eigen::Vector3d(0, -0.6, 0.8);
  Chain extreme = unit;
  extreme.joints[0].axis = Eigen::Vector3d(1e300, 1e300, 0);
  extreme.joints[1].axis = Eigen::Vector3d(0, 1e-300, 0);
  extreme.joints[2].axis =
      Eigen::Vector3d(0, std::ldexp(-3, -1070), std::ldexp(4, -1070));  // subnormal
  for (const Convention convention : {Convention::Classic, Convention::Modified})
    expect_same_as_chain(robot_from_chain(extreme, convention), unit, rng);
}

TEST(Chain, ClassicRobotToChainAndBack) {
  std::mt19937_64 rng(99);
  for (int k = 0; k < 100; ++k) {
    const Robot r = random_robot(rng);
    const Chain c = chain_from_robot(r);
    expect_same_as_chain(r, c, rng);
    expect_same_as_chain(robot_from_chain(c), c, rng);
  }
}

TEST(Chain, RandomChainsToModifiedRobots) {
  std::mt19937_64 rng(2027);
  for (int k = 0; k < 200; ++k) {
    const Chain c = random_chain(rng);
    const Robot r = robot_from_chain(c, Convention::Modified);
    EXPECT_EQ(r.convention(), Convention::Modified);
    expect_same_as_chain(r, c, rng);
  }
}

TEST(Chain, ModifiedRobotToChainAndBack) {
  std::mt19937_64 rng(98);
  RandomRobotOptions o;
  o.convention = Convention::Modified;
  for (int k = 0; k < 100; ++k) {
    const Robot r = random_robot(rng, o);
    const Chain c = chain_from_robot(r);
    expect_same_as_chain(r, c, rng);
    expect_same_as_chain(robot_from_chain(c, Convention::Modified), c, rng);
  }
}

// Same tool pose, Jacobian and world centres of mass at 100 random configurations.
void expect_same_robot(const Robot& a, const Robot& b, std::mt19937_64& rng) {
  ASSERT_EQ(a.dof(), b.dof());
  for (int t = 0; t < 100; ++t) {
    const Eigen::VectorXd q = random_q(a, rng);
    const double tol = 1e-12 * length_scale(a, q);
    const Frames fa = forward(a, q), fb = forward(b, q);
    ASSERT_LE((fa.T_tool().matrix() - fb.T_tool().matrix()).cwiseAbs().maxCoeff(), tol);
    ASSERT_LE((jacobian(a, fa) - jacobian(b, fb)).cwiseAbs().maxCoeff(), tol);
    for (int i = 1; i <= a.dof(); ++i)
      ASSERT_LE((fa.T_wi(i).isometry() * *a.joint(i).com - fb.T_wi(i).isometry() * *b.joint(i).com)
                    .cwiseAbs()
                    .maxCoeff(),
                tol);
  }
}

// Classic -> modified -> classic (and the reverse) gives back the table except where the row
// the first conversion emptied (classic: the last a, alpha; modified: the first) went: into the
// tool (base), which keeps it, Tx(a) Rx(alpha) multiplied in directly here.
TEST(Chain, ConventionRoundTrips) {
  std::mt19937_64 rng(5);
  for (int k = 0; k < 100; ++k) {
    RandomRobotOptions o;
    const bool from_classic = k % 2 == 0;
    o.convention = from_classic ? Convention::Classic : Convention::Modified;
    const Robot r = random_robot(rng, o);
    const Convention other = from_classic ? Convention::Modified : Convention::Classic;
    const Robot m = convert_convention(r, other);
    ASSERT_EQ(m.convention(), other);
    expect_same_robot(r, m, rng);
    const Robot back = convert_convention(m, r.convention());
    expect_same_robot(r, back, rng);
    const int n = r.dof(), emptied = from_classic ? n : 1;
    for (int i = 1; i <= n; ++i) {
      EXPECT_EQ(back.joint(i).d, r.joint(i).d);
      EXPECT_EQ(back.joint(i).theta, r.joint(i).theta);
      EXPECT_EQ(back.joint(i).a, i == emptied ? 0.0 : r.joint(i).a);
      EXPECT_EQ(back.joint(i).alpha, i == emptied ? 0.0 : r.joint(i).alpha);
      if (i != emptied) {
        EXPECT_LE((*back.joint(i).com - *r.joint(i).com).norm(), 1e-15);
      }
    }
    const DHJoint& e = r.joint(emptied);
    const Eigen::Matrix4d ax =
        (Eigen::Translation3d(e.a, 0, 0) * Eigen::AngleAxisd(e.alpha, Eigen::Vector3d::UnitX()))
            .matrix();
    const Eigen::Matrix4d base = from_classic ? r.base().matrix() : r.base().matrix() * ax;
    const Eigen::Matrix4d tool = from_classic ? ax * r.tool().matrix() : r.tool().matrix();
    EXPECT_LE((back.base().matrix() - base).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LE((back.tool().matrix() - tool).cwiseAbs().maxCoeff(), 1e-15);
  }
}

}  // namespace

}  // namespace unity_test_chain
