// What every search result must satisfy, checked with the check mode on textbook and random
// arms: examples are singular; a joint claimed independent can take any value in its range and
// the arm stays singular; a small change of a joint claimed dependent restores the rank.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "moro/singularities.hpp"
#include "test_singularities_robots.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_singularities_properties {

using namespace moro;

namespace {

void expect_claims_hold(const Robot& robot, const std::string& task, int samples,
                        std::uint64_t seed) {
  SearchOptions o;
  o.singularity.task = parse_task(task);
  o.samples = samples;
  o.seed = seed;
  const SearchResult r = search_singularities(robot, o);
  auto singular = [&](const Eigen::VectorXd& q) {
    return check_singularity(robot, q, o.singularity, r.rank_max).singular;
  };
  std::vector<SingularFamily> all = r.families;
  all.insert(all.end(), r.intersections.begin(), r.intersections.end());
  for (const SingularFamily& f : all) {
    const std::string what =
        robot.name() + " task " + task + " family " + describe(robot, f, false);
    ASSERT_FALSE(f.examples.empty()) << what;
    EXPECT_LE(f.examples.size(), 5u);
    for (const Eigen::VectorXd& q : f.examples) {
      ASSERT_TRUE(singular(q)) << what << " example " << q.transpose();
      for (int i : f.independent_of) {
        const Limits lim = sampling_range(robot, i);
        for (int t = 0; t <= 6; ++t) {
          Eigen::VectorXd qt = q;
          qt(i - 1) = lim.lo + (t + 0.37) / 7.0 * (lim.hi - lim.lo);
          EXPECT_TRUE(singular(qt))
              << what << ": q" << i << " = " << qt(i - 1) << " from " << q.transpose();
        }
      }
      if (f.meets.empty())
        for (int j : f.depends_on) {
          bool restored = false;
          for (double delta : {1e-4, -1e-4}) {
            Eigen::VectorXd qt = q;
            qt(j - 1) += delta;
            restored = restored || !singular(qt);
          }
          EXPECT_TRUE(restored) << what << ": changing q" << j << " from " << q.transpose();
        }
    }
    if (f.depends_on.size() == 1)
      for (double v : f.values) {
        Eigen::VectorXd q = f.examples.front();
        q(f.depends_on[0] - 1) = v;
        EXPECT_TRUE(singular(q)) << what << " value " << v;
      }
    for (const auto* set : {&f.curve, &f.points})
      for (const Eigen::Vector2d& p : *set) {
        Eigen::VectorXd q = f.examples.front();
        q(f.depends_on[0] - 1) = p(0);
        q(f.depends_on[1] - 1) = p(1);
        EXPECT_TRUE(singular(q)) << what << " point " << p.transpose();
      }
  }
}

}  // namespace

TEST(SingularityClaims, TextbookArms) {
  expect_claims_hold(moro::test::planar({1, 1}), "vx,vy", 100, 1);
  expect_claims_hold(moro::test::planar({1, 0.8, 0.5}), "vx,vy", 100, 2);
  expect_claims_hold(moro::test::planar({1, 0.8, 0.5}), "vx,vy,wz", 100, 3);
  expect_claims_hold(moro::test::puma560(), "full", 200, 4);
  expect_claims_hold(moro::test::puma560(), "position", 100, 5);
}

TEST(SingularityClaims, RandomArms) {
  std::mt19937_64 rng(2024);
  for (int n = 3; n <= 6; ++n) {
    const Robot arm = moro::test::random_arm(n, rng);
    expect_claims_hold(arm, "full", 60, static_cast<std::uint64_t>(n));
    expect_claims_hold(arm, "position", 60, static_cast<std::uint64_t>(n) + 10);
  }
}

}  // namespace unity_test_singularities_properties
