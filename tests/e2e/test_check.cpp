// moro-cli check as CI uses it: findings on stdout, exit status 0 / 1 (--strict) / 3 (invalid).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "e2e/run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_check {

namespace {

using moro::test::error_problems;
using moro::test::lines;
using moro::test::run_cli;

// alpha = 90 in a radian file (line 2, column 22) and a joint without limits (line 3).
const std::string kSuspicious =
    "joints:\n  - {type: r, alpha: 90, limits: [-1, 1]}\n  - {type: r}\n";

TEST(CheckCli, EveryRobotPassesStrict) {
  std::vector<std::string> args{"check", "--strict"};
  for (const auto& e : std::filesystem::directory_iterator(MORO_SOURCE_DIR "/robots"))
    if (e.path().extension() == ".yaml" || e.path().extension() == ".urdf")
      args.push_back(e.path().string());
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out, std::to_string(args.size() - 2) + " robot files: 0 warnings, 0 notes\n");
  EXPECT_EQ(r.err, "");
}

TEST(CheckCli, FindingsOneLineEachThenASummaryAndStrictFails) {
  const std::string path = moro::test::temp_file(kSuspicious);
  const auto r = run_cli({"check", path});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 3u) << r.out;
  EXPECT_EQ(out[0].rfind(path + ":2:22: warning: alpha = 90 rad", 0), 0u) << out[0];
  EXPECT_NE(out[0].find("[angle-looks-like-degrees]"), std::string::npos) << out[0];
  EXPECT_EQ(out[1].rfind(path + ":3:5: warning: joint 2: ", 0), 0u) << out[1];
  EXPECT_NE(out[1].find("[missing-limits]"), std::string::npos) << out[1];
  EXPECT_EQ(out[2], path + ": 2 warnings, 0 notes");

  const auto strict = run_cli({"check", "--strict", path});
  EXPECT_EQ(strict.exit_code, 1);
  EXPECT_EQ(strict.out, r.out);
  EXPECT_EQ(strict.err, "moro-cli: error: 2 warnings (--strict)\n");
}

