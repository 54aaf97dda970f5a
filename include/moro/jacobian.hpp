// Geometric Jacobians read from one forward pass (see docs/conventions.md).
#pragma once

#include <Eigen/Core>

#include "moro/kinematics.hpp"
#include "moro/robot.hpp"

namespace moro {

// 6 x n geometric Jacobian: rows vx,vy,vz,wx,wy,wz in world axes; column i belongs to joint i.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// Jacobian of the tool origin (base*T_0^n*tool): v at the tool origin, w of link n; 6 x n.
void jacobian(const Robot& robot, const Frames& frames, Jacobian& J);
Jacobian jacobian(const Robot& robot, const Frames& frames);

// Jacobian of a point fixed to link k (1..n), given by its coordinates in frame {k}: v of that
// point, w of link k, world axes; columns of joints after k are zero. 6 x n.
// Throws std::invalid_argument "expected a link in 1..n, got k".
void J_point(const Robot& robot, const Frames& frames, const Eigen::Vector3d& point_k, int k,
             Jacobian& J);
Jacobian J_point(const Robot& robot, const Frames& frames, const Eigen::Vector3d& point_k, int k);

// World position of the point with coordinates point_k in frame {k}, k = 0..n.
Eigen::Vector3d point_position(const Frames& frames, const Eigen::Vector3d& point_k, int k);

// Centre-of-mass Jacobians of link k (1..n): J_cm is 6 x n, Jv_cm its linear and Jw_cm its
// angular 3 x n block. Throw std::invalid_argument if link k has no `com` in the model.
Jacobian J_cm(const Robot& robot, const Frames& frames, int k);
Eigen::Matrix<double, 3, Eigen::Dynamic> Jv_cm(const Robot& robot, const Frames& frames, int k);
Eigen::Matrix<double, 3, Eigen::Dynamic> Jw_cm(const Robot& robot, const Frames& frames, int k);

// What a Jacobian is taken of: the tool origin, or a point fixed to link k (1..n) with
// coordinates `point` in {k} (a centre of mass is a point too). Used by the analysis commands.
struct Target {
  bool is_tool = true;
  int link = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();

  static Target tool() { return {}; }
  static Target on_link(int k, const Eigen::Vector3d& p) { return {false, k, p}; }
  // Throws std::invalid_argument if k is out of range or link k has no com.
  static Target com_of(const Robot& robot, int k);
};

// Jacobian of the target (tool origin or point): 6 x n, world axes.
void jacobian(const Robot& robot, const Frames& frames, const Target& target, Jacobian& J);
// World position of the target.
Eigen::Vector3d target_position(const Frames& frames, const Target& target);

}  // namespace moro
