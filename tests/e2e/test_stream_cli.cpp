// The stream driver's contract: comment lines, empty input, per-record joint rates / task
// velocities, joint limits, round-trip configurations in tables, option errors, magnitude caps
// and the size of rank records. Expected values are derived here (closed forms, the robot
// files' documented limits), never taken from the tool's own output.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_stream_cli {

namespace {
using moro::test::error_problems;
using moro::test::lines;
using moro::test::run_cli;
using nlohmann::json;

const std::string k2R = moro::test::robot("planar_2r.yaml");
const std::string kPuma = moro::test::robot("puma560.yaml");

std::vector<json> records(const std::string& out) {
  std::vector<json> v;
  for (const auto& l : lines(out)) v.push_back(json::parse(l));
  return v;
}

// Planar 2R (a1 = a2 = 1): the vx, vy rows of the Jacobian at (q1, q2).
struct J2 {
  double a, b, c, d;  // [[a, b], [c, d]]
};
J2 jacobian_2R(double q1, double q2) {
  return {-std::sin(q1) - std::sin(q1 + q2), -std::sin(q1 + q2), std::cos(q1) + std::cos(q1 + q2),
          std::cos(q1 + q2)};
}
// Singular values of a 2x2 matrix from the eigenvalues of J^T J.
std::pair<double, double> sigma_2x2(const J2& j) {
  const double t = j.a * j.a + j.b * j.b + j.c * j.c + j.d * j.d;
  const double det = j.a * j.d - j.b * j.c;
  const double root = std::sqrt(std::max(0.0, t * t - 4 * det * det));
  return {std::sqrt((t + root) / 2), std::sqrt(std::max(0.0, (t - root) / 2))};
}

std::string shortest(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}
}  // namespace

TEST(StreamCli, CommentLinesAreSkippedButCounted) {
  const auto r = run_cli({"jacobian", k2R, "--format=json"}, "# q1 q2\n  # more\n0 0\n\n0.5 x\n");
  EXPECT_EQ(error_problems(r, 4, {"stdin:5:", "'x'"}, lines(r.out).empty() ? "" : r.out), "");
  const auto rs = records(r.out);
  ASSERT_EQ(rs.size(), 1u);
  // J of the stretched 2R arm: vy row [2, 1].
  EXPECT_EQ(rs[0]["J"][1], json::parse("[2, 1]"));
  // numpy.savetxt's header, then its rows
  const auto np = run_cli({"fk", k2R, "--format=json"},
                          "# q1 q2\n0.000000000000000000e+00 "
                          "1.000000000000000000e+00\n");
  ASSERT_EQ(np.exit_code, 0) << np.err;
  EXPECT_EQ(np.err, "");
  ASSERT_EQ(records(np.out).size(), 1u);
  EXPECT_NEAR(records(np.out)[0]["position"][0].get<double>(), 1 + std::cos(1.0), 1e-15);
}

TEST(StreamCli, EmptyStdinNotesThatNothingWasRead) {
  for (const std::string cmd : {"fk", "rank", "singularities"}) {
    const auto r = run_cli({cmd, k2R, "--format=json"}, "");
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_EQ(r.out, "") << cmd;
    EXPECT_EQ(r.err, "moro-cli: note: no configurations read\n") << cmd;
  }
}

TEST(StreamCli, VelocityTakesPerRecordJointRates) {
  const double q2 = M_PI / 2;
  const std::string input = "{\"q\": [0, " + shortest(q2) + "], \"qd\": [1, 0]}\n" + "0 " +
                            shortest(q2) + "\n" + "{\"q\": [0.3, 0.2], \"qd\": [0.5, -2]}\n";
  const auto r = run_cli({"velocity", k2R, "--task=vx,vy", "--qd=0,1", "--format=json"}, input);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rs = records(r.out);
  ASSERT_EQ(rs.size(), 3u);
  const std::vector<std::vector<double>> q = {{0, q2}, {0, q2}, {0.3, 0.2}};
  const std::vector<std::vector<double>> qd = {{1, 0}, {0, 1}, {0.5, -2}};  // line, --qd, line
  for (size_t i = 0; i < 3; ++i) {
    const J2 j = jacobian_2R(q[i][0], q[i][1]);
    EXPECT_EQ(rs[i]["qd"], json(qd[i])) << i;
    EXPECT_NEAR(rs[i]["v"][0].get<double>(), j.a * qd[i][0] + j.b * qd[i][1], 1e-14) << i;
    EXPECT_NEAR(rs[i]["v"][1].get<double>(), j.c * qd[i][0] + j.d * qd[i][1], 1e-14) << i;
  }
  // Without --qd every line must carry its own.
  const auto none =
      run_cli({"velocity", k2R, "--format=json"}, "{\"q\": [0, 0], \"qd\": [0, 1]}\n0 0\n");
  EXPECT_EQ(error_problems(none, 4, {"stdin:2:", "\"qd\"", "--qd"},
                           none.out.substr(0, none.out.find('\n') + 1)),
            "");
  EXPECT_EQ(error_problems(run_cli({"velocity", k2R, "--q=0,0"}), 2, {"--qd"}), "");
  EXPECT_EQ(error_problems(run_cli({"velocity", k2R}, "{\"q\": [0, 0], \"qd\": [1]}\n"), 4,
                           {"stdin:1:", "expected 2 joint rates", "got 1"}),
            "");
}

