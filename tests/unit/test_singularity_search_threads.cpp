// The singularity search spreads its starts over threads: the result must be the same, to the
// bit, for any thread count.
#include <gtest/gtest.h>

#include <cstring>

#include "moro/singularities.hpp"
#include "test_singularities_robots.hpp"

namespace unity_test_singularity_search_threads {

using namespace moro;

namespace {

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

void expect_same(const std::vector<SingularFamily>& a, const std::vector<SingularFamily>& b,
                 const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    const SingularFamily &x = a[i], &y = b[i];
    const std::string w = what + " family " + std::to_string(i);
    EXPECT_EQ(x.rank, y.rank) << w;
    EXPECT_EQ(x.depends_on, y.depends_on) << w;
    EXPECT_EQ(x.independent_of, y.independent_of) << w;
    EXPECT_EQ(x.values, y.values) << w;
    EXPECT_EQ(x.hits, y.hits) << w;
    EXPECT_EQ(x.meets, y.meets) << w;
    ASSERT_EQ(x.curve.size(), y.curve.size()) << w;
    for (size_t k = 0; k < x.curve.size(); ++k) EXPECT_TRUE(x.curve[k] == y.curve[k]) << w;
    ASSERT_EQ(x.points.size(), y.points.size()) << w;
    for (size_t k = 0; k < x.points.size(); ++k) EXPECT_TRUE(x.points[k] == y.points[k]) << w;
    ASSERT_EQ(x.examples.size(), y.examples.size()) << w;
    for (size_t k = 0; k < x.examples.size(); ++k)
      EXPECT_TRUE(same_bits(x.examples[k], y.examples[k])) << w;
    EXPECT_TRUE(same_bits(x.lost_directions, y.lost_directions)) << w;
    ASSERT_EQ(x.geometry.size(), y.geometry.size()) << w;
    for (size_t k = 0; k < x.geometry.size(); ++k)
      EXPECT_EQ(describe(x.geometry[k]), describe(y.geometry[k])) << w;
  }
}

}  // namespace

TEST(SingularitySearch, SameResultForAnyThreadCount) {
  // A Puma (families meeting, lower strata) at few starts, kept cheap for the sanitizer build.
  const Robot robot = test::puma560();
  SearchOptions o;
  o.samples = 24;
  o.threads = 1;
  const SearchResult one = search_singularities(robot, o);
  ASSERT_FALSE(one.families.empty());
  for (int threads : {2, 3}) {
    o.threads = threads;
    const SearchResult r = search_singularities(robot, o);
    const std::string what = std::to_string(threads) + " threads";
    EXPECT_EQ(r.started, one.started) << what;
    EXPECT_EQ(r.converged, one.converged) << what;
    EXPECT_EQ(r.budget_exhausted, one.budget_exhausted) << what;
    expect_same(r.families, one.families, what);
    expect_same(r.intersections, one.intersections, what);
  }
}

}  // namespace unity_test_singularity_search_threads
