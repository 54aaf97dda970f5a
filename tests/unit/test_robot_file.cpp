// Robot files: the schema's values, and every schema error naming FILE:LINE:COL (1-based, counted
// by hand from the texts below).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "moro/robot_file.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_robot_file {

namespace {
namespace fs = std::filesystem;
using moro::parse_robot;
using moro::RobotFileError;

// Parses `text` as r.yaml, expecting a RobotFileError whose message starts with `prefix` and
// contains `detail`.
void expect_error(const std::string& text, const std::string& prefix,
                  const std::string& detail = "") {
  try {
    parse_robot(text, "r.yaml");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const RobotFileError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.substr(0, prefix.size()), prefix) << what;
    EXPECT_NE(what.find(detail), std::string::npos) << "missing '" << detail << "' in: " << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
  }
}

TEST(RobotFile, MissingOrEmptyJoints) {
  expect_error("name: arm\n", "r.yaml:1:1: ", "expected a 'joints' list");
  expect_error("# an arm\nname: arm\n", "r.yaml:2:1: ", "expected a 'joints' list");
  expect_error("name: arm\njoints: []\n", "r.yaml:2:9: ", "joints: expected a non-empty list");
  expect_error("name: arm\njoints: {a: 1}\n", "r.yaml:2:9: ", "got a mapping");
  // An empty value is reported at its key, not at the next line's token.
  expect_error("joints:\nname: arm\n", "r.yaml:1:1: ", "joints: expected a value, got nothing");
  expect_error("- {type: r}\n",
               "r.yaml:1:1: ", "expected a mapping with a 'joints' list at the top, got a list");
}

TEST(RobotFile, JointErrorsNameTheirPlace) {
  expect_error("joints:\n  - type: screw\n    a: 1\n", "r.yaml:2:11: ",
               "joint 1: type: expected revolute or prismatic (r or p), got 'screw'");
  expect_error("joints:\n  - type: r\n  - a: 1\n", "r.yaml:3:5: ", "joint 2: expected a 'type'");
  expect_error("joints:\n  - type: revolute\n    a: abc\n",
               "r.yaml:3:8: ", "joint 1: a: expected a number or an expression, got 'abc'");
  expect_error("joints:\n  - {type: r, d: [1]}\n",
               "r.yaml:2:18: ", "joint 1: d: expected a number or an expression, got a list");
  // In a flow mapping the comma ends the value: '2' is a key of its own.
  expect_error("joints:\n  - {type: r, a: 1,2}\n", "r.yaml:2:20: ", "joint 1: unknown key '2'");
  expect_error("joints:\n  - type: r\n    a: 1,2\n",
               "r.yaml:3:8: ", "expected one number or expression");
  expect_error("joints:\n  - type: r\n    alpha: 1/0\n",
               "r.yaml:3:12: ", "expected a finite number, got '1/0'");
  expect_error("joints:\n  - type: r\n    theta: .nan\n",
               "r.yaml:3:12: ", "joint 1: theta: expected");
  expect_error("joints: [1]\n",
               "r.yaml:1:10: ", "joint 1: expected a mapping of DH parameters, got '1'");
  expect_error("joints:\n  - type:\n    a: 1\n",
               "r.yaml:2:5: ", "joint 1: type: expected a value, got nothing");
  expect_error("joints:\n  - {type: r, com: [0, 0]}\n",
               "r.yaml:2:20: ", "joint 1: com: expected a list of 3 numbers, got a list of 2");
  expect_error("joints:\n  - {type: r, name: [x]}\n",
               "r.yaml:2:21: ", "joint 1: name: expected a text value");
}

