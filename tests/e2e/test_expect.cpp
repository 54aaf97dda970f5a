// --expect=FILE and `moro-cli diff`: golden records recomputed and compared. The expected
// differences come from the DH tables (a change delta in d_4 moves the tool by delta * z_3, with
// z_3 computed here from the joint angles and twists), or from edits the test makes to the
// golden records (a sign flip or rotation within a null space is none; a tilted basis is one).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_expect {

namespace {
using moro::test::error_problems;
using moro::test::lines;
using moro::test::run_cli;
using moro::test::temp_file;
using nlohmann::json;

const std::string kPuma = moro::test::robot("puma560.yaml");
constexpr double kDelta = 0.001;  // d4: 0.4318 -> 0.4328

// q1..q3 of each configuration (the wrist joints do not move frame 3); two have every
// component of z_3 below 0.7, so --atol=7e-4 passes them.
const std::vector<std::vector<double>> kConfigs = {{0, 0, 0, 0, 0, 0},
                                                   {0.1, 0.2, 0.3, 0.4, 0.5, 0.6},
                                                   {0.8, 0.6, 0.5, 0, 0, 0},
                                                   {1, 1, 1, -1, 0.5, 2},
                                                   {0.785, 0.3, 0.6, 0.1, 0.1, 0.1}};

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string edited_puma() {
  std::string yaml = read(kPuma);
  const size_t at = yaml.find("d: 0.4318");
  EXPECT_NE(at, std::string::npos);
  yaml.replace(at, 9, "d: 0.4328");
  return temp_file(yaml);
}

// z_3 of the Puma in the world: the third column of Rz(q1)Rx(90) Rz(q2) Rz(q3)Rx(-90).
std::vector<double> z3(const std::vector<double>& q) {
  const double alpha[3] = {M_PI / 2, 0, -M_PI / 2};
  double R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int j = 0; j < 3; ++j) {
    const double c = std::cos(q[j]), s = std::sin(q[j]), ca = std::cos(alpha[j]),
                 sa = std::sin(alpha[j]);
    const double A[3][3] = {{c, -s * ca, s * sa}, {s, c * ca, -c * sa}, {0, sa, ca}};
    double P[3][3] = {};
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k)
        for (int m = 0; m < 3; ++m) P[i][k] += R[i][m] * A[m][k];
    std::copy(&P[0][0], &P[0][0] + 9, &R[0][0]);
  }
  return {R[0][2], R[1][2], R[2][2]};
}

std::string config_lines() {
  std::string s;
  for (const auto& q : kConfigs) {
    for (double v : q) s += std::to_string(v) + " ";
    s += "\n";
  }
  return s;
}

std::string golden_fk() {
  const auto r = run_cli({"fk", kPuma, "--format=json"}, "# golden\n" + config_lines());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return temp_file(r.out, ".jsonl");
}

// The keys that move by more than atol at configuration i: T[r][3] and position[r].
std::set<std::string> moved_keys(size_t i, double atol) {
  std::set<std::string> keys;
  const auto z = z3(kConfigs[i]);
  for (int r = 0; r < 3; ++r)
    if (kDelta * std::abs(z[r]) > atol) {
      keys.insert("T[" + std::to_string(r) + "][3]");
      keys.insert("position[" + std::to_string(r) + "]");
    }
  return keys;
}

TEST(Expect, ChangedLinkLengthDiffersByDeltaTimesZ3) {
  const std::string golden = golden_fk(), edited = edited_puma();
  const auto r = run_cli({"fk", edited, "--expect=" + golden, "--format=json"});
  ASSERT_EQ(r.exit_code, 1) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), kConfigs.size() + 1);  // every record differs at the default atol
  double worst = 0;
  long worst_line = 0;
  for (size_t i = 0; i < kConfigs.size(); ++i) {
    const json block = json::parse(out[i]);
    EXPECT_EQ(block["line"], static_cast<long>(i) + 1);
    std::set<std::string> keys;
    const auto z = z3(kConfigs[i]);
    for (const json& d : block["differences"]) {
      const std::string key = d["key"];
      keys.insert(key);
      const int row = key[0] == 'T' ? key[2] - '0' : key[9] - '0';
      const double want = kDelta * std::abs(z[row]);
      EXPECT_NEAR(d["diff"].get<double>(), want, 1e-12) << key;
      EXPECT_NEAR(d["got"].get<double>() - d["want"].get<double>(), kDelta * z[row], 1e-12);
      if (want > worst) worst = want, worst_line = static_cast<long>(i) + 1;
    }
    EXPECT_EQ(keys, moved_keys(i, 1e-9)) << out[i];
  }
  const json summary = json::parse(out.back());
  EXPECT_EQ(summary["records"], kConfigs.size());
  EXPECT_EQ(summary["differ"], kConfigs.size());
  EXPECT_NEAR(summary["worst"]["diff"].get<double>(), worst, 1e-12);
  EXPECT_EQ(summary["worst"]["line"], worst_line);
}

