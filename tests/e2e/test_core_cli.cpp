// fk, jacobian and point-jacobian through the real executable, against closed forms derived by
// hand (planar 2R, the anthropomorphic 3R arm, an RP arm with a prismatic joint), with base and
// tool frames, --deg, --precision and JSON Lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_core_cli {

namespace {
using moro::test::lines;
using moro::test::run_cli;
using moro::test::temp_file;
using nlohmann::json;

const std::string k2R = moro::test::robot("planar_2r.yaml");

// The anthropomorphic arm of Siciliano et al. (2009), Sec. 2.9.4, with a2 = 0.4, a3 = 0.3.
const char* kAnthro3R =
    "name: anthropomorphic\n"
    "joints:\n"
    "  - {type: revolute, alpha: pi/2}\n"
    "  - {type: revolute, a: 0.4}\n"
    "  - {type: revolute, a: 0.3}\n";

// Revolute about z0, then a prismatic joint along z1 = (sin q1, -cos q1, 0) with offset d = 0.1:
// p = (q2 + 0.1) (sin q1, -cos q1, 0).
const char* kRP =
    "joints:\n"
    "  - {type: revolute, alpha: pi/2}\n"
    "  - {type: prismatic, d: 0.1}\n";

// Prismatic along z0 first, then a revolute joint with a = 1: p = (cos q2, sin q2, q1).
const char* kPR =
    "joints:\n"
    "  - {type: prismatic}\n"
    "  - {type: revolute, a: 1}\n";

json run_json(const std::vector<std::string>& args, const std::string& input = "") {
  std::vector<std::string> a = args;
  a.push_back("--format=json");
  const auto r = run_cli(a, input);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const auto ls = lines(r.out);
  EXPECT_EQ(ls.size(), 1u) << r.out;
  return ls.empty() ? json() : json::parse(ls[0]);
}

void expect_matrix(const json& got, const std::vector<std::vector<double>>& want,
                   double tol = 1e-12) {
  ASSERT_EQ(got.size(), want.size()) << got.dump();
  for (size_t r = 0; r < want.size(); ++r) {
    ASSERT_EQ(got[r].size(), want[r].size()) << got.dump();
    for (size_t c = 0; c < want[r].size(); ++c)
      EXPECT_NEAR(got[r][c].get<double>(), want[r][c], tol)
          << "entry (" << r << "," << c << ") of " << got.dump();
  }
}

void expect_vector(const json& got, const std::vector<double>& want, double tol = 1e-12) {
  ASSERT_EQ(got.size(), want.size()) << got.dump();
  for (size_t i = 0; i < want.size(); ++i)
    EXPECT_NEAR(got[i].get<double>(), want[i], tol) << "entry " << i << " of " << got.dump();
}

// Planar 2R, a1 = a2 = 1: tool pose and Jacobian.
std::vector<std::vector<double>> T_2R(double q1, double q2, double a2 = 1) {
  const double c1 = std::cos(q1), s1 = std::sin(q1), c12 = std::cos(q1 + q2),
               s12 = std::sin(q1 + q2);
  return {{c12, -s12, 0, c1 + a2 * c12}, {s12, c12, 0, s1 + a2 * s12}, {0, 0, 1, 0}, {0, 0, 0, 1}};
}
std::vector<std::vector<double>> J_2R(double q1, double q2, double a2 = 1) {
  const double c1 = std::cos(q1), s1 = std::sin(q1), c12 = std::cos(q1 + q2),
               s12 = std::sin(q1 + q2);
  return {{-s1 - a2 * s12, -a2 * s12}, {c1 + a2 * c12, a2 * c12}, {0, 0}, {0, 0}, {0, 0}, {1, 1}};
}
}  // namespace

TEST(CoreCli, Fk2RPoseEchoesQ) {
  const double q1 = 0.3, q2 = -1.1;
  const json j = run_json({"fk", k2R, "--q=0.3,-1.1"});
  EXPECT_EQ(j.at("q"), json::parse("[0.3,-1.1]"));
  const auto T = T_2R(q1, q2);
  expect_matrix(j.at("T"), T);
  expect_vector(j.at("position"), {T[0][3], T[1][3], 0});
  expect_matrix(j.at("rotation"), {{T[0][0], T[0][1], 0}, {T[1][0], T[1][1], 0}, {0, 0, 1}});
  EXPECT_FALSE(j.contains("frames"));
}