TEST(RobotFile, MisspeltKeyGetsAHint) {
  expect_error(
      "joints:\n  - type: revolute\n    alpah: 0\n", "r.yaml:3:5: ",
      "joint 1: unknown key 'alpah' (did you mean 'alpha'?); expected one of type, a, alpha");
  expect_error("joint:\n  - type: r\n",
               "r.yaml:1:1: ", "unknown key 'joint' (did you mean 'joints'?)");
  expect_error("joints:\n  - {type: r}\ntool: {xyz: [0, 0, 1], rpz: [0, 0, 0]}\n",
               "r.yaml:3:24: ", "tool: unknown key 'rpz' (did you mean 'rpy'?)");
  expect_error("joints:\n  - {type: r, mass: 3}\n",
               "r.yaml:2:15: ", "unknown key 'mass'; expected one of");
}

TEST(RobotFile, DuplicateKeysAreRejected) {
  expect_error("joints:\n  - type: revolute\n    a: 1\n    a: 2\n",
               "r.yaml:4:5: ", "joint 1: duplicate key 'a'");
  expect_error("joints:\n  - {type: r, a: 1, a: 2}\n", "r.yaml:2:21: ", "duplicate key 'a'");
  expect_error("joints:\n  - {type: r}\njoints:\n  - {type: p}\n",
               "r.yaml:3:1: ", "duplicate key 'joints'");
  expect_error("joints:\n  - {type: r}\nbase: {xyz: [0, 0, 1], xyz: [0, 0, 2]}\n",
               "r.yaml:3:24: ", "base: duplicate key 'xyz'");
  expect_error("joints:\n  - {type: r, \"a\": 1, a: 2}\n", "r.yaml:2:23: ", "duplicate key 'a'");
}

TEST(RobotFile, InvalidYaml) {
  // yaml-cpp quotes the offending character; the message stays one line (found by libFuzzer).
  expect_error(std::string("name: \"\\\x01\"\n"),
               "r.yaml:1:", "invalid YAML: unknown escape character: \\x01");
  expect_error(std::string("\n\n\x08\n\nA1\n\n") + std::string(1, '\0') + "\n",
               "r.yaml:", "invalid YAML: unknown escape character: \\n");
  expect_error("joints:\n  - type: r: x\n", "r.yaml:2:12: ", "invalid YAML: illegal map value");
  expect_error("joints:\n\t- type: r\n", "r.yaml:2:2: ", "invalid YAML");
  expect_error("joints: *nope\n",
               "r.yaml:1:9: ", "invalid YAML: the referenced anchor is not defined");
  expect_error("joints: [{type: r}\n",
               "r.yaml:2:1: ", "invalid YAML: end of sequence flow not found");
}

TEST(RobotFile, DeepNestingIsAnErrorNotACrash) {
  // yaml-cpp 0.7 (Debian) stops at 500 levels with DeepRecursion.
  expect_error(std::string(100000, '['), "r.yaml: invalid YAML: nested more than 500 levels deep");
  expect_error(std::string(100000, '{'), "r.yaml: invalid YAML: nested more than");
  expect_error("joints: " + std::string(5000, '['), "r.yaml: invalid YAML: nested more than");
  std::string block;
  for (int i = 0; i < 5000; ++i) block += "- ";
  expect_error(block + "x\n", "r.yaml: invalid YAML: nested more than");
  // Deep but within yaml-cpp's limit: parsed, then rejected by the schema.
  expect_error("joints: " + std::string(400, '[') + std::string(400, ']') + "\n",
               "r.yaml:1:10: ", "joint 1: expected a mapping of DH parameters, got a list");
}

TEST(RobotFile, EmptyAndMultipleDocuments) {
  for (const char* text : {"", "\n\n", "# nothing here\n", "---\n", "---\n...\n"})
    expect_error(text, "r.yaml: expected a robot description, got an empty file");
  expect_error("joints: [{type: r}]\n---\njoints: [{type: p}]\n",
               "r.yaml:3:1: ", "expected one YAML document, got more (a second one starts here)");
  expect_error("a: 1\n---\n---\n", "r.yaml:3:1: ", "expected one YAML document");
}

