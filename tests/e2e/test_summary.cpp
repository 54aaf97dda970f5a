// --summary and --summary-only over a stream of planar 2R configurations: count, min/max with
// their stdin lines, mean and nulls, derived here from the closed forms (manipulability
// |sin q2|, condition sigma1 / sigma2 of the 2x2 J), never from the tool's output.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_summary {

namespace {
using moro::test::lines;
using moro::test::run_cli;
using nlohmann::json;

const std::string k2R = moro::test::robot("planar_2r.yaml");

std::string text(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

struct Stats {
  long count = 0, nulls = 0, min_line = 0, max_line = 0;
  double min = 0, max = 0, sum = 0;
  void add(double x, long line) {
    if (count == 0 || x < min) min = x, min_line = line;
    if (count == 0 || x > max) max = x, max_line = line;
    ++count;
    sum += x;
  }
};

struct Stream {
  std::string input;
  long records = 0, singular = 0;
  Stats manipulability, condition;
};

// 13 regular configurations (no two with the same |sin q2|) and one singular one (q2 = 0:
// condition null), between a comment and a blank line so that lines and records differ.
Stream stream() {
  Stream s;
  s.input = "# q1 q2\n\n";
  long line = 2;
  auto add = [&](double q1, double q2) {
    s.input += text(q1) + " " + text(q2) + "\n";
    ++line, ++s.records;
    s.manipulability.add(std::abs(std::sin(q2)), line);  // a1 = a2 = 1
    // sigma^2: the eigenvalues of J^T J, J = [[-s1 - s12, -s12], [c1 + c12, c12]].
    const double a = -std::sin(q1) - std::sin(q1 + q2), b = -std::sin(q1 + q2);
    const double c = std::cos(q1) + std::cos(q1 + q2), d = std::cos(q1 + q2);
    const double t = a * a + b * b + c * c + d * d, det = a * d - b * c;
    const double root = std::sqrt(t * t - 4 * det * det);
    if (q2 == 0) {
      ++s.condition.nulls, ++s.singular;
    } else {
      s.condition.add(std::sqrt((t + root) / 2) / std::sqrt((t - root) / 2), line);
    }
  };
  for (int i = 0; i <= 12; ++i) {
    add(0.3 * i, -2.9 + 0.45 * i);
    if (i == 5) add(0.4, 0);
  }
  return s;
}

void expect_stats(const json& f, const Stats& e, const char* name) {
  SCOPED_TRACE(name);
  EXPECT_EQ(f.at("count"), e.count);
  EXPECT_EQ(f.at("nulls"), e.nulls);
  EXPECT_NEAR(f.at("min").get<double>(), e.min, 1e-12 * std::max(1.0, e.min));
  EXPECT_NEAR(f.at("max").get<double>(), e.max, 1e-12 * e.max);
  EXPECT_NEAR(f.at("mean").get<double>(), e.sum / e.count, 1e-12 * e.max);
  EXPECT_EQ(f.at("min_line"), e.min_line);
  EXPECT_EQ(f.at("max_line"), e.max_line);
}
}  // namespace

TEST(Summary, RankJsonSummaryFollowsTheClosedForms) {
  const Stream s = stream();
  const auto r = run_cli({"rank", k2R, "--task=vx,vy", "--format=json", "--summary"}, s.input);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), static_cast<size_t>(s.records + 1));
  const json sum = json::parse(out.back()).at("summary");
  EXPECT_EQ(sum.at("count"), s.records);
  const json& f = sum.at("fields");
  expect_stats(f.at("manipulability"), s.manipulability, "manipulability");
  expect_stats(f.at("condition"), s.condition, "condition");
  EXPECT_EQ(f.at("singular").at("true"), s.singular);
  EXPECT_EQ(f.at("singular").at("false"), s.records - s.singular);
  EXPECT_FALSE(f.contains("q"));  // arrays and strings are not summarised
  EXPECT_FALSE(f.contains("task"));

  // --summary-only: that record alone.
  const auto only =
      run_cli({"rank", k2R, "--task=vx,vy", "--format=json", "--summary-only"}, s.input);
  ASSERT_EQ(only.exit_code, 0) << only.err;
  EXPECT_EQ(only.out, out.back() + "\n");
}

TEST(Summary, TablesEndWithTheSummaryBlock) {
  const Stream s = stream();
  const auto r = run_cli({"rank", k2R, "--task=vx,vy", "--summary"}, s.input);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string block = r.out.substr(r.out.rfind("summary: "));
  EXPECT_EQ(block.rfind("summary: " + std::to_string(s.records) + " configurations\n", 0), 0u);
  const auto& m = s.manipulability;
  EXPECT_NE(block.find("  manipulability: min 0 (line " + std::to_string(m.min_line) + ")   max "),
            std::string::npos)
      << block;
  EXPECT_NE(block.find("(line " + std::to_string(m.max_line) + ")   mean "), std::string::npos);
  EXPECT_NE(block.find("  singular: true 1 of " + std::to_string(s.records)), std::string::npos);
  // Every record came first, and --summary-only prints the block alone.
  size_t headers = 0;
  for (const auto& l : lines(r.out)) headers += l.rfind("robot: ", 0) == 0;
  EXPECT_EQ(headers, static_cast<size_t>(s.records));
  const auto only = run_cli({"rank", k2R, "--task=vx,vy", "--summary-only"}, s.input);
  EXPECT_EQ(only.out, block);
}

TEST(Summary, EveryStreamingCommandCountsItsRecords) {
  const Stream s = stream();
  for (const std::string cmd : {"fk", "jacobian", "velocity"}) {
    std::vector<std::string> args = {cmd, k2R, "--format=json", "--summary-only"};
    if (cmd == "velocity") args.push_back("--qd=1,0");
    const auto r = run_cli(args, s.input);
    ASSERT_EQ(r.exit_code, 0) << cmd << ": " << r.err;
    ASSERT_EQ(lines(r.out).size(), 1u) << cmd;
    EXPECT_EQ(json::parse(r.out).at("summary").at("count"), s.records) << cmd;
  }
}

}  // namespace unity_test_summary
