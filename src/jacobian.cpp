#include "moro/jacobian.hpp"

#include <stdexcept>
#include <string>

#include "vec3_lanes.hpp"

namespace moro {

namespace {
void check_link(const Robot& robot, int k) {
  if (k < 1 || k > robot.dof())
    throw std::invalid_argument("expected a link in 1.." + std::to_string(robot.dof()) + ", got " +
                                std::to_string(k));
}

// Columns 1..k of the Jacobian of world point p moving with link k (joints 1..k move it, in
// both conventions), into J (6 x n, column-major); the rest are zero. Column i: z x (p - o), z
// for a revolute joint, z and 0 for a prismatic one (z, o: joint i's axis and a point on it).
MORO_LANES_INLINE void fill_body(const Robot& robot, const Frames& f, const double* p_world, int k,
                                 double* J) {
  using detail::Vec3;
  const int n = robot.dof();
  const detail::ChainRow* rows = detail::chain_rows(robot);
  const Vec3 p = detail::load3(p_world);
  const Pose* frames = &f.joint_frame(1);  // joint i + 1's frame is frames[i]
  for (int i = 0; i < k; ++i) {
    const Vec3 z = detail::load3(frames[i].R.data() + 6);
    const Vec3 o = detail::load3(frames[i].p.data());
    double* col = J + 6 * i;
    // A 4-lane store spills one lane into the next value, which a later store writes; the last
    // column of J has no next value.
    const bool last = i + 1 == n;
    if (!(rows[i].flags & detail::ChainRow::kPrismatic)) {
      detail::store4(col, detail::cross(z, p - o));
      if (last)
        detail::store3(col + 3, z);
      else
        detail::store4(col + 3, z);
    } else {
      detail::store4(col, z);
      col[3] = col[4] = col[5] = 0.0;
    }
  }
}

void fill_baseline(const Robot& robot, const Frames& f, const double* p, int k, double* J) {
  fill_body(robot, f, p, k, J);
}

#if MORO_VEC3_AVX2
__attribute__((target("avx2"))) void fill_avx2(const Robot& robot, const Frames& f, const double* p,
                                               int k, double* J) {
  fill_body(robot, f, p, k, J);
}
#endif

void fill_columns(const Robot& robot, const Frames& f, const Eigen::Vector3d& p, int k,
                  Jacobian& J) {
  const int n = robot.dof();
  if (J.cols() != n) J.resize(6, n);
#if MORO_VEC3_AVX2
  if (detail::use_avx2_lanes())
    fill_avx2(robot, f, p.data(), k, J.data());
  else
#endif
    fill_baseline(robot, f, p.data(), k, J.data());
  if (k < n) J.rightCols(n - k).setZero();
}
}  // namespace

Eigen::Vector3d point_position(const Frames& frames, const Eigen::Vector3d& point_k, int k) {
  const Pose& T = frames.T_wi(k);
  return T.p + T.R * point_k;
}

void jacobian(const Robot& robot, const Frames& frames, Jacobian& J) {
  fill_columns(robot, frames, frames.T_tool().p, robot.dof(), J);
}

Jacobian jacobian(const Robot& robot, const Frames& frames) {
  Jacobian J(6, robot.dof());
  jacobian(robot, frames, J);
  return J;
}

void J_point(const Robot& robot, const Frames& frames, const Eigen::Vector3d& point_k, int k,
             Jacobian& J) {
  check_link(robot, k);
  fill_columns(robot, frames, point_position(frames, point_k, k), k, J);
}

Jacobian J_point(const Robot& robot, const Frames& frames, const Eigen::Vector3d& point_k, int k) {
  Jacobian J(6, robot.dof());
  J_point(robot, frames, point_k, k, J);
  return J;
}

Target Target::com_of(const Robot& robot, int k) {
  check_link(robot, k);
  const auto& com = robot.joint(k).com;
  if (!com)
    throw std::invalid_argument("expected a centre of mass (com) for link " + std::to_string(k) +
                                " in the robot file, got none");
  return on_link(k, *com);
}

Jacobian J_cm(const Robot& robot, const Frames& frames, int k) {
  const Target t = Target::com_of(robot, k);
  return J_point(robot, frames, t.point, k);
}

Eigen::Matrix<double, 3, Eigen::Dynamic> Jv_cm(const Robot& robot, const Frames& frames, int k) {
  return J_cm(robot, frames, k).topRows<3>();
}

Eigen::Matrix<double, 3, Eigen::Dynamic> Jw_cm(const Robot& robot, const Frames& frames, int k) {
  return J_cm(robot, frames, k).bottomRows<3>();
}

void jacobian(const Robot& robot, const Frames& frames, const Target& target, Jacobian& J) {
  if (target.is_tool)
    jacobian(robot, frames, J);
  else
    J_point(robot, frames, target.point, target.link, J);
}

Eigen::Vector3d target_position(const Frames& frames, const Target& target) {
  return target.is_tool ? Eigen::Vector3d(frames.T_tool().p)
                        : point_position(frames, target.point, target.link);
}

}  // namespace moro
