// Robot writers: the YAML parses back to the same robot bit for bit; the URDF's joint origins
// (xyz, rpy as URDF defines it) multiplied in the test, and the model urdfdom reads from it, give
// the robot's tool pose, limits and centres of mass.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <regex>
#include <sstream>

#include "fd_reference.hpp"
#include "moro/kinematics.hpp"
#include "moro/robot_file.hpp"
#include "moro/robot_writer.hpp"
#include "random_robot.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_robot_writer {

namespace {
using namespace moro;
using namespace moro::test;

Robot with_names_limits(const Robot& r, std::mt19937_64& rng, Convention c) {
  std::vector<DHJoint> joints = r.joints();
  std::uniform_real_distribution<double> u(0, 3);
  for (size_t i = 0; i < joints.size(); ++i) {
    if (i % 2 == 0) joints[i].limits = Limits{-u(rng), u(rng)};
    if (i % 3 == 0) joints[i].name = "j\"" + std::to_string(i) + "\\ <&> ü";
  }
  return Robot(std::move(joints), "arm \"x\" <&>", r.base(), r.tool(), c);
}

void expect_bit_equal(const Robot& a, const Robot& b) {
  ASSERT_EQ(a.dof(), b.dof());
  EXPECT_EQ(a.name(), b.name());
  EXPECT_EQ(a.convention(), b.convention());
  EXPECT_EQ(a.base().matrix(), b.base().matrix());
  EXPECT_EQ(a.tool().matrix(), b.tool().matrix());
  for (int i = 1; i <= a.dof(); ++i) {
    const DHJoint &x = a.joint(i), &y = b.joint(i);
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.a, y.a);
    EXPECT_EQ(x.alpha, y.alpha);
    EXPECT_EQ(x.d, y.d);
    EXPECT_EQ(x.theta, y.theta);
    EXPECT_EQ(x.name, y.name);
    ASSERT_EQ(x.limits.has_value(), y.limits.has_value());
    if (x.limits) {
      EXPECT_EQ(x.limits->lo, y.limits->lo);
      EXPECT_EQ(x.limits->hi, y.limits->hi);
    }
    ASSERT_EQ(x.com.has_value(), y.com.has_value());
    if (x.com) {
      EXPECT_EQ(*x.com, *y.com);
    }
  }
}

TEST(RobotWriter, AnglesAtMultiplesOfQuarterPiAreWrittenWithPi) {
  EXPECT_EQ(angle_text(M_PI / 2), "pi/2");
  EXPECT_EQ(angle_text(-M_PI / 2), "-pi/2");
  EXPECT_EQ(angle_text(3 * M_PI / 4), "3*pi/4");
  EXPECT_EQ(angle_text(M_PI), "pi");
  EXPECT_EQ(angle_text(0.0), "0");
  EXPECT_EQ(angle_text(1.5707963), "1.5707963");  // not pi/2
}

TEST(RobotWriter, YamlParsesBackToTheSameRobot) {
  std::mt19937_64 rng(31);
  for (int k = 0; k < 40; ++k) {
    const Convention c = k % 2 ? Convention::Modified : Convention::Classic;
    const Robot r = with_names_limits(random_robot(rng), rng, c);
    const std::string text = robot_yaml(r, "converted\nfrom somewhere");
    expect_bit_equal(parse_robot(text, "written.yaml"), r);
  }
  // A pure translation is written as {xyz}, which must read back exactly too.
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() << 0.1, -0.2, 1.0 / 3;
  const Robot r({DHJoint{}}, "", Eigen::Isometry3d::Identity(), tool);
  const std::string text = robot_yaml(r);
  EXPECT_NE(text.find("tool: {xyz: [0.1, -0.2, 0.3333333333333333]}"), std::string::npos) << text;
  expect_bit_equal(parse_robot(text, "written.yaml"), r);
}

// R = Rz(yaw) Ry(pitch) Rx(roll), URDF's rpy.
Eigen::Isometry3d urdf_origin(const std::string& xyz, const std::string& rpy) {
  std::istringstream p(xyz), a(rpy);
  double x, y, z, r, pi, ya;
  p >> x >> y >> z;
  a >> r >> pi >> ya;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(ya, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pi, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() << x, y, z;
  return T;
}

// Multiplies the URDF's joints in document order (the writer emits the serial chain in order):
// origin, then the joint's motion about/along its axis (all axes are written as 0 0 1).
Eigen::Isometry3d urdf_tip(const std::string& xml, const Eigen::VectorXd& q, int* movable) {
  static const std::regex joint(
      "<joint name=\"[^\"]*\" type=\"(\\w+)\">[^]*?<origin xyz=\"([^\"]*)\" rpy=\"([^\"]*)\"/>");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  int i = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), joint); it != std::sregex_iterator();
       ++it) {
    const std::string type = (*it)[1];
    T = T * urdf_origin((*it)[2], (*it)[3]);
    if (type == "fixed") continue;
    const double qi = q(i++);
    T = type == "prismatic" ? T * Eigen::Translation3d(0, 0, qi)
                            : T * Eigen::AngleAxisd(qi, Eigen::Vector3d::UnitZ());
  }
  *movable = i;
  return T;
}

