// moro-cli singularities end to end: search and check agree, same input gives the same bytes,
// --fail-if-singular, and usage errors.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_singularities_cli {

using moro::test::run_cli;
using nlohmann::json;

namespace {
const char* kPlanar2R =
    "name: p2r\njoints:\n  - {type: revolute, a: 1}\n  - {type: revolute, a: 1}\n";
}  // namespace

TEST(SingularitiesCli, Planar2RSearchFindsQ2ZeroOrPi) {
  const auto r = run_cli({"singularities", moro::test::temp_file(kPlanar2R), "--search",
                          "--task=vx,vy", "--format=json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j.at("rank_max"), 2);
  ASSERT_EQ(j.at("families").size(), 1u);
  const json& f = j["families"][0];
  EXPECT_EQ(f.at("depends_on"), json::array({2}));
  EXPECT_EQ(f.at("independent_of"), json::array({1}));
  ASSERT_EQ(f.at("values").size(), 2u);
  EXPECT_NEAR(f["values"][0].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(f["values"][1].get<double>(), M_PI, 1e-9);
}

TEST(SingularitiesCli, EverySearchExampleIsSingularInCheckMode) {
  for (const std::string task : {"full", "position"}) {
    const std::string robot = moro::test::robot("puma560.yaml");
    const auto s = run_cli({"singularities", robot, "--search", "--task=" + task, "--format=json"});
    ASSERT_EQ(s.exit_code, 0) << s.err;
    const json j = json::parse(s.out);
    std::string input;
    size_t count = 0;
    for (const auto* list : {&j.at("families"), &j.at("intersections")})
      for (const json& f : *list)
        for (const json& q : f.at("examples")) {
          input += q.dump() + "\n";
          ++count;
        }
    ASSERT_GT(count, 0u);
    const auto c = run_cli({"singularities", robot, "--task=" + task, "--format=json"}, input);
    ASSERT_EQ(c.exit_code, 0) << c.err;
    const auto rows = moro::test::lines(c.out);
    ASSERT_EQ(rows.size(), count);
    for (const std::string& line : rows) {
      const json rec = json::parse(line);
      EXPECT_TRUE(rec.at("singular").get<bool>()) << line;
      EXPECT_LT(rec.at("rank").get<int>(), rec.at("rank_max").get<int>());
      EXPECT_EQ(rec.at("lost_directions").size(),
                static_cast<size_t>(rec["rank_max"].get<int>() - rec["rank"].get<int>()));
    }
    const auto fail =
        run_cli({"singularities", robot, "--task=" + task, "--fail-if-singular"}, input);
    EXPECT_EQ(fail.exit_code, 1) << fail.err;
    EXPECT_EQ(fail.err.rfind("moro-cli: error: ", 0), 0u) << fail.err;
  }
}

TEST(SingularitiesCli, SameSeedSameBytes) {
  const std::string robot = moro::test::robot("puma560.yaml");
  const auto a =
      run_cli({"singularities", robot, "--search", "--seed=9", "--samples=80", "--format=json"});
  const auto b =
      run_cli({"singularities", robot, "--search", "--seed=9", "--samples=80", "--format=json"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  const auto t = run_cli({"singularities", robot, "--search", "--seed=9", "--samples=80"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("q5 = 0"), std::string::npos) << t.out;
}

TEST(SingularitiesCli, CheckModeRegularAndSingular) {
  const std::string robot = moro::test::temp_file(kPlanar2R);
  const auto ok = run_cli(
      {"singularities", robot, "--task=vx,vy", "--q=0.3,1", "--fail-if-singular", "--format=json"});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const json j = json::parse(ok.out);
  EXPECT_FALSE(j.at("singular").get<bool>());
  EXPECT_NEAR(j.at("sigma_min").get<double>() * j.at("singular_values")[0].get<double>(),
              std::sin(1.0), 1e-12);  // sigma_1 sigma_2 = |det J| = |s2|
  const auto bad = run_cli({"singularities", robot, "--task=vx,vy", "--q=0.3,0", "--format=json"});
  ASSERT_EQ(bad.exit_code, 0) << bad.err;
  const json s = json::parse(bad.out);
  EXPECT_TRUE(s.at("singular").get<bool>());
  ASSERT_EQ(s.at("lost_directions").size(), 1u);
  EXPECT_NEAR(std::abs(s["lost_directions"][0][0].get<double>()), std::cos(0.3), 1e-12);
  ASSERT_EQ(s.at("null_motions").size(), 1u);
}

TEST(SingularitiesCli, UsageErrors) {
  const std::string robot = moro::test::temp_file(kPlanar2R);
  const auto q = run_cli({"singularities", robot, "--search", "--q=0,0"});
  EXPECT_EQ(q.exit_code, 2);
  EXPECT_TRUE(q.out.empty());
  const auto task = run_cli({"singularities", robot, "--q=0,0", "--task=vq"});
  EXPECT_EQ(task.exit_code, 2);
  EXPECT_NE(task.err.find("--task"), std::string::npos) << task.err;
  const auto samples = run_cli({"singularities", robot, "--search", "--samples=0"});
  EXPECT_EQ(samples.exit_code, 2);
  const auto wrong = run_cli({"singularities", robot, "--q=0,0,0"});
  EXPECT_EQ(wrong.exit_code, 4);
}

TEST(SingularitiesCli, HundredJointSearchIsBoundedAndValidJson) {
  // A seeded random 100-joint arm (revolute and prismatic, right angles and zeros among the
  // twists and lengths): the search must answer, bounded by its work budget, with valid JSON.
  // 50 starts keep it cheap under the sanitizers; its speed at the defaults is measured, not
  // asserted (docs/singularities.md).
  std::mt19937_64 rng(100);
  std::uniform_real_distribution<double> u(-1, 1);
  std::string yaml = "name: random100\njoints:\n";
  for (int i = 0; i < 100; ++i) {
    const bool prismatic = rng() % 5 == 0;
    const double alpha = rng() % 2 ? (static_cast<int>(rng() % 3) - 1) * M_PI / 2 : u(rng) * M_PI;
    yaml += "  - {type: " + std::string(prismatic ? "prismatic" : "revolute") +
            ", a: " + std::to_string(rng() % 3 ? u(rng) : 0.0) +
            ", alpha: " + std::to_string(alpha) +
            ", d: " + std::to_string(rng() % 3 ? u(rng) : 0.0) +
            (prismatic ? ", limits: [-0.5, 0.5]}\n" : "}\n");
  }
  const auto r = run_cli(
      {"singularities", moro::test::temp_file(yaml), "--search", "--samples=50", "--format=json"},
      "", 300);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j.at("dof"), 100);
  EXPECT_LE(j.at("started").get<int>(), 50);
  EXPECT_GE(j.at("started").get<int>(), 1);
  EXPECT_TRUE(j.at("families").is_array());
  EXPECT_TRUE(j.at("intersections").is_array());
}

TEST(SingularitiesCli, IntersectionsMeetValidFamiliesAndGeometryIsShort) {
  const std::string robot = moro::test::robot("kuka_iiwa.yaml");
  const auto r = run_cli({"singularities", robot, "--search", "--format=json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const size_t families = j.at("families").size();
  ASSERT_GT(j.at("intersections").size(), 0u);
  for (const json& f : j["intersections"]) {
    EXPECT_LT(f.at("rank").get<int>(), j.at("rank_max").get<int>() - 1);
    ASSERT_FALSE(f.at("meets").empty());
    for (const json& m : f["meets"]) {
      EXPECT_GE(m.get<int>(), 1);  // 1-based family numbers
      EXPECT_LE(m.get<size_t>(), families);
    }
  }
  for (const auto* list : {&j.at("families"), &j.at("intersections")})
    for (const json& f : *list) {
      EXPECT_LE(f.at("geometry").size(), 3u);
      EXPECT_FALSE(f.contains("geometry_all"));
    }
  // --verbose: every fact, the shown ones first.
  const auto v = run_cli({"singularities", robot, "--search", "--format=json", "--verbose"});
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const json jv = json::parse(v.out);
  bool more = false;
  for (const json& f : jv.at("families")) {
    const json& all = f.at("geometry_all");
    ASSERT_GE(all.size(), f.at("geometry").size());
    for (size_t i = 0; i < f["geometry"].size(); ++i) EXPECT_EQ(all[i], f["geometry"][i]);
    more = more || all.size() > 3;
  }
  EXPECT_TRUE(more);  // the iiwa's families have more than three facts each
}

TEST(SingularitiesCli, TableWordingSingularAndPlural) {
  const auto r = run_cli({"singularities",
                          moro::test::temp_file("name: p1\njoints:\n  - {type: revolute, a: 1}\n"),
                          "--search", "--task=vx,vy", "--samples=1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(1 joint)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("searched 1 seeded start "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("1 joints"), std::string::npos) << r.out;
  const auto p = run_cli({"singularities", moro::test::robot("planar_3r.yaml"), "--search",
                          "--task=vx,vy", "--format=table"});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(p.out.find(" 1 points"), std::string::npos) << p.out;
  EXPECT_EQ(p.out.find(" 1 starts"), std::string::npos) << p.out;
}

}  // namespace unity_test_singularities_cli
