// The rules of moro/robot_lint.hpp, each on a small file that breaks it and one that does not.
// Expected places are counted in the test's own text; expected figures are worked out by hand.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "moro/robot_file.hpp"
#include "moro/robot_lint.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_robot_lint {

namespace {

namespace fs = std::filesystem;
using moro::Finding;
using moro::lint_robot_text;

std::vector<Finding> with_code(const std::string& text, const std::string& code) {
  std::vector<Finding> out;
  for (const Finding& f : lint_robot_text(text, "arm.yaml"))
    if (f.code == code) out.push_back(f);
  return out;
}

TEST(RobotLint, AngleLooksLikeDegreesComesFromTheLoader) {
  const auto f = with_code("joints:\n  - {type: r, alpha: 90}\n", "angle-looks-like-degrees");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].file, "arm.yaml");
  EXPECT_EQ(f[0].line, 2);
  EXPECT_EQ(f[0].column, 22);
  EXPECT_EQ(f[0].severity, moro::Severity::Warning);
  EXPECT_NE(f[0].message.find("alpha = 90 rad"), std::string::npos) << f[0].message;
  EXPECT_TRUE(
      with_code("joints:\n  - {type: r, alpha: pi/2}\n", "angle-looks-like-degrees").empty());
}

TEST(RobotLint, MissingLimitsWhenOtherJointsHaveThem) {
  const std::string two = "joints:\n  - {type: r, limits: [-1, 1]}\n  - {type: r, name: wrist}\n";
  const auto f = with_code(two, "missing-limits");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].line, 3);
  EXPECT_EQ(f[0].column, 5);
  EXPECT_NE(f[0].message.find("joint 2 (wrist)"), std::string::npos) << f[0].message;
  EXPECT_TRUE(with_code("joints:\n  - {type: r}\n  - {type: r}\n", "missing-limits").empty());
  // A prismatic joint without limits is not this rule's business.
  EXPECT_TRUE(
      with_code("joints:\n  - {type: r, limits: [-1, 1]}\n  - {type: p}\n", "missing-limits")
          .empty());
}

TEST(RobotLint, WideLimitsInARadianFile) {
  const auto f = with_code("joints:\n  - {type: r, limits: [-170, 170]}\n", "wide-limits");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].line, 2);
  EXPECT_EQ(f[0].column, 23);
  EXPECT_TRUE(with_code("joints:\n  - {type: r, limits: [-2*pi, 2*pi]}\n", "wide-limits").empty());
  EXPECT_TRUE(
      with_code("angle_unit: deg\njoints:\n  - {type: r, limits: [-400, 400]}\n", "wide-limits")
          .empty());
  // Prismatic limits are lengths.
  EXPECT_TRUE(with_code("joints:\n  - {type: p, limits: [0, 10]}\n", "wide-limits").empty());
}

TEST(RobotLint, RotationOrthonormalOnlyToMoreThanRoundOff) {
  // R = diag(1 + 1e-10, 1, 1): (R^T R - I)(0,0) = 2e-10 + 1e-20, below the loader's 1e-9.
  const std::string loose =
      "joints:\n  - {type: r}\n"
      "tool: [[1.0000000001,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]\n";
  const auto f = with_code(loose, "non-orthonormal-rotation");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].line, 3);
  EXPECT_EQ(f[0].column, 7);
  EXPECT_NE(f[0].message.find("tool: rotation is orthonormal only to 2e-10"), std::string::npos)
      << f[0].message;
  const std::string exact =
      "joints:\n  - {type: r}\n"
      "base: [[sqrt(2)/2,-sqrt(2)/2,0,0],[sqrt(2)/2,sqrt(2)/2,0,0],[0,0,1,0],[0,0,0,1]]\n"
      "tool: {rpy: [0.1, 0.2, 0.3]}\n";
  EXPECT_TRUE(with_code(exact, "non-orthonormal-rotation").empty());
}

TEST(RobotLint, ComBeyondTheArmsTotalLength) {
  // Total length 1 + 1 = 2; |com| = 2.5 is beyond it, 1.9 is not.
  const std::string arm = "joints:\n  - {type: r, a: 1}\n  - {type: r, a: 1, com: [";
  const auto f = with_code(arm + "1.5, 2, 0]}\n", "com-out-of-reach");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].line, 3);
  EXPECT_EQ(f[0].column, 26);
  EXPECT_NE(f[0].message.find("com is 2.5 from the origin of frame {2}"), std::string::npos)
      << f[0].message;
  EXPECT_NE(f[0].message.find("total length 2 "), std::string::npos) << f[0].message;
  EXPECT_TRUE(with_code(arm + "1.9, 0, 0]}\n", "com-out-of-reach").empty());
  // The tool offset and a prismatic stroke count: 2 + 0.6 (tool) = 2.6 > 2.5; 2 + 1 > 2.5.
  EXPECT_TRUE(
      with_code(arm + "1.5, 2, 0]}\ntool: {xyz: [0, 0.6, 0]}\n", "com-out-of-reach").empty());
  EXPECT_TRUE(
      with_code(arm + "1.5, 2, 0]}\n  - {type: p, limits: [0, 1]}\n", "com-out-of-reach").empty());
}