TEST(CoreCli, Fk2RAllFrames) {
  const double q1 = 0.7, q2 = 0.4;
  const json j = run_json({"fk", k2R, "--q=0.7,0.4", "--all-frames"});
  const json& frames = j.at("frames");
  ASSERT_EQ(frames.size(), 3u);
  const std::vector<std::vector<double>> origins = {
      {0, 0, 0},
      {std::cos(q1), std::sin(q1), 0},
      {std::cos(q1) + std::cos(q1 + q2), std::sin(q1) + std::sin(q1 + q2), 0}};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(frames[i].at("frame"), i);
    expect_vector(frames[i].at("origin"), origins[i]);
    expect_vector(frames[i].at("z"), {0, 0, 1});
    for (int r = 0; r < 3; ++r)
      EXPECT_NEAR(frames[i].at("T")[r][3].get<double>(), origins[i][r], 1e-12);
  }
  expect_matrix(frames[0].at("T"), {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}});
  expect_matrix(frames[1].at("T"), {{std::cos(q1), -std::sin(q1), 0, std::cos(q1)},
                                    {std::sin(q1), std::cos(q1), 0, std::sin(q1)},
                                    {0, 0, 1, 0},
                                    {0, 0, 0, 1}});
  expect_matrix(frames[2].at("T"), T_2R(q1, q2));
}

TEST(CoreCli, Anthropomorphic3RPositionAndJacobian) {
  const std::string file = temp_file(kAnthro3R);
  const double q1 = 0.4, q2 = -0.7, q3 = 1.2, a2 = 0.4, a3 = 0.3;
  const double c1 = std::cos(q1), s1 = std::sin(q1), c2 = std::cos(q2), s2 = std::sin(q2);
  const double c23 = std::cos(q2 + q3), s23 = std::sin(q2 + q3);
  const double r = a2 * c2 + a3 * c23, h = a2 * s2 + a3 * s23;  // reach and height
  const json fk = run_json({"fk", file, "--q=0.4,-0.7,1.2"});
  expect_vector(fk.at("position"), {c1 * r, s1 * r, h});
  const json jac = run_json({"jacobian", file, "--q=0.4,-0.7,1.2"});
  // Siciliano et al. (2009), eq. (3.38) for Jp and the z axes for Jo.
  expect_matrix(jac.at("J"), {{-s1 * r, -c1 * h, -a3 * c1 * s23},
                              {c1 * r, -s1 * h, -a3 * s1 * s23},
                              {0, r, a3 * c23},
                              {0, s1, s1},
                              {0, -c1, -c1},
                              {1, 0, 0}});
}

TEST(CoreCli, PrismaticJointPositionAndJacobian) {
  const std::string file = temp_file(kRP);
  const double q1 = 0.6, q2 = 0.25, L = q2 + 0.1;
  const double c1 = std::cos(q1), s1 = std::sin(q1);
  expect_vector(run_json({"fk", file, "--q=0.6,0.25"}).at("position"), {L * s1, -L * c1, 0});
  // Columns: d p / d q1 and z1 for the prismatic joint; angular part z0 and 0.
  expect_matrix(run_json({"jacobian", file, "--q=0.6,0.25"}).at("J"),
                {{L * c1, s1}, {L * s1, -c1}, {0, 0}, {0, 0}, {0, 0}, {1, 0}});
}

