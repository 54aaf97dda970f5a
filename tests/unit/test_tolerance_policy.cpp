// The one tolerance policy of TaskAnalysis: unit-free (the same decisions at every length scale),
// never collapsing where a configuration's own sigma_max is round-off, and shared by rank and the
// singularity check. Expected values come from closed forms of the planar arms
// (sigma1 sigma2 = a1 a2 |sin q2| for the 2R arm's vx,vy task).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "moro/robot_file.hpp"
#include "moro/singularities.hpp"
#include "moro/task_analysis.hpp"
#include "test_singularities_robots.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_tolerance_policy {

namespace {
using moro::DHJoint;
using moro::Robot;
using moro::Target;
using moro::Task;
using moro::TaskAnalysis;

using moro::test::planar;

// The same arm in another length unit: every length times s.
Robot scaled(const Robot& r, double s) {
  std::vector<DHJoint> js = r.joints();
  for (DHJoint& j : js) {
    j.a *= s;
    j.d *= s;
    if (j.type == moro::JointType::Prismatic && j.limits)
      j.limits = {j.limits->lo * s, j.limits->hi * s};
    if (j.com) j.com = *j.com * s;
  }
  Eigen::Isometry3d base = r.base(), tool = r.tool();
  base.translation() *= s;
  tool.translation() *= s;
  return Robot(js, r.name(), base, tool);
}

Eigen::VectorXd scaled_q(const Robot& r, Eigen::VectorXd q, double s) {
  for (int i = 1; i <= r.dof(); ++i)
    if (!r.is_revolute(i)) q(i - 1) *= s;
  return q;
}

TEST(TolerancePolicy, OneRowTaskOfAStretchedArmIsSingular) {
  // vx of the 2R arm: J = [-(a1 s1 + a2 s12), -a2 s12], exactly zero at (pi, 0) where the
  // round-off left (~3e-16) is the configuration's own sigma_max.
  const Robot r = planar({1, 1});
  TaskAnalysis a(r, moro::parse_task("vx"), Target::tool());
  EXPECT_EQ(a.rank_max(), 1);
  // The scale is the largest linear column norm, at most a1 + a2 = 2 (the stretched arm).
  EXPECT_GT(a.scale().reference, 1.5);
  EXPECT_LE(a.scale().reference, 2.0 + 1e-12);
  EXPECT_DOUBLE_EQ(a.tolerance(), 1e-10 * a.scale().reference);
  a.compute(Eigen::Vector2d(M_PI, 0));
  EXPECT_EQ(a.rank(), 0);
  EXPECT_TRUE(a.singular());
  EXPECT_EQ(a.lost_directions().cols(), 1);
  EXPECT_EQ(a.null_space().basis.cols(), 2);
  a.compute(Eigen::Vector2d(M_PI, 0.3));  // -a2 sin(pi + 0.3) != 0: regular
  EXPECT_EQ(a.rank(), 1);
  EXPECT_FALSE(a.singular());
}

TEST(TolerancePolicy, SameDecisionsAtEveryLengthScale) {
  const Robot puma = moro::load_robot(MORO_SOURCE_DIR "/robots/puma560.yaml");
  const Robot scara = moro::load_robot(MORO_SOURCE_DIR "/robots/scara.yaml");
  const Robot arms[] = {planar({1, 1}), planar({0.4, 0.3, 0.2}), puma, scara};
  const char* tasks[] = {"vx", "vx,vy", "position", "full", "wz,vx"};
  std::mt19937_64 rng(7);
  for (const Robot& arm : arms) {
    // Generic configurations and, for each arm, ones on and right next to its singular set.
    std::vector<Eigen::VectorXd> qs;
    for (int i = 0; i < 4; ++i) qs.push_back(moro::random_configuration(arm, rng));
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(arm.dof());
    qs.push_back(q0);
    for (double eps : {1e-12, 1e-6}) {
      Eigen::VectorXd q = q0;
      q(arm.dof() - 1) = eps;
      if (arm.dof() > 1) q(1) = eps;
      qs.push_back(q);
    }
    for (const char* task_name : tasks) {
      const Task task = moro::parse_task(task_name);
      TaskAnalysis unit(arm, task, Target::tool());
      std::vector<int> ranks;
      for (const auto& q : qs) {
        unit.compute(q);
        ranks.push_back(unit.rank());
      }
      for (double s = 1e-12; s <= 1.01e12; s *= 1e3) {
        const Robot r = scaled(arm, s);
        TaskAnalysis a(r, task, Target::tool());
        SCOPED_TRACE(arm.name() + " task " + task_name + " scale " + std::to_string(s));
        ASSERT_EQ(a.rank_max(), unit.rank_max());
        // The tolerance is in length units for any task with linear rows: it scales with s.
        if (task.rows[0] < 3 || task.size() > 1) {
          EXPECT_NEAR(a.tolerance() / s, unit.tolerance(), 1e-9 * unit.tolerance());
        }
        for (size_t i = 0; i < qs.size(); ++i) {
          a.compute(scaled_q(r, qs[i], s));
          EXPECT_EQ(a.rank(), ranks[i]) << "configuration " << i;
        }
      }
    }
  }
}

TEST(TolerancePolicy, NearSingularTwoLinkArmByClosedForm) {
  // sigma1 sigma2 = a1 a2 |sin q2| and sigma1 ~ |J|: at q2 = 1e-12 sigma2 ~ 4.5e-13 * unit,
  // far below 1e-10 S; at q2 = 1e-6 it is ~4.5e-7 * unit, far above. At every length scale.
  for (double s : {1e-11, 1.0, 1e9}) {
    const Robot r = planar({1 * s, 1 * s});
    TaskAnalysis a(r, moro::parse_task("vx,vy"), Target::tool());
    a.compute(Eigen::Vector2d(0.3, 1e-12));
    const Eigen::VectorXd& sv = a.singular_values();
    // (sigma2 carries round-off of order eps sigma1, 1e-3 of its value here)
    EXPECT_NEAR(sv(0) * sv(1), s * s * std::sin(1e-12), 1e-3 * s * s * 1e-12);
    EXPECT_EQ(a.rank(), 1);
    EXPECT_TRUE(a.singular());
    a.compute(Eigen::Vector2d(0.3, 1e-6));
    EXPECT_EQ(a.rank(), 2);
    EXPECT_FALSE(a.singular());
    // The full task of a planar arm mixes vx, vy with wz: decided on scaled rows, so a
    // 1e-11 m arm is as regular as a 1 m one.
    TaskAnalysis full(r, Task::full(), Target::tool());
    EXPECT_EQ(full.rank_max(), 2);
    full.compute(Eigen::Vector2d(0.3, 0.8));
    EXPECT_EQ(full.rank(), 2);  // two joints: rank 2 of rank_max 2 (min(m, n) = 2)
    EXPECT_FALSE(full.singular());
  }
}

TEST(TolerancePolicy, RankAndSingularityCheckAgree) {
  const Robot puma = moro::load_robot(MORO_SOURCE_DIR "/robots/puma560.yaml");
  const Robot r2 = planar({1, 1});
  std::mt19937_64 rng(3);
  for (const Robot* arm : {&r2, &puma}) {
    for (const char* task_name : {"full", "position", "vx,vy", "vx"}) {
      moro::SingularityOptions so;
      so.task = moro::parse_task(task_name);
      TaskAnalysis a(*arm, so.task, Target::tool());
      TaskAnalysis b(*arm, so.task, Target::tool());
      for (int i = 0; i < 30; ++i) {
        Eigen::VectorXd q = moro::random_configuration(*arm, rng);
        // A third of them right next to (or on) the q_2 = 0 / q_5 = 0 singular sets.
        if (i % 3 == 0) q(1) = i % 2 ? 0.0 : 1e-12;
        if (i % 3 == 1 && arm->dof() >= 5) q(4) = i % 2 ? 0.0 : 1e-12;
        a.compute(q);
        const moro::SingularityCheck c = moro::check_singularity(b, q);
        const moro::SingularityCheck d = moro::check_singularity(
            *arm, q, so, moro::estimate_rank_max(*arm, so.task, Target::tool()).rank_max);
        EXPECT_EQ(c.singular, a.singular());
        EXPECT_EQ(c.rank, a.rank());
        EXPECT_EQ(d.singular, a.singular());
        EXPECT_EQ(c.tolerance, a.tolerance());
        EXPECT_EQ(c.lost_directions.cols(), a.rank_max() - a.rank());
      }
    }
  }
}

TEST(TolerancePolicy, LostDirectionsLeaveOutWhatNoConfigurationReaches) {
  // Planar 3R, task vx,vy,vz: vz is never reachable (rank_max 2). Stretched, the arm also loses
  // the radial direction (cos q1, sin q1, 0) and only that.
  const Robot r = planar({0.4, 0.3, 0.2});
  TaskAnalysis a(r, moro::parse_task("vx,vy,vz"), Target::tool());
  ASSERT_EQ(a.rank_max(), 2);
  const double q1 = 0.7;
  a.compute(Eigen::Vector3d(q1, 0, 0));
  ASSERT_EQ(a.rank(), 1);
  const Eigen::MatrixXd L = a.lost_directions();
  ASSERT_EQ(L.cols(), 1);
  EXPECT_NEAR(std::abs(L(0, 0) * std::cos(q1) + L(1, 0) * std::sin(q1)), 1.0, 1e-9);
  EXPECT_NEAR(L(2, 0), 0.0, 1e-9);
  a.compute(Eigen::Vector3d(q1, 0.5, 0.2));
  EXPECT_EQ(a.lost_directions().cols(), 0);
}

TEST(TolerancePolicy, GivenToleranceIsAbsoluteOnTheSingularValuesOfJ) {
  // The 2R arm's full-task Jacobian at (q1, q2), rows vx, vy, wz (vz, wx, wy are zero); its
  // singular values from an SVD in the test, and a --tol between them.
  const double q1 = 0.2, q2 = 0.1;
  Eigen::Matrix<double, 3, 2> J;
  J << -std::sin(q1) - std::sin(q1 + q2), -std::sin(q1 + q2), std::cos(q1) + std::cos(q1 + q2),
      std::cos(q1 + q2), 1, 1;
  const Eigen::Vector2d sv = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
  moro::TolerancePolicy p;
  p.tol = 0.5 * (sv(0) + sv(1));
  TaskAnalysis a(planar({1, 1}), Task::full(), Target::tool(), p);
  a.compute(Eigen::Vector2d(q1, q2));
  EXPECT_NEAR(a.singular_values()(0), sv(0), 1e-12);
  EXPECT_NEAR(a.singular_values()(1), sv(1), 1e-12);
  EXPECT_EQ(a.rank(), 1);
  EXPECT_FALSE(a.decides_scaled());
  EXPECT_EQ(a.tolerance(), *p.tol);
}

TEST(TolerancePolicy, PrismaticColumnsAreScaledToo) {
  // A revolute-prismatic arm in a tiny length unit: the prismatic column (unit-free) would
  // dwarf the revolute one (a length) without column scaling; rank and null space keep their
  // meaning. RP arm in the plane: q1 about z, then slide along x1 (alpha = pi/2 turns z1 to x).
  for (double s : {1e-12, 1.0, 1e12}) {
    std::vector<DHJoint> js(2);
    js[0].alpha = M_PI / 2;
    js[1].type = moro::JointType::Prismatic;
    js[1].limits = moro::Limits{0.5 * s, 1.5 * s};
    const Robot r(js, "rp");
    TaskAnalysis a(r, moro::parse_task("vx,vy"), Target::tool());
    EXPECT_EQ(a.rank_max(), 2);
    a.compute(Eigen::Vector2d(0.3, 1.0 * s));
    EXPECT_EQ(a.rank(), 2) << s;
    a.compute(Eigen::Vector2d(0.3, 0.0));  // at the axis: the revolute joint moves nothing
    EXPECT_EQ(a.rank(), 1) << s;
    const moro::NullSpace ns = a.null_space();
    ASSERT_EQ(ns.basis.cols(), 1);
    EXPECT_NEAR(std::abs(ns.basis(0, 0)), 1.0, 1e-12);  // the pure q1 motion
  }
}

TEST(TolerancePolicy, RankIsNotCappedOutsideTheSampledLimits) {
  // Joint 2 locked by its limits [0, 0]: within them the 2R arm is stretched, rank_max 1 for
  // vx,vy. Outside them (q2 = 1.5, computed as data) both directions are there: rank 2, and the
  // null space is empty rather than a "null" vector that J moves (J N != 0).
  std::vector<DHJoint> js(2);
  js[0].a = js[1].a = 1;
  js[1].limits = moro::Limits{0, 0};
  TaskAnalysis a(Robot(js, "locked"), moro::parse_task("vx,vy"), Target::tool());
  EXPECT_EQ(a.rank_max(), 1);
  a.compute(Eigen::Vector2d(0, 1.5));
  EXPECT_EQ(a.rank(), 2);
  EXPECT_FALSE(a.singular());
  EXPECT_EQ(a.null_space().basis.cols(), 0);
  EXPECT_TRUE(a.condition().has_value());
  EXPECT_NEAR(a.manipulability(), std::sin(1.5), 1e-12);  // a1 a2 |sin q2|
}

TEST(TolerancePolicy, DecisionWithoutTheScaledSvdIsTheScaledOne) {
  // compute() skips the SVD of D J C where J's own singular values settle the decision; over
  // mixed arms and tasks, generic and near-singular configurations, the rank must be what the
  // SVD of D J C (computed here from the decision matrix) gives.
  const Robot arms[] = {moro::load_robot(MORO_SOURCE_DIR "/robots/puma560.yaml"),
                        moro::load_robot(MORO_SOURCE_DIR "/robots/stanford_arm.yaml"),
                        moro::load_robot(MORO_SOURCE_DIR "/robots/cylindrical_rpp.yaml"),
                        scaled(moro::load_robot(MORO_SOURCE_DIR "/robots/ur5.yaml"), 1e-6)};
  std::mt19937_64 rng(11);
  int checked = 0;
  for (const Robot& arm : arms)
    for (const char* task : {"full", "position", "wz,vx,vy"}) {
      TaskAnalysis a(arm, moro::parse_task(task), Target::tool());
      for (int i = 0; i < 40; ++i) {
        Eigen::VectorXd q = moro::random_configuration(arm, rng);
        if (i % 2) q(arm.dof() - 2) = i % 4 == 1 ? 0.0 : 1e-9 * (i % 7);  // near a wrist set
        a.compute(q);
        const int rank = a.rank();
        const Eigen::VectorXd sd =
            Eigen::JacobiSVD<Eigen::MatrixXd>(a.decision_matrix()).singularValues();
        EXPECT_EQ(rank, (sd.array() > a.tolerance()).count()) << arm.name() << " " << task;
        ++checked;
      }
    }
  EXPECT_EQ(checked, 4 * 3 * 40);
}

}  // namespace

}  // namespace unity_test_tolerance_policy