TEST(RobotFile, StrayCommaIsAnErrorNotAHang) {
  // yaml-cpp 0.7's LoadAll loops forever, allocating, on these (jbeder/yaml-cpp#1040).
  expect_error(",", "r.yaml:1:1: ", "invalid YAML: unexpected text outside any node");
  expect_error(",0,0,", "r.yaml:1:1: ", "invalid YAML");
  expect_error("  ,", "r.yaml:1:3: ", "invalid YAML");
  expect_error("[{type: r}]\n,\n",
               "r.yaml:2:1: ", "invalid YAML: unexpected text outside any node");
  expect_error("&x ,", "r.yaml:1:4: ", "invalid YAML");
}

TEST(RobotFile, MatrixShapesAndRigidity) {
  const std::string joints = "joints:\n  - {type: r}\n";
  expect_error(joints + "base: [[1,0,0],[0,1,0],[0,0,1]]\n", "r.yaml:3:7: ",
               "base: expected a 4x4 matrix (a list of 4 rows) or {xyz: [...], rpy: [...]}, got a "
               "list of 3");
  expect_error(joints + "base: [[1,0,0,0],[0,1,0],[0,0,1,0],[0,0,0,1]]\n",
               "r.yaml:3:18: ", "base: row 2: expected a list of 4 numbers, got a list of 3");
  expect_error(joints + "tool: 1\n", "r.yaml:3:7: ", "tool: expected a 4x4 matrix");
  expect_error(joints + "tool: [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]\n", "r.yaml:3:7: ",
               "tool: expected an orthonormal rotation, got one with |R^T R - I| = 3 > 1e-9");
  expect_error(joints + "tool: [[1,0,0,0],[0,1,0,0],[0,0,-1,0],[0,0,0,1]]\n", "r.yaml:3:7: ",
               "tool: expected a rotation with determinant +1, got -1 (a reflection)");
  expect_error(joints + "tool: [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]\n",
               "r.yaml:3:7: ", "tool: expected last row [0, 0, 0, 1], got [0, 0, 1, 1]");
  expect_error(
      joints + "tool:\n  - [1, 0, 0, 0]\n  - [0, 1, 0, 0]\n  - [0, 0, 1, x]\n  - [0, 0, 0, 1]\n",
      "r.yaml:6:15: ", "tool: row 3: expected a number or an expression, got 'x'");
}

TEST(RobotFile, Limits) {
  expect_error("joints:\n  - {type: r, limits: [1, -1]}\n", "r.yaml:2:23: ",
               "joint 1: limits: expected [min, max] with min <= max, got [1, -1]");
  expect_error("joints:\n  - {type: r, limits: [1]}\n",
               "r.yaml:2:23: ", "joint 1: limits: expected a list of 2 numbers, got a list of 1");
  const moro::Robot r = parse_robot("joints:\n  - {type: r, limits: [-pi/2, pi/2]}\n", "r.yaml");
  ASSERT_TRUE(r.joint(1).limits);
  EXPECT_EQ(r.joint(1).limits->lo, -M_PI / 2);
  EXPECT_EQ(r.joint(1).limits->hi, M_PI / 2);
}