TEST(Expect, ToleranceDecidesWhichConfigurationsDiffer) {
  const std::string golden = golden_fk(), edited = edited_puma();
  EXPECT_EQ(run_cli({"fk", edited, "--expect=" + golden, "--atol=2e-3"}).exit_code, 0);
  // At 7e-4 only the configurations with a component of z_3 above 0.7 differ (text report).
  const auto r = run_cli({"fk", edited, "--expect=" + golden, "--atol=7e-4"});
  EXPECT_EQ(r.exit_code, 1);
  std::string want;
  size_t differ = 0;
  for (size_t i = 0; i < kConfigs.size(); ++i) {
    const auto keys = moved_keys(i, 7e-4);
    if (keys.empty()) continue;
    ++differ;
    want += golden + ":" + std::to_string(i + 1) + ":\n";
    for (const char* k :
         {"T[0][3]", "T[1][3]", "T[2][3]", "position[0]", "position[1]", "position[2]"})
      if (keys.count(k)) want += "  " + std::string(k) + ": ";
  }
  ASSERT_GE(differ, 2u);
  ASSERT_LT(differ, kConfigs.size());
  // Compare the block structure: header lines and the key at the start of each line.
  std::string got;
  for (const std::string& l : lines(r.out)) {
    if (l.rfind("  ", 0) == 0)
      got += l.substr(0, l.find(": ") + 2);
    else if (l.find(" records, ") == std::string::npos)
      got += l + "\n";
  }
  EXPECT_EQ(got, want);
  EXPECT_NE(r.out.find(std::to_string(kConfigs.size()) + " records, " + std::to_string(differ) +
                       " differ, worst |diff| 0.001 at line 1 key T[2][3]"),
            std::string::npos)
      << r.out;
}

TEST(Expect, IdenticalMissingKeyAndWrongCount) {
  const std::string golden = golden_fk();
  const auto same = run_cli({"fk", kPuma, "--expect=" + golden});
  EXPECT_EQ(same.exit_code, 0) << same.err;
  EXPECT_EQ(same.out, std::to_string(kConfigs.size()) + " records, 0 differ\n");
  auto records = lines(read(golden));
  json a = json::parse(records[1]), b = json::parse(records[2]);
  a.erase("rotation");
  b["position"].erase(2);
  const std::string edited = temp_file(a.dump() + "\n" + b.dump() + "\n", ".jsonl");
  const auto r = run_cli({"fk", kPuma, "--expect=" + edited, "--format=json"});
  EXPECT_EQ(r.exit_code, 1);
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 3u) << r.out;
  const json d1 = json::parse(out[0])["differences"], d2 = json::parse(out[1])["differences"];
  ASSERT_EQ(d1.size(), 1u);
  EXPECT_EQ(d1[0]["key"], "rotation");
  EXPECT_EQ(d1[0]["missing"], "want");
  ASSERT_EQ(d2.size(), 1u);
  EXPECT_EQ(d2[0]["key"], "position");
  EXPECT_EQ(d2[0]["want"].size(), 2u);
  EXPECT_EQ(d2[0]["got"].size(), 3u);
}

TEST(Expect, NotJsonLinesIsExit4WithFileAndLine) {
  const std::string bad = temp_file("{\"q\":[0,0,0,0,0,0]}\n\nnot json\n", ".jsonl");
  const auto r = run_cli({"fk", kPuma, "--expect=" + bad});
  EXPECT_EQ(error_problems(r, 4, {bad + ":3:", "expected a JSON object"}), "");
  const std::string no_q = temp_file("{\"position\":[0,0,0]}\n", ".jsonl");
  EXPECT_EQ(error_problems(run_cli({"fk", kPuma, "--expect=" + no_q}), 4, {no_q + ":1:", "\"q\""}),
            "");
  // A record the recomputation refuses (2 joint values for the 6-joint Puma) is the file's fault.
  const std::string short_q = temp_file("{\"q\":[0,0]}\n", ".jsonl");
  EXPECT_EQ(error_problems(run_cli({"fk", kPuma, "--expect=" + short_q}), 4,
                           {short_q + ":1:", "expected 6 joint values, got 2"}),
            "");
}

// Rotates basis vectors b1, b2 within their plane by `angle` and flips b3.
json rotated(const json& basis, double angle) {
  json out = basis;
  for (size_t i = 0; i < basis[0].size(); ++i) {
    const double x = basis[0][i], y = basis[1][i];
    out[0][i] = std::cos(angle) * x - std::sin(angle) * y;
    out[1][i] = std::sin(angle) * x + std::cos(angle) * y;
    if (basis.size() > 2) out[2][i] = -basis[2][i].get<double>();
  }
  return out;
}

