// Singularity check and search against closed forms: the planar 2R and 3R arms (det = a1 a2 s2,
// collinear links) and the Puma 560 (wrist s5 = 0, elbow d4 c3 + a3 s3 = 0, shoulder
// a2 c2 + a3 c23 - d4 s23 = 0; Corke & Armstrong-Helouvry 1994, Craig Sec. 5.8).
#include <gtest/gtest.h>

#include <cmath>

#include "moro/kinematics.hpp"
#include "moro/singularities.hpp"
#include "test_singularities_robots.hpp"

using namespace moro;
using moro::test::planar;
using moro::test::puma560;

namespace {

SearchResult search(const Robot& r, const std::string& task, int samples = 200,
                    std::uint64_t seed = 1) {
  SearchOptions o;
  o.singularity.task = parse_task(task);
  o.samples = samples;
  o.seed = seed;
  return search_singularities(r, o);
}

}  // namespace

TEST(SingularitySearch, Planar2RHasOneFamilyAtQ2ZeroOrPi) {
  const SearchResult r = search(planar({1, 1}), "vx,vy");
  EXPECT_EQ(r.rank_max, 2);
  ASSERT_EQ(r.families.size(), 1u);
  const SingularFamily& f = r.families[0];
  EXPECT_EQ(f.rank, 1);
  EXPECT_EQ(f.depends_on, std::vector<int>({2}));
  EXPECT_EQ(f.independent_of, std::vector<int>({1}));
  ASSERT_EQ(f.values.size(), 2u);
  EXPECT_NEAR(f.values[0], 0.0, 1e-9);
  EXPECT_NEAR(f.values[1], M_PI, 1e-9);
  EXPECT_EQ(describe(planar({1, 1}), f, false), "q2 ∈ {0, π}");
}

TEST(SingularitySearch, Planar3RWithOrientationDependsOnQ2Only) {
  const SearchResult r = search(planar({1, 0.8, 0.5}), "vx,vy,wz");
  ASSERT_EQ(r.families.size(), 1u);
  const SingularFamily& f = r.families[0];
  EXPECT_EQ(f.depends_on, std::vector<int>({2}));
  EXPECT_EQ(f.independent_of, std::vector<int>({1, 3}));
  ASSERT_EQ(f.values.size(), 2u);
  EXPECT_NEAR(f.values[0], 0.0, 1e-9);
  EXPECT_NEAR(f.values[1], M_PI, 1e-9);
}

TEST(SingularitySearch, Planar3RPositionIsStretchedOrFoldedOnly) {
  const SearchResult r = search(planar({1, 0.8, 0.5}), "vx,vy");
  ASSERT_EQ(r.families.size(), 1u);
  const SingularFamily& f = r.families[0];
  EXPECT_EQ(f.depends_on, std::vector<int>({2, 3}));
  EXPECT_EQ(f.independent_of, std::vector<int>({1}));
  EXPECT_TRUE(f.curve.empty());
  ASSERT_EQ(f.points.size(), 4u);
  const double expected[4][2] = {{0, 0}, {0, M_PI}, {M_PI, 0}, {M_PI, M_PI}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(f.points[static_cast<size_t>(i)](0), expected[i][0], 1e-9);
    EXPECT_NEAR(f.points[static_cast<size_t>(i)](1), expected[i][1], 1e-9);
  }
}

TEST(SingularitySearch, Puma560WristElbowShoulder) {
  const Robot puma = puma560();
  const double a2 = 0.4318, a3 = 0.0203, d4 = 0.4318;
  const SearchResult r = search(puma, "full");
  EXPECT_EQ(r.rank_max, 6);
  ASSERT_EQ(r.families.size(), 3u);
  bool wrist = false, elbow = false, shoulder = false;
  for (const SingularFamily& f : r.families) {
    EXPECT_EQ(f.rank, 5);
    if (f.depends_on == std::vector<int>{5}) {
      wrist = true;
      EXPECT_EQ(f.independent_of, std::vector<int>({1, 2, 3, 4, 6}));
      ASSERT_EQ(f.values.size(), 1u);
      EXPECT_NEAR(f.values[0], 0.0, 1e-9);
      EXPECT_EQ(describe(puma, f, false), "q5 = 0");
    } else if (f.depends_on == std::vector<int>{3}) {
      elbow = true;
      // d4 c3 + a3 s3 = 0 within q3 in [-225, 45] deg: only atan2(-d4, a3) (-87.3 deg).
      ASSERT_EQ(f.values.size(), 1u);
      EXPECT_NEAR(f.values[0], std::atan2(-d4, a3), 1e-9);
    } else if (f.depends_on == std::vector<int>({2, 3})) {
      shoulder = true;
      ASSERT_GE(f.curve.size(), 10u);
      for (const Eigen::Vector2d& p : f.curve) {
        const double c2 = std::cos(p(0)), c23 = std::cos(p(0) + p(1)), s23 = std::sin(p(0) + p(1));
        EXPECT_NEAR(a2 * c2 + a3 * c23 - d4 * s23, 0.0, 1e-9) << p.transpose();
      }
    }
  }
  EXPECT_TRUE(wrist && elbow && shoulder);
}

