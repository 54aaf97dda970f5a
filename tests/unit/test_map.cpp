// Maps (include/moro/map.hpp): values against closed forms, the singular segments against the
// singular set (closed form for the 2R arm, the singularity search for the Puma), and parts of a
// map (rows, threads) against the whole.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "moro/map.hpp"
#include "moro/robot_file.hpp"
#include "moro/singularities.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_map {

namespace {

using moro::MapAxis;
using moro::MapMeasure;
using moro::MapRows;
using moro::MapSpec;

std::string source(const std::string& file) {
  return std::string(MORO_SOURCE_DIR) + "/" + file;
}

// The link lengths a1, a2 of robots/planar_2r.yaml, read from the text itself.
std::pair<double, double> planar_2r_lengths() {
  std::ifstream f(source("robots/planar_2r.yaml"));
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  static const std::regex a("a:\\s*([0-9.eE+-]+)");
  std::vector<double> as;
  for (std::sregex_iterator it(text.begin(), text.end(), a), end; it != end; ++it)
    as.push_back(std::stod((*it)[1].str()));
  EXPECT_EQ(as.size(), 2u);
  return {as.at(0), as.at(1)};
}

MapSpec spec_2r(MapMeasure m, int nx, int ny) {
  MapSpec s;
  s.x = MapAxis{0, -M_PI, M_PI, nx};
  s.y = MapAxis{1, -M_PI, M_PI, ny};
  s.q = Eigen::VectorXd::Zero(2);
  s.measure = m;
  return s;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

bool same_segments(const std::vector<moro::MapSegment>& a, const std::vector<moro::MapSegment>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0);
}

TEST(Map, Planar2RManipulabilityIsA1A2AbsSinQ2AtEveryCell) {
  const auto [a1, a2] = planar_2r_lengths();
  const moro::Robot robot = moro::load_robot(source("robots/planar_2r.yaml"));
  const moro::TaskAnalysis a(robot, moro::parse_task("vx,vy"), moro::Target::tool());
  const MapSpec s = spec_2r(MapMeasure::Manipulability, 13, 17);
  const MapRows r = moro::compute_map(a, s, 0, s.y.points, 2);
  ASSERT_EQ(r.values.size(), 13u * 17u);
  for (int i = 0; i < s.y.points; ++i)
    for (int j = 0; j < s.x.points; ++j) {
      const double want = a1 * a2 * std::abs(std::sin(s.y.value(i)));
      EXPECT_NEAR(r.values[static_cast<size_t>(i) * 13 + j], want, 1e-12 * std::max(1.0, want))
          << "cell " << i << "," << j;
    }
}

TEST(Map, AxisEndsAreExact) {
  const MapAxis ax{0, -0.3, 1.7, 7};
  EXPECT_EQ(ax.value(0), -0.3);
  EXPECT_EQ(ax.value(6), 1.7);
  EXPECT_NEAR(ax.value(3), 0.7, 1e-15);
}

TEST(Map, AxisValuesAreExactInTheGivenUnit) {
  // Degrees: lo (1 - t) + hi t in the given unit gives the integers, the midpoint exactly 0.
  const MapAxis deg{0, -180, 180, 5, M_PI / 180};
  const double want[] = {-180, -90, 0, 90, 180};
  for (int k = 0; k < 5; ++k) EXPECT_EQ(deg.given(k), want[k]) << k;
  EXPECT_EQ(deg.value(2), 0.0);
  EXPECT_EQ(deg.value(4), M_PI);
  const MapAxis rad{0, -M_PI, M_PI, 21};
  EXPECT_EQ(rad.given(10), 0.0);
}

TEST(Map, NoZeroLengthSegmentsAtAnIsolatedSingularGridPoint) {
  // Review 11b, finding 7: the planar 3R arm with task vx, vy is singular at q2 = q3 = 0 (a point,
  // and the other isolated points q2, q3 in {-pi, 0, pi}), here grid points; it used to give
  // the segment [0, 0, 0, 0].
  const moro::Robot robot = moro::load_robot(source("robots/planar_3r.yaml"));
  const moro::TaskAnalysis a(robot, moro::parse_task("vx,vy"), moro::Target::tool());
  MapSpec s;
  s.x = MapAxis{1, -M_PI, M_PI, 21};
  s.y = MapAxis{2, -M_PI, M_PI, 21};
  s.q = Eigen::VectorXd::Zero(3);
  s.measure = MapMeasure::Rank;
  const MapRows r = moro::compute_map(a, s, 0, s.y.points, 1);
  EXPECT_GE(r.singular_points, 1);
  for (const auto& g : r.singular) EXPECT_TRUE(g.x0 != g.x1 || g.y0 != g.y1) << g.x0 << "," << g.y0;
}

TEST(Map, Planar2RSingularSegmentsLieOnSinQ2EqualsZero) {
  const moro::Robot robot = moro::load_robot(source("robots/planar_2r.yaml"));
  const moro::TaskAnalysis a(robot, moro::parse_task("vx,vy"), moro::Target::tool());
  // 20 rows: q2 = 0 falls inside a cell row, not on a grid line.
  const MapSpec s = spec_2r(MapMeasure::Rank, 9, 20);
  const MapRows r = moro::compute_map(a, s, 0, s.y.points, 1);
  ASSERT_FALSE(r.singular.empty());
  EXPECT_FALSE(r.singular_everywhere);
  int on_zero = 0;
  for (const auto& g : r.singular) {
    EXPECT_NEAR(std::sin(g.y0), 0, 1e-12);
    EXPECT_NEAR(std::sin(g.y1), 0, 1e-12);
    on_zero += std::abs(g.y0) < 1e-12 && std::abs(g.y1) < 1e-12;
  }
  // The line q2 = 0 crosses every one of the 8 cells of its cell row.
  EXPECT_GE(on_zero, 8);
  // Rank: 1 on the rows q2 = +-pi (sin = 0 up to round-off), 2 elsewhere.
  for (int i = 1; i + 1 < s.y.points; ++i) EXPECT_EQ(r.values[static_cast<size_t>(i) * 9], 2);
}

TEST(Map, RowPartsAndThreadsGiveTheWholeMapExactly) {
  const moro::Robot robot = moro::load_robot(source("robots/puma560.yaml"));
  const moro::TaskAnalysis a(robot, moro::Task::full(), moro::Target::tool());
  MapSpec s;
  s.x = MapAxis{1, robot.joint(2).limits->lo, robot.joint(2).limits->hi, 12};
  s.y = MapAxis{2, robot.joint(3).limits->lo, robot.joint(3).limits->hi, 11};
  s.q = Eigen::VectorXd::Zero(6);
  s.q(4) = 0.5;
  s.measure = MapMeasure::SigmaMin;
  const MapRows whole = moro::compute_map(a, s, 0, 11, 1);
  ASSERT_FALSE(whole.singular.empty());
  const MapRows two = moro::compute_map(a, s, 0, 11, 2);
  EXPECT_TRUE(same_bits(whole.values, two.values));
  EXPECT_TRUE(same_segments(whole.singular, two.singular));
  for (int cut : {1, 4, 10}) {
    const MapRows p1 = moro::compute_map(a, s, 0, cut, 2);
    const MapRows p2 = moro::compute_map(a, s, cut, 11, 1);
    std::vector<double> v = p1.values;
    v.insert(v.end(), p2.values.begin(), p2.values.end());
    std::vector<moro::MapSegment> g = p1.singular;
    g.insert(g.end(), p2.singular.begin(), p2.singular.end());
    EXPECT_TRUE(same_bits(whole.values, v)) << "cut at row " << cut;
    EXPECT_TRUE(same_segments(whole.singular, g)) << "cut at row " << cut;
  }
}

double distance_to_segment(const Eigen::Vector2d& p, const moro::MapSegment& g) {
  const Eigen::Vector2d a(g.x0, g.y0), b(g.x1, g.y1);
  const Eigen::Vector2d d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0;
  return (a + t * d - p).norm();
}

TEST(Map, PumaSingularCurvesPassThroughTheSearchedSingularities) {
  const moro::Robot robot = moro::load_robot(source("robots/puma560.yaml"));
  const moro::TaskAnalysis a(robot, moro::Task::full(), moro::Target::tool());
  MapSpec s;
  s.x = MapAxis{1, robot.joint(2).limits->lo, robot.joint(2).limits->hi, 41};
  s.y = MapAxis{2, robot.joint(3).limits->lo, robot.joint(3).limits->hi, 41};
  s.q = Eigen::VectorXd::Zero(6);
  s.q(4) = 0.5;
  s.measure = MapMeasure::Rank;
  const MapRows r = moro::compute_map(a, s, 0, s.y.points, 2);
  ASSERT_FALSE(r.singular.empty());
  const double cell =
      std::hypot((s.x.hi - s.x.lo) / (s.x.points - 1), (s.y.hi - s.y.lo) / (s.y.points - 1));
  auto near_a_segment = [&](const Eigen::Vector2d& p) {
    double best = 1e300;
    for (const auto& g : r.singular) best = std::min(best, distance_to_segment(p, g));
    return best;
  };

  moro::SearchOptions opts;
  opts.samples = 60;
  const moro::SearchResult found = moro::search_singularities(robot, opts);
  int checked = 0;
  for (const auto& f : found.families) {
    if (f.depends_on == std::vector<int>{3}) {
      // The elbow: q3 at these values, whatever q2: a horizontal line of the map.
      for (double v : f.values) {
        if (v < s.y.lo || v > s.y.hi) continue;
        for (int k = 0; k < 5; ++k) {
          const Eigen::Vector2d p(s.x.lo + (s.x.hi - s.x.lo) * (k + 0.5) / 5, v);
          EXPECT_LE(near_a_segment(p), cell) << "elbow singularity q3 = " << v;
          ++checked;
        }
      }
    } else if (f.depends_on == std::vector<int>{2, 3}) {
      // The shoulder (the wrist centre on axis 1): a curve in (q2, q3).
      for (const Eigen::Vector2d& p : f.curve) {
        if (p.x() < s.x.lo || p.x() > s.x.hi || p.y() < s.y.lo || p.y() > s.y.hi) continue;
        EXPECT_LE(near_a_segment(p), cell) << "shoulder singularity at " << p.transpose();
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 5);

  // Every end point drawn is singular: sigma_6 of the Jacobian (numpy-free: Eigen's SVD of the
  // 6 x 6 Jacobian there) is round-off relative to sigma_1.
  Eigen::VectorXd q = s.q;
  for (const auto& g : r.singular)
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(g.x0, g.y0), Eigen::Vector2d(g.x1, g.y1)}) {
      q(1) = p.x();
      q(2) = p.y();
      const moro::Jacobian J = moro::jacobian(robot, moro::forward(robot, q));
      const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
      EXPECT_LT(sv(5), 1e-9 * sv(0)) << "segment end " << p.transpose();
    }
}

TEST(Map, PumaWristSingularEverywhereIsReportedAndNotContoured) {
  const moro::Robot robot = moro::load_robot(source("robots/puma560.yaml"));
  const moro::TaskAnalysis a(robot, moro::Task::full(), moro::Target::tool());
  MapSpec s;
  s.x = MapAxis{1, -1, 1, 6};
  s.y = MapAxis{2, -1, 1, 5};
  s.q = Eigen::VectorXd::Zero(6);  // q5 = 0: wrist singular at every (q2, q3)
  const MapRows r = moro::compute_map(a, s, 0, 5, 1);
  EXPECT_TRUE(r.singular_everywhere);
  EXPECT_TRUE(r.singular.empty());
  EXPECT_EQ(r.singular_points, 30);
}

TEST(Map, BadSpecsAreRefused) {
  const moro::Robot robot = moro::load_robot(source("robots/planar_2r.yaml"));
  const moro::TaskAnalysis a(robot, moro::parse_task("vx,vy"), moro::Target::tool());
  MapSpec s = spec_2r(MapMeasure::Rank, 3, 3);
  s.y.joint = 0;
  EXPECT_THROW(moro::compute_map(a, s, 0, 3), std::invalid_argument);
  s = spec_2r(MapMeasure::Rank, 3, 3);
  EXPECT_THROW(moro::compute_map(a, s, 0, 4), std::invalid_argument);
  s.q = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(moro::compute_map(a, s, 0, 3), std::invalid_argument);
  EXPECT_THROW(moro::parse_map_measure("volume"), std::invalid_argument);
}

}  // namespace

}  // namespace unity_test_map
