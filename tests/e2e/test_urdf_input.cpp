// URDF robot files through moro-cli and its helper moro-cli-urdf: poses and Jacobians of
// generated URDFs against the product of their origins and joint motions (multiplied here),
// the shipped URDFs against their DH tables and closed forms, and one-line errors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "moro/robot_file.hpp"
#include "moro/robot_text.hpp"
#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_urdf_input {

using moro::test::error_problems;
using moro::test::run_cli;

namespace {

// Rz(yaw) Ry(pitch) Rx(roll), as URDF's rpy.
Eigen::Matrix3d rpy(const Eigen::Vector3d& a) {
  return (Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

struct UrdfJoint {
  std::string name, type, parent, child;  // type: revolute, continuous, prismatic, fixed
  Eigen::Vector3d xyz, angles, axis;      // axis as written (not unit)
  std::string extra;                      // e.g. a <mimic> element
};

std::string num(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}
std::string triple(const Eigen::Vector3d& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}

std::string urdf_text(const std::vector<UrdfJoint>& joints, const std::vector<std::string>& links,
                      const std::string& padding = "") {
  std::string t =
      "<?xml version=\"1.0\"?>\n<!-- generated" + padding + " -->\n<robot name=\"gen\">\n";
  for (const auto& l : links) t += "  <link name=\"" + l + "\"/>\n";
  for (const auto& j : joints) {
    t += "  <joint name=\"" + j.name + "\" type=\"" + j.type + "\">\n    <parent link=\"" +
         j.parent + "\"/><child link=\"" + j.child + "\"/>\n    <origin xyz=\"" + triple(j.xyz) +
         "\" rpy=\"" + triple(j.angles) + "\"/>\n";
    if (j.type != "fixed") t += "    <axis xyz=\"" + triple(j.axis) + "\"/>\n";
    if (j.type == "revolute" || j.type == "prismatic")
      t += "    <limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/>\n";
    t += j.extra + "  </joint>\n";
  }
  return t + "</robot>\n";
}

// Tip pose of the chain of `joints` (in order, base to tip) at q, one q value per moving joint.
Eigen::Isometry3d chain_pose(const std::vector<UrdfJoint>& joints, const Eigen::VectorXd& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  int k = 0;
  for (const auto& j : joints) {
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    origin.linear() = rpy(j.angles);
    origin.translation() = j.xyz;
    T = T * origin;
    const Eigen::Vector3d u = j.axis.normalized();
    if (j.type == "prismatic")
      T = T * Eigen::Translation3d(q(k++) * u);
    else if (j.type != "fixed")
      T = T * Eigen::AngleAxisd(q(k++), u);
  }
  return T;
}

// A 5-joint chain with every kind of joint and frame on it, and a gripper off the chain.
struct GeneratedArm {
  std::vector<UrdfJoint> chain, all;
  std::vector<std::string> chain_links, links;
  int dof = 0;
};

GeneratedArm generated_arm(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> len(-0.5, 0.5), ang(-3.0, 3.0), unit(-1.0, 1.0);
  auto v = [&](auto& d) { return Eigen::Vector3d(d(rng), d(rng), d(rng)); };
  // Axes with negative components and well away from z.
  auto axis = [&] { return Eigen::Vector3d(-0.5 + 0.3 * unit(rng), 0.7 + 0.2 * unit(rng), -0.4); };
  GeneratedArm arm;
  const char* types[] = {"fixed",      "revolute", "prismatic", "fixed",
                         "continuous", "revolute", "prismatic", "fixed"};
  for (int i = 0; i < 8; ++i) {
    const std::string parent = i == 0 ? "base" : "l" + std::to_string(i - 1);
    const std::string child = i == 7 ? "tool" : "l" + std::to_string(i);
    arm.chain.push_back(
        {"j" + std::to_string(i), types[i], parent, child, v(len), v(ang), axis(), ""});
    arm.links.push_back(parent);
    if (std::string(types[i]) != "fixed") ++arm.dof;
  }
  arm.links.push_back("tool");
  arm.chain_links = arm.links;
  arm.all = arm.chain;
  // Off the chain (ignored): two fingers on l2, one of them a mimic joint, one floating body.
  arm.all.push_back({"finger_a", "prismatic", "l2", "fa", v(len), v(ang), axis(), ""});
  arm.all.push_back({"finger_b", "prismatic", "l2", "fb", v(len), v(ang), axis(),
                     "    <mimic joint=\"finger_a\"/>\n"});
  arm.all.push_back({"loose", "floating", "l4", "lz", v(len), v(ang), axis(), ""});
  for (const char* l : {"fa", "fb", "lz"}) arm.links.push_back(l);
  return arm;
}

std::vector<Eigen::VectorXd> random_configurations(int n, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-2.5, 2.5);
  std::vector<Eigen::VectorXd> qs;
  for (int c = 0; c < count; ++c) {
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q(i) = d(rng);
    qs.push_back(q);
  }
  return qs;
}

std::string stdin_lines(const std::vector<Eigen::VectorXd>& qs) {
  std::string text;
  for (const auto& q : qs) {
    for (Eigen::Index i = 0; i < q.size(); ++i) text += (i ? " " : "") + num(q(i));
    text += "\n";
  }
  return text;
}

Eigen::Matrix4d matrix(const nlohmann::json& rows) {
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) M(r, c) = rows.at(r).at(c).get<double>();
  return M;
}

std::vector<nlohmann::json> records(const std::string& out) {
  std::vector<nlohmann::json> r;
  for (const auto& line : moro::test::lines(out)) r.push_back(nlohmann::json::parse(line));
  return r;
}

// A generated URDF with a 1 MiB comment: more than any pipe holds, so moro-cli must write the
// helper's stdin while it reads its output.
TEST(UrdfInput, GeneratedChainFkEqualsProductOfOrigins) {
  const GeneratedArm arm = generated_arm(7);
  const std::string path =
      moro::test::temp_file(urdf_text(arm.all, arm.links, std::string(1 << 20, '.')), ".urdf");
  const auto qs = random_configurations(arm.dof, 4, 11);
  const auto r = run_cli({"fk", path, "--tip-link=tool", "-f", "json"}, stdin_lines(qs));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto out = records(r.out);
  ASSERT_EQ(out.size(), qs.size());
  for (size_t c = 0; c < qs.size(); ++c)
    EXPECT_LT((matrix(out[c]["T"]) - chain_pose(arm.chain, qs[c]).matrix()).cwiseAbs().maxCoeff(),
              1e-12)
        << "configuration " << c;
}

// Central differences of the pose multiplied here: v = dp/dq, w from (dR/dq) R^T.
TEST(UrdfInput, GeneratedChainJacobianEqualsFiniteDifferences) {
  const GeneratedArm arm = generated_arm(8);
  const std::string path = moro::test::temp_file(urdf_text(arm.all, arm.links), ".urdf");
  const auto qs = random_configurations(arm.dof, 3, 12);
  const auto r = run_cli({"jacobian", path, "--tip-link=tool", "-f", "json"}, stdin_lines(qs));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto out = records(r.out);
  ASSERT_EQ(out.size(), qs.size());
  const double h = 1e-6;
  for (size_t c = 0; c < qs.size(); ++c) {
    const Eigen::Matrix3d R = chain_pose(arm.chain, qs[c]).linear();
    for (int k = 0; k < arm.dof; ++k) {
      Eigen::VectorXd qp = qs[c], qm = qs[c];
      qp(k) += h, qm(k) -= h;
      const Eigen::Isometry3d Tp = chain_pose(arm.chain, qp), Tm = chain_pose(arm.chain, qm);
      const Eigen::Vector3d v = (Tp.translation() - Tm.translation()) / (2 * h);
      const Eigen::Matrix3d W = (Tp.linear() - Tm.linear()) / (2 * h) * R.transpose();
      const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(out[c]["J"][i][k].get<double>(), v(i), 1e-8) << c << " v" << i << " q" << k;
        EXPECT_NEAR(out[c]["J"][3 + i][k].get<double>(), w(i), 1e-8) << c << " w" << i << " q" << k;
      }
    }
  }
}

