// moro-cli map end to end: every cell against numpy (tests/python/check_map_numpy.py), the 2R
// closed form through the JSON document, CSV read back, shards and threads byte-identical to one
// process (through merge_maps' twin, the map document's rows), and the usage errors.
#include <dirent.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_map_cli {

namespace {
using moro::test::run_cli;
using nlohmann::json;

const std::string k2R = moro::test::robot("planar_2r.yaml");
const std::string kPuma = moro::test::robot("puma560.yaml");
const std::string kUR5 = moro::test::robot("ur5.yaml");

TEST(MapCli, EveryCellOfEveryMeasureAgreesWithNumpy) {
  std::vector<std::string> files;
  for (const char* m : {"manipulability", "sigma-min", "inverse-condition", "condition", "rank"}) {
    const auto r = run_cli({"map", kUR5, "--over=q2,q3", "--grid=15x11", "--task=position",
                            "--q=0.3,0,0,-1.1,0.7,0.2", "--range=-pi:pi,-3:3",
                            std::string("--measure=") + m, "--output=-"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    files.push_back(moro::test::temp_file(r.out, ".json"));
  }
  std::string cmd = std::string(MORO_PYTHON3) + " " + MORO_SOURCE_DIR +
                    "/tests/python/check_map_numpy.py " + kUR5 + " 0,1,2";
  for (const auto& f : files) cmd += " " + f;
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "numpy oracle failed (or is missing): " << cmd;
  // A square task (6 x 6, the indicator a determinant) at q5 != 0: the elbow (q3 = 0, inside a
  // cell row of 8) and the shoulder curves, every segment end point singular in numpy.
  std::string square = std::string(MORO_PYTHON3) + " " + MORO_SOURCE_DIR +
                       "/tests/python/check_map_numpy.py " + kUR5 + " 0,1,2,3,4,5";
  for (const char* m : {"manipulability", "rank"}) {
    const auto r = run_cli({"map", kUR5, "--over=q2,q3", "--grid=9x8", "--q=0.3,0,0,-1.1,0.7,0.2",
                            "--range=-pi:pi,-3:3", std::string("--measure=") + m});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_NE(json::parse(r.out)["singular_segments"].size(), 0u);
    square += " " + moro::test::temp_file(r.out, ".json");
  }
  EXPECT_EQ(std::system(square.c_str()), 0) << "numpy oracle failed: " << square;
}

TEST(MapCli, Planar2RDocumentHoldsA1A2AbsSinQ2) {
  // robots/planar_2r.yaml: a1 = a2 = 1 (unit links, its comment and table).
  const auto r =
      run_cli({"map", k2R, "--over=q1,q2", "--task=vx,vy", "--grid=5x7", "--range=-1:1,-3:3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json d = json::parse(r.out);
  EXPECT_EQ(d["over"], json({"q1", "q2"}));
  EXPECT_EQ(d["units"], json({"rad", "rad"}));
  EXPECT_EQ(d["measure"], "manipulability");
  EXPECT_EQ(d["target"], "tool");
  ASSERT_EQ(d["x"].size(), 5u);
  ASSERT_EQ(d["y"].size(), 7u);
  EXPECT_EQ(d["x"][0], -1.0);
  EXPECT_EQ(d["x"][4], 1.0);
  for (size_t i = 0; i < 7; ++i)
    for (size_t j = 0; j < 5; ++j)
      EXPECT_NEAR(d["values"][i][j].get<double>(), std::abs(std::sin(d["y"][i].get<double>())),
                  1e-12);
  // The singular set: q2 = 0 (in the middle cell row of [-3, 3] with 7 rows: a grid line).
  ASSERT_FALSE(d["singular_segments"].empty());
  for (const json& g : d["singular_segments"]) {
    EXPECT_NEAR(g[1].get<double>(), 0, 1e-12);
    EXPECT_NEAR(g[3].get<double>(), 0, 1e-12);
  }
}

TEST(MapCli, JointsByNameFromTheRobotFile) {
  const auto r = run_cli({"map", kPuma, "--over=elbow,shoulder", "--grid=2", "--q=0,0,0,0,1,0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json d = json::parse(r.out);
  EXPECT_EQ(d["over"], json({"elbow", "shoulder"}));
  EXPECT_EQ(d["joints"], json({3, 2}));
  EXPECT_EQ(d["names"], json({"elbow", "shoulder"}));
  // x is q3 over its limits [-225, 45] deg, y is q2 over [-45, 225] deg.
  EXPECT_NEAR(d["x"][0].get<double>(), -225 * M_PI / 180, 1e-12);
  EXPECT_NEAR(d["y"][1].get<double>(), 225 * M_PI / 180, 1e-12);
}

TEST(MapCli, DegreesScaleAxesAndUnits) {
  const auto r = run_cli(
      {"map", k2R, "--over=q1,q2", "--task=vx,vy", "--grid=3", "--deg", "--range=-90:90,0:90"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json d = json::parse(r.out);
  EXPECT_EQ(d["units"], json({"deg", "deg"}));
  EXPECT_EQ(d["y"], json({0.0, 45.0, 90.0}));
  EXPECT_NEAR(d["values"][1][0].get<double>(), std::sqrt(0.5), 1e-12);
}

TEST(MapCli, CsvReadsBackAsTheGrid) {
  const std::string path = moro::test::temp_file("", ".csv");
  const auto r = run_cli({"map", k2R, "--over=q1,q2", "--task=vx,vy", "--grid=3x2",
                          "--range=0:1,0:2", "--measure=condition", "--output=" + path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  std::ifstream f(path);
  std::vector<std::string> l;
  for (std::string s; std::getline(f, s);) l.push_back(s);
  ASSERT_EQ(l.size(), 7u);
  EXPECT_EQ(l[0], "q1,q2,condition");
  // Row q2 = 0: singular, condition undefined (empty field); x then y, y outer.
  EXPECT_EQ(l[1], "0,0,");
  EXPECT_EQ(l[2], "0.5,0,");
  EXPECT_EQ(l[3], "1,0,");
  // q2 = 2: J^T J of the unit 2R is [[2 + 2 cos q2, 1 + cos q2], [1 + cos q2, 1]] (trace T,
  // determinant sin^2 q2), whatever q1; the condition is sqrt(lambda_max / lambda_min).
  const double T = 3 + 2 * std::cos(2.0), D = std::pow(std::sin(2.0), 2);
  const double root = std::sqrt(T * T - 4 * D);
  const double condition = std::sqrt((T + root) / (T - root));
  for (int k = 4; k < 7; ++k) {
    const std::string v = l[k].substr(l[k].rfind(',') + 1);
    EXPECT_NEAR(std::stod(v), condition, 1e-12 * condition) << l[k];
  }
}

TEST(MapCli, ShardsConcatenateToTheWholeMapAndThreadsDoNotMatter) {
  const std::vector<std::string> base = {
      "map", kPuma, "--over=q2,q3", "--grid=9x10", "--q=0,0,0,0,0.5,0", "--measure=sigma-min"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return run_cli(a);
  };
  const auto one = with({"--threads=1"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(with({"--threads=2"}).out, one.out);
  const json whole = json::parse(one.out);
  ASSERT_FALSE(whole["singular_segments"].empty());
  for (int n : {3, 7}) {
    json y = json::array(), values = json::array(), segs = json::array();
    for (int k = 1; k <= n; ++k) {
      const auto r = with({"--shard=" + std::to_string(k) + "/" + std::to_string(n)});
      ASSERT_EQ(r.exit_code, 0) << r.err;
      const json d = json::parse(r.out);
      EXPECT_EQ(d["shard"], std::to_string(k) + "/" + std::to_string(n));
      EXPECT_EQ(d["rows"][0].get<int>(), (k - 1) * 10 / n);
      EXPECT_EQ(d["rows"][1].get<int>(), k * 10 / n);
      EXPECT_EQ(d["x"], whole["x"]);
      for (const auto& v : d["y"]) y.push_back(v);
      for (const auto& v : d["values"]) values.push_back(v);
      for (const auto& v : d["singular_segments"]) segs.push_back(v);
    }
    EXPECT_EQ(y, whole["y"]) << n << " shards";
    EXPECT_EQ(values, whole["values"]) << n << " shards";
    EXPECT_EQ(segs, whole["singular_segments"]) << n << " shards";
  }
}

TEST(MapCli, WholeMapSingularIsANote) {
  const auto r = run_cli({"map", kPuma, "--over=q2,q3", "--grid=4"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("note: map: the whole map is singular"), std::string::npos) << r.err;
  EXPECT_EQ(json::parse(r.out)["singular_segments"], json::array());
}

TEST(MapCli, BadInputIsOneLineAndNothingOnStdout) {
  struct Case {
    std::vector<std::string> args;
    int code;
    std::vector<std::string> mentions;
  };
  const std::vector<Case> cases = {
      {{"map", k2R}, 2, {"--over"}},
      {{"map", k2R, "--over=q1"}, 2, {"--over", "two joints"}},
      {{"map", k2R, "--over=q1,q3"}, 2, {"--over", "q1..q2", "q3"}},
      {{"map", k2R, "--over=q2,q2"}, 2, {"--over", "q2 twice"}},
      {{"map", k2R, "--over=q1,q2", "--range=0:1"}, 2, {"--range", "lo:hi,lo:hi"}},
      {{"map", k2R, "--over=q1,q2", "--range=0:x,0:1"}, 2, {"--range"}},
      {{"map", k2R, "--over=q1,q2", "--range=1:0,0:1"}, 2, {"--range", "lo < hi"}},
      {{"map", k2R, "--over=q1,q2", "--grid=1"}, 2, {"--grid", "2..4000", "'1'"}},
      {{"map", k2R, "--over=q1,q2", "--grid=5x4001"}, 2, {"--grid"}},
      {{"map", k2R, "--over=q1,q2", "--measure=volume"}, 2, {"--measure", "volume"}},
      {{"map", k2R, "--over=q1,q2", "--measure=rank", "--log", "--output=a.png"}, 2, {"--log"}},
      {{"map", k2R, "--over=q1,q2", "--log"}, 2, {"--log", "picture"}},
      {{"map", k2R, "--over=q1,q2", "--shard=3/2"}, 2, {"--shard", "K/N"}},
      {{"map", k2R, "--over=q1,q2", "--shard=1/2", "--output=a.png"}, 2, {"--shard", "merge"}},
      {{"map", k2R, "--over=q1,q2", "--output=a.txt"}, 2, {"--output", "a.txt"}},
      {{"map", k2R, "--over=q1,q2", "--shard=1/2", "--output=a.csv"}, 2, {"--shard", "CSV"}},
      // The default --q (all 0) is validated too: the Stanford arm's boom q3 = 0 < 0.3048.
      {{"map", moro::test::robot("stanford_arm.yaml"), "--over=q1,q2", "--grid=2",
        "--strict-limits"},
       4,
       {"--q (default 0)", "q3 = 0", "outside its limits"}},
      {{"map", k2R, "--over=q1,q2", "--format=json"}, 2, {"--format"}},
      {{"map", k2R, "--over=q1,q2", "--q=0"}, 4, {"--q", "2"}},
      {{"map", kPuma, "--over=q2,q3", "--range=-3:3,-1:0", "--strict-limits"},
       4,
       {"--range", "q2", "beyond its limits"}},
      {{"map", k2R, "--over=q1,q2", "--task=vx,vy", "--grid=3", "--range=0:1,0.5:1",
        "--output=/nonexistent/dir/m.json"},
       5,
       {"/nonexistent/dir/m.json", "No such file or directory"}},
  };
  for (const Case& c : cases) {
    const auto r = run_cli(c.args);
    std::string cmd;
    for (const auto& a : c.args) cmd += a + " ";
    EXPECT_EQ(moro::test::error_problems(r, c.code, c.mentions), "") << cmd << "\n" << r.err;
  }
}

TEST(MapCli, DefaultQIsValidatedAndTheMappedJointsAreNotChecked) {
  // The Stanford arm's boom q3 = 0 is outside its limits [0.3048, 1.27]: a note, as for a --q.
  const auto r = run_cli({"map", moro::test::robot("stanford_arm.yaml"), "--over=q1,q2", "--grid=2",
                          "--task=position"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("note: map: --q (default 0): q3 = 0 outside its limits"), std::string::npos)
      << r.err;
  // The mapped joints' entries of --q are ignored, also by --strict-limits.
  const auto s = run_cli(
      {"map", kPuma, "--over=q2,q3", "--grid=3", "--q=0,900,0,0,50,0", "--deg", "--strict-limits"});
  EXPECT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(s.err.find("900"), std::string::npos) << s.err;
}

TEST(MapCli, DegreeAxesAreExactAndPrismaticRangesMayUsePi) {
  const auto r = run_cli({"map", k2R, "--over=q1,q2", "--task=vx,vy", "--deg", "--grid=5x3",
                          "--range=-180:180,-90:90"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json d = json::parse(r.out);
  EXPECT_EQ(d["x"], json({-180, -90, 0, 90, 180}));
  EXPECT_EQ(d["y"], json({-90, 0, 90}));
  EXPECT_EQ(d["grid"], json({5, 3}));
  EXPECT_EQ(d["range"], json({{-180, 180}, {-90, 90}}));
  // SCARA q3 is prismatic: pi is a length there, even with --deg.
  const auto p = run_cli({"map", moro::test::robot("scara.yaml"), "--over=q2,q3", "--deg",
                          "--grid=3", "--range=-90:90,0:pi/20", "--task=vx,vy,vz"});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NEAR(json::parse(p.out)["y"][2].get<double>(), M_PI / 20, 1e-16);
}

TEST(MapCli, NotesForIsolatedSingularPointsAndMeasuresZeroEverywhere) {
  // Planar 3R, task vx, vy: singular where the links are parallel, isolated points (here grid
  // points); no segment.
  const auto r = run_cli({"map", moro::test::robot("planar_3r.yaml"), "--over=q2,q3",
                          "--task=vx,vy", "--measure=rank", "--grid=21"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("isolated points, they are not drawn"), std::string::npos) << r.err;
  // Rank < 2 where the three links are parallel: q2, q3 in {-pi, 0, pi}, 3 x 3 grid points.
  EXPECT_NE(r.err.find("(9 of 441 grid points are singular)"), std::string::npos) << r.err;
  EXPECT_EQ(json::parse(r.out)["singular_segments"], json::array());
  // Planar 2R with the default task (6 rows, rank at most 2): manipulability 0 at every cell.
  const auto z = run_cli({"map", k2R, "--over=q1,q2", "--grid=3"});
  ASSERT_EQ(z.exit_code, 0) << z.err;
  EXPECT_NE(z.err.find("manipulability is 0 at every cell"), std::string::npos) << z.err;
  EXPECT_NE(z.err.find("--task=vx,vy"), std::string::npos) << z.err;
}

TEST(MapCli, FileOutputIsWrittenWholeWithNoTemporaryLeft) {
  char tmpl[] = "/tmp/moro-map-out-XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  const std::string path = dir + "/m.json";
  { std::ofstream(path) << "old"; }
  const auto r =
      run_cli({"map", k2R, "--over=q1,q2", "--task=vx,vy", "--grid=3", "--output=" + path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_EQ(json::parse(ss.str())["grid"], json({3, 3}));
  // Only m.json in the directory: the temporary was renamed onto it.
  std::vector<std::string> names;
  if (DIR* d = opendir(dir.c_str())) {
    while (const dirent* e = readdir(d))
      if (e->d_name[0] != '.') names.push_back(e->d_name);
    closedir(d);
  }
  EXPECT_EQ(names, std::vector<std::string>{"m.json"});
  std::remove(path.c_str());
  rmdir(dir.c_str());
}

TEST(MapCli, PrecisionHelpSaysNothingOfTables) {
  const auto r = run_cli({"map", "--help"});
  ASSERT_EQ(r.exit_code, 0);
  const size_t at = r.out.find("--precision");
  ASSERT_NE(at, std::string::npos) << r.out;
  // The option's text, up to the next option.
  const std::string text = r.out.substr(at, r.out.find("\n  -", at) - at);
  EXPECT_NE(text.find("JSON"), std::string::npos) << text;
  EXPECT_EQ(text.find("table"), std::string::npos) << text;
}

TEST(MapCli, PrismaticJointWithoutLimitsAsksForRange) {
  const std::string robot = moro::test::temp_file(
      "name: rp\njoints:\n  - {type: revolute, a: 1}\n  - {type: prismatic}\n");
  const auto r = run_cli({"map", robot, "--over=q1,q2", "--task=vx,vy", "--grid=3"});
  EXPECT_EQ(moro::test::error_problems(r, 2, {"--range", "q2", "prismatic"}), "") << r.err;
  const auto ok =
      run_cli({"map", robot, "--over=q1,q2", "--task=vx,vy", "--grid=3", "--range=-1:1,0:2"});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(json::parse(ok.out)["units"], json({"rad", "length"}));
  // The revolute joint without limits: [-pi, pi] and a note saying so.
  const auto note = run_cli({"map", k2R, "--over=q1,q2", "--grid=3", "--task=vx,vy"});
  ASSERT_EQ(note.exit_code, 0);
  EXPECT_NE(note.err.find("q1 has no limits"), std::string::npos) << note.err;
}

}  // namespace

namespace {

// PICTURE TEST: needs the real src/cli/picture.cpp and moro-cli-map (the picture part). On the map
// branch alone picture.cpp is a placeholder that refuses to draw, and the test is skipped.
TEST(MapCli, PngOutputIsAPngFileAndNothingOnStdout) {
  const std::string path = moro::test::temp_file("", ".png");
  const auto r = run_cli({"map", k2R, "--over=q1,q2", "--task=vx,vy", "--grid=20", "--size=300x200",
                          "--output=" + path});
  if (r.exit_code != 0 && r.err.find("(placeholder)") != std::string::npos)
    GTEST_SKIP() << "src/cli/picture.cpp is the placeholder: " << r.err;
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  std::ifstream f(path, std::ios::binary);
  std::string head(8, '\0');
  f.read(&head[0], 8);
  EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8));
}

}  // namespace

}  // namespace unity_test_map_cli