TEST(CoreCli, BaseAndToolFrames) {
  // Base: {0} rotated by 90 deg about z and moved to (1, 2, 3); tool 0.5 along x of {2}.
  const std::string file = temp_file(
      "joints:\n  - {type: revolute, a: 1}\n  - {type: revolute, a: 1}\n"
      "base: [[0,-1,0,1],[1,0,0,2],[0,0,1,3],[0,0,0,1]]\n"
      "tool: [[1,0,0,0.5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]\n");
  const double q1 = 0.3, q2 = 0.5;
  const auto T = T_2R(q1, q2, 1.5);  // the tool lengthens link 2 to 1.5
  // World = Rz(90deg): (x, y) -> (-y, x), then + (1, 2, 3).
  const json fk = run_json({"fk", file, "--q=0.3,0.5", "--all-frames"});
  expect_vector(fk.at("position"), {1 - T[1][3], 2 + T[0][3], 3});
  expect_matrix(fk.at("rotation"), {{-T[1][0], -T[1][1], 0}, {T[0][0], T[0][1], 0}, {0, 0, 1}});
  expect_matrix(fk.at("frames")[0].at("T"),
                {{0, -1, 0, 1}, {1, 0, 0, 2}, {0, 0, 1, 3}, {0, 0, 0, 1}});
  // Frame {2} is the last DH frame, without the tool.
  expect_vector(fk.at("frames")[2].at("origin"),
                {1 - (std::sin(q1) + std::sin(q1 + q2)), 2 + std::cos(q1) + std::cos(q1 + q2), 3});
  const auto J = J_2R(q1, q2, 1.5);
  expect_matrix(run_json({"jacobian", file, "--q=0.3,0.5"}).at("J"),
                {{-J[1][0], -J[1][1]}, {J[0][0], J[0][1]}, {0, 0}, {0, 0}, {0, 0}, {1, 1}});
}

TEST(CoreCli, DegConvertsRevoluteOnlyAndEchoesQAsGiven) {
  const json j = run_json({"jacobian", k2R, "--q=30,45", "--deg"});
  EXPECT_EQ(j.at("q"), json::parse("[30,45]"));
  expect_matrix(j.at("J"), J_2R(M_PI / 6, M_PI / 4));
  // Prismatic q1 = 0.25 is a length: untouched by --deg; q2 = 90 deg.
  const json pr = run_json({"fk", temp_file(kPR), "--q=0.25,90", "--deg"});
  EXPECT_EQ(pr.at("q"), json::parse("[0.25,90]"));
  expect_vector(pr.at("position"), {0, 1, 0.25});
  const json stdin_deg = run_json({"fk", temp_file(kPR), "--deg"}, "0.5 180\n");
  expect_vector(stdin_deg.at("position"), {-1, 0, 0.5});
}

TEST(CoreCli, PrecisionGivesSignificantDigits) {
  const double q1 = 0.3, q2 = -1.1;
  for (int p : {1, 3, 10}) {
    const json j = run_json({"jacobian", k2R, "--q=0.3,-1.1", "--precision=" + std::to_string(p)});
    const auto J = J_2R(q1, q2);
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) {
        char want[40];
        std::snprintf(want, sizeof want, "%.*g", p, J[r][c]);
        EXPECT_EQ(j.at("J")[r][c].get<double>(), std::stod(want)) << "precision " << p;
      }
  }
  // Without --precision, numbers round-trip: the closed form to the last bit or two.
  expect_matrix(run_json({"jacobian", k2R, "--q=0.3,-1.1"}).at("J"), J_2R(q1, q2), 1e-15);
}

TEST(CoreCli, PointJacobianOnLinkAndAtCom) {
  const double q1 = 0.3, q2 = 0.4, c1 = std::cos(q1), s1 = std::sin(q1);
  // The middle of link 1: 0.5 back along x1 from the origin of {1} at (c1, s1, 0).
  const json j = run_json({"point-jacobian", k2R, "--q=0.3,0.4", "--link=1", "--point=-0.5,0,0"});
  EXPECT_EQ(j.at("q"), json::parse("[0.3,0.4]"));
  EXPECT_EQ(j.at("link"), 1);
  expect_vector(j.at("point"), {-0.5, 0, 0});
  expect_vector(j.at("position"), {0.5 * c1, 0.5 * s1, 0});
  expect_matrix(j.at("J"), {{-0.5 * s1, 0}, {0.5 * c1, 0}, {0, 0}, {0, 0}, {0, 0}, {1, 0}});
  // Link 2's centre of mass half-way along it: the 2R Jacobian with a2 = 0.5.
  const std::string file = temp_file(
      "joints:\n  - {type: revolute, a: 1}\n  - {type: revolute, a: 1, com: [-0.5, 0, 0]}\n");
  const json cm = run_json({"point-jacobian", file, "--q=0.3,0.4", "--com=2"});
  EXPECT_EQ(cm.at("link"), 2);
  expect_vector(cm.at("point"), {-0.5, 0, 0});
  const auto T = T_2R(q1, q2, 0.5);
  expect_vector(cm.at("position"), {T[0][3], T[1][3], 0});
  expect_matrix(cm.at("J"), J_2R(q1, q2, 0.5));
}

