// moro-cli convert through the real executable: the Puma 560 to modified DH and back to classic,
// fk on each output against fk on the original; a bad --to is a usage error naming the choices.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_convert {

namespace {
using moro::test::run_cli;
using nlohmann::json;

json tool_pose(const std::string& robot, const std::string& q) {
  const auto r = run_cli({"fk", robot, "--q=" + q, "--format=json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out)["T"];
}

TEST(Convert, Puma560ToModifiedAndBackKeepsTheToolPose) {
  const std::string puma = moro::test::robot("puma560.yaml");
  const auto m = run_cli({"convert", puma, "--to=modified"});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.out.find("convention: modified"), std::string::npos) << m.out;
  EXPECT_EQ(m.out.rfind("# converted by moro-cli convert from ", 0), 0u) << m.out;
  // Modified frame {k} is classic {k} Rx(-alpha_k) Tx(-a_k): rows 1..5 of the Puma have a or
  // alpha, row 6 neither, so frames {1}..{5} move and {0}, {6} stay.
  EXPECT_NE(m.out.find("frames {1}..{5} moved"), std::string::npos) << m.out;
  EXPECT_EQ(std::count(m.err.begin(), m.err.end(), '\n'), 1) << m.err;
  const std::string modified = moro::test::temp_file(m.out);
  const auto c = run_cli({"convert", modified, "--to=classic"});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const std::string classic = moro::test::temp_file(c.out);
  for (const std::string q : {"0,0,0,0,0,0", "0.3,-1.2,0.5,2,-0.7,1.1", "-2,1,3,-0.2,0.9,-3"}) {
    const json want = tool_pose(puma, q);
    for (const std::string& file : {modified, classic}) {
      const json got = tool_pose(file, q);
      for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k)
          EXPECT_NEAR(got[r][k].get<double>(), want[r][k].get<double>(), 1e-12)
              << file << " q=" << q;
    }
  }
}

TEST(Convert, BadTargetIsAUsageErrorNamingTheChoices) {
  const auto r = run_cli({"convert", moro::test::robot("puma560.yaml"), "--to=dh"});
  EXPECT_EQ(moro::test::error_problems(r, 2, {"--to", "classic", "modified", "urdf", "'dh'"}), "");
}

}  // namespace

