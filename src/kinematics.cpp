#include "moro/kinematics.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "sincos.hpp"
#include "sincos_lanes.hpp"
#include "vec3_lanes.hpp"

namespace moro {

namespace detail {
std::atomic<int> avx2_lanes_state{-1};

namespace {
bool cpu_has_avx2() {
#if MORO_VEC3_AVX2
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}
}  // namespace

bool ask_avx2_lanes() {
  int unknown = -1;
  // A test that turned the copies off before the first call keeps them off.
  avx2_lanes_state.compare_exchange_strong(unknown, cpu_has_avx2() ? 1 : 0,
                                           std::memory_order_relaxed);
  return avx2_lanes_state.load(std::memory_order_relaxed) > 0;
}

void set_avx2_lanes_for_testing(bool enabled) {
  avx2_lanes_state.store(enabled && cpu_has_avx2() ? 1 : 0, std::memory_order_relaxed);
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
using detail::ChainRow;

// cos/sin of theta_i and d_i of row r at joint value q, given sq = sin q and cq = cos q; has_d:
// d_i != 0. A theta offset goes in by the angle-addition formula so that an exact offset (say
// pi/2) stays exact at q = 0; a zero offset (the usual case) needs no addition.
MORO_LANES_INLINE void joint_values(const ChainRow& r, double q, double sq, double cq, double& ct,
                                    double& st, double& d, bool& has_d) {
  const DHTrig& t = r.trig;
  if (r.flags & ChainRow::kPrismatic) {
    ct = t.ct;
    st = t.st;
    d = q + r.d;
    has_d = d != 0;
    return;
  }
  if (r.flags & ChainRow::kOffset) {
    ct = cq * t.ct - sq * t.st;
    st = sq * t.ct + cq * t.st;
  } else {
    ct = cq;
    st = sq;
  }
  d = r.d;
  has_d = r.flags & ChainRow::kHasD;
}

// The pose of the frame being built, its rotation's columns and its origin in world axes, kept
// in registers from one joint to the next.
struct Columns {
  detail::Vec3 x, y, z, p;
};

// The 4-lane stores put lane 3 on R(0,1) and R(0,2), which the next store writes. (Wider stores
// spanning z and p measured slower: the Jacobian's loads of z and p then straddle two stores and
// cannot be forwarded from them.)
MORO_LANES_INLINE void store_pose(const Columns& f, Pose& T) {
  double* R = T.R.data();
  detail::store4(R, f.x);
  detail::store4(R + 3, f.y);
  detail::store3(R + 6, f.z);
  detail::store3(T.p.data(), f.p);
}

// R_i = R_{i-1} Rz(theta) Rx(alpha) and p_i = p_{i-1} + d z_{i-1} + a x_i, column by column
// (never a 4x4 product). Twists of 0 and +-pi/2 are exact in ChainRow (sa or ca is 0), so their
// branches drop only products with an exact 0 or 1: the same values, fewer flops.
MORO_LANES_INLINE void dh_step(const ChainRow& r, double ct, double st, double d, bool has_d,
                               Columns& f) {
  using detail::Vec3;
  const DHTrig& t = r.trig;
  const Vec3 x = ct * f.x + st * f.y;
  const Vec3 yr = ct * f.y - st * f.x;
  Vec3 y, z;
  if (r.flags & ChainRow::kTwistSin0) {
    y = t.ca * yr;
    z = t.ca * f.z;
  } else if (r.flags & ChainRow::kTwistCos0) {
    y = t.sa * f.z;
    z = -t.sa * yr;
  } else {
    y = t.ca * yr + t.sa * f.z;
    z = t.ca * f.z - t.sa * yr;
  }
  if (has_d) f.p += d * f.z;
  if (r.flags & ChainRow::kHasA) f.p += r.a * x;
  f.x = x;
  f.y = y;
  f.z = z;
}

// Modified (Craig) DH: R_i = R_{i-1} Rx(alpha) Rz(theta) and p_i = p_{i-1} + a x_{i-1} + d z_i,
// column by column, with the same exact-twist branches as dh_step.
MORO_LANES_INLINE void mdh_step(const ChainRow& r, double ct, double st, double d, bool has_d,
                                Columns& f) {
  using detail::Vec3;
  const DHTrig& t = r.trig;
  Vec3 y, z;  // y and z of Rx(alpha) applied to {i-1}
  if (r.flags & ChainRow::kTwistSin0) {
    y = t.ca * f.y;
    z = t.ca * f.z;
  } else if (r.flags & ChainRow::kTwistCos0) {
    y = t.sa * f.z;
    z = -t.sa * f.y;
  } else {
    y = t.ca * f.y + t.sa * f.z;
    z = t.ca * f.z - t.sa * f.y;
  }
  if (r.flags & ChainRow::kHasA) f.p += r.a * f.x;
  if (has_d) f.p += d * z;
  const Vec3 x = ct * f.x + st * y;
  f.y = ct * y - st * f.x;
  f.x = x;
  f.z = z;
}

// Frames {0}..{n} at q (the base, then one DH row at a time). The sines and cosines of a block of
// joint values first, side by side (they do not depend on the chain), then the serial frame
// updates. One convention branch per block, not per joint. kInlineLanes: the sines and cosines
// inlined, 4 lanes at a time (the AVX2 copy), else sincos_batch.
template <bool kInlineLanes>
MORO_LANES_INLINE void chain_body(const Robot& robot, const double* q, Pose* T, Pose& tool) {
  const int n = robot.dof();
  const ChainRow* rows = detail::chain_rows(robot);
  // The columns of the base transform, whose bottom row (0 0 0 1) fills lane 3.
  const double* base = robot.base().matrix().data();
  Columns f{detail::load4(base), detail::load4(base + 4), detail::load4(base + 8),
            detail::load4(base + 12)};
  store_pose(f, T[0]);
  constexpr int kBlock = 16;
  double sq[kBlock], cq[kBlock];
  double ct, st, d;
  bool has_d;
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
        joint_values(rows[i], q[i], sq[i - b], cq[i - b], ct, st, d, has_d);
        dh_step(rows[i], ct, st, d, has_d, f);
        store_pose(f, T[i + 1]);
      }
    } else {
      for (int i = b; i < b + m; ++i) {
        joint_values(rows[i], q[i], sq[i - b], cq[i - b], ct, st, d, has_d);
        mdh_step(rows[i], ct, st, d, has_d, f);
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
  const int n = robot.dof();
  if (q.size() != n) robot.check_configuration_size(q.size());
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
