// One definition of singular through the executable: rank and singularities agree, the default
// tolerance never collapses and does not depend on the length unit, search results survive being
// copied from a table, and the unit traps of --deg and radian robot files. Expected values come
// from the closed forms of the planar 2R arm: J_vx = [-(a1 s1 + a2 s12), -a2 s12], and
// sigma1 sigma2 = a1 a2 |sin q2| for the vx,vy task.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_tolerance_cli {

using moro::test::run_cli;
using nlohmann::json;

namespace {
std::string planar_2r(double a) {
  char l[32];
  std::snprintf(l, sizeof l, "%.17g", a);
  return moro::test::temp_file("name: p2r\njoints:\n  - {type: revolute, a: " + std::string(l) +
                               "}\n  - {type: revolute, a: " + std::string(l) + "}\n");
}

json one(const moro::test::CliResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);
}
}  // namespace

TEST(ToleranceCli, OneRowTaskOfTheStretchedArmIsSingularInRankAndSingularities) {
  const std::string arm = planar_2r(1);
  // At (pi, 0), J_vx = [-(sin pi + sin pi), -sin pi] = 0: the arm cannot move its tool along x.
  const json r = one(run_cli({"rank", arm, "--q=pi,0", "--task=vx", "--format=json"}));
  EXPECT_EQ(r["rank"], 0);
  EXPECT_EQ(r["singular"], true);
  // 1e-10 times a length of the arm (at most a1 + a2 = 2), not 1e-31.
  EXPECT_GT(r["tolerance"].get<double>(), 1e-10);
  EXPECT_LE(r["tolerance"].get<double>(), 2e-10);
  const json c = one(run_cli({"singularities", arm, "--q=pi,0", "--task=vx", "--format=json"}));
  EXPECT_EQ(c["singular"], true);
  EXPECT_EQ(c["tolerance"], r["tolerance"]);
  // The search finds where J_vx vanishes: sin q1 = 0 and sin(q1 + q2) = 0.
  const json s = one(run_cli({"singularities", arm, "--search", "--task=vx", "--format=json"}));
  ASSERT_EQ(s["families"].size(), 1u);
  const json& f = s["families"][0];
  ASSERT_EQ(f["points"].size(), 4u) << f.dump();
  for (const json& p : f["points"]) {
    EXPECT_NEAR(std::sin(p[0].get<double>()), 0.0, 1e-9);
    EXPECT_NEAR(std::sin(p[0].get<double>() + p[1].get<double>()), 0.0, 1e-9);
  }
}

TEST(ToleranceCli, RankAndSingularitiesAgreeNearTheSingularSetAtEveryLengthScale) {
  for (double a : {1e-11, 1.0, 1e6}) {
    const std::string arm = planar_2r(a);
    SCOPED_TRACE("link length " + std::to_string(a));
    // q2 = 1e-12: sigma2 ~ a * 4.5e-13, far below 1e-10 * (~2a); q2 = 1e-6: far above.
    const std::string stdin_text = "0.3 1e-12\n0.3 1e-6\n0.3 0.8\n";
    const auto rank = run_cli({"rank", arm, "--task=vx,vy", "--format=json"}, stdin_text);
    const auto check = run_cli({"singularities", arm, "--task=vx,vy", "--format=json"}, stdin_text);
    ASSERT_EQ(rank.exit_code, 0) << rank.err;
    ASSERT_EQ(check.exit_code, 0) << check.err;
    const auto rl = moro::test::lines(rank.out), cl = moro::test::lines(check.out);
    ASSERT_EQ(rl.size(), 3u);
    ASSERT_EQ(cl.size(), 3u);
    const bool expected[] = {true, false, false};
    for (size_t i = 0; i < 3; ++i) {
      const json r = json::parse(rl[i]), c = json::parse(cl[i]);
      EXPECT_EQ(r["singular"], expected[i]) << rl[i];
      EXPECT_EQ(c["singular"], expected[i]) << cl[i];
      EXPECT_EQ(r["tolerance"], c["tolerance"]);
    }
    // The full (mixed linear/angular) task: a 1e-11 m arm is as regular as a 1 m one.
    const json full = one(run_cli({"singularities", arm, "--q=0.3,0.8", "--format=json"}));
    EXPECT_EQ(full["singular"], false);
  }
}

