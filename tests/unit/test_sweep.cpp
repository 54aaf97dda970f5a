// Sweeps (include/moro/sweep.hpp): the documented sample formula, singular fractions known in
// closed form, the sketch's rank error, and summaries independent of shards and threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "moro/robot_file.hpp"
#include "moro/sweep.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_sweep {

namespace {

using moro::SweepSpec;
using moro::SweepSummary;

moro::Robot robot_file(const char* name) {
  return moro::load_robot(std::string(MORO_SOURCE_DIR) + "/robots/" + name);
}

// SplitMix64 as Vigna publishes it: a running state, one output per call.
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
};

TEST(Sweep, SplitMix64MatchesThePublishedSequence) {
  SplitMix64 g{0};
  EXPECT_EQ(g.next(), 0xE220A8397B1DCDAFULL);  // the first output from seed 0
  SplitMix64 h{12345};
  for (std::uint64_t i = 0; i < 100; ++i) ASSERT_EQ(moro::splitmix64_at(12345, i), h.next()) << i;
}

TEST(Sweep, SamplesFollowTheDocumentedFormula) {
  const moro::Robot puma = robot_file("puma560.yaml");
  SweepSpec spec;
  spec.seed = 7;
  spec.samples = 1000;
  SplitMix64 g{7};  // sample i, joint j is output i n + j (0-based), so read them in order
  for (long long i = 0; i < 4; ++i) {
    const Eigen::VectorXd q = moro::sweep_configuration(puma, spec, i);
    for (int j = 0; j < 6; ++j) {
      const double u = static_cast<double>(g.next() >> 11) / 9007199254740992.0;  // 2^53
      const moro::Limits& l = *puma.joint(j + 1).limits;
      EXPECT_DOUBLE_EQ(q(j), l.lo + (l.hi - l.lo) * u) << i << "," << j;
      EXPECT_GE(q(j), l.lo);
      EXPECT_LT(q(j), l.hi);
    }
  }
}

TEST(Sweep, GridIsMixedRadixWithJointOneFastest) {
  const moro::Robot r = robot_file("planar_2r.yaml");  // no limits: [-pi, pi]
  SweepSpec spec;
  spec.grid = 3;
  EXPECT_EQ(moro::sweep_count(r, spec), 9);
  const Eigen::VectorXd q5 = moro::sweep_configuration(r, spec, 5);  // digits (2, 1)
  EXPECT_EQ(q5(0), M_PI);
  EXPECT_NEAR(q5(1), 0, 1e-15);
  EXPECT_EQ(moro::sweep_configuration(r, spec, 0)(1), -M_PI);
  spec.grid = 1 << 16;
  const moro::Robot puma = robot_file("puma560.yaml");
  EXPECT_THROW(moro::sweep_count(puma, spec), std::invalid_argument);  // 2^96 > 2^62
}

moro::TaskAnalysis planar_xy() {
  return moro::TaskAnalysis(robot_file("planar_2r.yaml"), moro::parse_task("vx,vy"),
                            moro::Target::tool());
}

TEST(Sweep, Planar2RRandomSamplesAreNeverSingular) {
  SweepSpec spec;
  spec.samples = 2000;
  const SweepSummary s = moro::run_sweep(planar_xy(), spec, {}, 2);
  EXPECT_EQ(s.count, 2000u);
  EXPECT_EQ(s.singular, 0u);  // sin q2 = 0 has probability zero
  EXPECT_EQ(s.measures[0].count, 2000u);
}

TEST(Sweep, Planar2RGridSingularFractionIsTheShareOfZerosOfSinQ2) {
  // q2 in {-pi + 2 pi d / (K-1)}: sin q2 = 0 at -pi, 0, pi for odd K: 3 of the K values.
  for (int k : {5, 9}) {
    SweepSpec spec;
    spec.grid = k;
    const SweepSummary s = moro::run_sweep(planar_xy(), spec, {}, 1);
    EXPECT_EQ(s.count, static_cast<std::uint64_t>(k * k));
    EXPECT_EQ(s.singular, static_cast<std::uint64_t>(3 * k)) << k;
    // manipulability a1 a2 |sin q2| = 1 at q2 = +-pi/2 (grid points for K = 5, 9)
    EXPECT_NEAR(s.measures[4].max.value, 1.0, 1e-12);
  }
}

