// Rank, singular values, rank_max and null spaces against closed forms and identities
// (J N = 0, N^T N = I), never against numbers the code printed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "moro/analysis.hpp"
#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "moro/task_analysis.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_analysis {

namespace {
using moro::DHJoint;
using moro::JointType;
using moro::Robot;
using moro::Task;

DHJoint rev(double a, double alpha, double d, double theta = 0) {
  DHJoint j;
  j.a = a;
  j.alpha = alpha;
  j.d = d;
  j.theta = theta;
  return j;
}
DHJoint pri(double a, double alpha, double theta, double d = 0) {
  DHJoint j = rev(a, alpha, d, theta);
  j.type = JointType::Prismatic;
  return j;
}

Robot planar(std::vector<double> a) {
  std::vector<DHJoint> js;
  for (double ai : a) js.push_back(rev(ai, 0, 0));
  return Robot(js);
}

// KUKA LBR iiwa 14 (classic DH, d in m): a 7-joint redundant arm.
Robot iiwa() {
  return Robot({rev(0, -M_PI / 2, 0.36), rev(0, M_PI / 2, 0), rev(0, M_PI / 2, 0.42),
                rev(0, -M_PI / 2, 0), rev(0, -M_PI / 2, 0.4), rev(0, M_PI / 2, 0),
                rev(0, 0, 0.126)});
}

Eigen::MatrixXd task_J(const Robot& r, const Eigen::VectorXd& q, const Task& t) {
  return moro::task_jacobian(moro::jacobian(r, moro::forward(r, q)), t);
}

// The rank record of moro-cli's one policy (TaskAnalysis) at q.
moro::RankInfo analyse(const Robot& r, const Eigen::VectorXd& q, const Task& t) {
  moro::TaskAnalysis a(r, t, moro::Target::tool());
  a.compute(q);
  return a.info();
}

int rank_max(const Robot& r, const Task& t) {
  return moro::estimate_rank_max(r, t, moro::Target::tool()).rank_max;
}

TEST(ParseTask, NamesAndErrors) {
  EXPECT_EQ(moro::parse_task("full").rows, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(moro::parse_task("position").rows, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(moro::parse_task("orientation").rows, (std::vector<int>{3, 4, 5}));
  EXPECT_EQ(moro::parse_task("wz,vx, vy").rows, (std::vector<int>{5, 0, 1}));
  EXPECT_EQ(moro::parse_task("wz,vx").names(), (std::vector<std::string>{"wz", "vx"}));
  for (const char* bad : {"", "vx,", ",vx", "vx,vx", "vq", "Position", "vx,,vy"})
    EXPECT_THROW(moro::parse_task(bad), std::invalid_argument) << bad;
}

TEST(Rank, Planar2RManipulabilityAndSingularSet) {
  const Robot r = planar({2, 3});
  const Task t = moro::parse_task("vx,vy");
  const int rmax = rank_max(r, t);
  EXPECT_EQ(rmax, 2);
  // |det J_v| = a1 a2 |sin q2| (Siciliano et al. 2009, eq. 3.41).
  auto info = analyse(r, Eigen::Vector2d(0, M_PI / 2), t);
  EXPECT_NEAR(info.manipulability, 6.0, 1e-14);
  EXPECT_FALSE(info.singular);
  EXPECT_TRUE(info.full_rank);
  // At q = [0, pi/2], J_v = [[-3, -3], [2, 0]]: J J^T = [[18, -6], [-6, 4]].
  const double tr = 22, det = 36;
  const double s1 = std::sqrt((tr + std::sqrt(tr * tr - 4 * det)) / 2);
  const double s2 = std::sqrt((tr - std::sqrt(tr * tr - 4 * det)) / 2);
  EXPECT_NEAR(info.singular_values(0), s1, 1e-14 * s1);
  EXPECT_NEAR(info.singular_values(1), s2, 1e-14 * s1);
  ASSERT_TRUE(info.condition.has_value());
  EXPECT_NEAR(*info.condition, s1 / s2, 1e-12);

  info = analyse(r, Eigen::Vector2d(0.7, 0), t);
  EXPECT_EQ(info.manipulability, 0.0);
  EXPECT_EQ(info.rank, 1);
  EXPECT_TRUE(info.singular);
  EXPECT_FALSE(info.condition.has_value());

  for (double q1 : {-2.0, 0.0, 1.1})
    for (double q2 : {-M_PI, -2.0, -1e-6, 0.0, 1e-6, 0.5, M_PI / 2, 3.0, M_PI - 1e-6, M_PI}) {
      const auto i = analyse(r, Eigen::Vector2d(q1, q2), t);
      const bool on_singular_set = q2 == 0.0 || std::abs(q2) == M_PI;
      EXPECT_EQ(i.rank, on_singular_set ? 1 : 2) << q1 << " " << q2;
      EXPECT_NEAR(i.manipulability, 6 * std::abs(std::sin(q2)), 1e-13) << q2;
    }
}

TEST(Rank, Planar3RTaskDependentRankMax) {
  const Robot r = planar({1, 0.8, 0.5});
  const Eigen::Vector3d q(0.2, 0.8, -0.4);
  const Task txy = moro::parse_task("vx,vy");
  const auto i2 = analyse(r, q, txy);
  EXPECT_EQ(i2.rank, 2);
  EXPECT_EQ(i2.rank_max, 2);
  EXPECT_FALSE(i2.singular);
  EXPECT_TRUE(i2.full_rank);

  // vz is identically zero: rank 2 everywhere. moro (rank < min(m,n)) would call this singular.
  const Task txyz = moro::parse_task("vx,vy,vz");
  const int rmax = rank_max(r, txyz);
  EXPECT_EQ(rmax, 2);
  const auto i3 = analyse(r, q, txyz);
  EXPECT_EQ(i3.rank, 2);
  EXPECT_FALSE(i3.singular);
  EXPECT_FALSE(i3.full_rank);
  EXPECT_FALSE(i3.condition.has_value());
  EXPECT_EQ(i3.manipulability, 0.0);
  // Stretched: singular for the task, by the rank_max definition.
  const auto is = analyse(r, Eigen::Vector3d(0.3, 0, 0), txyz);
  EXPECT_EQ(is.rank, 1);
  EXPECT_TRUE(is.singular);
}

TEST(Rank, CartesianPPPOrientationRankZero) {
  const Robot r({pri(0, -M_PI / 2, 0), pri(0, -M_PI / 2, -M_PI / 2), pri(0, 0, 0)});
  const Task t = moro::parse_task("orientation");
  const int rmax = rank_max(r, t);
  EXPECT_EQ(rmax, 0);
  const auto info = analyse(r, Eigen::Vector3d(0.1, 0.2, 0.3), t);
  EXPECT_EQ(info.rank, 0);
  EXPECT_FALSE(info.singular);
  EXPECT_FALSE(info.condition.has_value());
  EXPECT_EQ(info.manipulability, 0.0);
  EXPECT_EQ(info.singular_values.norm(), 0.0);
  const Task p = moro::parse_task("position");
  const auto ip = analyse(r, Eigen::Vector3d(0.1, 0.2, 0.3), p);
  EXPECT_EQ(ip.rank, 3);
  // Three orthogonal unit axes: all sigmas 1, condition 1, manipulability 1.
  EXPECT_NEAR(*ip.condition, 1.0, 1e-15);
  EXPECT_NEAR(ip.manipulability, 1.0, 1e-15);
}

TEST(Rank, RoundOffOfTrueZeroRowIsNotRank) {
  // A planar 3R arm turned on its side by a base rotation computed with cos(pi/2) = 6e-17: all
  // axes are horizontal, so wz is zero in exact arithmetic but 6e-17-ish here.
  const Eigen::Isometry3d base(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  const Robot r({rev(1, 0, 0), rev(1, 0, 0), rev(1, 0, 0)}, "side", base);
  const Task wz = moro::parse_task("wz");
  EXPECT_EQ(rank_max(r, wz), 0);
  const Eigen::Vector3d q(0.3, 0.4, 0.5);
  const Eigen::MatrixXd Jt = task_J(r, q, wz);
  ASSERT_GT(Jt.norm(), 0.0) << "the test needs round-off in the wz row";
  // The tightest tolerance counts it; the rank must not exceed rank_max anyway.
  const auto info = moro::analyse_rank(Jt, 0.0, rank_max(r, wz));
  EXPECT_EQ(info.rank, 0);
  EXPECT_FALSE(info.singular);
  // Same for the full task: 3 + 0 of wz... rank_max is 3 (vx, vz, wy span the motion).
  EXPECT_EQ(rank_max(r, Task::full()), 3);
  EXPECT_EQ(moro::analyse_rank(task_J(r, q, Task::full()), 0.0, 3).rank, 3);
}

TEST(Rank, ToleranceRules) {
  Eigen::VectorXd sv(3);
  sv << 2, 1, 1e-20;
  auto info = moro::analyse_rank(sv, 3, 5, std::nullopt, 3);
  EXPECT_DOUBLE_EQ(info.tolerance, 5 * std::numeric_limits<double>::epsilon() * 2);
  EXPECT_FALSE(info.tolerance_given);
  EXPECT_EQ(info.rank, 2);
  EXPECT_TRUE(info.singular);
  EXPECT_FALSE(info.condition);
  info = moro::analyse_rank(sv, 3, 5, 1.5, 3);
  EXPECT_TRUE(info.tolerance_given);
  EXPECT_EQ(info.rank, 1);
  info = moro::analyse_rank(sv, 3, 5, 0.0, 3);
  EXPECT_EQ(info.rank, 3);
  EXPECT_DOUBLE_EQ(*info.condition, 2e20);
  EXPECT_DOUBLE_EQ(info.manipulability, 2e-20);
  // m > n: manipulability 0 even at full rank.
  Eigen::VectorXd sv2(2);
  sv2 << 3, 2;
  info = moro::analyse_rank(sv2, 6, 2, std::nullopt, 2);
  EXPECT_EQ(info.rank, 2);
  EXPECT_TRUE(info.full_rank);
  EXPECT_DOUBLE_EQ(*info.condition, 1.5);
  EXPECT_EQ(info.manipulability, 0.0);
}

TEST(Rank, ReusedAnalysisMatchesAFreshOneAndManipulabilityIsSqrtDet) {
  const Robot r = iiwa();
  std::mt19937_64 rng(7);
  const Task t = moro::parse_task("position");
  moro::TaskAnalysis reused(r, t, moro::Target::tool());
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = moro::random_configuration(r, rng);
    const Eigen::MatrixXd Jt = task_J(r, q, t);
    reused.compute(q, moro::TaskAnalysis::Needs::Values);
    const moro::RankInfo a = reused.info();
    const moro::RankInfo b = analyse(r, q, t);
    EXPECT_EQ(a.singular_values, b.singular_values);
    EXPECT_EQ(a.rank, b.rank);
    EXPECT_NEAR(a.manipulability, std::sqrt((Jt * Jt.transpose()).determinant()),
                1e-12 * a.manipulability);
  }
}

TEST(RankMax, DeterministicAndDescribed) {
  const Robot r = iiwa();
  const auto a = moro::estimate_rank_max(r, Task::full(), moro::Target::tool());
  const auto b = moro::estimate_rank_max(r, Task::full(), moro::Target::tool());
  EXPECT_EQ(a.rank_max, 6);
  EXPECT_EQ(a.method(), b.method());
  EXPECT_NE(a.method().find("seed"), std::string::npos);
  EXPECT_GE(a.evaluated, 1);
  // A point on link 2 moves with 2 joints only.
  const auto p = moro::estimate_rank_max(r, Task::full(),
                                         moro::Target::on_link(2, Eigen::Vector3d(0.1, 0, 0)));
  EXPECT_EQ(p.rank_max, 2);
}

TEST(NullSpace, SevenJointArmHasOneDimensionalNullSpace) {
  const Robot r = iiwa();
  const Eigen::VectorXd q = (Eigen::VectorXd(7) << 0.1, 0.5, -0.3, 1.2, 0.4, -0.8, 0.3).finished();
  const Eigen::MatrixXd Jt = task_J(r, q, Task::full());
  moro::TaskAnalysis a(r, Task::full(), moro::Target::tool());
  a.compute(q);
  ASSERT_EQ(a.rank(), 6);
  const moro::NullSpace ns = a.null_space();
  ASSERT_EQ(ns.basis.cols(), 1);
  EXPECT_LT((Jt * ns.basis).norm(), 1e-14);
  EXPECT_NEAR(ns.basis.norm(), 1.0, 1e-15);
  EXPECT_LT(ns.residual, 1e-14);
  // The sign rule: largest-magnitude entry positive.
  Eigen::Index imax;
  ns.basis.col(0).cwiseAbs().maxCoeff(&imax);
  EXPECT_GT(ns.basis(imax, 0), 0);
  // Same input, same bytes.
  a.compute(q);
  EXPECT_EQ(a.null_space().basis, ns.basis);
  // The projection (I - J^+ J) qd, J^+ from the closed form J^T (J J^T)^-1.
  const Eigen::VectorXd qd = Eigen::VectorXd::LinSpaced(7, 1, 7);
  const Eigen::MatrixXd Jp = Jt.transpose() * (Jt * Jt.transpose()).inverse();
  const Eigen::VectorXd expected = qd - Jp * (Jt * qd);
  EXPECT_LT((moro::project_onto_null_space(ns, qd) - expected).norm(), 1e-12);
}

TEST(NullSpace, RandomRobotsIdentities) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  const double angles[] = {0, M_PI / 2, -M_PI / 2, M_PI, 0.3};
  for (int k = 0; k < 60; ++k) {
    const int n = 1 + static_cast<int>(rng() % 8);
    std::vector<DHJoint> js;
    for (int i = 0; i < n; ++i) {
      DHJoint j = rev(u(rng), angles[rng() % 5], u(rng), u(rng));
      if (rng() % 4 == 0) j.type = JointType::Prismatic;
      js.push_back(j);
    }
    const Robot r(js);
    const Task tasks[] = {Task::full(), moro::parse_task("position"),
                          moro::parse_task("orientation"), moro::parse_task("wz,vx")};
    for (const Task& t : tasks) {
      const Eigen::VectorXd q = moro::random_configuration(r, rng);
      const Eigen::MatrixXd Jt = task_J(r, q, t);
      moro::TaskAnalysis a(r, t, moro::Target::tool());
      a.compute(q);
      const moro::RankInfo info = a.info();
      const auto ns = a.null_space();
      ASSERT_EQ(ns.basis.cols(), n - info.rank);
      EXPECT_LE(info.rank, info.rank_max);
      if (ns.basis.cols() == 0) continue;
      EXPECT_LT((Jt * ns.basis).norm(), 1e-12 * std::max(1.0, Jt.norm()));
      EXPECT_LT((ns.basis.transpose() * ns.basis -
                 Eigen::MatrixXd::Identity(ns.basis.cols(), ns.basis.cols()))
                    .norm(),
                1e-13);
    }
  }
}

TEST(LostDirections, Planar3RNeverReachesVzSoVzIsNotLost) {
  // vz is out of reach everywhere (rank_max 2 of 3 rows): a regular configuration loses
  // nothing; the folded one (q2 = pi, q3 = 0 with a2 != a3... any q2 = 0 or pi, q3 = 0 or pi
  // puts the three links on one line) loses the radial direction only, never vz.
  const Robot r = planar({1, 0.8, 0.5});
  moro::TaskAnalysis a(r, moro::parse_task("vx,vy,vz"), moro::Target::tool());
  a.compute(Eigen::Vector3d(0.2, 0.8, -0.4));
  EXPECT_EQ(a.lost_directions().cols(), 0);
  a.compute(Eigen::Vector3d(0.2, M_PI, 0));
  const Eigen::MatrixXd lost = a.lost_directions();
  ASSERT_EQ(lost.cols(), 1);
  EXPECT_NEAR(std::abs(lost(0, 0) * std::cos(0.2) + lost(1, 0) * std::sin(0.2)), 1.0, 1e-9);
  EXPECT_NEAR(lost(2, 0), 0.0, 1e-9);
}

}  // namespace

namespace {
// Puma 560-like table (Corke's classic DH) with every length multiplied by `s`.
Robot scaled_puma(double s) {
  std::vector<DHJoint> j(6);
  const double alpha[6] = {M_PI / 2, 0, -M_PI / 2, M_PI / 2, -M_PI / 2, 0};
  for (int i = 0; i < 6; ++i) j[static_cast<size_t>(i)].alpha = alpha[i];
  j[1].a = 0.4318 * s;
  j[2].a = 0.0203 * s;
  j[2].d = 0.15005 * s;
  j[3].d = 0.4318 * s;
  return Robot(j, "puma-scaled");
}
}  // namespace

TEST(RankMax, IndependentOfTheLengthUnit) {
  // Row scaling does not change rank: a Puma measured in any unit has the same generic ranks
  // (6 for the full task, 3 for position and for orientation, 2 for vx,vy).
  const std::pair<const char*, int> tasks[] = {
      {"full", 6}, {"position", 3}, {"orientation", 3}, {"vx,vy", 2}, {"vz,wx", 2}};
  for (double s : {1e-11, 1e-6, 1e-3, 1.0, 1e3, 1e6, 1e11})
    for (const auto& [task, expected] : tasks)
      EXPECT_EQ(
          moro::estimate_rank_max(scaled_puma(s), moro::parse_task(task), moro::Target::tool())
              .rank_max,
          expected)
          << "scale " << s << " task " << task;
  // The 2R arm with 1e-11 links moves in the plane all the same.
  DHJoint a;
  a.a = 1e-11;
  EXPECT_EQ(moro::estimate_rank_max(Robot({a, a}), moro::parse_task("vx,vy"), moro::Target::tool())
                .rank_max,
            2);
}

}  // namespace unity_test_analysis