// The centre of mass of joint 2's body: links l2 and l3 (rigidly attached by the fixed joint j3),
// mass-weighted; the fingers on l2 are off the chain and not counted. Its world velocity
// (finite differences of the pose multiplied here) is the linear part of point-jacobian --com=2.
TEST(UrdfInput, ComIsTheMassWeightedBodyOnTheChain) {
  GeneratedArm arm = generated_arm(9);
  std::string text = urdf_text(arm.all, arm.links);
  const Eigen::Vector3d c2(0.1, -0.2, 0.3), c3(-0.4, 0.05, 0.2), cf(1, 1, 1);
  auto inertial = [](const std::string& link, const Eigen::Vector3d& c, double m) {
    return "  <link name=\"" + link + "\"><inertial><origin xyz=\"" + triple(c) +
           "\"/><mass value=\"" + num(m) +
           "\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>"
           "</inertial></link>\n";
  };
  for (const auto& [link, body] : {std::pair{"l2", inertial("l2", c2, 2)},
                                   {"l3", inertial("l3", c3, 6)},
                                   {"fa", inertial("fa", cf, 5)}}) {
    const std::string plain = "  <link name=\"" + std::string(link) + "\"/>\n";
    text.replace(text.find(plain), plain.size(), body);
  }
  const std::string path = moro::test::temp_file(text, ".urdf");
  const Eigen::VectorXd q = random_configurations(arm.dof, 1, 13)[0];
  const auto r =
      run_cli({"point-jacobian", path, "--tip-link=tool", "--com=2", "-f", "json", "--q=" + [&] {
                 std::string s;
                 for (int i = 0; i < q.size(); ++i) s += (i ? "," : "") + num(q(i));
                 return s;
               }()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // Joint 2 is chain[2]; its body frame is l2; l3 sits at chain[3]'s origin in it.
  auto com_world = [&](const Eigen::VectorXd& qq) {
    std::vector<UrdfJoint> upto(arm.chain.begin(), arm.chain.begin() + 3);
    const Eigen::Isometry3d T2 = chain_pose(upto, qq);
    Eigen::Isometry3d O3 = Eigen::Isometry3d::Identity();
    O3.linear() = rpy(arm.chain[3].angles);
    O3.translation() = arm.chain[3].xyz;
    return Eigen::Vector3d(T2 * ((2 * c2 + 6 * (O3 * c3)) / 8));
  };
  const double h = 1e-6;
  for (int k = 0; k < arm.dof; ++k) {
    Eigen::VectorXd qp = q, qm = q;
    qp(k) += h, qm(k) -= h;
    const Eigen::Vector3d v = (com_world(qp) - com_world(qm)) / (2 * h);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(j["J"][i][k].get<double>(), v(i), 1e-8) << i << k;
  }
}

// robots/planar_2r.urdf: p = (c1 + c12, s1 + s12, 0), R = Rz(q1 + q2).
TEST(UrdfInput, Planar2rUrdfMatchesClosedForm) {
  const auto qs = random_configurations(2, 3, 14);
  const auto r =
      run_cli({"fk", moro::test::robot("planar_2r.urdf"), "-f", "json"}, stdin_lines(qs));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto out = records(r.out);
  ASSERT_EQ(out.size(), qs.size());
  for (size_t c = 0; c < qs.size(); ++c) {
    const double q1 = qs[c](0), q12 = qs[c](0) + qs[c](1);
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.block<3, 3>(0, 0) = Eigen::AngleAxisd(q12, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.block<3, 1>(0, 3) << std::cos(q1) + std::cos(q12), std::sin(q1) + std::sin(q12), 0;
    EXPECT_LT((matrix(out[c]["T"]) - T).cwiseAbs().maxCoeff(), 1e-12) << c;
  }
}

// robots/ur5.urdf (ROS-Industrial ur_description) against robots/ur5.yaml (UR's DH table): the
// tool poses differ by a constant base transform B = T_urdf(0) T_dh(0)^-1, the same at every q.
TEST(UrdfInput, Ur5UrdfMatchesUr5DhUpToABaseTransform) {
  std::vector<Eigen::VectorXd> qs{Eigen::VectorXd::Zero(6)};
  for (const auto& q : random_configurations(6, 3, 15)) qs.push_back(q);
  const auto u = run_cli({"fk", moro::test::robot("ur5.urdf"), "-f", "json"}, stdin_lines(qs));
  const auto d = run_cli({"fk", moro::test::robot("ur5.yaml"), "-f", "json"}, stdin_lines(qs));
  ASSERT_EQ(u.exit_code, 0) << u.err;
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const auto tu = records(u.out), td = records(d.out);
  ASSERT_EQ(tu.size(), qs.size());
  ASSERT_EQ(td.size(), qs.size());
  const Eigen::Matrix4d B = matrix(tu[0]["T"]) * matrix(td[0]["T"]).inverse();
  for (size_t c = 1; c < qs.size(); ++c)
    EXPECT_LT((matrix(tu[c]["T"]) - B * matrix(td[c]["T"])).cwiseAbs().maxCoeff(), 1e-9) << c;
}

// robots/puma560.yaml written as URDF by `moro-cli convert` and read back: the same tool pose.
TEST(UrdfInput, ConvertedToUrdfAndReadBackKeepsTheToolPose) {
  const auto urdf = run_cli({"convert", moro::test::robot("puma560.yaml"), "--to=urdf"});
  ASSERT_EQ(urdf.exit_code, 0) << urdf.err;
  const auto qs = random_configurations(6, 3, 16);
  const auto u =
      run_cli({"fk", moro::test::temp_file(urdf.out, ".urdf"), "-f", "json"}, stdin_lines(qs));
  const auto d = run_cli({"fk", moro::test::robot("puma560.yaml"), "-f", "json"}, stdin_lines(qs));
  ASSERT_EQ(u.exit_code, 0) << u.err;
  const auto tu = records(u.out), td = records(d.out);
  ASSERT_EQ(tu.size(), qs.size());
  ASSERT_EQ(td.size(), qs.size());
  for (size_t c = 0; c < qs.size(); ++c)
    EXPECT_LT((matrix(tu[c]["T"]) - matrix(td[c]["T"])).cwiseAbs().maxCoeff(), 1e-12) << c;
}

struct BadUrdf {
  std::string what, text;
  std::vector<std::string> args;
  int code;
  std::vector<std::string> mentions;
};

TEST(UrdfInput, InvalidUrdfsAreOneLineErrors) {
  const GeneratedArm arm = generated_arm(10);
  const std::string good = urdf_text(arm.all, arm.links);
  std::vector<UrdfJoint> floating = arm.chain;
  floating[4].type = "floating";
  const std::string floating_text = urdf_text(floating, arm.chain_links);
  const std::string floating_line =
      std::to_string(1 + std::count(floating_text.begin(),
                                    floating_text.begin() + floating_text.find("\"j4\""), '\n'));
  std::vector<UrdfJoint> mimic = arm.chain;
  mimic[5].extra = "    <mimic joint=\"j1\" multiplier=\"2\"/>\n";
  std::vector<UrdfJoint> rigid(arm.chain.begin(), arm.chain.begin() + 1);
  rigid.push_back({"j1", "fixed", "l0", "tool", {0, 0, 1}, {0, 0, 0}, {0, 0, 1}, ""});
  std::vector<UrdfJoint> cycle = arm.chain;
  cycle.push_back({"back", "fixed", "l5", "l1", {0, 0, 0}, {0, 0, 0}, {0, 0, 1}, ""});
  const std::vector<BadUrdf> cases{
      {"not XML",
       "<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n",
       {},
       3,
       {"not a valid URDF", ":3:"}},
      {"no chain", good, {"--base-link=l3", "--tip-link=l1"}, 3, {"no chain from l3 to l1"}},
      {"cycle",
       urdf_text(cycle, arm.chain_links),
       {"--tip-link=tool"},
       3,
       {"joint 'back'", "link 'l1'"}},
      {"floating", floating_text, {}, 3, {".urdf:" + floating_line + ": joint 'j4'", "floating"}},
      {"mimic", urdf_text(mimic, arm.chain_links), {}, 3, {"joint 'j5'", "mimic"}},
      {"no moving joint",
       urdf_text(rigid, {"base", "l0", "tool"}),
       {},
       3,
       {"moving joint", "base", "tool"}},
      {"leaves", good, {}, 3, {"tool", "fa", "fb", "--tip-link"}},
      {"unknown link", good, {"--tip-link=tol"}, 2, {"--tip-link", "'tol'", "did you mean tool?"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    std::vector<std::string> args{"fk", moro::test::temp_file(c.text, ".urdf"), "--q=0,0,0,0,0"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    EXPECT_EQ(error_problems(run_cli(args), c.code, c.mentions), "");
  }
}

TEST(UrdfInput, LinkOptionsWithYamlAndAMissingHelperAreErrors) {
  EXPECT_EQ(error_problems(
                run_cli({"fk", moro::test::robot("planar_2r.yaml"), "--q=0,0", "--tip-link=tool"}),
                2, {"--tip-link applies to URDF robot files only"}),
            "");
  ::setenv("MORO_CLI_HELPER_DIR", "/nonexistent", 1);
  const auto r = run_cli({"fk", moro::test::robot("planar_2r.urdf"), "--q=0,0"});
  ::unsetenv("MORO_CLI_HELPER_DIR");
  EXPECT_EQ(error_problems(r, 3, {"needs the helper moro-cli-urdf", "/nonexistent"}), "");
}

// A URDF is told by its first element, after the XML prolog; YAML mentioning <robot> is not one.
TEST(UrdfInput, DetectionAndTheLibraryLoaderRefusingUrdf) {
  EXPECT_TRUE(moro::is_urdf_text(
      "\xEF\xBB\xBF<?xml version=\"1.0\"?>\n<!-- a <b> -->\n<robot name=\"x\"/>"));
  EXPECT_TRUE(moro::is_urdf_text("  <robot>"));
  EXPECT_FALSE(moro::is_urdf_text("<robots name=\"x\"/>"));
  EXPECT_FALSE(moro::is_urdf_text("# <robot>\njoints: []\n"));
  EXPECT_FALSE(moro::is_urdf_text("<!-- <robot> never closed"));
  try {
    moro::load_robot(moro::test::robot("planar_2r.urdf"));
    ADD_FAILURE() << "load_robot read a URDF";
  } catch (const moro::RobotFileError& e) {
    EXPECT_NE(std::string(e.what()).find("robot_from_chain"), std::string::npos) << e.what();
  }
}

}  // namespace

// Found by tests/fuzz/fuzz_urdf.cpp and by hand: each crashed the helper, hung it, or reached
// moro-cli as JSON it could not read ("internal error", exit 5).
TEST(UrdfInput, HostileUrdfsAreOneLineErrors) {
  const std::string limit = "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";
  auto joint = [&](const std::string& name, const std::string& type, const std::string& parent,
                   const std::string& child, const std::string& body) {
    return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/>" + body + "</joint>\n";
  };
  const std::string revolute = "<axis xyz=\"0 0 1\"/>" + limit;
  // Root r, and a loop a -> b -> a beside it (no link with two parents): the walk from a went
  // round it until the stack overflowed (SIGSEGV).
  const std::string loop =
      "<robot name=\"x\">\n<link name=\"r\"/><link name=\"a\"/><link name=\"b\"/>\n" +
      joint("j1", "revolute", "a", "b", revolute) + joint("j2", "revolute", "b", "a", revolute) +
      "</robot>\n";
  // 200000 nested elements: TinyXML's recursive descent overflowed the stack.
  std::string deep = "<robot name=\"x\">\n<link name=\"a\"/>";
  for (int i = 0; i < 200000; ++i) deep += "<a>";
  // Two fixed offsets of 1e308 sum to inf, written to JSON as null.
  const std::string far =
      "<robot name=\"x\">\n<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n" +
      joint("f", "fixed", "a", "b", "<origin xyz=\"1e308 0 0\"/>") +
      joint("j", "revolute", "b", "c", "<origin xyz=\"1e308 0 0\"/>" + revolute) + "</robot>\n";
  // Masses of 1e308 at 1e308: the mass-weighted centre is inf / inf.
  const std::string inertial =
      "<inertial><origin xyz=\"1e308 0 0\"/><mass value=\"1e308\"/>"
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" "
      "izz=\"1\"/></inertial>";
  const std::string heavy = "<robot name=\"x\">\n<link name=\"a\"/><link name=\"b\">" + inertial +
                            "</link><link name=\"c\">" + inertial + "</link>\n" +
                            joint("j", "revolute", "a", "b", revolute) +
                            joint("f", "fixed", "b", "c", "") + "</robot>\n";
  const std::vector<BadUrdf> cases{
      // A UTF-8 lead byte (of 3 bytes) as the last byte: TinyXML read past the text (ASan
      // reports it in fuzz_urdf, where the text is exactly that long; here it is only an error).
      {"UTF-8 lead byte at the end",
       "<?xml version=\"1.0\"?>\n<robot name=\"p,,,\xE6\xE6,\xE6",
       {},
       3,
       {".urdf:2:", "not a valid URDF"}},
      {"loop beside the root",
       loop,
       {"--base-link=a"},
       3,
       {".urdf:4: joint 'j2'", "expected a tree of links, got a cycle through link 'a'"}},
      {"deep nesting", deep, {}, 3, {".urdf:2:", "expected elements nested at most 1000 deep"}},
      {"origin overflow",
       far,
       {},
       3,
       {".urdf:4: joint 'j'", "expected an origin", "magnitude <= 1e100", "got inf 0 0"}},
      {"com overflow",
       heavy,
       {"--tip-link=c"},
       3,
       {".urdf:3: joint 'j'", "expected a centre of mass", "got "}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    std::vector<std::string> args{"fk", moro::test::temp_file(c.text, ".urdf"), "--q=0"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    EXPECT_EQ(error_problems(run_cli(args, "", 20), c.code, c.mentions), "");
  }
}

// Axes written with huge or tiny components: their squares overflow or underflow, and the
// unscaled norm made the first axis 0 0 0 and called the second zero. Joint 1 turns about
// (1, 1, 0)/sqrt(2) through the origin and joint 2 slides along y; the tool is 1 m up z, so the
// Jacobian's columns are (u x (0, 0, 1), u) = (1, -1, 0, 1, 1, 0)/sqrt(2) and (0, 1, 0, 0, 0, 0).
TEST(UrdfInput, AxesOfExtremeMagnitudeAreDirections) {
  const std::string text =
      "<robot name=\"x\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/><link "
      "name=\"t\"/>\n<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
      "<axis xyz=\"1e300 1e300 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
      "velocity=\"1\"/></joint>\n<joint name=\"j2\" type=\"prismatic\"><parent link=\"b\"/>"
      "<child link=\"c\"/><axis xyz=\"0 1e-300 0\"/><limit lower=\"-1\" upper=\"1\" "
      "effort=\"1\" velocity=\"1\"/></joint>\n<joint name=\"tool\" type=\"fixed\"><parent "
      "link=\"c\"/><child link=\"t\"/><origin xyz=\"0 0 1\"/></joint>\n</robot>\n";
  const auto r =
      run_cli({"jacobian", moro::test::temp_file(text, ".urdf"), "--q=0,0", "-f", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto J = nlohmann::json::parse(r.out)["J"];
  const double h = std::sqrt(0.5);
  const double want[6][2] = {{h, 0}, {-h, 1}, {0, 0}, {h, 0}, {h, 0}, {0, 0}};
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(J[i][k].get<double>(), want[i][k], 1e-12) << i << k;
}

// A wrong --tip-link of 100000 characters against a link name of 3 MB: the "did you mean"
// search spent minutes on a quadratic edit distance; now it is an immediate usage error.
TEST(UrdfInput, LongLinkNamesDoNotStallTheSuggestion) {
  const std::string big(3000000, 'n');
  const std::string text = "<robot name=\"x\"><link name=\"a\"/><link name=\"" + big +
                           "\"/>\n<joint name=\"j\" type=\"continuous\"><parent link=\"a\"/>"
                           "<child link=\"" +
                           big + "\"/><axis xyz=\"0 0 1\"/></joint>\n</robot>\n";
  const auto r = run_cli({"fk", moro::test::temp_file(text, ".urdf"), "--q=0",
                          "--tip-link=" + std::string(100000, 'n')},
                         "", 20);
  EXPECT_EQ(error_problems(r, 2, {"--tip-link: expected a link of"}), "");
}

}  // namespace unity_test_urdf_input
