// moro-cli sweep and merge end to end: numpy as the oracle of the summary (samples regenerated
// from the documented formula, SVDs of Jacobians from the robot table), shards merged back into
// exactly what one process prints, --threads byte-identical, and the errors of the contract.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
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

TEST(SweepCli, SummaryMatchesNumpy) {
  const std::string exact =
      output_of({"sweep", kPuma, "--samples=100000", "--seed=11", "--format=json"});
  const std::string sketch = output_of(
      {"sweep", kPuma, "--samples=100000", "--seed=11", "--exact-limit=0", "--format=json"});
  const std::string cmd = std::string(MORO_PYTHON3) + " " + MORO_SOURCE_DIR +
                          "/tests/python/check_sweep_numpy.py " + kPuma + " " +
                          moro::test::temp_file(exact, ".json") + " " +
                          moro::test::temp_file(sketch, ".json") + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_TRUE(p);
  std::string text;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  EXPECT_EQ(pclose(p), 0) << cmd << "\n" << text;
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
  EXPECT_EQ(output_of({"merge"}, s2 + s3 + s1),
            output_of({"sweep", k2R, "--samples=50", "--task=vx,vy", "--format=json"}));
}

}  // namespace

}  // namespace unity_test_sweep_cli
