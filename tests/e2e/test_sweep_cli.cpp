// moro-cli sweep and merge end to end: numpy as the oracle of the summary (samples regenerated
// from the documented formula, SVDs of Jacobians from the robot table), shards merged back into
// exactly what one process prints, --threads byte-identical, and the errors of the contract.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_sweep_cli {

namespace {
using moro::test::error_problems;
using moro::test::run_cli;
using nlohmann::json;

const std::string kPuma = moro::test::robot("puma560.yaml");
const std::string k2R = moro::test::robot("planar_2r.yaml");

std::string output_of(const std::vector<std::string>& args, const std::string& input = "") {
  const auto r = run_cli(args, input);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

// What check_sweep_numpy.py finds wrong with the exact and sketch summaries of `args` (the rank
// threshold given as --tol, so the oracle need not read it from the output).
std::string numpy_problems(const std::string& robot, std::vector<std::string> args,
                           const std::string& tol) {
  args.insert(args.begin(), {"sweep", robot, "--tol=" + tol, "--format=json"});
  const std::string exact = output_of(args);
  args.push_back("--exact-limit=0");
  const std::string sketch = output_of(args);
  const std::string cmd = std::string(MORO_PYTHON3) + " " + MORO_SOURCE_DIR +
                          "/tests/python/check_sweep_numpy.py " + robot + " " +
                          moro::test::temp_file(exact, ".json") + " " +
                          moro::test::temp_file(sketch, ".json") + " " + tol + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "cannot run " + cmd;
  std::string text;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  return pclose(p) == 0 ? "" : cmd + "\n" + text;
}

TEST(SweepCli, SummaryMatchesNumpy) {
  EXPECT_EQ(numpy_problems(kPuma, {"--samples=100000", "--seed=11"}, "1e-8"), "");
}

TEST(SweepCli, SingularAndInfiniteConditionGridMatchesNumpy) {
  // The anthropomorphic arm's position Jacobian on a 5^3 grid over [-pi, pi]^3: q3 = -pi, 0, pi
  // (3 of 5 values) stretch or fold the elbow, rank 2 < 3, condition infinite (null).
  EXPECT_EQ(numpy_problems(moro::test::robot("anthropomorphic_3r.yaml"),
                           {"--grid=5", "--task=position"}, "1e-9"),
            "");
}

TEST(SweepCli, Planar2RGridCountsTheSingularRowsExactly) {
  // --grid=7 over [-pi, pi]^2: sin q2 = 0 at q2 = -pi, 0, pi, 3 of the 7 values of q2.
  const json j = json::parse(output_of({"sweep", k2R, "--grid=7", "--task=vx,vy", "-f", "json"}));
  EXPECT_EQ(j.at("count"), 49);
  EXPECT_EQ(j.at("singular_fraction").get<double>(), 3.0 / 7.0);
  EXPECT_EQ(j.at("grid"), 7);
  // manipulability a1 a2 |sin q2| = |sin q2|: 0 on 3 of 7 rows, so the 25% quantile is 0
  EXPECT_EQ(j.at("quantiles").at("manipulability").at("0.25").get<double>(), 0.0);
  const json random =
      json::parse(output_of({"sweep", k2R, "--samples=500", "--task=vx,vy", "--format=json"}));
  EXPECT_EQ(random.at("singular_fraction").get<double>(), 0.0);
}

TEST(SweepCli, ShardsMergeIntoExactlyWhatOneProcessPrints) {
  for (const char* method : {"--exact-limit=100000", "--exact-limit=0"}) {
    const std::vector<std::string> base = {
        "sweep", kPuma, "--samples=3001", "--workspace", "--task=position", method};
    std::vector<std::string> args = base;
    args.push_back("--format=json");
    const std::string whole = output_of(args);
    args.push_back("--threads=1");
    EXPECT_EQ(output_of(args), whole) << "--threads=1";
    args.back() = "--threads=3";
    EXPECT_EQ(output_of(args), whole) << "--threads=3";
    std::vector<std::string> table = base;
    const std::string whole_table = output_of(table);
    for (int n : {1, 3, 8}) {
      std::string all;
      for (int k = n; k >= 1; --k) {
        std::vector<std::string> a = base;
        a.push_back("--format=json");
        a.push_back("--shard=" + std::to_string(k) + "/" + std::to_string(n));
        all += output_of(a);
      }
      EXPECT_EQ(output_of({"merge"}, all), whole) << n << " shards " << method;
      EXPECT_EQ(output_of({"merge", "--format=table"}, all), whole_table) << n;
    }
  }
}

TEST(SweepCli, BadInputIsOneLineWithTheDocumentedExit) {
  struct Case {
    std::vector<std::string> args;
    int code;
    std::vector<std::string> mentions;
  };
  const std::vector<Case> cases = {
      {{"sweep", kPuma, "--samples=0"}, 2, {"--samples", "0"}},
      {{"sweep", kPuma, "--samples=abc"}, 2, {"--samples"}},
      {{"sweep", kPuma, "--samples=10", "--grid=3"}, 2, {"--grid", "--samples"}},
      {{"sweep", kPuma, "--grid=1"}, 2, {"--grid", "2"}},
      {{"sweep", kPuma, "--grid=2000000"}, 2, {"--grid", "2^62"}},
      {{"sweep", kPuma, "--shard=3/2"}, 2, {"--shard", "3/2"}},
      {{"sweep", kPuma, "--shard=x"}, 2, {"--shard"}},
      {{"sweep", kPuma, "--thresholds=17,-3"}, 2, {"--thresholds", "-3"}},
      {{"sweep", kPuma, "--thresholds=17,,30"}, 2, {"--thresholds"}},
      {{"sweep", kPuma, "--format=csv"}, 2, {"--format", "csv"}},
      {{"sweep", kPuma, "--voxel=0.1"}, 2, {"--voxel", "--workspace"}},
      {{"sweep", kPuma, "--threads=0"}, 2, {"--threads"}},
      {{"sweep", "/nonexistent.yaml"}, 3, {"nonexistent"}},
  };
  for (const Case& c : cases) {
    const auto r = run_cli(c.args);
    EXPECT_EQ(error_problems(r, c.code, c.mentions), "") << c.args.back();
  }
  // A prismatic joint without limits cannot be swept.
  const std::string slider = moro::test::temp_file(
      "name: slider\njoints:\n  - {type: revolute, a: 1}\n  - {type: prismatic}\n");
  EXPECT_EQ(error_problems(run_cli({"sweep", slider, "--samples=5"}), 2, {"prismatic", "limits"}),
            "");
}

TEST(SweepCli, MergeRefusesShardsThatDoNotBelongTogether) {
  const auto shard = [](const std::string& k, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> a = {"sweep",         k2R,           "--samples=50", "--task=vx,vy",
                                  "--format=json", "--shard=" + k};
    a.insert(a.end(), extra.begin(), extra.end());
    return output_of(a);
  };
  const std::string s1 = shard("1/3"), s2 = shard("2/3"), s3 = shard("3/3");
  const std::string f1 = moro::test::temp_file(s1, ".json"),
                    f2 = moro::test::temp_file(s2, ".json");
  const std::string other_seed = moro::test::temp_file(shard("3/3", {"--seed=2"}), ".json");
  EXPECT_EQ(error_problems(run_cli({"merge", f1, f2}), 2, {"missing", "3"}), "");
  EXPECT_EQ(error_problems(run_cli({"merge", f1, f2, f1}), 2, {f1 + ":1", "repeated"}), "");
  EXPECT_EQ(error_problems(run_cli({"merge", f1, f2, other_seed}), 2, {other_seed + ":1", "seed"}),
            "");
  EXPECT_EQ(error_problems(run_cli({"merge", f1, moro::test::temp_file(shard("1/2"), ".json")}), 2,
                           {":1", "1/2"}),
            "");
  EXPECT_EQ(error_problems(run_cli({"merge"}, s1 + s2 + "{\"count\": 3,\n"), 4, {"stdin:3"}), "");
  EXPECT_EQ(error_problems(run_cli({"merge"}, s1 + s2 + "[1, 2]\n"), 4, {"stdin:3"}), "");
  const std::string plain =
      output_of({"sweep", k2R, "--samples=50", "--task=vx,vy", "--format=json"});
  EXPECT_EQ(error_problems(run_cli({"merge"}, plain), 4, {"stdin:1", "--shard"}), "");
  std::string broken = s3;
  broken.replace(broken.find("\"singular\":"), 11, "\"singular\":\"x\",\"_\":");
  EXPECT_EQ(error_problems(run_cli({"merge"}, s1 + s2 + broken), 4, {"stdin:3", "sketch"}), "");
  EXPECT_EQ(error_problems(run_cli({"merge", "/nonexistent.json"}), 5, {"/nonexistent.json"}), "");
  // Picture options without a picture output would be ignored: refused before reading.
  EXPECT_EQ(
      error_problems(run_cli({"merge", "--log", "/nonexistent.json"}), 2, {"--log", "picture"}),
      "");
  EXPECT_EQ(
      error_problems(run_cli({"merge", "--size=400x300", "--output=m.json", "/nonexistent.json"}),
                     2, {"--size"}),
      "");
  EXPECT_EQ(output_of({"merge"}, s2 + s3 + s1),
            output_of({"sweep", k2R, "--samples=50", "--task=vx,vy", "--format=json"}));
}

TEST(SweepCli, MergeRefusesDamagedShardsNamingTheKey) {
  // Each damage of shard 1/2 that the shard's own spec contradicts: exit 4, stdin:1, the key, one
  // line without the JSON library's text; the undamaged pair merges.
  const auto shard = [](const std::string& k, const std::string& limit) {
    return json::parse(output_of({"sweep", k2R, "--samples=40", "--task=vx,vy", "--workspace",
                                  limit, "--format=json", "--shard=" + k}));
  };
  for (const std::string limit : {"--exact-limit=100", "--exact-limit=0"}) {
    const json s1 = shard("1/2", limit);
    const std::string s2 = shard("2/2", limit).dump() + "\n";
    EXPECT_EQ(run_cli({"merge"}, s1.dump() + "\n" + s2).exit_code, 0);
    const bool exact = limit == "--exact-limit=100";
    using Edit = std::function<void(json&)>;
    const std::vector<std::pair<std::string, Edit>> damages = {
        {"sketch.count", [](json& k) { k["count"] = -1; }},
        {"sketch.count", [](json& k) { k["count"] = 1e30; }},
        {"sketch.count", [](json& k) { k["count"] = 21; }},
        {"sketch.singular", [](json& k) { k["singular"] = 21; }},
        {"sketch.above", [](json& k) { k["above"].erase(0); }},
        {"sketch.above", [](json& k) { k["above"][1] = 2.5; }},
        {"sketch.exact_mode", [](json& k) { k["exact_mode"] = !k["exact_mode"].get<bool>(); }},
        {"sketch.workspace", [](json& k) { k.erase("workspace"); }},
        {"sketch.workspace.origin", [](json& k) { k["workspace"]["origin"] = {1}; }},
        {"voxel_deltas", [](json& k) { k["workspace"]["voxel_deltas"][0] = -3; }},
        {"voxel_first", [](json& k) { k["workspace"]["voxel_first"][0] = 20; }},
        {"condition.min.q", [](json& k) { k["measures"]["condition"]["min"]["q"].erase(0); }},
        {"rank.min.index", [](json& k) { k["measures"]["rank"]["min"]["index"] = -5; }},
        {"rank.min.index",
         [](json& k) { k["measures"]["rank"]["min"]["index"] = (1ULL << 63) + 5; }},
        {"rank.min.index", [](json& k) { k["measures"]["rank"]["min"]["index"] = 1e300; }},
        {"rank.max.index", [](json& k) { k["measures"]["rank"]["max"]["index"] = 20; }},
        {"sigma_min.count", [](json& k) { k["measures"]["sigma_min"]["count"] = 0; }},
        {"spec", [](json& k) { k["spec"].erase("robot"); }},
        {"spec.deg", [](json& k) { k["spec"]["deg"] = "yes"; }},
        {"spec.task", [](json& k) { k["spec"]["task"] = 5; }},
        {"spec.grid", [](json& k) { k["spec"]["grid"] = "x"; }},
        {"spec.thresholds", [](json& k) { k["spec"]["thresholds"] = "17"; }},
        {"min.q", [](json& k) { k["spec"]["revolute"] = {true}; }},
        {exact ? "manipulability.exact" : "manipulability.bins",
         [exact](json& k) {
           json& m = k["measures"]["manipulability"];
           if (exact)
             m["exact"].erase(0);
           else
             m["bins"][1] = m["bins"][1].get<long long>() + 1;
         }},
        {"condition.bins",
         [exact](json& k) {
           k["measures"]["condition"]["bins"] = exact ? json{7, 1} : json{7, -2};
         }},
    };
    for (const auto& [mention, edit] : damages) {
      json bad = s1;
      edit(bad["sketch"]);
      const auto r = run_cli({"merge"}, bad.dump() + "\n" + s2);
      EXPECT_EQ(error_problems(r, 4, {"stdin:1", mention}), "") << mention << " " << limit;
      EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
    }
  }
}

TEST(SweepCli, MergeTellsNonShardsFromShardsOfAnotherKind) {
  EXPECT_EQ(error_problems(run_cli({"merge"}, "{}\n"), 4, {"stdin:1", "sweep or map"}), "");
  const std::string sweep =
      output_of({"sweep", k2R, "--samples=10", "--task=vx,vy", "--format=json", "--shard=1/2"});
  const std::string map = output_of(
      {"map", k2R, "--over=q1,q2", "--task=vx,vy", "--grid=3", "--measure=rank", "--shard=2/2"});
  EXPECT_EQ(error_problems(run_cli({"merge"}, sweep + map), 2, {"stdin:2", "map"}), "");
  // A line that is not JSON: the reason and the byte.
  EXPECT_EQ(error_problems(run_cli({"merge"}, "{\"count\": 1e400}\n"), 4, {"stdin:1", "1e400"}),
            "");
  EXPECT_EQ(error_problems(run_cli({"merge"}, "{\"count\": tru}\n"), 4, {"stdin:1", "byte"}), "");
  // '-' with a terminal on stdin is refused like no FILE at all, instead of waiting.
  const std::string f = moro::test::temp_file(sweep, ".json");
  EXPECT_EQ(error_problems(moro::test::run_cli_tty({"merge", f, "-"}), 2, {"stdin"}), "");
  EXPECT_EQ(error_problems(moro::test::run_cli_tty({"merge"}), 2, {"stdin"}), "");
}

TEST(SweepCli, MergeWritesMapsToJsonInAnyCase) {
  std::string parts;
  for (const char* k : {"1/2", "2/2"})
    parts += output_of({"map", k2R, "--over=q1,q2", "--task=vx,vy", "--grid=3", "--measure=rank",
                        std::string("--shard=") + k});
  const std::string path = moro::test::temp_file("", ".JSON");
  EXPECT_EQ(output_of({"merge", "--output=" + path}, parts), "");
  std::ifstream in(path);
  const json m = json::parse(in);
  EXPECT_EQ(m.at("values").size(), 3u);
}

TEST(SweepCli, RepeatedThresholdsAndTheExactLimitAreRefused) {
  EXPECT_EQ(error_problems(run_cli({"sweep", k2R, "--samples=5", "--thresholds=17,30,1.7e1"}), 2,
                           {"--thresholds", "position 3", "position 1"}),
            "");
  EXPECT_EQ(error_problems(run_cli({"sweep", k2R, "--samples=5", "--exact-limit=1000001"}), 2,
                           {"--exact-limit"}),
            "");
  EXPECT_EQ(
      error_problems(run_cli({"sweep", k2R, "--samples=5", "--color=always"}), 2, {"--color"}), "");
  const std::string help = output_of({"sweep", "--help"});
  EXPECT_EQ(help.find("--color"), std::string::npos);
  EXPECT_NE(help.find("q of min and max"), std::string::npos);
}

TEST(SweepCli, CartesianArmQuantilesAndWorkspaceHaveClosedForms) {
  // cartesian_ppp: position = (q3, q2, q1), each in [0, 1], so the position Jacobian is a signed
  // permutation: every singular value 1, condition 1 everywhere, the box [0, 1]^3.
  const std::string ppp = moro::test::robot("cartesian_ppp.yaml");
  const json sk = json::parse(output_of(
      {"sweep", ppp, "--samples=1000", "--exact-limit=0", "--task=position", "-f", "json"}));
  for (const char* m : {"condition", "sigma_min", "inverse_condition", "manipulability"})
    for (const auto& [level, v] : sk.at("quantiles").at(m).items())
      EXPECT_NEAR(v.get<double>(), 1.0, 1e-12) << m << " " << level;
  // A grid of 11 points per joint at the voxel edge 0.1: every point is a voxel centre, 11^3.
  const json g = json::parse(output_of(
      {"sweep", ppp, "--grid=11", "--workspace", "--voxel=0.1", "--task=position", "-f", "json"}));
  EXPECT_EQ(g.at("workspace").at("voxels"), 1331);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(g.at("workspace").at("min")[c].get<double>(), 0.0, 1e-12);
    EXPECT_NEAR(g.at("workspace").at("max")[c].get<double>(), 1.0, 1e-12);
  }
  // Random samples, voxel 0.5: centres 0, 0.5, 1 per axis, all 27 hit (each has probability at
  // least 1/64 per sample), the box inside [0, 1]^3 and within 0.02 of it.
  const json r = json::parse(output_of({"sweep", ppp, "--samples=2000", "--workspace",
                                        "--voxel=0.5", "--task=position", "-f", "json"}));
  EXPECT_EQ(r.at("workspace").at("voxels"), 27);
  // All 27 are hit long before the last 200 samples (the chance that one is still empty after
  // 1800 samples is below 27 (63/64)^1800 ~ 1e-11): none of those is new, the count converged.
  EXPECT_EQ(r.at("workspace").at("voxels_new_in_last_tenth"), 0.0);
  // An edge of 1e-4 holds about one sample per voxel in the unit cube: every sample is new.
  const json fine = json::parse(output_of({"sweep", ppp, "--samples=200", "--workspace",
                                           "--voxel=1e-4", "--task=position", "-f", "json"}));
  EXPECT_EQ(fine.at("workspace").at("voxels"), 200);
  EXPECT_EQ(fine.at("workspace").at("voxels_new_in_last_tenth"), 1.0);
  for (int c = 0; c < 3; ++c) {
    const double lo = r.at("workspace").at("min")[c], hi = r.at("workspace").at("max")[c];
    EXPECT_TRUE(lo >= 0 && lo < 0.02 && hi <= 1 && hi > 0.98) << lo << " " << hi;
  }
}

TEST(SweepCli, InfiniteConditionEverywhereIsNotedAndIsNotSingular) {
  // planar_3r moves in the plane: vz never, so rank_max 2 < min(3, 3) and condition is infinite
  // at every configuration, while none is singular.
  const std::string p3r = moro::test::robot("planar_3r.yaml");
  const json j =
      json::parse(output_of({"sweep", p3r, "--samples=50", "--task=vx,vy,vz", "--format=json"}));
  EXPECT_EQ(j.at("singular_fraction"), 0.0);
  EXPECT_EQ(j.at("condition_above").at("17"), 1.0);
  EXPECT_NE(j.value("condition_note", "").find("rank_max 2 < min(m, n) = 3"), std::string::npos);
  EXPECT_NE(output_of({"sweep", p3r, "--samples=50", "--task=vx,vy,vz"}).find("note: condition"),
            std::string::npos);
  EXPECT_FALSE(json::parse(output_of({"sweep", p3r, "--samples=50", "--task=vx,vy", "-f", "json"}))
                   .contains("condition_note"));
}

TEST(SweepCli, AnEmptyShardTableSaysSo) {
  const std::string t = output_of({"sweep", k2R, "--samples=3", "--task=vx,vy", "--shard=2/8"});
  EXPECT_NE(t.find("shard 2/8: no configurations"), std::string::npos) << t;
  EXPECT_EQ(t.find("to -1"), std::string::npos) << t;
  EXPECT_EQ(t.find("where the extremes are"), std::string::npos) << t;
}

}  // namespace

}  // namespace unity_test_sweep_cli