void expect_same(const SweepSummary& a, const SweepSummary& b, const std::string& what) {
  EXPECT_EQ(a.count, b.count) << what;
  EXPECT_EQ(a.singular, b.singular) << what;
  EXPECT_EQ(a.above, b.above) << what;
  for (int m = 0; m < moro::kSweepMeasures; ++m) {
    const moro::MeasureSummary &x = a.measures[m], &y = b.measures[m];
    EXPECT_EQ(x.count, y.count) << what << " " << m;
    EXPECT_EQ(x.exact, y.exact) << what << " " << m;
    EXPECT_EQ(x.sketch.sorted(), y.sketch.sorted()) << what << " " << m;
    EXPECT_EQ(x.min.index, y.min.index) << what << " " << m;
    EXPECT_EQ(x.max.index, y.max.index) << what << " " << m;
    EXPECT_EQ(x.min.value, y.min.value) << what << " " << m;
    EXPECT_EQ(x.max.value, y.max.value) << what << " " << m;
  }
  EXPECT_EQ(a.sorted_voxels(), b.sorted_voxels()) << what;
  EXPECT_TRUE(a.voxels == b.voxels) << what << ": the voxels' first sample indices differ";
  EXPECT_EQ(a.lo, b.lo) << what;
  EXPECT_EQ(a.hi, b.hi) << what;
}

TEST(Sweep, ShardsAndThreadsGiveTheSummaryOfOneProcess) {
  const moro::TaskAnalysis a(robot_file("puma560.yaml"), moro::Task::full(), moro::Target::tool());
  for (long long exact_limit : {100000LL, 0LL}) {  // exact values, then the sketch
    SweepSpec spec;
    spec.samples = 300;
    spec.workspace = true;
    spec.exact_limit = exact_limit;
    const SweepSummary whole = moro::run_sweep(a, spec, {}, 1);
    expect_same(moro::run_sweep(a, spec, {}, 3), whole, "3 threads");
    for (long long n = 1; n <= 8; ++n) {
      SweepSummary merged;
      for (long long k = n; k >= 1; --k) {  // in reverse order, to show the merge is order-free
        const SweepSummary part = moro::run_sweep(a, spec, moro::Shard{k, n}, 2);
        if (k == n)
          merged = part;
        else
          merged.merge(part);
      }
      merged.finish();
      expect_same(merged, whole, std::to_string(n) + " shards");
    }
  }
}

TEST(Sweep, ExtremeTiesGoToTheSmallerIndexInAnyMergeOrder) {
  SweepSummary a, b;
  a.measures[1].min = {0.5, 9};
  b.measures[1].min = {0.5, 4};
  a.measures[1].max = {2.0, 9};
  b.measures[1].max = {2.0, 4};
  SweepSummary ab = a, ba = b;
  ab.merge(b);
  ba.merge(a);
  EXPECT_EQ(ab.measures[1].min.index, 4);
  EXPECT_EQ(ba.measures[1].min.index, 4);
  EXPECT_EQ(ab.measures[1].max.index, 4);
  EXPECT_EQ(ba.measures[1].max.index, 4);
}

// numpy's default quantile of sorted values (linear interpolation between order statistics).
double numpy_linear(const std::vector<double>& sorted, double p) {
  const double h = (sorted.size() - 1) * p;
  const size_t j = static_cast<size_t>(std::floor(h));
  if (j + 1 >= sorted.size()) return sorted[j];
  return sorted[j] + (h - j) * (sorted[j + 1] - sorted[j]);
}

TEST(Sweep, SketchQuantilesAreWithinHalfAPercentInRank) {
  // Skewed data over 12 decades, with zeros and repeats: a lognormal, a point mass and 0.
  std::mt19937_64 g(3);
  std::lognormal_distribution<double> logn(0.0, 4.0);
  std::vector<double> v;
  moro::LogHistogram h;
  for (int i = 0; i < 20000; ++i) {
    const double x = i % 10 == 0 ? 0.0 : i % 10 == 1 ? 3.25 : logn(g);
    v.push_back(x);
    h.add(x);
  }
  std::sort(v.begin(), v.end());
  for (double p : {0.01, 0.05, 0.1, 0.25, 0.5, 0.75, 0.95, 0.99}) {
    const double q = h.quantile(p);
    const double exact = numpy_linear(v, p);
    // The estimate's rank lies in the true quantile's rank +- 0.5% of the count.
    const double below = std::lower_bound(v.begin(), v.end(), q * (1 - 1e-3)) - v.begin();
    const double upto = std::upper_bound(v.begin(), v.end(), q * (1 + 1e-3)) - v.begin();
    EXPECT_LE(below / v.size(), p + 0.005) << p;
    EXPECT_GE(upto / v.size(), p - 0.005) << p;
    EXPECT_NEAR(q, exact, 1e-3 * exact + 1e-300) << p;
  }
  moro::LogHistogram ranks(true);  // integer values are binned exactly
  std::vector<double> r;
  for (int i = 0; i < 1001; ++i) {
    r.push_back(i % 7 == 0 ? 5 : 6);
    ranks.add(r.back());
  }
  std::sort(r.begin(), r.end());
  for (double p : {0.01, 0.13, 0.142, 0.5}) EXPECT_DOUBLE_EQ(ranks.quantile(p), numpy_linear(r, p));
}

}  // namespace

}  // namespace unity_test_sweep
