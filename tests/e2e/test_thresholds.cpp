// rank and singularities thresholds (--max-condition, --min-sigma, --min-manipulability,
// --fail-on-violation) along a stream of planar 2R configurations: which records violate is
// derived here from the closed forms (manipulability |sin q2|, sigma of the 2x2 J), never from
// the tool's output.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_thresholds {

namespace {
using moro::test::error_problems;
using moro::test::lines;
using moro::test::run_cli;
using nlohmann::json;

const std::string k2R = moro::test::robot("planar_2r.yaml");
constexpr double kMaxCondition = 4, kMinSigma = 0.3, kMinManipulability = 0.5;

std::string text(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

struct Expected {
  std::string input;
  std::vector<long> lines;                      // stdin line of each record
  std::vector<std::vector<std::string>> names;  // violated options of each record
};

// q2 from -3 to 3 through 0 (a singularity: infinite condition, zero sigma_min and
// manipulability), after a comment line so that record and line numbers differ.
Expected expected() {
  Expected e;
  e.input = "# q1 q2\n";
  long line = 1;
  for (int i = 0; i <= 12; ++i) {
    const double q1 = 0.1 * i, q2 = -3 + 0.5 * i;
    e.input += text(q1) + " " + text(q2) + "\n";
    e.lines.push_back(++line);
    // J = [[-s1 - s12, -s12], [c1 + c12, c12]] (a1 = a2 = 1): det = sin q2.
    const double a = -std::sin(q1) - std::sin(q1 + q2), b = -std::sin(q1 + q2);
    const double c = std::cos(q1) + std::cos(q1 + q2), d = std::cos(q1 + q2);
    const double t = a * a + b * b + c * c + d * d, det = a * d - b * c;
    const double root = std::sqrt(t * t - 4 * det * det);
    const double s1 = std::sqrt((t + root) / 2), s2 = std::sqrt(std::max(0.0, (t - root) / 2));
    std::vector<std::string> v;
    if (std::abs(std::sin(q2)) < 1e-12 || s1 / s2 > kMaxCondition) v.push_back("max-condition");
    if (s2 < kMinSigma) v.push_back("min-sigma");
    if (std::abs(det) < kMinManipulability) v.push_back("min-manipulability");
    e.names.push_back(v);
  }
  return e;
}

std::vector<std::string> options() {
  return {"--task=vx,vy", "--max-condition=" + text(kMaxCondition),
          "--min-sigma=" + text(kMinSigma), "--min-manipulability=" + text(kMinManipulability)};
}

void expect_violations(const std::string& command) {
  const Expected e = expected();
  std::vector<std::string> args = {command, k2R, "--format=json"};
  for (const auto& o : options()) args.push_back(o);
  const auto r = run_cli(args, e.input);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), e.names.size());
  size_t violating = 0;
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(json::parse(out[i]).at("violations"), json(e.names[i])) << command << " " << i;
    violating += !e.names[i].empty();
  }
  ASSERT_GT(violating, 0u);
  ASSERT_LT(violating, out.size());

  // --fail-on-violation: every record printed, then exit 1 naming the first violating line.
  args.push_back("--fail-on-violation");
  const auto f = run_cli(args, e.input);
  size_t first = 0;
  while (e.names[first].empty()) ++first;
  EXPECT_EQ(
      error_problems(f, 1,
                     {command + ": stdin:" + std::to_string(e.lines[first]) + ": ",
                      "--" + e.names[first][0] + "=",
                      "(first of " + std::to_string(violating) + " violating configurations)"},
                     r.out),
      "");
}
}  // namespace

TEST(Thresholds, RankViolationsFollowTheClosedForms) {
  expect_violations("rank");
}

TEST(Thresholds, SingularitiesViolationsFollowTheClosedForms) {
  expect_violations("singularities");
}

TEST(Thresholds, TablesShowViolationsAndJsonWithoutThresholdsHasNoKey) {
  const Expected e = expected();
  std::vector<std::string> args = {"rank", k2R};
  for (const auto& o : options()) args.push_back(o);
  const auto t = run_cli(args, e.input);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  size_t none = 0, some = 0;
  for (const auto& l : lines(t.out)) {
    none += l == "violations: none";
    some += l.rfind("violations: max-condition (condition inf > 4)", 0) == 0 ||
            (l.rfind("violations: ", 0) == 0 && l != "violations: none");
  }
  size_t expect_none = 0;
  for (const auto& n : e.names) expect_none += n.empty();
  EXPECT_EQ(none, expect_none);
  EXPECT_EQ(some, e.names.size() - expect_none);
  const auto plain = run_cli({"rank", k2R, "--task=vx,vy", "--format=json", "--q=0,0"});
  EXPECT_FALSE(json::parse(plain.out).contains("violations"));
}

TEST(Thresholds, LimitsMustBePositiveFiniteNumbers) {
  for (const std::string bad : {"0", "-1", "1/0", "x"}) {
    const auto r = run_cli({"rank", k2R, "--q=0,1", "--max-condition=" + bad});
    EXPECT_EQ(error_problems(r, 2, {"--max-condition"}), "") << bad;
  }
  const auto alone = run_cli({"singularities", k2R, "--q=0,1", "--fail-on-violation"});
  EXPECT_EQ(error_problems(alone, 2, {"--fail-on-violation", "--max-condition"}), "");
}

}  // namespace unity_test_thresholds