TEST(CoreCli, PointJacobianOf3RElbowHasZeroColumnAfterItsLink) {
  // The origin of frame {2} (the elbow) on the anthropomorphic arm: p = a2 (c1 c2, s1 c2, s2).
  const double q1 = -0.2, q2 = 0.9, a2 = 0.4;
  const double c1 = std::cos(q1), s1 = std::sin(q1), c2 = std::cos(q2), s2 = std::sin(q2);
  const json j = run_json({"point-jacobian", temp_file(kAnthro3R), "--q=-0.2,0.9,0.5", "--link",
                           "2", "--point", "0,0,0"});
  expect_vector(j.at("position"), {a2 * c1 * c2, a2 * s1 * c2, a2 * s2});
  expect_matrix(j.at("J"), {{-a2 * s1 * c2, -a2 * c1 * s2, 0},
                            {a2 * c1 * c2, -a2 * s1 * s2, 0},
                            {0, a2 * c2, 0},
                            {0, s1, 0},
                            {0, -c1, 0},
                            {1, 0, 0}});
}

TEST(CoreCli, NegativeFirstValueAfterASpace) {
  // "--q -0.5,1" must not be taken for a short option.
  for (const std::string q : {"-0.5,1", "-pi/6,1", "-.5,1"}) {
    const auto r = run_cli({"jacobian", k2R, "--q", q, "--format=json"});
    ASSERT_EQ(r.exit_code, 0) << q << ": " << r.err;
    const double q1 = q == "-pi/6,1" ? -M_PI / 6 : -0.5;
    expect_matrix(json::parse(r.out).at("J"), J_2R(q1, 1));
  }
  const auto p = run_cli(
      {"point-jacobian", k2R, "--q", "0,0", "--link", "2", "--point", "-1,0,0", "--format=json"});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  expect_vector(json::parse(p.out).at("position"), {1, 0, 0});
}

TEST(CoreCli, JsonLinesOneCompactObjectPerConfiguration) {
  const std::string input = "0 0\n0.1 0.2\n-1 2\n";
  for (const std::string cmd : {"fk", "jacobian", "point-jacobian"}) {
    std::vector<std::string> args = {cmd, k2R, "--format=json"};
    if (cmd == "point-jacobian") args.insert(args.end(), {"--link=2", "--point=0,0,0"});
    if (cmd == "fk") args.push_back("--all-frames");
    const auto r = run_cli(args, input);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_FALSE(r.out.empty());
    EXPECT_EQ(r.out.back(), '\n');
    const auto ls = lines(r.out);
    ASSERT_EQ(ls.size(), 3u) << r.out;
    const std::vector<std::vector<double>> qs = {{0, 0}, {0.1, 0.2}, {-1, 2}};
    for (size_t i = 0; i < ls.size(); ++i) {
      const json j = json::parse(ls[i]);
      EXPECT_TRUE(j.is_object());
      EXPECT_EQ(ls[i].find_first_of(" \t"), std::string::npos) << "not compact: " << ls[i];
      expect_vector(j.at("q"), qs[i], 0);
      const char* key = cmd == "fk" ? "T" : "J";
      EXPECT_TRUE(j.contains(key)) << ls[i];
    }
  }
}

TEST(CoreCli, MagnitudesThatWouldOverflowAreRejected) {
  // Two prismatic joints along z: p_z = q1 + q2 would overflow to infinity near DBL_MAX, and an
  // SVD of an infinite Jacobian is garbage; such values are refused up front instead.
  const std::string file = temp_file("joints:\n  - {type: prismatic}\n  - {type: prismatic}\n");
  const auto q = run_cli({"fk", file, "--q=1.5e308,1.5e308", "--format=json"});
  EXPECT_EQ(q.exit_code, 4) << q.err;
  EXPECT_TRUE(q.out.empty());
  EXPECT_NE(q.err.find("--q: expected joint values of magnitude <= 1e100"), std::string::npos)
      << q.err;
  const auto in = run_cli({"rank", file, "--format=json"}, "0 0\n1e150 0\n");
  EXPECT_EQ(in.exit_code, 4) << in.err;
  EXPECT_EQ(std::count(in.out.begin(), in.out.end(), '\n'), 1) << in.out;  // the first record
  EXPECT_NE(in.err.find("stdin:2:"), std::string::npos) << in.err;
  const std::string huge = temp_file("joints:\n  - {type: revolute, a: 1e308}\n");
  const auto f = run_cli({"rank", huge, "--q=0"});
  EXPECT_EQ(f.exit_code, 3) << f.err;
  EXPECT_NE(f.err.find("1e100"), std::string::npos) << f.err;
}