TEST(CheckCli, JsonObjectPerFile) {
  const std::string path = moro::test::temp_file(kSuspicious);
  const auto r = run_cli({"check", path, moro::test::robot("ur5.yaml"), "--format=json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 2u) << r.out;
  const auto j = nlohmann::json::parse(out[0]);
  EXPECT_EQ(j["robot"], path);
  EXPECT_EQ(j["valid"], true);
  EXPECT_EQ(j["warnings"], 2);
  EXPECT_EQ(j["notes"], 0);
  ASSERT_EQ(j["findings"].size(), 2u);
  const auto& f = j["findings"][0];
  EXPECT_EQ(f["file"], path);
  EXPECT_EQ(f["line"], 2);
  EXPECT_EQ(f["column"], 22);
  EXPECT_EQ(f["severity"], "warning");
  EXPECT_EQ(f["code"], "angle-looks-like-degrees");
  EXPECT_EQ(j["findings"][1]["code"], "missing-limits");
  const auto clean = nlohmann::json::parse(out[1]);
  EXPECT_TRUE(clean["findings"].empty());
}

TEST(CheckCli, InvalidFileIsTheUsualErrorAndTheWorstExitCode) {
  const std::string bad = moro::test::temp_file("joints:\n  - {type: r, alpah: 1}\n");
  EXPECT_EQ(moro::test::error_problems(run_cli({"check", bad}), 3, {bad + ":2:15:", "alpah"}), "");
  const std::string warned = moro::test::temp_file(kSuspicious);
  const auto r = run_cli({"check", "--strict", warned, bad});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(lines(r.out).back(), "2 robot files: 2 warnings, 0 notes, 1 invalid");
  const auto err = lines(r.err);
  ASSERT_EQ(err.size(), 2u) << r.err;
  EXPECT_EQ(err[0].rfind("moro-cli: error: " + bad + ":2:15: joint 1: unknown key 'alpah'", 0), 0u);
  EXPECT_EQ(err[1], "moro-cli: error: 1 of 2 robot files invalid");
}

// A 3R URDF: shoulder (revolute, limits), elbow (continuous, or revolute), wrist (revolute);
// link1's mesh exists, link2's is `link2_mesh`, link3's a package:// URI. Lines are counted as
// the text is written.
struct GeneratedUrdf {
  std::string path;
  int elbow_line = 0, link2_mesh_line = 0, package_line = 0;
};

GeneratedUrdf generated_urdf(const std::string& elbow_type, const std::string& link2_mesh) {
  static const std::string present = moro::test::temp_file("solid\n", ".stl");
  std::string text;
  int line = 0;
  auto add = [&](const std::string& l) {
    text += l + "\n";
    return ++line;
  };
  auto link = [&](const std::string& name, const std::string& mesh) {
    add("  <link name=\"" + name + "\"><visual><geometry>");
    const int at = add("    <mesh filename=\"" + mesh + "\"/>");
    add("  </geometry></visual></link>");
    return at;
  };
  auto joint = [&](const std::string& name, const std::string& type, const std::string& parent,
                   const std::string& child) {
    const int at = add("  <joint name=\"" + name + "\" type=\"" + type + "\">");
    add("    <parent link=\"" + parent + "\"/><child link=\"" + child + "\"/>");
    add("    <origin xyz=\"0 0 0.5\" rpy=\"0 0 0\"/><axis xyz=\"0 1 0\"/>");
    if (type == "revolute")
      add("    <limit lower=\"-2\" upper=\"2\" effort=\"1\" velocity=\"1\"/>");
    add("  </joint>");
    return at;
  };
  GeneratedUrdf g;
  add("<?xml version=\"1.0\"?>");
  add("<robot name=\"gen\">");
  add("  <link name=\"base\"/>");
  link("link1", present);
  joint("shoulder", "revolute", "base", "link1");
  g.link2_mesh_line = link("link2", link2_mesh);
  g.elbow_line = joint("elbow", elbow_type, "link1", "link2");
  g.package_line = link("link3", "package://gen/meshes/link3.stl");
  joint("wrist", "revolute", "link2", "link3");
  add("</robot>");
  g.path = moro::test::temp_file(text, ".urdf");
  return g;
}

// package:// meshes are looked up only through these; the tests expect them unset.
struct CheckUrdf : ::testing::Test {
  void SetUp() override {
    ::unsetenv("ROS_PACKAGE_PATH");
    ::unsetenv("AMENT_PREFIX_PATH");
  }
};

TEST_F(CheckUrdf, FindingsAtTheirUrdfLines) {
  const GeneratedUrdf g = generated_urdf("continuous", "/nonexistent/link2.stl");
  const auto r = run_cli({"check", g.path});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 4u) << r.out;
  const std::string at = g.path + ":";
  EXPECT_EQ(out[0], at + std::to_string(g.link2_mesh_line) +
                        ": warning: link 'link2': visual mesh '/nonexistent/link2.stl' not found "
                        "(looked for /nonexistent/link2.stl) [missing-mesh]");
  EXPECT_EQ(out[1], at + std::to_string(g.elbow_line) +
                        ": warning: joint 2 (elbow): continuous joint (no limits), while 2 of "
                        "the 3 joints have them; --strict-limits cannot guard it [missing-limits]");
  EXPECT_EQ(
      out[2].rfind(at + std::to_string(g.package_line) + ": note: cannot check package://", 0), 0u)
      << out[2];
  EXPECT_EQ(out[3], g.path + ": 2 warnings, 1 note");
}

TEST_F(CheckUrdf, StrictFailsOnWarningsNotOnNotes) {
  const auto warned = run_cli({"check", "--strict", generated_urdf("continuous", "x.stl").path});
  EXPECT_EQ(warned.exit_code, 1);
  EXPECT_EQ(warned.err, "moro-cli: error: 2 warnings (--strict)\n");
  // An existing mesh and limits everywhere: only the package:// note is left.
  const GeneratedUrdf clean = generated_urdf("revolute", moro::test::temp_file("", ".stl"));
  const auto r = run_cli({"check", "--strict", clean.path});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 2u) << r.out;
  EXPECT_NE(out[0].find(": note: "), std::string::npos) << out[0];
  EXPECT_EQ(out[1], clean.path + ": 0 warnings, 1 note");
}

TEST_F(CheckUrdf, TipLinkChoosesTheChain) {
  // Up to link2: shoulder and elbow, one of the two limited.
  const GeneratedUrdf g = generated_urdf("continuous", moro::test::temp_file("", ".stl"));
  const auto r = run_cli({"check", g.path, "--tip-link=link2"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 3u) << r.out;
  EXPECT_NE(out[0].find("while 1 of the 2 joints has them"), std::string::npos) << out[0];
  EXPECT_EQ(error_problems(run_cli({"check", moro::test::robot("ur5.yaml"), "--tip-link=tool0"}), 2,
                           {"--tip-link", "ur5.yaml", "YAML"}),
            "");
}

TEST(CheckCli, MalformedUrdfIsOneLineExit3) {
  const std::string bad =
      moro::test::temp_file("<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n", ".urdf");
  EXPECT_EQ(error_problems(run_cli({"check", bad}), 3, {bad + ":"}), "");
}

}  // namespace

}  // namespace unity_test_check