TEST(SingularitySearch, SameSeedSameResult) {
  const Robot puma = puma560();
  const SearchResult a = search(puma, "full", 30, 42), b = search(puma, "full", 30, 42);
  ASSERT_EQ(a.families.size(), b.families.size());
  for (size_t i = 0; i < a.families.size(); ++i) {
    EXPECT_EQ(a.families[i].values, b.families[i].values);
    ASSERT_EQ(a.families[i].examples.size(), b.families[i].examples.size());
    for (size_t e = 0; e < a.families[i].examples.size(); ++e)
      EXPECT_EQ(a.families[i].examples[e], b.families[i].examples[e]);
  }
}

TEST(SingularityCheck, Planar2RLostDirectionIsRadialAndNullMotionMovesNothing) {
  const Robot r = planar({1, 1});
  SingularityOptions o;
  o.task = parse_task("vx,vy");
  const double q1 = 0.3;
  const SingularityCheck c = check_singularity(r, Eigen::Vector2d(q1, 0), o, 2);
  EXPECT_TRUE(c.singular);
  EXPECT_EQ(c.rank, 1);
  ASSERT_EQ(c.lost_directions.cols(), 1);
  // Both links along (cos q1, sin q1): every tip velocity is perpendicular to it.
  EXPECT_NEAR(std::abs(c.lost_directions.col(0).dot(Eigen::Vector2d(std::cos(q1), std::sin(q1)))),
              1.0, 1e-12);
  // J = [-2s -s; 2c c]: J (1, -2) = 0.
  ASSERT_EQ(c.null_motions.cols(), 1);
  EXPECT_NEAR(std::abs(c.null_motions.col(0).dot(Eigen::Vector2d(1, -2) / std::sqrt(5.0))), 1.0,
              1e-12);
  const SingularityCheck regular = check_singularity(r, Eigen::Vector2d(q1, 1.0), o, 2);
  EXPECT_FALSE(regular.singular);
  EXPECT_EQ(regular.lost_directions.cols(), 0);
  // sigma_1 sigma_2 = |det J| = a1 a2 |s2|.
  EXPECT_NEAR(regular.singular_values(0) * *regular.sigma_min, std::sin(1.0), 1e-12);
}

TEST(SingularityCheck, LostDirectionsLeaveOutWhatThePlanarArmNeverReaches) {
  // Full 6-row task of a planar 3R arm: vz, wx, wy are never reachable (rank_max 3); at q2 = 0
  // one more direction, in the plane, is lost.
  const Robot r = planar({1, 0.8, 0.5});
  SingularityOptions o;
  const SingularityCheck c = check_singularity(r, Eigen::Vector3d(0.4, 0, -0.7), o, 3);
  EXPECT_TRUE(c.singular);
  ASSERT_EQ(c.lost_directions.cols(), 1);
  const Eigen::VectorXd u = c.lost_directions.col(0);
  EXPECT_NEAR(u.norm(), 1.0, 1e-12);
  EXPECT_NEAR(u(2), 0.0, 1e-9);  // vz
  EXPECT_NEAR(u(3), 0.0, 1e-9);  // wx
  EXPECT_NEAR(u(4), 0.0, 1e-9);  // wy
  Frames f = forward(r, Eigen::Vector3d(0.4, 0, -0.7));
  EXPECT_LT((u.transpose() * jacobian(r, f)).norm(), 1e-12);
}

TEST(SingularityCheck, Puma560WristLostDirectionAnnihilatesJ) {
  const Robot puma = puma560();
  Eigen::VectorXd q(6);
  q << 0.3, 0.5, -0.4, 1.1, 0.0, -0.6;
  const SingularityCheck c = check_singularity(puma, q, SingularityOptions{}, 6);
  EXPECT_TRUE(c.singular);
  ASSERT_EQ(c.lost_directions.cols(), 1);
  ASSERT_EQ(c.null_motions.cols(), 1);
  const Jacobian J = jacobian(puma, forward(puma, q));
  EXPECT_LT((c.lost_directions.col(0).transpose() * J).norm(), 1e-12);
  EXPECT_LT((J * c.null_motions.col(0)).norm(), 1e-12);
  // Axes 4 and 6 line up: turning them in opposite directions moves nothing.
  EXPECT_NEAR(std::abs(c.null_motions(3, 0)), std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(c.null_motions(3, 0), -c.null_motions(5, 0), 1e-9);
}