TEST(RobotLint, MixedLengthUnits) {
  // 150 / 0.02 = 7500 > 1000: one d in mm in a metre file.
  const auto f = with_code("joints:\n  - {type: r, a: 0.02}\n  - {type: r, a: 0.4, d: 150}\n",
                           "mixed-length-units");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].line, 3);
  EXPECT_EQ(f[0].column, 26);
  EXPECT_NE(f[0].message.find("7500 times joint 1's |a| = 0.02"), std::string::npos)
      << f[0].message;
  // 0.4 / 0.0005 = 800; zeros do not count as the smallest length.
  EXPECT_TRUE(with_code("joints:\n  - {type: r, a: 0.0005, d: 0}\n  - {type: r, a: 0.4}\n",
                        "mixed-length-units")
                  .empty());
}

TEST(RobotLint, AllowCommentSilencesAFindingOnItsLine) {
  const std::string base = "joints:\n  - {type: r, limits: [-1, 1]}\n  - {type: r}";
  EXPECT_TRUE(with_code(base + "  # check: allow missing-limits\n", "missing-limits").empty());
  EXPECT_EQ(with_code(base + "  # check: allow wide-limits\n", "missing-limits").size(), 1u);
}

TEST(RobotLint, EveryRobotInRobotsIsClean) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(MORO_SOURCE_DIR "/robots")) {
    if (entry.path().extension() != ".yaml") continue;
    ++checked;
    for (const Finding& f : moro::lint_robot_file(entry.path().string()))
      ADD_FAILURE() << f.file << ":" << f.line << ":" << f.column << ": " << f.code << ": "
                    << f.message;
  }
  EXPECT_GE(checked, 19);
}

TEST(RobotLint, InvalidFileThrowsAsTheLoaderDoes) {
  EXPECT_THROW(lint_robot_text("joints:\n  - {type: r, alpah: 1}\n", "arm.yaml"),
               moro::RobotFileError);
  EXPECT_THROW(moro::lint_robot_file("/nonexistent/arm.yaml"), moro::RobotFileError);
}

// A chain as moro-cli-urdf would report it: revolute joints about z, joint k+1 `offset` along
// joint k's x axis, the tip `offset` beyond the last; `limited[k]` false: a continuous joint.
moro::Chain planar_chain(const std::vector<bool>& limited, double offset = 1) {
  moro::Chain c;
  for (size_t k = 0; k < limited.size(); ++k) {
    moro::ChainJoint j;
    j.name = "j" + std::to_string(k + 1);
    if (k > 0) j.origin.translation() = Eigen::Vector3d(offset, 0, 0);
    if (limited[k]) j.limits = moro::Limits{-1, 1};
    c.joints.push_back(j);
  }
  c.tip.translation() = Eigen::Vector3d(offset, 0, 0);
  return c;
}

std::vector<Finding> urdf_findings(const moro::Chain& chain, const std::string& text = "") {
  return moro::lint_urdf(chain, {4, 9, 14}, {}, text, "arm.urdf", {});
}

TEST(UrdfLint, ContinuousJointAmongLimitedOnesAtItsLine) {
  const auto f = urdf_findings(planar_chain({true, false, true}));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].code, "missing-limits");
  EXPECT_EQ(f[0].file, "arm.urdf");
  EXPECT_EQ(f[0].line, 9);
  EXPECT_EQ(f[0].column, 0);
  EXPECT_NE(f[0].message.find("joint 2 (j2): continuous joint (no limits), while 2 of the 3"),
            std::string::npos)
      << f[0].message;
  EXPECT_TRUE(urdf_findings(planar_chain({false, false, false})).empty());
  // The comment on the joint's line (line 9) silences it; one on line 8 does not.
  std::string text;
  for (int l = 1; l <= 14; ++l)
    text += l == 9 ? "  <joint name=\"j2\" type=\"continuous\"> <!-- check: allow missing-limits "
                     "-->\n"
                   : "\n";
  EXPECT_TRUE(urdf_findings(planar_chain({true, false, true}), text).empty());
  EXPECT_EQ(urdf_findings(planar_chain({true, false, true}), "\n" + text).size(), 1u);
}

TEST(UrdfLint, WideLimitsAreDegreesInAUrdf) {
  moro::Chain c = planar_chain({true, true});
  c.joints[1].limits = moro::Limits{-170, 170};
  const auto f = urdf_findings(c);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].code, "wide-limits");
  EXPECT_EQ(f[0].line, 9);
  EXPECT_NE(f[0].message.find("(URDF limits are in rad)"), std::string::npos) << f[0].message;
}

TEST(UrdfLint, ComOutOfReachOnTheDhRobot) {
  // DH a1 = a2 = 1, total length 2; frame {2} sits at the tip, (2, 0, 0) in the world. A com
  // (1, 2.5, 0) in joint 2's frame (origin (1, 0, 0)) is at (2, 2.5, 0): 2.5 from frame {2}.
  moro::Chain c = planar_chain({true, true});
  c.joints[1].com = Eigen::Vector3d(1, 2.5, 0);
  const auto f = urdf_findings(c);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].code, "com-out-of-reach");
  EXPECT_EQ(f[0].line, 9);
  EXPECT_NE(f[0].message.find("com is 2.5 from the origin of frame {2}"), std::string::npos)
      << f[0].message;
  EXPECT_NE(f[0].message.find("total length 2 "), std::string::npos) << f[0].message;
  c.joints[1].com = Eigen::Vector3d(1, 1.9, 0);
  EXPECT_TRUE(urdf_findings(c).empty());
}