TEST(ToleranceCli, TablesStateTheToleranceOnce) {
  const auto r = run_cli({"rank", planar_2r(1), "--task=vx,vy"}, "0 1\n0 2\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  size_t count = 0;
  for (const std::string& l : moro::test::lines(r.out))
    if (l.rfind("tolerance: ", 0) == 0 && l.find("= 1e-10 * S, S = ") != std::string::npos) ++count;
  EXPECT_EQ(count, 1u) << r.out;
}

TEST(ToleranceCli, ExamplesCopiedFromASearchTableAreSingular) {
  const std::string puma = moro::test::robot("puma560.yaml");
  const auto t = run_cli({"singularities", puma, "--search", "--samples=60"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  std::string configurations;
  int examples = 0;
  for (const std::string& l : moro::test::lines(t.out)) {
    const size_t at = l.find("example: [");
    if (at == std::string::npos) continue;
    configurations += l.substr(at + 9) + "\n";  // the "[...]" as printed: a JSON array line
    ++examples;
  }
  ASSERT_GE(examples, 3);
  const auto c = run_cli({"singularities", puma, "--format=json"}, configurations);
  ASSERT_EQ(c.exit_code, 0) << c.err;
  for (const std::string& l : moro::test::lines(c.out))
    EXPECT_EQ(json::parse(l)["singular"], true) << l;
}

TEST(ToleranceCli, UnitTraps) {
  // --deg with pi: pi/2 would otherwise be pi/2 degrees.
  const auto d = run_cli({"fk", planar_2r(1), "--q=pi/2,0", "--deg"});
  EXPECT_EQ(moro::test::error_problems(d, 4, {"--q", "pi", "degrees"}), "");
  // alpha: 90 in a radian file is legal but almost surely degrees: a warning, still computed.
  const std::string f = moro::test::temp_file("joints:\n  - {type: revolute, a: 1, alpha: 90}\n");
  const auto w = run_cli({"fk", f, "--q=0", "--format=json"});
  EXPECT_EQ(w.exit_code, 0);
  EXPECT_NE(w.err.find(":2:35: warning"), std::string::npos) << w.err;  // line 2, at the 90
  EXPECT_NE(w.err.find("warning: alpha = 90"), std::string::npos) << w.err;
  EXPECT_EQ(moro::test::lines(w.out).size(), 1u);
  // The robot from stdin ('-'), configurations then from --q only.
  const auto s = run_cli({"fk", "-", "--q=0,0", "--format=json"},
                         "joints:\n  - {type: revolute, a: 1}\n  - {type: revolute, a: 1}\n");
  EXPECT_EQ(one(s)["position"], json({2, 0, 0}));
  EXPECT_EQ(
      moro::test::error_problems(run_cli({"fk", "-"}, "joints: [{type: r}]\n"), 2, {"'-'", "--q"}),
      "");
}

TEST(ToleranceCli, SigmaMinIsJsOwnAndTablesDoNotZeroSmallArms) {
  // Full task of the Puma (mixed rows): sigma_min is J's rank_max-th singular value, and the
  // scaled value the tolerance is compared with comes separately.
  const json r = one(run_cli(
      {"rank", moro::test::robot("puma560.yaml"), "--q=0.1,0.2,0.3,0.4,0.5,0.6", "--format=json"}));
  EXPECT_EQ(r["sigma_min"], r["singular_values"][5]);
  EXPECT_FALSE(r.contains("decision_sigma_min"));  // rank keeps to one SVD
  const json c = one(run_cli({"singularities", moro::test::robot("puma560.yaml"),
                              "--q=0.1,0.2,0.3,0.4,0.5,0.6", "--format=json"}));
  EXPECT_EQ(c["sigma_min"], r["sigma_min"]);
  EXPECT_GT(c["decision_sigma_min"].get<double>(), c["tolerance"].get<double>());
  // A 2R arm of 1e-11 m links at q2 = 1e-3: sigma2 = a^2 sin(q2) / sigma1 ~ 4.5e-15 is a real
  // value next to sigma1 ~ 2.2e-11, not round-off: the table must not print it as 0.
  const auto t = run_cli({"rank", planar_2r(1e-11), "--q=0.3,1e-3", "--task=vx,vy"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto ls = moro::test::lines(t.out);
  bool seen = false;
  for (size_t i = 0; i + 1 < ls.size(); ++i)
    if (ls[i].find("sigma1") != std::string::npos && ls[i].find("sigma2") != std::string::npos) {
      seen = true;
      EXPECT_EQ(ls[i + 1].find(" 0 "), std::string::npos) << ls[i + 1];
      EXPECT_NE(ls[i + 1].find("e-15"), std::string::npos) << ls[i + 1];
    }
  EXPECT_TRUE(seen) << t.out;
}

TEST(ToleranceCli, RobotOnStdinAndMisspeltSubcommands) {
  const std::string robot = "joints:\n  - {type: revolute, a: 1}\n";
  EXPECT_EQ(
      moro::test::error_problems(run_cli({"fk", "/dev/stdin"}, robot), 2, {"/dev/stdin", "--q"}),
      "");
  EXPECT_EQ(moro::test::error_problems(run_cli({"rnak", "x"}), 2, {"'rnak'", "did you mean rank?"}),
            "");
}

}  // namespace unity_test_tolerance_cli