TEST(Expect, NullSpaceComparedAsSubspace) {
  const std::vector<std::string> args = {"nullspace", kPuma, "--task=position"};
  auto with = [&](const std::string& extra) {
    auto a = args;
    a.push_back(extra);
    return a;
  };
  const auto rec = run_cli(with("--format=json"), "0.3 0.4 0.5 0.6 0.7 0.8\n");
  ASSERT_EQ(rec.exit_code, 0) << rec.err;
  json g = json::parse(rec.out);
  ASSERT_EQ(g["basis"].size(), 3u);
  g["basis"] = rotated(g["basis"], 0.7);
  const std::string same = temp_file(g.dump() + "\n", ".jsonl");
  const auto ok = run_cli(with("--expect=" + same));
  EXPECT_EQ(ok.exit_code, 0) << ok.out;
  // Tilt b1 towards a unit vector u orthogonal to the null space: another subspace.
  std::vector<double> u(6, 0.0);
  u[0] = 1;
  for (const json& b : g["basis"]) {
    double dot = 0;
    for (size_t i = 0; i < 6; ++i) dot += b[i].get<double>() * u[i];
    for (size_t i = 0; i < 6; ++i) u[i] -= dot * b[i].get<double>();
  }
  double norm = 0;
  for (double x : u) norm += x * x;
  ASSERT_GT(norm, 0.01);
  for (size_t i = 0; i < 6; ++i)
    g["basis"][0][i] = (g["basis"][0][i].get<double>() + u[i] / std::sqrt(norm)) / std::sqrt(2.0);
  const std::string other = temp_file(g.dump() + "\n", ".jsonl");
  const auto bad = run_cli(with("--expect=" + other));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.out.find("  basis: want a 3-dimensional subspace, got a 3-dimensional subspace"),
            std::string::npos)
      << bad.out;
}

// velocity-ik prints "qd" (and velocity "v") as results, which may be null: in a golden record
// they are compared, not read as inputs. The 2R at q = (0, pi/2) with v = (0, 1) has
// qd = J^-1 v = (1, -1) for J = [[-1, -1], [1, 0]]; a golden null there is a difference (exit 1),
// not an invalid record (exit 4).
TEST(Expect, OutputRatesInGoldenRecordsAreComparedNotRead) {
  const std::string r2 = moro::test::robot("planar_2r.yaml");
  json g = {{"q", {0, M_PI / 2}}};
  const auto rec = run_cli({"velocity-ik", r2, "--v=0,1", "--task=vx,vy", "--format=json",
                            "--q=0," + json(M_PI / 2).dump()});
  ASSERT_EQ(rec.exit_code, 0) << rec.err;
  g = json::parse(rec.out);
  ASSERT_NEAR(g["qd"][0].get<double>(), 1, 1e-12);
  ASSERT_NEAR(g["qd"][1].get<double>(), -1, 1e-12);
  g["qd"] = nullptr;
  const auto r = run_cli({"velocity-ik", r2, "--v=0,1", "--task=vx,vy",
                          "--expect=" + temp_file(g.dump() + "\n", ".jsonl")});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("qd"), std::string::npos) << r.out;
}

TEST(Diff, SameAndDifferentFiles) {
  const std::string a = temp_file("{\"x\":1,\"y\":[1,2]}\n# c\n{\"x\":2}\n", ".jsonl");
  const std::string b = temp_file("{\"x\":1,\"y\":[1,2]}\n{\"x\":2}\n", ".jsonl");
  const auto same = run_cli({"diff", a, b});
  EXPECT_EQ(same.exit_code, 0);
  EXPECT_EQ(same.out, "2 records, 0 differ\n");
  const std::string c = temp_file("{\"x\":1,\"y\":[1,2.5]}\n{\"x\":2}\n{\"x\":3}\n", ".jsonl");
  const auto r = run_cli({"diff", a, c});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, a + ":1 vs " + c + ":1:\n  y[1]: want 2, got 2.5, |diff| 0.5\n" + a + ": - vs " +
                       c + ":3:\n  (record): want (missing), got {\"x\":3}\n" +
                       "3 records, 2 differ, worst |diff| 0.5 at line 1 key y[1]\n");
  EXPECT_EQ(run_cli({"diff", a, c, "--atol=0.5"}).exit_code, 1);  // the extra record remains
  const std::string bad = temp_file("[1,2]\n", ".jsonl");
  EXPECT_EQ(error_problems(run_cli({"diff", a, bad}), 4, {bad + ":1:"}), "");
}
}  // namespace

}  // namespace unity_test_expect