TEST(CoreCli, JacobianTableForPeople) {
  const auto r = run_cli({"jacobian", k2R, "--q=0.3,-1.1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_GE(ls.size(), 9u) << r.out;
  EXPECT_NE(ls[0].find("planar_2r"), std::string::npos) << ls[0];
  EXPECT_NE(ls[0].find("[0.3, -1.1]"), std::string::npos) << ls[0];
  // Column labels, then rows vx..wz whose columns end where the labels end.
  const std::string& labels = ls[2];
  const size_t q1_end = labels.find("q1") + 2, q2_end = labels.find("q2") + 2;
  ASSERT_NE(labels.find("q1"), std::string::npos) << r.out;
  const char* rows[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  for (int i = 0; i < 6; ++i) {
    const std::string& row = ls[3 + static_cast<size_t>(i)];
    EXPECT_EQ(row.substr(0, 4), std::string("  ") + rows[i]) << r.out;
    EXPECT_EQ(row.size(), q2_end) << r.out;
    EXPECT_NE(row[q1_end - 1], ' ') << r.out;
    EXPECT_EQ(row[q1_end], ' ') << r.out;
  }
  EXPECT_NE(ls[3].find(std::to_string(J_2R(0.3, -1.1)[0][0]).substr(0, 7)), std::string::npos)
      << r.out;
}

TEST(CoreCli, FkAndPointJacobianTablesForPeople) {
  const auto fk = run_cli({"fk", k2R, "--q=30,45", "--deg", "--all-frames"});
  ASSERT_EQ(fk.exit_code, 0) << fk.err;
  EXPECT_NE(fk.out.find("q = [30, 45] (deg)"), std::string::npos) << fk.out;
  for (const char* s : {"{0}", "{1}", "{2}", "o_x", "z_z", "T (tool in the world)", "position:"})
    EXPECT_NE(fk.out.find(s), std::string::npos) << s << " in\n" << fk.out;
  const auto pj = run_cli({"point-jacobian", k2R, "--q=0,0", "--link=1", "--point=0.5,0,0"});
  ASSERT_EQ(pj.exit_code, 0) << pj.err;
  // At q = 0 the origin of {1} is (1, 0, 0).
  for (const char* s : {"link 1", "point [0.5, 0, 0]", "world position [1.5, 0, 0]", "q1", "wz"})
    EXPECT_NE(pj.out.find(s), std::string::npos) << s << " in\n" << pj.out;
}

TEST(CoreCli, HelpOfEverySubcommandHasExamples) {
  const auto top = run_cli({"--help"});
  ASSERT_EQ(top.exit_code, 0);
  // Every subcommand listed in the top-level help, including those added later.
  std::vector<std::string> subs;
  const auto ls = lines(top.out);
  bool in_list = false;
  for (const auto& l : ls) {
    if (l.rfind("Subcommands:", 0) == 0) {
      in_list = true;
      continue;
    }
    if (in_list && l.size() > 2 && l[0] == ' ' && l[2] != ' ')
      subs.push_back(l.substr(2, l.find(' ', 2) - 2));
    if (in_list && l.empty()) break;
  }
  for (const char* core : {"fk", "jacobian", "point-jacobian"})
    EXPECT_NE(std::find(subs.begin(), subs.end(), core), subs.end()) << top.out;
  for (const auto& s : subs) {
    const auto r = run_cli({s, "--help"});
    EXPECT_EQ(r.exit_code, 0) << s;
    const size_t ex = r.out.find("Examples:\n");
    ASSERT_NE(ex, std::string::npos) << s << " --help:\n" << r.out;
    EXPECT_NE(r.out.find("moro-cli " + s + " ", ex), std::string::npos) << s << " --help:\n"
                                                                        << r.out;
  }
}

}  // namespace unity_test_core_cli
