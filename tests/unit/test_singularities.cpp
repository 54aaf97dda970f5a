// Singularity check and search against closed forms: the planar 2R and 3R arms (det = a1 a2 s2,
// collinear links) and the Puma 560 (wrist s5 = 0, elbow d4 c3 + a3 s3 = 0, shoulder
// a2 c2 + a3 c23 - d4 s23 = 0; Corke & Armstrong-Helouvry 1994, Craig Sec. 5.8).
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <set>
#include <string>

#include "moro/kinematics.hpp"
#include "moro/robot_file.hpp"
#include "moro/singularities.hpp"
#include "test_singularities_robots.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_singularities {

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

Robot library_robot(const std::string& file) {
  return load_robot(std::string(MORO_SOURCE_DIR) + "/robots/" + file);
}

using FamilyKeys = std::set<std::pair<int, std::vector<int>>>;

FamilyKeys keys(const SearchResult& r) {
  FamilyKeys out;
  for (const SingularFamily& f : r.families) out.insert({f.rank, f.depends_on});
  return out;
}

// The rank of the full geometric Jacobian at q, from its SVD (singular values above 1e-8 of the
// largest: the examples are singular to ~1e-15, regular ones far above 1e-8).
int svd_rank(const Robot& robot, const Eigen::VectorXd& q) {
  const Eigen::MatrixXd J = jacobian(robot, forward(robot, q));
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
  int r = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i) r += sv(i) > 1e-8 * sv(0);
  return r;
}

// What must hold for any seed and sample count: a one-joint family has values, each a root of
// that joint alone (the examples' other joints kept), and every `meets` index names a family.
void expect_well_formed(const Robot& robot, const SearchResult& r, const std::string& what) {
  SingularityOptions so;
  for (const SingularFamily& f : r.families) {
    EXPECT_TRUE(f.meets.empty()) << what;
    if (f.depends_on.size() != 1) continue;
    EXPECT_FALSE(f.values.empty()) << what << ": " << describe(robot, f, false);
    for (double v : f.values) {
      Eigen::VectorXd q = f.examples.front();
      q(f.depends_on[0] - 1) = v;
      EXPECT_LT(svd_rank(robot, q), r.rank_max) << what << " value " << v;
    }
  }
  for (const SingularFamily& f : r.intersections) {
    EXPECT_FALSE(f.meets.empty()) << what;
    for (int i : f.meets) {
      EXPECT_GE(i, 0) << what;
      EXPECT_LT(i, static_cast<int>(r.families.size())) << what;
    }
  }
}

}  // namespace

TEST(SingularitySearch, Puma560ElbowValueWhereExamplesSitNearTheShoulder) {
  // Seed 3, 1500 starts: the first elbow example has q2 ~ pi/2, where a shoulder root of q3
  // (-1.49411) lies closer to the elbow root than the scan step; the values must still be the
  // closed form's single root, d4 c3 + a3 s3 = 0.
  const Robot puma = library_robot("puma560.yaml");
  const SearchResult r = search(puma, "full", 1500, 3);
  bool elbow = false;
  for (const SingularFamily& f : r.families)
    if (f.depends_on == std::vector<int>{3}) {
      elbow = true;
      ASSERT_EQ(f.values.size(), 1u);
      EXPECT_NEAR(f.values[0], std::atan2(-0.4318, 0.0203), 1e-9);
      EXPECT_EQ(describe(puma, f, false), "q3 = -1.52382");
    }
  EXPECT_TRUE(elbow);
  expect_well_formed(puma, r, "puma560 seed 3");
}

TEST(SingularitySearch, FamiliesStableAcrossSeedsAndSampleCounts) {
  for (const std::string file :
       {"puma560.yaml", "ur5.yaml", "planar_3r.yaml", "stanford_arm.yaml", "scara.yaml"}) {
    const Robot robot = library_robot(file);
    const FamilyKeys reference = keys(search(robot, "full", 200, 1));
    EXPECT_FALSE(reference.empty()) << file;
    // Kept cheap (it runs under the sanitizers too): 6 seeds at 50 starts, 2 more at 200 (seed 1
    // at 200 is the reference).
    for (std::uint64_t seed = 1; seed <= 6; ++seed)
      for (int samples : {50, 200}) {
        if (samples == 200 && (seed == 1 || seed > 3)) continue;
        const std::string what =
            file + " seed " + std::to_string(seed) + " samples " + std::to_string(samples);
        const SearchResult r = search(robot, "full", samples, seed);
        expect_well_formed(robot, r, what);
        if (samples >= 200) {
          EXPECT_EQ(keys(r), reference) << what;
        }
      }
  }
}

TEST(SingularitySearch, PrismaticStepsScaleWithTheRange) {
  // Cylindrical RPP arm in millimetres with strokes of 0..2000 mm: the end point on the axis of
  // joint 1 (q3 = 0) is the only singularity of the position task, whatever the length unit.
  std::vector<DHJoint> joints(3);
  joints[0].d = 500;
  joints[1].type = JointType::Prismatic;
  joints[1].alpha = -M_PI / 2;
  joints[1].limits = Limits{0, 2000};
  joints[2].type = JointType::Prismatic;
  joints[2].limits = Limits{-2000, 2000};
  const Robot arm(joints, "rpp_mm");
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const SearchResult r = search(arm, "position", 100, seed);
    ASSERT_EQ(r.families.size(), 1u) << seed;
    EXPECT_EQ(r.families[0].depends_on, std::vector<int>({3})) << seed;
    ASSERT_EQ(r.families[0].values.size(), 1u) << seed;
    EXPECT_NEAR(r.families[0].values[0], 0.0, 1e-9) << seed;
  }
}