TEST(StreamCli, VelocityIkTakesPerRecordTaskVelocityAndReportsConditioning) {
  const auto r =
      run_cli({"velocity-ik", k2R, "--task=vx,vy", "--format=json"},
              "{\"q\": [0.3, 1.1], \"v\": [0.1, -0.2]}\n{\"q\": [0, 0], \"v\": [0, 1]}\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rs = records(r.out);
  ASSERT_EQ(rs.size(), 2u);
  // Regular: qd = J^-1 v, condition = sigma_max / sigma_min, sigma_min = sigma_2.
  const J2 j = jacobian_2R(0.3, 1.1);
  const double det = j.a * j.d - j.b * j.c;
  EXPECT_NEAR(rs[0]["qd"][0].get<double>(), (j.d * 0.1 - j.b * -0.2) / det, 1e-12);
  EXPECT_NEAR(rs[0]["qd"][1].get<double>(), (-j.c * 0.1 + j.a * -0.2) / det, 1e-12);
  const auto [smax, smin] = sigma_2x2(j);
  EXPECT_NEAR(rs[0]["condition"].get<double>(), smax / smin, 1e-12);
  EXPECT_NEAR(rs[0]["sigma_min"].get<double>(), smin, 1e-14);
  EXPECT_EQ(rs[0]["v"], json::parse("[0.1, -0.2]"));
  // Stretched: rank 1, condition infinite (null), sigma_min 0.
  EXPECT_TRUE(rs[1]["condition"].is_null());
  EXPECT_NEAR(rs[1]["sigma_min"].get<double>(), 0, 1e-15);
  EXPECT_EQ(rs[1]["v"], json::parse("[0, 1]"));
  EXPECT_EQ(error_problems(run_cli({"velocity-ik", k2R, "--task=vx,vy"}, "0.3 0.4\n"), 4,
                           {"stdin:1:", "\"v\"", "--v"}),
            "");
  EXPECT_EQ(error_problems(run_cli({"velocity-ik", k2R, "--task=vx,vy", "--q=0,1"}), 2, {"--v"}),
            "");
}

TEST(StreamCli, ConfigurationsOutsideTheJointLimitsAreFlaggedOrRefused) {
  // puma560.yaml: shoulder (q2) limits [-45, 225] degrees.
  const double hi = 225 * M_PI / 180;
  const std::string inside = "0 " + shortest(hi) + " 0 0 0 0\n";
  const std::string outside = "0 4 0 0 0 0\n";
  const auto r = run_cli({"fk", kPuma, "--format=json"}, inside + outside);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rs = records(r.out);
  ASSERT_EQ(rs.size(), 2u);
  EXPECT_FALSE(rs[0].contains("outside_limits"));
  EXPECT_EQ(rs[1]["outside_limits"], json::parse("[2]"));
  // In degrees: 225 is the limit itself, 225.001 is outside.
  const auto deg = run_cli({"jacobian", kPuma, "--deg", "--format=json"},
                           "0 225 0 0 0 0\n0 225.001 0 0 0 300\n");
  ASSERT_EQ(deg.exit_code, 0) << deg.err;
  EXPECT_FALSE(records(deg.out)[0].contains("outside_limits"));
  EXPECT_EQ(records(deg.out)[1]["outside_limits"], json::parse("[2, 6]"));  // q6: +-266 deg
  const auto table = run_cli({"rank", kPuma, "--deg"}, "0 225.001 0 0 0 300\n");
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("[stdin line 1]\nnote: q2, q6 outside their limits\n"),
            std::string::npos)
      << table.out;
  // --strict-limits: exit 4 naming the line and the joint; the records before it are complete.
  const auto before = run_cli({"fk", kPuma, "--format=json"}, inside);
  const auto strict = run_cli({"fk", kPuma, "--format=json", "--strict-limits"}, inside + outside);
  EXPECT_EQ(error_problems(strict, 4, {"stdin:2:", "q2 = 4", "outside its limits"}, before.out),
            "");
  EXPECT_EQ(error_problems(
                run_cli({"singularities", kPuma, "--q=0,230,0,0,0,0", "--deg", "--strict-limits"}),
                4, {"--q:", "q2 = 230", "225"}),
            "");
}