TEST(RobotFile, AngleUnitDegrees) {
  const moro::Robot r = parse_robot(
      "angle_unit: deg\n"
      "joints:\n"
      "  - {type: r, alpha: 90, theta: -45, d: 0.5, limits: [-180, 90]}\n"
      "  - {type: p, alpha: -90, theta: 30, a: 2, limits: [0, 0.5]}\n"
      "base: {xyz: [1, 2, 3], rpy: [0, 0, 90]}\n",
      "r.yaml");
  const moro::DHJoint &j1 = r.joint(1), &j2 = r.joint(2);
  EXPECT_DOUBLE_EQ(j1.alpha, M_PI / 2);
  EXPECT_DOUBLE_EQ(j1.theta, -M_PI / 4);
  EXPECT_EQ(j1.d, 0.5);  // lengths are never converted
  EXPECT_DOUBLE_EQ(j1.limits->lo, -M_PI);
  EXPECT_DOUBLE_EQ(j1.limits->hi, M_PI / 2);
  EXPECT_DOUBLE_EQ(j2.alpha, -M_PI / 2);
  EXPECT_DOUBLE_EQ(j2.theta, M_PI / 6);
  EXPECT_EQ(j2.a, 2.0);
  EXPECT_EQ(j2.limits->lo, 0.0);  // prismatic limits are lengths
  EXPECT_EQ(j2.limits->hi, 0.5);
  // 90 degrees is a right angle exactly where it matters: cos(alpha) is a structural zero.
  EXPECT_EQ(r.trig(0).ca, 0.0);
  EXPECT_EQ(r.trig(0).sa, 1.0);
  // rpy [0, 0, 90] deg: a quarter turn about z.
  Eigen::Matrix3d Rz90;
  Rz90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_LT((r.base().linear() - Rz90).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(r.base().translation(), Eigen::Vector3d(1, 2, 3));

  const moro::Robot rad =
      parse_robot("angle_unit: rad\njoints:\n  - {type: r, alpha: 1.5}\n", "r.yaml");
  EXPECT_EQ(rad.joint(1).alpha, 1.5);
  expect_error("angle_unit: grad\njoints:\n  - {type: r}\n",
               "r.yaml:1:13: ", "angle_unit: expected rad, radians, deg or degrees, got 'grad'");
}

TEST(RobotFile, AngleUnitValues) {
  // Every accepted spelling; alpha 90 deg is pi/2, alpha 1.5 rad is 1.5.
  for (const char* unit : {"deg", "degree", "degrees"}) {
    const moro::Robot r = parse_robot(
        std::string("angle_unit: ") + unit + "\njoints:\n  - {type: r, alpha: 90}\n", "r.yaml");
    EXPECT_DOUBLE_EQ(r.joint(1).alpha, M_PI / 2) << unit;
  }
  for (const char* unit : {"rad", "radian", "radians"}) {
    const moro::Robot r = parse_robot(
        std::string("angle_unit: ") + unit + "\njoints:\n  - {type: r, alpha: 1.5}\n", "r.yaml");
    EXPECT_EQ(r.joint(1).alpha, 1.5) << unit;
  }
  expect_error("angle_unit: Deg\njoints:\n  - {type: r}\n",
               "r.yaml:1:13: ", "angle_unit: expected rad, radians, deg or degrees, got 'Deg'");
}

TEST(RobotFile, DegreeAnglesMustNotUsePi) {
  // alpha: pi/2 in a degree file would be pi/2 DEGREES (0.027 rad): an error, with the fix.
  expect_error("angle_unit: deg\njoints:\n  - {type: r, alpha: pi/2}\n", "r.yaml:3:22: ",
               "joint 1: alpha: expected an angle in degrees (angle_unit: deg), got 'pi/2', which "
               "uses pi (a radian quantity); write 90, or drop angle_unit: deg");
  expect_error("angle_unit: degrees\njoints:\n  - type: p\n    theta: -pi/4\n", "r.yaml:4:12: ",
               "joint 1: theta: expected an angle in degrees (angle_unit: deg), got '-pi/4', "
               "which uses pi (a radian quantity); write -45, or drop angle_unit: deg");
  expect_error("angle_unit: deg\njoints:\n  - {type: r, limits: [-170, pi]}\n", "r.yaml:3:30: ",
               "joint 1: limits: expected an angle in degrees (angle_unit: deg), got 'pi', which "
               "uses pi (a radian quantity); write 180, or drop angle_unit: deg");
  expect_error("angle_unit: deg\njoints:\n  - {type: r}\nbase: {rpy: [0, 0, 2*pi]}\n",
               "r.yaml:4:20: ", "base: rpy: expected an angle in degrees (angle_unit: deg)");
  // atan returns radians: 4*atan(1) is pi, i.e. 180 degrees.
  expect_error("angle_unit: deg\njoints:\n  - {type: r, alpha: 4*atan(1)}\n", "r.yaml:3:22: ",
               "got '4*atan(1)', which uses atan (its result is in radians); write 180");
  // Lengths and prismatic limits are no angles: pi is fine there; sqrt and e are fine in angles.
  const moro::Robot r = parse_robot(
      "angle_unit: deg\n"
      "joints:\n"
      "  - {type: r, a: pi/10, d: 2*pi, alpha: 45+45, theta: sqrt(4)*e, com: [pi, 0, 0]}\n"
      "  - {type: p, limits: [0, pi]}\n"
      "tool: {xyz: [0, 0, pi]}\n"
      "base: [[cos(pi/3), -sin(pi/3), 0, 0], [sin(pi/3), cos(pi/3), 0, 0], [0, 0, 1, 0], "
      "[0, 0, 0, 1]]\n",
      "r.yaml");
  EXPECT_EQ(r.joint(1).a, M_PI / 10);
  EXPECT_EQ(r.joint(1).d, 2 * M_PI);
  EXPECT_DOUBLE_EQ(r.joint(1).alpha, M_PI / 2);
  EXPECT_DOUBLE_EQ(r.joint(1).theta, 2 * M_E * M_PI / 180);
  EXPECT_EQ(r.joint(1).com->x(), M_PI);
  EXPECT_EQ(r.joint(2).limits->hi, M_PI);
  EXPECT_EQ(r.tool().translation().z(), M_PI);
  EXPECT_EQ(r.base().matrix()(1, 0), std::sin(M_PI / 3));  // matrix entries are no angles
}

TEST(RobotFile, RadianAnglesBeyondTwoPiWarn) {
  std::vector<std::string> warnings;
  const moro::Robot r = parse_robot(
      "joints:\n"
      "  - {type: r, alpha: 90, theta: 2*pi}\n"  // 2 pi itself is not "more than 2 pi"
      "  - type: p\n"
      "    theta: -7\n"
      "    limits: [0, 170]\n"                             // a length
      "  - {type: r, alpha: 6.28, limits: [-170, 170]}\n"  // multi-turn limits are legal
      "base: {rpy: [0, 0, 90]}\n",
      "r.yaml", &warnings);
  EXPECT_EQ(r.joint(1).alpha, 90.0);  // a warning, not a conversion
  const std::vector<std::string> expected = {
      "r.yaml:2:22: warning: alpha = 90 rad (more than 2π): did you mean degrees? (angle_unit: "
      "deg)",
      "r.yaml:4:12: warning: theta = -7 rad (more than 2π): did you mean degrees? (angle_unit: "
      "deg)",
      "r.yaml:7:20: warning: base rpy = 90 rad (more than 2π): did you mean degrees? "
      "(angle_unit: deg)",
  };
  EXPECT_EQ(warnings, expected);
  // The same in degrees is no warning, and without a list nothing is collected or printed.
  warnings.clear();
  parse_robot("angle_unit: deg\njoints:\n  - {type: r, alpha: 90}\n", "r.yaml", &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_NO_THROW(parse_robot("joints:\n  - {type: r, alpha: 90}\n", "r.yaml"));
}

TEST(RobotFile, NumbersAreCappedAtTheirPlace) {
  // 1e100 is the cap of every number; the message names the value's own line:column and prints
  // numbers as shortest round-trip text (not a 300-digit %f).
  expect_error("joints:\n  - {type: r, limits: [-1, 1e308]}\n", "r.yaml:2:28: ",
               "joint 1: limits: expected a number of magnitude <= 1e100, got 1e+308");
  expect_error("joints:\n  - {type: r}\n  - {type: r, com: [0, 1.7e308, 0]}\n", "r.yaml:3:24: ",
               "joint 2: com: expected a number of magnitude <= 1e100, got 1.7e+308");
  expect_error("joints:\n  - type: r\n    d: -2e101\n",
               "r.yaml:3:8: ", "joint 1: d: expected a number of magnitude <= 1e100, got -2e+101");
  expect_error("joints:\n  - {type: r}\nbase: {xyz: [0, 1e200, 0]}\n",
               "r.yaml:3:17: ", "base: xyz: expected a number of magnitude <= 1e100, got 1e+200");
  expect_error("joints:\n  - {type: r}\ntool: [[1,0,0,1e300],[0,1,0,0],[0,0,1,0],[0,0,0,1]]\n",
               "r.yaml:3:15: ", "tool: row 1: expected a number of magnitude <= 1e100");
  expect_error("angle_unit: deg\njoints:\n  - {type: r, theta: 9e307*10}\n",
               "r.yaml:3:22: ", "joint 1: theta: expected a finite number, got '9e307*10' = inf");
  try {
    parse_robot("joints:\n  - {type: r, limits: [-1e308, 1e308]}\n", "r.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const RobotFileError& e) {
    EXPECT_LT(std::string(e.what()).size(), 120u) << e.what();
  }
  // The cap itself is allowed.
  EXPECT_EQ(parse_robot("joints:\n  - {type: r, com: [1e100, 0, 0]}\n", "r.yaml").joint(1).com->x(),
            1e100);
  // The Robot checks com as it checks the DH numbers.
  moro::DHJoint j;
  j.com = Eigen::Vector3d(0, 0, 1.7e308);
  try {
    moro::Robot({j});
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "joint 1 com: expected a finite number of magnitude <= 1e100, got 1.7e+308");
  }
}

TEST(RobotFile, NonRigidSaysByHowMuch) {
  const std::string joints = "joints:\n  - {type: r}\n";
  // R = diag(0.5, 1, 1): (R^T R - I)(0,0) = 0.25 - 1, so |R^T R - I| = 0.75.
  expect_error(joints + "base: [[0.5,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]\n", "r.yaml:3:7: ",
               "base: expected an orthonormal rotation, got one with |R^T R - I| = 0.75 > 1e-9 "
               "(write entries");
  // 0.7071 for sqrt(2)/2: 2 * 0.7071^2 - 1 = 2 * 0.49999041 - 1 = -1.918e-05 (to 4 digits).
  try {
    parse_robot(joints +
                    "tool:\n  - [0.7071, -0.7071, 0, 0]\n  - [0.7071, 0.7071, 0, 0]\n"
                    "  - [0, 0, 1, 0]\n  - [0, 0, 0, 1]\n",
                "r.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const RobotFileError& e) {
    const std::string what = e.what();
    EXPECT_EQ(
        what.rfind(
            "r.yaml:4:3: tool: expected an orthonormal rotation, got one with |R^T R - I| = 1.918",
            0),
        0u)
        << what;
  }
}

TEST(RobotFile, NamesMustBeCleanUtf8) {
  const moro::Robot r = parse_robot(
      "name: \"Bräunlich arm \\u00e9\"\njoints:\n  - {type: r, name: \"ellbogen \\u2192 1\"}\n",
      "r.yaml");
  EXPECT_EQ(r.name(), "Br\xc3\xa4unlich arm \xc3\xa9");
  EXPECT_EQ(r.joint(1).name, "ellbogen \xe2\x86\x92 1");
  expect_error("name: a\xc3\x28z\njoints:\n  - {type: r}\n",
               "r.yaml:1:7: ", "name: expected UTF-8 text, got 'a\\xc3(z' (byte 2 is not UTF-8)");
  expect_error("joints:\n  - {type: r, name: \xff\xfe}\n", "r.yaml:2:21: ",
               "joint 1: name: expected UTF-8 text, got '\\xff\\xfe' (byte 1 is not UTF-8)");
  // An overlong '/', a UTF-16 surrogate, a code point beyond U+10FFFF, a truncated sequence.
  for (const char* bad : {"\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "ab\xe2\x86"})
    expect_error(std::string("joints:\n  - type: r\n    name: x") + bad + "\n",
                 "r.yaml:3:11: ", "joint 1: name: expected UTF-8 text");
  expect_error("name: \"a\\tb\"\njoints:\n  - {type: r}\n",
               "r.yaml:1:7: ", "name: expected a name without control characters, got 'a\\tb'");
  expect_error("joints:\n  - {type: r, name: \"x\\u0085\"}\n", "r.yaml:2:21: ",
               "joint 1: name: expected a name without control characters, got 'x\\xc2\\x85'");
  expect_error("joints:\n  - {type: r, name: \"\\x7f\"}\n",
               "r.yaml:2:21: ", "expected a name without control characters");
}

TEST(RobotFile, ExpressionsAndAbbreviations) {
  const moro::Robot r = parse_robot(
      "name: exprs\n"
      "joints:\n"
      "  - {type: r, alpha: pi/2, theta: -pi/4, a: 0.1+0.05}\n"
      "  - {type: p, alpha: 2*pi/3, d: -0.25, com: [0, sqrt(2)/2, 1e-3]}\n"
      "  - {type: Revolute, a: '3', name: wrist}\n"
      "  - {type: PRISMATIC}\n",
      "r.yaml");
  EXPECT_EQ(r.name(), "exprs");
  ASSERT_EQ(r.dof(), 4);
  EXPECT_EQ(r.joint(1).type, moro::JointType::Revolute);
  EXPECT_EQ(r.joint(2).type, moro::JointType::Prismatic);
  EXPECT_EQ(r.joint(3).type, moro::JointType::Revolute);
  EXPECT_EQ(r.joint(4).type, moro::JointType::Prismatic);
  EXPECT_EQ(r.joint(1).alpha, M_PI / 2);
  EXPECT_EQ(r.joint(1).theta, -M_PI / 4);
  EXPECT_EQ(r.joint(1).a, 0.1 + 0.05);
  EXPECT_EQ(r.joint(2).alpha, 2 * M_PI / 3);
  EXPECT_EQ(r.joint(2).d, -0.25);
  EXPECT_EQ(*r.joint(2).com, Eigen::Vector3d(0, std::sqrt(2.0) / 2, 0.001));
  EXPECT_EQ(r.joint(3).a, 3.0);
  EXPECT_EQ(r.joint(3).name, "wrist");
  EXPECT_FALSE(r.joint(1).com);
  EXPECT_FALSE(r.has_base());
  EXPECT_FALSE(r.has_tool());
}

// A temporary directory removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("moro_unit_robot_file_" + std::to_string(std::random_device{}()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string write(const std::string& name, const std::string& bytes) const {
    const fs::path p = path / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
  }
};

void expect_load_error(const std::string& path, const std::string& message_after_path) {
  try {
    moro::load_robot(path);
    ADD_FAILURE() << "loaded " << path;
  } catch (const RobotFileError& e) {
    EXPECT_EQ(std::string(e.what()), path + message_after_path);
  }
}

TEST(RobotFile, LoadFromFiles) {
  const TempDir dir;
  const std::string good = dir.write("good.yaml", "joints:\n  - {type: r, a: 1}\n  - {type: p}\n");
  EXPECT_EQ(moro::load_robot(good).dof(), 2);

  const std::string bad = dir.write("bad.yaml", "joints:\n  - type: screw\n");
  expect_load_error(bad,
                    ":2:11: joint 1: type: expected revolute or prismatic (r or p), got 'screw'");

  std::string garbage = "joints:\n\x7f\x45LF";
  garbage += std::string("\0\x01\x02\xff", 4);
  expect_load_error(dir.write("garbage.bin", garbage),
                    ":2: expected a YAML text file, got binary data (a NUL byte)");

  expect_load_error(dir.path.string(), ": expected a robot file, got a directory");
  expect_load_error((dir.path / "missing.yaml").string(),
                    ": cannot read the robot file: no such file");
  expect_load_error(dir.write("empty.yaml", ""),
                    ": expected a robot description, got an empty file");
}

// Runs `body` with standard input read from `path`, then restores it.
template <class F>
void with_stdin_from(const std::string& path, F body) {
  const int saved = ::dup(STDIN_FILENO);
  const int fd = ::open(path.c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::dup2(fd, STDIN_FILENO), STDIN_FILENO);
  ::close(fd);
  body();
  ::dup2(saved, STDIN_FILENO);
  ::close(saved);
}

TEST(RobotFile, LoadFromStreamsAndStdin) {
  const TempDir dir;
  const std::string text = "name: piped\njoints:\n  - {type: r, a: 1}\n  - {type: p}\n";
  const std::string file = dir.write("arm.yaml", text);
  // "-" and /dev/stdin: standard input, which is not a regular file here.
  with_stdin_from(file, [] {
    const moro::Robot r = moro::load_robot("-");
    EXPECT_EQ(r.name(), "piped");
    EXPECT_EQ(r.dof(), 2);
  });
  with_stdin_from(file, [] { EXPECT_EQ(moro::load_robot("/dev/stdin").dof(), 2); });
  with_stdin_from(dir.write("bad.yaml", "joints:\n  - type: screw\n"), [] {
    try {
      moro::load_robot("-");
      ADD_FAILURE() << "loaded";
    } catch (const RobotFileError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("<stdin>:2:11: joint 1: type:", 0), 0u) << e.what();
    }
  });
  // A FIFO, as bash's <(...) makes.
  const std::string fifo = (dir.path / "arm.fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] { std::ofstream(fifo, std::ios::binary) << text; });
  const moro::Robot r = moro::load_robot(fifo);
  writer.join();
  EXPECT_EQ(r.name(), "piped");
}

TEST(RobotFile, EndlessStreamsStopAtTheCap) {
  const TempDir dir;
  // /dev/zero: the first chunk holds a NUL byte.
  expect_load_error("/dev/zero", ":1: expected a YAML text file, got binary data (a NUL byte)");
  // `yes |`: text without end, cut off once over 16 MiB.
  const std::string fifo = (dir.path / "yes.fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto old = std::signal(SIGPIPE, SIG_IGN);
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    if (fd < 0) return;
    std::string chunk;
    for (int i = 0; i < 32768; ++i) chunk += "y\n";
    for (size_t sent = 0; sent < (64u << 20);) {  // stops at EPIPE once the reader is gone
      const ssize_t n = ::write(fd, chunk.data(), chunk.size());
      if (n <= 0) break;
      sent += static_cast<size_t>(n);
    }
    ::close(fd);
  });
  expect_load_error(fifo, ": expected a robot file of at most 16 MiB, got more");
  writer.join();
  std::signal(SIGPIPE, old);
  // A regular file says its size up front (a sparse file: nothing is written).
  const std::string big = dir.write("big.yaml", "");
  fs::resize_file(big, (16u << 20) + 1);
  expect_load_error(big, ": expected a robot file of at most 16 MiB, got 16777217 bytes");
}

TEST(RobotFile, UnreadablePathsSayWhy) {
  const TempDir dir;
  const fs::path a = dir.path / "a.yaml", b = dir.path / "b.yaml";
  fs::create_symlink(b, a);
  fs::create_symlink(a, b);
  expect_load_error(a.string(), std::string(": cannot read the robot file: ") +
                                    "too many levels of symbolic links");
  expect_load_error(dir.path.string(), ": expected a robot file, got a directory");
  const fs::path link = dir.path / "dir.yaml";
  fs::create_directory_symlink(dir.path, link);
  expect_load_error(link.string(), ": expected a robot file, got a directory");
  expect_load_error((dir.path / "nope" / "x.yaml").string(),
                    ": cannot read the robot file: no such file");
  expect_load_error((dir.write("f.yaml", "x") + "/x.yaml"),
                    ": cannot read the robot file: not a directory");
}

TEST(RobotFile, BinaryGarbageIsAnErrorNotACrash) {
  std::mt19937_64 rng(12345);
  std::uniform_int_distribution<int> byte(1, 255);  // no NUL: the text goes to yaml-cpp
  for (int t = 0; t < 200; ++t) {
    std::string text(static_cast<size_t>(1 + t * 3), ' ');
    for (char& c : text) c = static_cast<char>(byte(rng));
    EXPECT_THROW(parse_robot(text, "r.yaml"), RobotFileError);
  }
}

}  // namespace

}  // namespace unity_test_robot_file
