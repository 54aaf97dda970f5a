// Chains a DH table cannot hold exactly (nearly parallel axes: a common normal ~offset/angle
// away; a base placed far away), chains that must be refused (values beyond 1e100, control
// characters), and XML that is no URDF. The reference is the chain's tip pose, multiplied out.
#include <gtest/gtest.h>

#include <cmath>

#include "moro/chain.hpp"
#include "moro/kinematics.hpp"
#include "moro/robot_file.hpp"
#include "moro/robot_text.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_chain_limits {

namespace {
using namespace moro;
using Iso = Eigen::Isometry3d;

Iso at(double x, double y, double z) {
  return Iso(Eigen::Translation3d(x, y, z));
}

// Tip pose multiplied out: origin_i Rot(axis_i, q_i), then the tip.
Iso tip_pose(const Chain& c, const Eigen::VectorXd& q) {
  Iso T = Iso::Identity();
  for (size_t i = 0; i < c.joints.size(); ++i)
    T = T * c.joints[i].origin *
        Iso(Eigen::AngleAxisd(q(static_cast<Eigen::Index>(i)), c.joints[i].axis.normalized()));
  return T * c.tip;
}

// A planar 3R arm (links 0.4 and 0.3) whose second axis is tilted by `tilt` rad towards the
// first (about y: in the plane of both axes, so they meet ~0.4/tilt away).
Chain tilted_planar(double tilt) {
  Chain c;
  c.joints.resize(3);
  c.joints[0].origin = at(0, 0, 0.1);
  c.joints[1].origin = at(0.4, 0, 0) * Iso(Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()));
  c.joints[2].origin = at(0.3, 0, 0) * Iso(Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitY()));
  c.tip = at(0.2, 0, 0);
  return c;
}

double worst_deviation(const Robot& r, const Chain& c) {
  double worst = 0;
  for (int k = 0; k < 20; ++k) {
    Eigen::VectorXd q(3);
    q << std::sin(k), std::cos(2.0 * k), std::sin(0.5 + k);
    const Iso want = tip_pose(c, q);
    worst = std::max(worst, (forward(r, q).T_tool().p - want.translation()).norm());
  }
  return worst;
}

TEST(ChainLimits, NearlyParallelAxesAreTakenAsParallelAndSaySo) {
  // xacro's pi = 3.14159265 leaves axes 1.8e-9 rad from parallel: the exact common normal lies
  // ~2e8 away, where d's round-off alone is ~1e-8. Taken as parallel, the table stays sane and
  // the tip moves by about angle x lever (1.8e-9 rad x < 1 m, for each of two tilts), and the
  // warning says so.
  const Chain c = tilted_planar(1.8e-9);
  std::vector<std::string> warnings;
  const Robot r = robot_from_chain(c, Convention::Classic, &warnings);
  for (const DHJoint& j : r.joints()) EXPECT_LT(std::abs(j.d), 1.0) << j.d;
  EXPECT_LT(worst_deviation(r, c), 4e-9);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("axes of joints 1 and 2 are parallel only to within"),
            std::string::npos)
      << warnings[0];
}

TEST(ChainLimits, ClearlyTiltedAxesStayExactWithoutWarning) {
  const Chain c = tilted_planar(1e-2);
  std::vector<std::string> warnings;
  const Robot r = robot_from_chain(c, Convention::Classic, &warnings);
  EXPECT_LT(worst_deviation(r, c), 1e-13);
  EXPECT_TRUE(warnings.empty()) << warnings[0];
}

TEST(ChainLimits, AFarBaseDoesNotMakeALinkNegligible) {
  // Two parallel z axes 1 m apart, the first placed 1e16 m from the world origin: a1 = 1 exactly
  // (a tolerance scaled by the base offset would round the link away).
  Chain c;
  c.joints.resize(2);
  c.joints[0].origin = at(1e16, 0, 0);
  c.joints[1].origin = at(1, 0, 0);
  const Robot r = robot_from_chain(c);
  EXPECT_EQ(r.joint(1).a, 1.0);
  EXPECT_EQ(r.base().translation().x(), 1e16);
}

TEST(ChainLimits, ValuesBeyond1e100AndReversedLimitsNameTheJoint) {
  Chain c = tilted_planar(0);
  c.joints[1].origin = at(1e200, 0, 0);
  try {
    robot_from_chain(c);
    FAIL() << "accepted an origin of 1e200";
  } catch (const ChainError& e) {
    EXPECT_EQ(e.joint(), 2);
    EXPECT_NE(std::string(e.what()).find("expected finite values of magnitude <= 1e100"),
              std::string::npos)
        << e.what();
  }
  c = tilted_planar(0);
  c.joints[2].limits = Limits{1, -1};
  try {
    robot_from_chain(c);
    FAIL() << "accepted limits [1, -1]";
  } catch (const ChainError& e) {
    EXPECT_EQ(e.joint(), 3);
    EXPECT_NE(std::string(e.what()).find("expected lower <= upper, got [1, -1]"), std::string::npos)
        << e.what();
  }
}

TEST(ChainLimits, ControlCharactersInNamesAreRefused) {
  Chain c = tilted_planar(0);
  c.joints[1].name = "elbow\njoint";
  try {
    robot_from_chain(c);
    FAIL() << "accepted a newline in a joint name";
  } catch (const ChainError& e) {
    EXPECT_EQ(e.joint(), 2);
    EXPECT_NE(std::string(e.what()).find("without control characters, got one (0x0a)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace

// Not every XML file is a URDF: an SDF or a bare XML root gets a message naming its root.
TEST(RobotText, XmlThatIsNotAUrdfIsNamedByItsRoot) {
  EXPECT_EQ(moro::xml_root_name("<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"><model/></sdf>"),
            "sdf");
  EXPECT_EQ(moro::xml_root_name("<!-- c --><robot name=\"x\"/>"), "robot");
  EXPECT_EQ(moro::xml_root_name("<a: 1\n"), "");  // YAML, not an element
  EXPECT_EQ(moro::xml_root_name("joints: []\n"), "");
  try {
    moro::parse_robot("<sdf version=\"1.6\"/>", "x.sdf");
    FAIL() << "accepted an SDF";
  } catch (const moro::RobotFileError& e) {
    EXPECT_NE(std::string(e.what()).find("got XML with root element <sdf>"), std::string::npos)
        << e.what();
  }
}

}  // namespace unity_test_chain_limits