TEST(StreamCli, TableConfigurationsHaveRoundTripDigits) {
  const auto r = run_cli({"jacobian", k2R, "--q=0.1234567891,pi/2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(lines(r.out)[0],
            "robot: planar_2r (2 joints)   q = [0.1234567891, " + shortest(M_PI / 2) + "]");
  const auto p = run_cli({"velocity-ik", k2R, "--task=vx,vy", "--v=0,1", "--precision=3"},
                         "0.1234567891 1.5\n");
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(lines(p.out)[0], "robot: planar_2r (2 joints)   q = [0.123, 1.5]   [stdin line 1]");
}

TEST(StreamCli, OptionErrorsNameTheSubcommandAndSuggest) {
  EXPECT_EQ(
      error_problems(run_cli({"rank", k2R, "--q=0,0", "--fromat=json"}), 2,
                     {"error: rank: ", "unknown option '--fromat'", "did you mean --format?"}),
      "");
  EXPECT_EQ(error_problems(run_cli({"velocity-ik", k2R, "--q=0,0", "--damp=1", "--v=1,0,0,0,0,0"}),
                           2, {"error: velocity-ik: ", "'--damp'", "did you mean --damping?"}),
            "");
  EXPECT_EQ(error_problems(run_cli({"fk", k2R, "--q=0,0", "--zzzzzzzz"}), 2,
                           {"error: fk: ", "unknown option '--zzzzzzzz'"}),
            "");
  EXPECT_EQ(error_problems(run_cli({"point-jacobian", k2R, "--q=0,0", "--link=3", "--point=0,0,0"}),
                           2, {"error: point-jacobian: ", "--link"}),
            "");
  // -f is --format, with a separate value too.
  const auto a = run_cli({"jacobian", k2R, "--q=0.3,0.4", "-f", "json"});
  const auto b = run_cli({"jacobian", k2R, "--q=0.3,0.4", "--format=json"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(records(a.out).size(), 1u);
  // Flags take no value: --deg=false would read degrees as radians.
  EXPECT_EQ(
      error_problems(run_cli({"fk", k2R, "--q=0,90", "--deg=false"}), 2,
                     {"error: fk: ", "--deg is a flag and takes no value, got '--deg=false'"}),
      "");
  EXPECT_EQ(error_problems(run_cli({"fk", k2R, "--q=0,0", "--all-frames=yes"}), 2,
                           {"--all-frames is a flag"}),
            "");
  EXPECT_EQ(error_problems(run_cli({"rank", k2R, "--q=0,0", "--lost-directions=1"}), 2,
                           {"--lost-directions is a flag"}),
            "");
}

TEST(StreamCli, HugeOptionValuesAreRefusedNamingOptionAndPosition) {
  EXPECT_EQ(
      error_problems(run_cli({"point-jacobian", k2R, "--q=0,0", "--link=1", "--point=0,1e200,0"}),
                     2, {"--point", "magnitude <= 1e100", "1e+200", "position 2"}),
      "");
  EXPECT_EQ(error_problems(run_cli({"velocity", k2R, "--q=0,0", "--qd=1e101,0"}), 2,
                           {"--qd", "1e+101", "position 1"}),
            "");
  EXPECT_EQ(error_problems(run_cli({"velocity-ik", k2R, "--q=0,1", "--task=vx,vy", "--v=0,-2e150"}),
                           2, {"--v", "-2e+150", "position 2"}),
            "");
  EXPECT_EQ(error_problems(run_cli({"nullspace", k2R, "--q=0,1", "--project=3e100,0"}), 2,
                           {"--project", "3e+100", "position 1"}),
            "");
  EXPECT_EQ(error_problems(run_cli({"velocity-ik", k2R, "--q=0,1", "--task=vx,vy", "--v=0,1",
                                    "--qd-limits=1,-1e300:1"}),
                           2, {"--qd-limits", "-1e+300", "q2"}),
            "");
  // Joint values: shortest text, not std::to_string's digits.
  const auto q = run_cli({"fk", k2R, "--q=1.5e200,0"});
  EXPECT_EQ(error_problems(q, 4, {"--q", "q1 = 1.5e+200"}), "");
  EXPECT_EQ(q.err.find("000000"), std::string::npos) << q.err;
  EXPECT_EQ(error_problems(run_cli({"velocity", k2R}, "{\"q\": [0, 0], \"qd\": [0, 1e101]}\n"), 4,
                           {"stdin:1:", "\"qd\"", "1e+101", "position 2"}),
            "");
}

TEST(StreamCli, RankStreamsInBatchesGiveEachConfigurationsValuesAndStopAtABadLine) {
  // rank computes eight lines at a time (their SVDs side by side). Planar 2R, task vx,vy: the
  // singular values are the roots of s^4 - tr(J^T J) s^2 + det(J)^2, det J = sin q2 (a1 = a2 =
  // 1). 17 lines: two full batches and a single line; every 5th is singular (q2 = 0).
  std::vector<std::string> text;
  std::string input;
  for (int i = 0; i < 17; ++i) {
    const double q1 = -2.5 + 0.23 * i, q2 = i % 5 == 0 ? 0.0 : 2.9 - 0.31 * i;
    text.push_back(std::to_string(q1) + " " + std::to_string(q2));
    input += text.back() + "\n";
  }
  const std::vector<std::string> args = {"rank", k2R, "--task=vx,vy", "--format=json"};
  const auto r = run_cli(args, input);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto all = lines(r.out);
  ASSERT_EQ(all.size(), text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const json rec = json::parse(all[i]);
    const double q1 = rec["q"][0], q2 = rec["q"][1];
    const J2 j = jacobian_2R(q1, q2);
    const double tr = j.a * j.a + j.b * j.b + j.c * j.c + j.d * j.d, det = std::sin(q2);
    const double root = std::sqrt(std::max(0.0, tr * tr - 4 * det * det));
    const double s1 = std::sqrt((tr + root) / 2), s2 = std::abs(det) / s1;
    const auto sv = rec["singular_values"].get<std::vector<double>>();
    ASSERT_EQ(sv.size(), 2u);
    EXPECT_NEAR(sv[0], s1, 1e-12) << "line " << i + 1;
    EXPECT_NEAR(sv[1], s2, 1e-12) << "line " << i + 1;
    EXPECT_EQ(rec["rank"], q2 == 0 ? 1 : 2) << "line " << i + 1;
    // The same bytes as the configuration alone (--q computes one line, without batches).
    std::vector<std::string> one = args;
    one.push_back("--q=" + text[i].substr(0, text[i].find(' ')) + "," +
                  text[i].substr(text[i].find(' ') + 1));
    const auto alone = run_cli(one);
    ASSERT_EQ(alone.exit_code, 0) << alone.err;
    EXPECT_EQ(alone.out, all[i] + "\n") << "line " << i + 1;
  }
  // A bad line inside the second batch: the ten records before it, nothing after, exit 4.
  std::string bad;
  for (size_t i = 0; i < text.size(); ++i) bad += (i == 10 ? "0.5 zero" : text[i]) + "\n";
  const auto b = run_cli(args, bad);
  EXPECT_EQ(b.exit_code, 4);
  EXPECT_NE(b.err.find("stdin:11"), std::string::npos) << b.err;
  const auto before = lines(b.out);
  ASSERT_EQ(before.size(), 10u) << b.out;
  for (size_t i = 0; i < before.size(); ++i) EXPECT_EQ(before[i], all[i]);
}

TEST(StreamCli, RankRecordsAreSmallWithTokensNotSentences) {
  const auto r =
      run_cli({"rank", kPuma, "--format=json"}, "0.1 0.2 0.3 0.4 0.5 0.6\n0 0.5 -0.3 0 0 0\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 2u);
  std::function<void(const json&)> short_strings = [&](const json& j) {
    if (j.is_string()) {
      EXPECT_LE(j.get<std::string>().size(), 16u) << j;
    }
    if (j.is_structured())
      for (const auto& v : j) short_strings(v);
  };
  for (const std::string& l : ls) {
    EXPECT_LT(l.size(), 650u) << l;
    const json j = json::parse(l);
    short_strings(j);
    EXPECT_EQ(j["rank_max_method"], "sampled");
    EXPECT_EQ(j["tolerance_source"], "default");
  }
  const auto given =
      run_cli({"nullspace", kPuma, "--q=0.1,0.2,0.3,0.4,0.5,0.6", "--tol=1e-9", "--format=json"});
  ASSERT_EQ(given.exit_code, 0) << given.err;
  EXPECT_EQ(json::parse(given.out)["tolerance_source"], "given");
  EXPECT_EQ(json::parse(given.out)["rank_max_method"], "sampled");
  // Tables: the sentence once per run, at the top.
  const auto t = run_cli({"rank", kPuma}, "0 0 0 0 0 0\n0.1 0.2 0.3 0.4 0.5 0.6\n0 0 0 0 0 0\n");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_EQ(t.out.rfind("rank_max: sampled: the largest rank at ", 0), 0u) << t.out.substr(0, 200);
  size_t count = 0;
  for (size_t at = t.out.find("seeded random"); at != std::string::npos;
       at = t.out.find("seeded random", at + 1))
    ++count;
  EXPECT_EQ(count, 1u);
}

}  // namespace unity_test_stream_cli