// The UR5 URDF is written from UR's published lengths; its DH table must come out as exactly
// those decimals (the fit's round-off tidied away), with 0 offsets: classic DH of the
// ur_description chain, lengths in the URDF's order d1, a2, a3, d4, d5 and the tool's d6.
TEST(Convert, Ur5UrdfGivesThePublishedDecimalsExactly) {
  const auto r = run_cli({"convert", moro::test::robot("ur5.urdf"), "--to=classic"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(URDF) to classic DH"), std::string::npos) << r.out;
  const std::string yaml = r.out;
  for (const char* row :
       {"a: 0, alpha: -pi/2, d: 0.089159, theta: 0,", "a: 0.425, alpha: 0, d: 0, theta: 0,",
        "a: 0.39225, alpha: 0, d: 0, theta: 0,", "a: 0, alpha: -pi/2, d: 0.10915, theta: 0,",
        "a: 0, alpha: pi/2, d: 0.09465, theta: 0,"})
    EXPECT_NE(yaml.find(row), std::string::npos) << row << "\n" << yaml;
  EXPECT_NE(yaml.find("[0, 0, 1, 0.0823]"), std::string::npos) << yaml;
}

// Random arms (classic and modified; prismatic joints; parallel, intersecting and anti-parallel
// axes; base and tool) through every form: YAML -> URDF -> (moro-cli-urdf) DH, and YAML ->
// other convention. Each form's Jacobian stream at 100 random configurations equals the
// original's (world axes at the tool origin, so the pose's position and J are frame-free), and
// the names, limits and centres of mass come through.
namespace {
std::string random_arm_yaml(std::mt19937& rng, bool modified, int n) {
  std::uniform_real_distribution<double> len(-0.5, 0.5), ang(-3, 3), u(0, 1);
  auto pick_len = [&] { return u(rng) < 0.35 ? 0.0 : len(rng); };
  auto pick_twist = [&] {
    const double r = u(rng);
    return r < 0.25 ? 0.0 : r < 0.5 ? M_PI / 2 : r < 0.6 ? -M_PI / 2 : r < 0.7 ? M_PI : ang(rng);
  };
  std::ostringstream y;
  y.precision(17);
  y << "name: arm\nconvention: " << (modified ? "modified" : "classic") << "\njoints:\n";
  for (int i = 1; i <= n; ++i) {
    const bool prismatic = u(rng) < 0.25;
    y << "  - {name: j" << i << ", type: " << (prismatic ? "p" : "r") << ", a: " << pick_len()
      << ", alpha: " << pick_twist() << ", d: " << pick_len() << ", theta: " << ang(rng);
    if (prismatic)
      y << ", limits: [" << -u(rng) << ", " << u(rng) << "]";
    else if (u(rng) < 0.8)
      y << ", limits: [" << -1 - 2 * u(rng) << ", " << 1 + 2 * u(rng) << "]";
    y << ", com: [" << len(rng) << ", " << len(rng) << ", " << len(rng) << "]}\n";
  }
  y << "base: {xyz: [" << len(rng) << ", " << len(rng) << ", " << len(rng) << "], rpy: ["
    << ang(rng) << ", " << ang(rng) / 2 << ", " << ang(rng) << "]}\n";
  y << "tool: {xyz: [" << len(rng) << ", 0, " << len(rng) << "], rpy: [" << ang(rng) << ", 0.3, "
    << ang(rng) << "]}\n";
  return y.str();
}

std::vector<json> records(const moro::test::CliResult& r) {
  std::vector<json> out;
  for (const std::string& line : moro::test::lines(r.out)) out.push_back(json::parse(line));
  return out;
}
}  // namespace

TEST(Convert, RandomArmsKeepPoseJacobianNamesLimitsAndComThroughEveryForm) {
  std::mt19937 rng(20261215);
  std::uniform_real_distribution<double> qd(-2, 2);
  for (int arm = 0; arm < 4; ++arm) {
    const int n = 3 + arm;
    const std::string yaml = random_arm_yaml(rng, arm % 2 == 1, n);
    const std::string original = moro::test::temp_file(yaml);
    const auto urdf = run_cli({"convert", original, "--to=urdf"});
    ASSERT_EQ(urdf.exit_code, 0) << urdf.err << yaml;
    const auto other = run_cli({"convert", original, arm % 2 ? "--to=classic" : "--to=modified"});
    ASSERT_EQ(other.exit_code, 0) << other.err;
    const std::vector<std::string> forms{original, moro::test::temp_file(urdf.out, ".urdf"),
                                         moro::test::temp_file(other.out)};
    std::string stream;
    for (int k = 0; k < 100; ++k) {
      for (int i = 0; i < n; ++i) stream += std::to_string(qd(rng) * 0.4) + " ";
      stream += "\n";
    }
    std::vector<std::vector<json>> J, com;
    for (const std::string& f : forms) {
      const auto j = run_cli({"jacobian", f, "--format=json"}, stream);
      ASSERT_EQ(j.exit_code, 0) << j.err << f;
      J.push_back(records(j));
      const auto c =
          run_cli({"point-jacobian", f, "--com=" + std::to_string(n), "--format=json"}, stream);
      ASSERT_EQ(c.exit_code, 0) << c.err << f;
      com.push_back(records(c));
    }
    for (size_t f = 1; f < forms.size(); ++f) {
      ASSERT_EQ(J[f].size(), 100u);
      for (size_t k = 0; k < 100; ++k) {
        for (int r = 0; r < 6; ++r)
          for (int c = 0; c < n; ++c)
            EXPECT_NEAR(J[f][k]["J"][r][c].get<double>(), J[0][k]["J"][r][c].get<double>(), 1e-12)
                << forms[f] << " record " << k;
        for (int r = 0; r < 3; ++r)
          EXPECT_NEAR(com[f][k]["position"][r].get<double>(),
                      com[0][k]["position"][r].get<double>(), 1e-12)
              << forms[f] << " com, record " << k;
      }
    }
    // Names and limits: the URDF read back as a classic table lists each joint with its limits.
    const auto back = run_cli({"convert", forms[1], "--to=classic"});
    ASSERT_EQ(back.exit_code, 0) << back.err;
    const auto o = run_cli({"convert", original, "--to=classic"});
    for (int i = 1; i <= n; ++i) {
      const std::string name = "name: j" + std::to_string(i) + "}";
      EXPECT_NE(back.out.find(name), std::string::npos) << back.out;
    }
    auto limits_of = [](const std::string& text) {
      std::vector<std::string> out;
      for (const std::string& line : moro::test::lines(text))
        if (const auto p = line.find("limits: ["); p != std::string::npos)
          out.push_back(line.substr(p, line.find(']', p) - p));
      return out;
    };
    EXPECT_EQ(limits_of(back.out), limits_of(o.out));
  }
}

// A full disk is an error (exit 5, one line), not a success note over a truncated file; the
// same for check.
TEST(Convert, UnwritableStdoutIsAnError) {
  const std::string puma = moro::test::robot("puma560.yaml");
  for (const std::string& cmd : {moro::test::cli_path() + " convert " + puma + " --to=urdf",
                                 moro::test::cli_path() + " check " + puma}) {
    const int status = std::system((cmd + " >/dev/full 2>/dev/null").c_str());
    ASSERT_TRUE(WIFEXITED(status)) << cmd;
    EXPECT_EQ(WEXITSTATUS(status), 5) << cmd;
  }
}

// Values the DH fit refuses (here limits lower > upper, which urdfdom accepts) are pointed at
// by the joint's line in the URDF, as the helper's own errors are.
TEST(Convert, ChainErrorsNameTheUrdfLine) {
  const std::string urdf = moro::test::temp_file(
      "<robot name=\"x\"><link name=\"a\"/><link name=\"b\"/>\n"
      "<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
      "<axis xyz=\"0 0 1\"/><limit lower=\"2\" upper=\"1\" effort=\"0\" velocity=\"0\"/>"
      "</joint></robot>\n",
      ".urdf");
  const auto r = run_cli({"convert", urdf, "--to=classic"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err, "moro-cli: error: " + urdf +
                       ":2: joint 1 (j1) limits: expected lower <= upper, got [2, 1]\n");
}

}  // namespace unity_test_convert