TEST(SingularitySearch, KukaIiwaIntersectionsCarryTheirRank) {
  const Robot iiwa = library_robot("kuka_iiwa.yaml");
  // Independently of the search: the rank drops to 4 and to 3 at these configurations.
  Eigen::VectorXd q4(7), q0 = Eigen::VectorXd::Zero(7);
  q4 << 0.3, 0, 0.5, 0, 0.4, 0, 0.1;
  ASSERT_EQ(svd_rank(iiwa, q4), 4);
  ASSERT_EQ(svd_rank(iiwa, q0), 3);
  const SearchResult r = search(iiwa, "full");
  EXPECT_EQ(r.rank_max, 6);
  std::set<int> ranks;
  for (const SingularFamily& f : r.families) {
    EXPECT_EQ(f.rank, 5);
    for (const Eigen::VectorXd& q : f.examples) EXPECT_EQ(svd_rank(iiwa, q), 5) << q.transpose();
  }
  for (const SingularFamily& f : r.intersections) {
    ranks.insert(f.rank);
    EXPECT_LT(f.rank, 5);
    ASSERT_FALSE(f.examples.empty());
    for (const Eigen::VectorXd& q : f.examples)
      EXPECT_EQ(svd_rank(iiwa, q), f.rank) << describe(iiwa, f, false) << ": " << q.transpose();
  }
  EXPECT_TRUE(ranks.count(4)) << "no intersection of rank 4";
  EXPECT_TRUE(ranks.count(3)) << "no intersection of rank 3";
  expect_well_formed(iiwa, r, "kuka_iiwa");
}

TEST(SingularitySearch, StrataSitOnTheirSetAndMeetOnlyFamiliesThroughThem) {
  // iiwa: with q2 = q4 = q6 = 0 axes 1, 3, 5 and 7 are collinear: rank 4 whatever q1, q3, q5,
  // q7 (checked by SVD here), so that stratum depends on exactly q2, q4, q6.
  const Robot iiwa = library_robot("kuka_iiwa.yaml");
  std::mt19937_64 rng(5);
  for (int i = 0; i < 5; ++i) {
    Eigen::VectorXd q = moro::random_configuration(iiwa, rng);
    q(1) = q(3) = q(5) = 0;
    ASSERT_EQ(svd_rank(iiwa, q), 4);
  }
  const SearchResult r = search(iiwa, "full");
  bool found = false;
  for (const SingularFamily& f : r.intersections)
    found = found || (f.rank == 4 && f.depends_on == std::vector<int>{2, 4, 6});
  EXPECT_TRUE(found) << "no rank-4 stratum depending on q2, q4, q6";
  // Puma, seed 3: the shoulder-elbow crossing (q2, q3) = (pi/2, atan2(-d4, a3)) meets the
  // elbow and shoulder families, not the wrist (q5 = 0), which merely passes nearby an example.
  moro::SearchOptions so;
  so.samples = 1500;
  so.seed = 3;
  const Robot puma = library_robot("puma560.yaml");
  const SearchResult p = moro::search_singularities(puma, so);
  for (const SingularFamily& f : p.intersections) {
    if (f.depends_on != std::vector<int>{2, 3}) continue;
    for (int m : f.meets)
      EXPECT_NE(p.families[static_cast<size_t>(m)].depends_on, std::vector<int>{5});
  }
}

TEST(SingularitySearch, GeometryMostTellingFirstWithoutImpliedFacts) {
  // UR5 wrist, q5 in {0, pi}: axes 4 and 6 parallel (offset d5: not collinear); Puma wrist:
  // collinear, which implies parallel (not listed).
  const Robot ur5 = library_robot("ur5.yaml");
  const SearchResult u = search(ur5, "full");
  bool wrist = false, shoulder = false;
  for (const SingularFamily& f : u.families) {
    if (f.depends_on == std::vector<int>{5}) {
      wrist = true;
      ASSERT_FALSE(f.geometry.empty());
      EXPECT_EQ(describe(f.geometry.front()), "axes 4 and 6 parallel");
    }
    if (f.depends_on == std::vector<int>({2, 3, 4})) {
      shoulder = true;
      ASSERT_FALSE(f.geometry.empty());
      // The point where the axes of joints 5 and 6 cross lies in the plane of axes 1 and 2:
      // checked here from the frames of every example.
      EXPECT_EQ(describe(f.geometry.front()),
                "the crossing of axes 5 and 6 in the plane of axes 1 and 2");
      EXPECT_EQ(describe(ur5, f, false),
                "the crossing of axes 5 and 6 in the plane of axes 1 and 2 (q2, q3, q4)");
      for (const Eigen::VectorXd& q : f.examples) {
        const Frames F = forward(ur5, q);
        const Eigen::Vector3d n = F.z(0).cross(F.z(1)).normalized();
        // Axes 5 and 6 (z4, z5) cross at o5 (a5 = 0, alpha5 = -pi/2).
        EXPECT_NEAR(n.dot(F.r_o(5) - F.r_o(0)), 0.0, 1e-9) << q.transpose();
      }
    }
  }
  EXPECT_TRUE(wrist && shoulder);
  const SearchResult p = search(puma560(), "full");
  for (const SingularFamily& f : p.families)
    if (f.depends_on == std::vector<int>{5}) {
      ASSERT_FALSE(f.geometry.empty());
      EXPECT_EQ(describe(f.geometry.front()), "axes 4 and 6 collinear");
      for (const GeometricFact& g : f.geometry) EXPECT_NE(describe(g), "axes 4 and 6 parallel");
    }
}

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

}  // namespace unity_test_singularities
