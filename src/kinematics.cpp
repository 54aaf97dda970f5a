#include "moro/kinematics.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "sincos.hpp"
#include "sincos_lanes.hpp"
#include "vec3_lanes.hpp"

namespace moro {

namespace detail {
namespace {
std::atomic<bool> avx2_lanes_off{false};
}
bool use_avx2_lanes() {
#if MORO_VEC3_AVX2
  static const bool has_avx2 = __builtin_cpu_supports("avx2");
  return has_avx2 && !avx2_lanes_off.load(std::memory_order_relaxed);
#else
  return false;
#endif
}
void set_avx2_lanes_for_testing(bool enabled) {
  avx2_lanes_off.store(!enabled, std::memory_order_relaxed);
}
}  // namespace detail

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
MORO_LANES_INLINE void joint_angle(double sq, double cq, const Robot::Trig& t, double& c,
                                   double& s) {
  if (t.st == 0 && t.ct == 1) {
    c = cq;
    s = sq;
    return;
  }
  c = cq * t.ct - sq * t.st;
  s = sq * t.ct + cq * t.st;
}

// cos/sin of theta_i and d_i of row j at joint value q, given sq = sin q and cq = cos q.
MORO_LANES_INLINE void joint_values(const DHJoint& j, const Robot::Trig& t, double q, double sq,
                                    double cq, double& ct, double& st, double& d) {
  if (j.type == JointType::Revolute) {
    joint_angle(sq, cq, t, ct, st);
    d = j.d;
  } else {
    ct = t.ct;
    st = t.st;
    d = q + j.d;
  }
}

// The pose of the frame being built, its rotation's columns and its origin in world axes, kept
// in registers from one joint to the next.
struct Columns {
  detail::Vec3 x, y, z, p;
};

MORO_LANES_INLINE void store_pose(const Columns& f, Pose& T) {
  double* R = T.R.data();
  detail::store4(R, f.x);  // lane 3 lands on R(0,1), written next
  detail::store4(R + 3, f.y);
  detail::store3(R + 6, f.z);
  detail::store3(T.p.data(), f.p);
}

// R_i = R_{i-1} Rz(theta) Rx(alpha) and p_i = p_{i-1} + d z_{i-1} + a x_i, column by column
// (never a 4x4 product). Twists of 0 and +-pi/2 are exact in Trig (sa or ca is 0), so their
// branches drop only products with an exact 0 or 1: the same values, fewer flops.
MORO_LANES_INLINE void dh_step(double ct, double st, const Robot::Trig& t, double a, double d,
                               Columns& f) {
  using detail::Vec3;
  const Vec3 x = ct * f.x + st * f.y;
  const Vec3 yr = ct * f.y - st * f.x;
  Vec3 y, z;
  if (t.sa == 0) {
    y = t.ca * yr;
    z = t.ca * f.z;
  } else if (t.ca == 0) {
    y = t.sa * f.z;
    z = -t.sa * yr;
  } else {
    y = t.ca * yr + t.sa * f.z;
    z = t.ca * f.z - t.sa * yr;
  }
  if (d != 0) f.p += d * f.z;
  if (a != 0) f.p += a * x;
  f.x = x;
  f.y = y;
  f.z = z;
}

// Modified (Craig) DH: R_i = R_{i-1} Rx(alpha) Rz(theta) and p_i = p_{i-1} + a x_{i-1} + d z_i,
// column by column, with the same exact-twist branches as dh_step.
MORO_LANES_INLINE void mdh_step(double ct, double st, const Robot::Trig& t, double a, double d,
                                Columns& f) {
  using detail::Vec3;
  Vec3 y, z;  // y and z of Rx(alpha) applied to {i-1}
  if (t.sa == 0) {
    y = t.ca * f.y;
    z = t.ca * f.z;
  } else if (t.ca == 0) {
    y = t.sa * f.z;
    z = -t.sa * f.y;
  } else {
    y = t.ca * f.y + t.sa * f.z;
    z = t.ca * f.z - t.sa * f.y;
  }
  if (a != 0) f.p += a * f.x;
  if (d != 0) f.p += d * z;
  const Vec3 x = ct * f.x + st * y;
  f.y = ct * y - st * f.x;
  f.x = x;
  f.z = z;
}

// Frames {0}..{n} at q (the base, then one DH row at a time). The sines and cosines of a block of joint
// values first, side by side (they do not depend on the chain), then the serial frame updates.
// One convention branch per block, not per joint. kInlineLanes: the sines and cosines inlined, 4
// lanes at a time (the AVX2 copy), else sincos_batch.
template <bool kInlineLanes>
MORO_LANES_INLINE void chain_body(const Robot& robot, const double* q, Pose* T, Pose& tool) {
  const int n = robot.dof();
  const auto& joints = robot.joints();
  // The columns of the base transform, whose bottom row (0 0 0 1) fills lane 3.
  const double* base = robot.base().matrix().data();
  Columns f{detail::load4(base), detail::load4(base + 4), detail::load4(base + 8),
            detail::load4(base + 12)};
  store_pose(f, T[0]);
  constexpr int kBlock = 16;
  double sq[kBlock], cq[kBlock];
  double ct, st, d;
  for (int b = 0; b < n; b += kBlock) {
    const int m = std::min(kBlock, n - b);
    if constexpr (kInlineLanes) {
      for (int k = 0; k < m; k += 4)
        detail::sincos_block<4>(q + b + k, sq + k, cq + k, std::min(4, m - k));
    } else {
      detail::sincos_batch(q + b, sq, cq, m);
    }
    if (robot.convention() == Convention::Classic) {
      for (int i = b; i < b + m; ++i) {
        const DHJoint& j = joints[static_cast<size_t>(i)];
        const Robot::Trig& t = robot.trig(i);
        joint_values(j, t, q[i], sq[i - b], cq[i - b], ct, st, d);
        dh_step(ct, st, t, j.a, d, f);
        store_pose(f, T[i + 1]);
      }
    } else {
      for (int i = b; i < b + m; ++i) {
        const DHJoint& j = joints[static_cast<size_t>(i)];
        const Robot::Trig& t = robot.trig(i);
        joint_values(j, t, q[i], sq[i - b], cq[i - b], ct, st, d);
        mdh_step(ct, st, t, j.a, d, f);
        store_pose(f, T[i + 1]);
      }
    }
  }
  if (!robot.has_tool()) store_pose(f, tool);
}

// Frames {0}..{n} at q into T, and into `tool` the tool pose if the robot has no tool.
void chain_baseline(const Robot& robot, const double* q, Pose* T, Pose& tool) {
  chain_body<false>(robot, q, T, tool);
}

#if MORO_VEC3_AVX2
__attribute__((target("avx2"))) void chain_avx2(const Robot& robot, const double* q, Pose* T,
                                                Pose& tool) {
  chain_body<true>(robot, q, T, tool);
}
#endif
}  // namespace

void forward(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q, Frames& out) {
  robot.check_configuration_size(q.size());
  const int n = robot.dof();
  if (out.dof() != n) out = Frames(n);

  out.axis_shift_ = robot.convention() == Convention::Classic ? 0 : 1;
#if MORO_VEC3_AVX2
  if (detail::use_avx2_lanes())
    chain_avx2(robot, q.data(), out.T_.data(), out.tool_);
  else
#endif
    chain_baseline(robot, q.data(), out.T_.data(), out.tool_);

  if (robot.has_tool()) {
    const Pose& last = out.T_[static_cast<size_t>(n)];
    out.tool_.R = last.R * robot.tool().linear();
    out.tool_.p = last.p + last.R * robot.tool().translation();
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
