// --format=csv against --format=json of the same stream: Python's csv module reads the CSV back,
// Python's json module the JSON records (numbers kept as their text), and every column must hold
// its JSON value under the name docs/cli.md ("CSV") gives it. The expected names are built here
// from the documented rules, not from the tool's header.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_csv {

namespace {
using moro::test::run_cli;
using nlohmann::json;

const std::string k2R = moro::test::robot("planar_2r.yaml");
const std::string kPuma = moro::test::robot("puma560.yaml");
const std::vector<std::string> kFull = {"vx", "vy", "vz", "wx", "wy", "wz"};

// Reads CSV and JSON Lines files with Python; prints {"header", "rows", "records"} where records
// keep every number as its JSON text. No python3 is a failure, not a skip.
const char* kReader = R"(import csv, json, sys
with open(sys.argv[1], newline="") as f:
    table = list(csv.reader(f, strict=True))
with open(sys.argv[2]) as f:
    records = [json.loads(l, parse_float=str, parse_int=str) for l in f if l.strip()]
print(json.dumps({"header": table[0], "rows": table[1:], "records": records}))
)";

struct Read {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  json records;                   // numbers as text
  std::vector<json> parsed_json;  // numbers as numbers (for fields holding JSON text)
};

Read run_both(std::vector<std::string> args, const std::string& input = "") {
  args.push_back("--format=csv");
  const auto csv = run_cli(args, input);
  args.back() = "--format=json";
  const auto js = run_cli(args, input);
  EXPECT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(js.exit_code, 0) << js.err;
  const std::string script = moro::test::temp_file(kReader, ".py");
  const std::string cmd = "python3 " + script + " " + moro::test::temp_file(csv.out, ".csv") + " " +
                          moro::test::temp_file(js.out, ".jsonl");
  FILE* p = popen(cmd.c_str(), "r");
  std::string text;
  char buf[4096];
  for (size_t n; p && (n = fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  const int status = p ? pclose(p) : -1;
  EXPECT_EQ(status, 0) << "python3 (needed by this test) failed: " << cmd;
  const json j = json::parse(text);
  Read r{j.at("header").get<std::vector<std::string>>(),
         j.at("rows").get<std::vector<std::vector<std::string>>>(),
         j.at("records"),
         {}};
  for (const auto& l : moro::test::lines(js.out)) r.parsed_json.push_back(json::parse(l));
  return r;
}

// A JSON value as its CSV field: text as is, null empty.
std::string field(const json& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return v.get<std::string>();
}

std::vector<std::string> joints(size_t n, const std::string& stem = "q") {
  std::vector<std::string> v;
  for (size_t j = 1; j <= n; ++j) v.push_back(stem + std::to_string(j));
  return v;
}
std::vector<std::string> indices(size_t n) {
  return joints(n, "");
}

// The expected columns of one record: names in order and values.
struct Expected {
  std::vector<std::string> names, values;
  std::vector<bool> is_json;  // a field holding JSON text: compared as JSON
  const json& rec;            // numbers as text
  const json& parsed;         // the same record, numbers as numbers
  Expected(const json& r, const json& p) : rec(r), parsed(p) {}
  void add(const std::string& name, const std::string& value, bool as_json = false) {
    names.push_back(name);
    values.push_back(value);
    is_json.push_back(as_json);
  }
  void scalar(const std::string& key) { add(key, field(rec.at(key))); }
  // One field with the JSON text of the list (empty where the key is absent).
  void json_text(const std::string& key) {
    add(key, parsed.contains(key) ? parsed[key].dump() : "", true);
  }
  // key + sep + element name.
  void vec(const std::string& key, const std::vector<std::string>& el,
           const std::string& sep = "_") {
    for (size_t i = 0; i < el.size(); ++i) add(key + sep + el[i], field(rec.at(key).at(i)));
  }
  void mat(const std::string& key, const std::vector<std::string>& rows,
           const std::vector<std::string>& cols) {
    for (size_t i = 0; i < rows.size(); ++i)
      for (size_t j = 0; j < cols.size(); ++j)
        add(key + "_" + rows[i] + "_" + cols[j], field(rec.at(key).at(i).at(j)));
  }
};

// Every row of `r` holds exactly the expected columns (header included): q1..qn, what `expect`
// adds, and outside_limits last.
void check(const Read& r, const std::function<void(Expected&)>& expect) {
  ASSERT_EQ(r.rows.size(), r.records.size());
  ASSERT_EQ(r.rows.size(), r.parsed_json.size());
  for (size_t k = 0; k < r.rows.size(); ++k) {
    Expected e(r.records[k], r.parsed_json[k]);
    e.vec("q", indices(r.records[k]["q"].size()), "");
    expect(e);
    e.json_text("outside_limits");
    ASSERT_EQ(r.header, e.names) << "record " << k;
    ASSERT_EQ(r.rows[k].size(), e.values.size()) << "record " << k;
    for (size_t i = 0; i < e.values.size(); ++i) {
      const std::string& got = r.rows[k][i];
      if (e.is_json[i] && !got.empty())
        EXPECT_EQ(json::parse(got).dump(), e.values[i]) << "record " << k << " " << e.names[i];
      else
        EXPECT_EQ(got, e.values[i]) << "record " << k << " " << e.names[i];
    }
  }
}

TEST(Csv, FkKeepsColumnsAlignedAroundARecordOutsideTheLimitsAndQuotesFrames) {
  // Joint limits of 1 rad; the middle configuration has both joints outside (field "[1,2]").
  const std::string robot = moro::test::temp_file(
      "name: r2\njoints:\n  - {type: revolute, a: 1, limits: [-1, 1]}\n"
      "  - {type: revolute, a: 0.5, limits: [-1, 1]}\n");
  const Read r = run_both({"fk", robot, "--all-frames"}, "0.1 0.2\n2 -3\n0.3 1e-20\n");
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_EQ(r.rows[1].back(), "[1,2]");
  EXPECT_EQ(r.rows[0].back(), "");
  check(r, [](Expected& e) {
    e.mat("T", indices(4), indices(4));
    e.vec("position", {"x", "y", "z"});
    e.mat("rotation", indices(3), indices(3));
    e.json_text("frames");  // its keys' quotes are doubled in the CSV field
  });
}

TEST(Csv, JacobianRowsByTaskRowColumnsByJoint) {
  const Read r =
      run_both({"jacobian", kPuma, "--precision=5"}, "0 0 0 0 0 0\n0.1 0.5 -0.3 0.2 0.4 0.6\n");
  check(r, [](Expected& e) {
    e.scalar("frame");
    e.mat("J", kFull, joints(6));
  });
}

// The columns of a `rank --task=vx,vy` record, in the order it prints them.
void expect_rank_2_rows(Expected& e) {
  e.vec("task", indices(2));
  for (const char* k : {"frame", "rank_max", "rank", "singular", "full_rank"}) e.scalar(k);
  e.vec("singular_values", indices(2));
  for (const char* k : {"tolerance", "condition", "inverse_condition", "manipulability",
                        "sigma_min", "tolerance_source", "rank_max_method"})
    e.scalar(k);
}

TEST(Csv, RankWithTaskAndNullCondition) {
  // q2 = 0 is singular for the planar 2R: condition null (an empty field).
  const Read r = run_both({"rank", k2R, "--task=vx,vy"}, "0 1.5\n0.3 0\n");
  ASSERT_EQ(r.records[1]["condition"], nullptr);
  check(r, [](Expected& e) { expect_rank_2_rows(e); });
}

// Threshold violations vary in number between records (none, then one, then two): one field of
// JSON text, so a first record that violates nothing still fixes the columns.
TEST(Csv, ViolationsAreOneFieldWhateverTheirCount) {
  // Planar 2R (a1 = a2 = 1), task vx,vy, J = [[-s1 - s12, -s12], [c1 + c12, c12]]. At q2 = pi/2
  // J = [[-1, -1], [1, 0]]: sigma = 1.618, 0.618, condition 2.6 (no violation); at q2 = 0.1:
  // sigma_min = |sin 0.1| / sigma_max = 0.0447 >= 0.04 but condition ~50 > 5 (one); at q2 = 0:
  // sigma_min 0 and condition infinite (two).
  const Read r = run_both({"rank", k2R, "--task=vx,vy", "--max-condition=5", "--min-sigma=0.04"},
                          "0 1.5707963267948966\n0 0.1\n0 0\n");
  check(r, [](Expected& e) {
    expect_rank_2_rows(e);
    e.json_text("violations");
  });
  const auto col = std::find(r.header.begin(), r.header.end(), "violations") - r.header.begin();
  ASSERT_LT(static_cast<size_t>(col), r.header.size());
  EXPECT_EQ(json::parse(r.rows[0][static_cast<size_t>(col)]).size(), 0u);
  EXPECT_EQ(json::parse(r.rows[1][static_cast<size_t>(col)]).size(), 1u);
  EXPECT_EQ(json::parse(r.rows[2][static_cast<size_t>(col)]).size(), 2u);
}

TEST(Csv, NullspaceBasisOfVaryingDimensionIsOneField) {
  // Planar 3R, task vx,vy: dimension 1, and 2 where stretched out (rank 1).
  const std::string robot = moro::test::robot("planar_3r.yaml");
  const Read r = run_both({"nullspace", robot, "--task=vx,vy"}, "0.2 0.8 -0.4\n0 0 0\n");
  ASSERT_NE(r.records[0]["dimension"], r.records[1]["dimension"]);
  check(r, [](Expected& e) {
    e.vec("task", indices(2));
    for (const char* k : {"frame", "rank", "rank_max", "dimension"}) e.scalar(k);
    e.json_text("basis");
    for (const char* k : {"residual", "tolerance", "tolerance_source", "rank_max_method"})
      e.scalar(k);
  });
  // The field is JSON text read back whole: its commas were quoted.
  const auto col = std::find(r.header.begin(), r.header.end(), "basis") - r.header.begin();
  ASSERT_LT(static_cast<size_t>(col), r.header.size());
  EXPECT_EQ(json::parse(r.rows[1][static_cast<size_t>(col)]).size(), 2u);
}

TEST(Csv, SingularitiesLostDirectionsAndNullMotions) {
  const Read r = run_both({"singularities", k2R, "--task=vx,vy"}, "0 0\n0.4 1\n");
  check(r, [](Expected& e) {
    e.vec("task", indices(2));
    e.scalar("target");
    for (const char* k : {"frame", "singular", "rank", "rank_max", "tolerance", "sigma_min"})
      e.scalar(k);
    e.vec("singular_values", indices(2));
    e.json_text("lost_directions");
    e.json_text("null_motions");
  });
}

TEST(Csv, SearchHasNoRows) {
  const auto r = run_cli({"singularities", k2R, "--search", "--format=csv"});
  EXPECT_EQ(moro::test::error_problems(r, 2, {"--search", "csv"}), "");
}

}  // namespace

}  // namespace unity_test_csv
