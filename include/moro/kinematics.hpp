// The forward pass: every frame pose of one configuration, computed once, read by all quantities.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "moro/robot.hpp"

namespace moro {

// Rotation and origin of one frame in world axes (the world is {0} when the robot has no base).
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Isometry3d isometry() const;
  Eigen::Matrix4d matrix() const;
};

// Workspace of a forward pass for an n-joint robot: world poses of frames {0}..{n} and of the
// tool. Allocate once, refill with forward() for each configuration (no allocation there).
class Frames {
 public:
  explicit Frames(int dof = 0) : T_(static_cast<size_t>(dof) + 1) {}
  int dof() const { return static_cast<int>(T_.size()) - 1; }

  // World pose of frame {i}, i = 0..n: base * T_0^i.
  const Pose& T_wi(int i) const { return T_[static_cast<size_t>(i)]; }
  // Axis z of frame {i} in world axes, i = 0..n (a frame axis: see joint_axis for joints).
  Eigen::Vector3d z(int i) const { return T_wi(i).R.col(2); }
  // Origin of frame {i} in the world, i = 0..n (length unit of the robot file).
  const Eigen::Vector3d& r_o(int i) const { return T_wi(i).p; }
  // Unit direction of joint i's axis (i = 1..n) in world axes: z_{i-1} (classic) or z_i
  // (modified DH). A revolute joint turns about it, a prismatic one slides along it.
  Eigen::Vector3d joint_axis(int i) const { return z(i - 1 + axis_shift_); }
  // A point of joint i's axis (i = 1..n) in the world: o_{i-1} (classic) or o_i (modified).
  const Eigen::Vector3d& joint_origin(int i) const { return r_o(i - 1 + axis_shift_); }
  // World pose of the frame whose z axis is joint i's axis and whose origin lies on it
  // (i = 1..n): {i-1} (classic) or {i} (modified DH).
  const Pose& joint_frame(int i) const { return T_wi(i - 1 + axis_shift_); }
  // World pose of the tool frame: base * T_0^n * tool.
  const Pose& T_tool() const { return tool_; }

 private:
  friend void forward(const Robot&, const Eigen::Ref<const Eigen::VectorXd>&, Frames&);
  std::vector<Pose> T_;
  Pose tool_;
  int axis_shift_ = 0;  // frame index of joint i's axis minus (i - 1): 0 classic, 1 modified
};

// One forward pass at configuration q (n values: rad for revolute, length for prismatic joints).
// Fills every world frame pose and the tool pose; resizes `out` if needed. Throws
// std::invalid_argument if q has the wrong size.
void forward(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q, Frames& out);
Frames forward(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q);

// DH transform A_i of row i (1-based) at joint value q_i, taking {i-1} to {i} in the robot's
// convention, as docs/theory.md writes it.
Eigen::Matrix4d dh_transform(const Robot& robot, int i, double q_i);

}  // namespace moro
