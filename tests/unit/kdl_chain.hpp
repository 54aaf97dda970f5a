// Orocos KDL chains built from our DH rows, for the tests that use KDL as an independent oracle.
#pragma once

#include <Eigen/Geometry>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>

#include "moro/robot.hpp"

namespace moro::test {

inline KDL::Frame to_kdl(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(T.translation().x(), T.translation().y(), T.translation().z()));
}

// KDL chain of joints 1..k: base, then per joint a z rotation/translation followed by the DH
// frame of its constant parameters (KDL's own Frame::DH), then `tip` in frame {k}.
inline KDL::Chain kdl_chain(const Robot& r, int k, const KDL::Frame& tip) {
  KDL::Chain c;
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), to_kdl(r.base())));
  for (int i = 1; i <= k; ++i) {
    const DHJoint& j = r.joint(i);
    const KDL::Joint joint(j.type == JointType::Revolute ? KDL::Joint::RotZ : KDL::Joint::TransZ);
    c.addSegment(KDL::Segment(joint, KDL::Frame::DH(j.a, j.alpha, j.d, j.theta)));
  }
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), tip));
  return c;
}

}  // namespace moro::test
