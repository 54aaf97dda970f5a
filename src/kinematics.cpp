#include "moro/kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "sincos.hpp"

namespace moro {

Eigen::Isometry3d Pose::isometry() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = p;
  return T;
}

Eigen::Matrix4d Pose::matrix() const {
  return isometry().matrix();
}

namespace {
// cos/sin of theta_i = q + offset from sq = sin q, cq = cos q, by the angle-addition formula so
// that an exact offset (say pi/2) stays exact at q = 0. A zero offset (the usual case) needs no
// addition.
inline void joint_angle(double sq, double cq, const Robot::Trig& t, double& c, double& s) {
  if (t.st == 0 && t.ct == 1) {
    c = cq;
    s = sq;
    return;
  }
  c = cq * t.ct - sq * t.st;
  s = sq * t.ct + cq * t.st;
}

// R_i = R_{i-1} Rz(theta) Rx(alpha) and p_i = p_{i-1} + d z_{i-1} + a x_i, column by column
// (never a 4x4 product). Twists of 0 and +-pi/2 are exact in Trig (sa or ca is 0), so their
// branches drop only products with an exact 0 or 1: the same values, fewer flops.
inline void dh_step(const Pose& prev, double ct, double st, const Robot::Trig& t, double a,
                    double d, Pose& cur) {
  const Eigen::Vector3d x0 = prev.R.col(0), y0 = prev.R.col(1), z0 = prev.R.col(2);
  const Eigen::Vector3d x = ct * x0 + st * y0;
  const Eigen::Vector3d yr = ct * y0 - st * x0;
  cur.R.col(0) = x;
  if (t.sa == 0) {
    cur.R.col(1) = t.ca * yr;
    cur.R.col(2) = t.ca * z0;
  } else if (t.ca == 0) {
    cur.R.col(1) = t.sa * z0;
    cur.R.col(2) = -t.sa * yr;
  } else {
    cur.R.col(1) = t.ca * yr + t.sa * z0;
    cur.R.col(2) = t.ca * z0 - t.sa * yr;
  }
  cur.p = prev.p;
  if (d != 0) cur.p += d * z0;
  if (a != 0) cur.p += a * x;
}

// Modified (Craig) DH: R_i = R_{i-1} Rx(alpha) Rz(theta) and p_i = p_{i-1} + a x_{i-1} + d z_i,
// column by column, with the same exact-twist branches as dh_step.
inline void mdh_step(const Pose& prev, double ct, double st, const Robot::Trig& t, double a,
                     double d, Pose& cur) {
  const Eigen::Vector3d x0 = prev.R.col(0), y0 = prev.R.col(1), z0 = prev.R.col(2);
  Eigen::Vector3d y, z;  // y and z of Rx(alpha) applied to {i-1}
  if (t.sa == 0) {
    y = t.ca * y0;
    z = t.ca * z0;
  } else if (t.ca == 0) {
    y = t.sa * z0;
    z = -t.sa * y0;
  } else {
    y = t.ca * y0 + t.sa * z0;
    z = t.ca * z0 - t.sa * y0;
  }
  cur.R.col(0) = ct * x0 + st * y;
  cur.R.col(1) = ct * y - st * x0;
  cur.R.col(2) = z;
  cur.p = prev.p;
  if (a != 0) cur.p += a * x0;
  if (d != 0) cur.p += d * z;
}

// cos/sin of theta_i and d_i of row j at joint value q, given sq = sin q and cq = cos q.
inline void joint_values(const DHJoint& j, const Robot::Trig& t, double q, double sq, double cq,
                         double& ct, double& st, double& d) {
  if (j.type == JointType::Revolute) {
    joint_angle(sq, cq, t, ct, st);
    d = j.d;
  } else {
    ct = t.ct;
    st = t.st;
    d = q + j.d;
  }
}
}  // namespace

void forward(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q, Frames& out) {
  robot.check_configuration_size(q.size());
  const int n = robot.dof();
  if (out.dof() != n) out = Frames(n);

  Pose& P0 = out.T_[0];
  P0.R = robot.base().linear();
  P0.p = robot.base().translation();

  // The sines and cosines of a block of joint values first, side by side (they do not depend on
  // the chain), then the serial frame updates. One convention branch per block, not per joint.
  const auto& joints = robot.joints();
  out.axis_shift_ = robot.convention() == Convention::Classic ? 0 : 1;
  constexpr int kBlock = 16;
  double sq[kBlock], cq[kBlock];
  double ct, st, d;
  for (int b = 0; b < n; b += kBlock) {
    const int m = std::min(kBlock, n - b);
    detail::sincos_batch(q.data() + b, sq, cq, m);
    if (robot.convention() == Convention::Classic) {
      for (int i = b; i < b + m; ++i) {
        const DHJoint& j = joints[static_cast<size_t>(i)];
        const Robot::Trig& t = robot.trig(i);
        joint_values(j, t, q[i], sq[i - b], cq[i - b], ct, st, d);
        dh_step(out.T_[static_cast<size_t>(i)], ct, st, t, j.a, d,
                out.T_[static_cast<size_t>(i) + 1]);
      }
    } else {
      for (int i = b; i < b + m; ++i) {
        const DHJoint& j = joints[static_cast<size_t>(i)];
        const Robot::Trig& t = robot.trig(i);
        joint_values(j, t, q[i], sq[i - b], cq[i - b], ct, st, d);
        mdh_step(out.T_[static_cast<size_t>(i)], ct, st, t, j.a, d,
                 out.T_[static_cast<size_t>(i) + 1]);
      }
    }
  }
  const Pose& last = out.T_[static_cast<size_t>(n)];
  if (robot.has_tool()) {
    out.tool_.R = last.R * robot.tool().linear();
    out.tool_.p = last.p + last.R * robot.tool().translation();
  } else {
    out.tool_ = last;
  }
}

Frames forward(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q) {
  Frames f(robot.dof());
  forward(robot, q, f);
  return f;
}

Eigen::Matrix4d dh_transform(const Robot& robot, int i, double q_i) {
  const DHJoint& j = robot.joint(i);
  const double theta = j.type == JointType::Revolute ? q_i + j.theta : j.theta;
  const double d = j.type == JointType::Prismatic ? q_i + j.d : j.d;
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(j.alpha), sa = std::sin(j.alpha);
  Eigen::Matrix4d A;
  if (robot.convention() == Convention::Modified)
    A << ct, -st, 0, j.a,                //
        st * ca, ct * ca, -sa, -sa * d,  //
        st * sa, ct * sa, ca, ca * d,    //
        0, 0, 0, 1;
  else
    A << ct, -st * ca, st * sa, j.a * ct,  //
        st, ct * ca, -ct * sa, j.a * st,   //
        0, sa, ca, d,                      //
        0, 0, 0, 1;
  return A;
}

}  // namespace moro