TEST(RobotWriter, UrdfJointOriginsGiveTheToolPose) {
  std::mt19937_64 rng(32);
  for (int k = 0; k < 50; ++k) {
    const Convention c = k % 2 ? Convention::Modified : Convention::Classic;
    const Robot r = with_names_limits(random_robot(rng), rng, c);
    const std::string xml = robot_urdf(r, "a comment -- with dashes");
    EXPECT_EQ(xml.find("j\""), std::string::npos);  // names escaped
    EXPECT_EQ(xml.find("<!-- a comment -- with"), std::string::npos);
    for (int t = 0; t < 5; ++t) {
      const Eigen::VectorXd q = random_q(r, rng);
      int movable = 0;
      const Eigen::Isometry3d T = urdf_tip(xml, q, &movable);
      ASSERT_EQ(movable, r.dof());
      EXPECT_LE((T.matrix() - forward(r, q).T_tool().matrix()).cwiseAbs().maxCoeff(),
                1e-12 * length_scale(r, q));
    }
  }
}

// rpy must reproduce a rotation with pitch +-pi/2 (gimbal lock): a tool turned so.
TEST(RobotWriter, UrdfRpyAtPitchQuarterTurn) {
  for (double s : {1.0, -1.0}) {
    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
    tool.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(s * M_PI / 2, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    const Robot r({DHJoint{}}, "", Eigen::Isometry3d::Identity(), tool);
    int movable = 0;
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.4);
    const Eigen::Isometry3d T = urdf_tip(robot_urdf(r), q, &movable);
    EXPECT_LE((T.matrix() - forward(r, q).T_tool().matrix()).cwiseAbs().maxCoeff(), 1e-15);
  }
}

Eigen::Isometry3d urdf_pose(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  T.translation() << p.position.x, p.position.y, p.position.z;
  return T;
}

// urdfdom's own reading: walk from the root through each link's one child joint, multiplying
// origin and motion; joint types, limits and inertial origins against the robot's.
TEST(RobotWriter, UrdfdomReadsTheSameArm) {
  std::mt19937_64 rng(33);
  for (int k = 0; k < 20; ++k) {
    const Convention c = k % 2 ? Convention::Modified : Convention::Classic;
    const Robot r = with_names_limits(random_robot(rng), rng, c);
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(robot_urdf(r));
    ASSERT_TRUE(model);
    EXPECT_EQ(model->getName(), r.name());
    const Eigen::VectorXd q = random_q(r, rng);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    urdf::LinkConstSharedPtr link = model->getRoot();
    EXPECT_EQ(link->name, "base_link");
    int i = 0;
    while (!link->child_joints.empty()) {
      ASSERT_EQ(link->child_joints.size(), 1u);
      const urdf::JointSharedPtr j = link->child_joints[0];
      T = T * urdf_pose(j->parent_to_joint_origin_transform);
      const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
      if (j->type != urdf::Joint::FIXED) {
        ++i;
        const DHJoint& dh = r.joint(i);
        const bool rev = dh.type == JointType::Revolute;
        EXPECT_EQ(j->type, !rev        ? urdf::Joint::PRISMATIC
                           : dh.limits ? urdf::Joint::REVOLUTE
                                       : urdf::Joint::CONTINUOUS);
        if (dh.limits) {
          EXPECT_EQ(j->limits->lower, dh.limits->lo);
          EXPECT_EQ(j->limits->upper, dh.limits->hi);
        }
        const double qi = q(i - 1);
        T = rev ? T * Eigen::AngleAxisd(qi, axis) : T * Eigen::Translation3d(qi * axis);
      }
      link = model->getLink(j->child_link_name);
      ASSERT_TRUE(link);
      if (i > 0 && j->type != urdf::Joint::FIXED) {
        // The centre of mass, as a world point, is where the robot puts it.
        ASSERT_TRUE(link->inertial);
        const Frames f = forward(r, q);
        const Eigen::Vector3d world = T * urdf_pose(link->inertial->origin).translation();
        EXPECT_LE((world - f.T_wi(i).isometry() * *r.joint(i).com).norm(),
                  1e-12 * length_scale(r, q));
      }
    }
    ASSERT_EQ(i, r.dof());
    EXPECT_EQ(link->name, "tool");
    EXPECT_LE((T.matrix() - forward(r, q).T_tool().matrix()).cwiseAbs().maxCoeff(),
              1e-12 * length_scale(r, q));
  }
}

}  // namespace

// The writer adds a fixed joint "tool_joint" to the tool link; a DH joint of that name must not
// collide with it (URDF joint names are unique).
TEST(RobotWriter, UrdfJointNamesStayUniqueBesideTheToolJoint) {
  DHJoint j;
  j.a = 0.5;
  j.name = "tool_joint";
  const std::string urdf = robot_urdf(Robot({j, j}, "arm"));
  size_t count = 0;
  for (size_t p = urdf.find("name=\"tool_joint\""); p != std::string::npos;
       p = urdf.find("name=\"tool_joint\"", p + 1))
    ++count;
  EXPECT_EQ(count, 1u) << urdf;
}

}  // namespace unity_test_robot_writer