TEST(UrdfLint, YamlWritingRulesDoNotApply) {
  // Lengths 1e-4 and 1 (ratio 10000) would be mixed-length-units in a YAML table.
  moro::Chain c = planar_chain({true, true}, 1e-4);
  c.tip.translation() = Eigen::Vector3d(1, 0, 0);
  EXPECT_TRUE(urdf_findings(c).empty());
}

TEST(UrdfLint, MeshFindingsComeInFileOrderWithTheJoints) {
  const auto f = moro::lint_urdf(planar_chain({true, false}), {4, 9},
                                 {{"link1", "/nonexistent/a.stl", 6}}, "", "arm.urdf", {});
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].code, "missing-mesh");
  EXPECT_EQ(f[0].line, 6);
  EXPECT_EQ(f[1].code, "missing-limits");
}

// A URDF in a temporary directory with meshes/present.stl beside it, and a package `arm` both
// under a ROS_PACKAGE_PATH root and under an AMENT_PREFIX_PATH prefix.
struct MeshTree : ::testing::Test {
  static inline fs::path root;
  static inline std::string urdf;
  // One tree for the suite: file-system set-up costs more than the tests.
  static void SetUpTestSuite() {
    root = fs::temp_directory_path() / ("moro_mesh_" + std::to_string(::getpid()));
    fs::create_directories(root / "robot" / "meshes");
    fs::create_directories(root / "ros" / "arm" / "meshes");
    fs::create_directories(root / "ament" / "share" / "arm" / "meshes");
    std::ofstream(root / "robot" / "meshes" / "present.stl") << "solid\n";
    std::ofstream(root / "ros" / "arm" / "meshes" / "ros.stl") << "solid\n";
    std::ofstream(root / "ament" / "share" / "arm" / "meshes" / "ament.stl") << "solid\n";
    urdf = (root / "robot" / "arm.urdf").string();
  }
  static void TearDownTestSuite() { fs::remove_all(root); }
  static std::vector<Finding> lint(const std::string& filename,
                                   const moro::PackagePaths& paths = {}) {
    return moro::lint_meshes({{"link1", filename, 7}}, urdf, paths);
  }
};

TEST_F(MeshTree, RelativeAbsoluteAndFileUrisResolveAgainstTheUrdfDirectory) {
  EXPECT_TRUE(lint("meshes/present.stl").empty());
  EXPECT_TRUE(lint("file://meshes/present.stl").empty());
  EXPECT_TRUE(lint("file://" + (root / "robot" / "meshes" / "present.stl").string()).empty());
  EXPECT_TRUE(lint((root / "robot" / "meshes" / "present.stl").string()).empty());
  const auto f = lint("meshes/absent.stl");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].code, "missing-mesh");
  EXPECT_EQ(f[0].severity, moro::Severity::Warning);
  EXPECT_EQ(f[0].file, urdf);
  EXPECT_EQ(f[0].line, 7);
  EXPECT_NE(f[0].message.find("link 'link1'"), std::string::npos) << f[0].message;
  EXPECT_EQ(lint("file:///nonexistent/absent.stl").size(), 1u);
  // A directory is not a mesh.
  EXPECT_EQ(lint("meshes").size(), 1u);
}

TEST_F(MeshTree, PackageUrisResolveThroughRosAndAmentPaths) {
  const moro::PackagePaths ros{"/nonexistent:" + (root / "ros").string(), std::nullopt};
  const moro::PackagePaths ament{std::nullopt, (root / "ament").string()};
  EXPECT_TRUE(lint("package://arm/meshes/ros.stl", ros).empty());
  EXPECT_TRUE(lint("package://arm/meshes/ament.stl", ament).empty());
  EXPECT_EQ(lint("package://arm/meshes/ament.stl", ros).size(), 1u);
  const auto f = lint("package://other/meshes/ros.stl", ros);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].code, "missing-mesh");
  EXPECT_NE(f[0].message.find("package 'other'"), std::string::npos) << f[0].message;
}

TEST_F(MeshTree, PackageUrisWithoutPathsAreOneNote) {
  const auto f = moro::lint_meshes(
      {{"a", "package://arm/meshes/ros.stl", 3}, {"b", "package://arm/x.stl", 9}}, urdf, {});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].severity, moro::Severity::Note);
  EXPECT_EQ(f[0].code, "unchecked-mesh");
  EXPECT_EQ(f[0].line, 3);
  EXPECT_NE(f[0].message.find(
                "cannot check package:// meshes without ROS_PACKAGE_PATH or AMENT_PREFIX_PATH"),
            std::string::npos)
      << f[0].message;
}

}  // namespace

}  // namespace unity_test_robot_lint
