// The frame a Jacobian is expressed in (docs/conventions.md): world axes at the target point
// (moro-cli's default), the target's own axes, or the spatial form referred to the world origin.
#pragma once

#include <Eigen/Core>
#include <string>

#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "moro/robot.hpp"

namespace moro {

enum class JacobianFrame {
  World,    // world axes, reference point the target: RTB jacob0, Pinocchio LOCAL_WORLD_ALIGNED
  Local,    // axes of the frame the target is fixed to, same point: RTB jacobe, Pinocchio LOCAL
  Spatial,  // world axes, reference point the world origin, v_s = v - w x p: Pinocchio WORLD
};

// "world", "local" or "spatial". Throws std::invalid_argument "expected world, local or
// spatial, got '...'".
JacobianFrame parse_frame(const std::string& text);
const char* frame_name(JacobianFrame frame);

// Rotation (columns: the axes in world coordinates) of the frame the target is fixed to: the
// tool frame for the tool, frame {k} for a point on link k.
Eigen::Matrix3d target_rotation(const Frames& frames, const Target& target);

// Re-expresses J (6 x n, world axes, reference point p, the target's world position) in
// `frame`: Local [R^T 0; 0 R^T] J, Spatial v_s = v + p x w (w unchanged). R: target_rotation.
void change_frame(JacobianFrame frame, const Eigen::Matrix3d& R, const Eigen::Vector3d& p,
                  Jacobian& J);

// The target's Jacobian in `frame` (6 x n): jacobian(robot, frames, target, J), then change_frame.
void jacobian(const Robot& robot, const Frames& frames, const Target& target, JacobianFrame frame,
              Jacobian& J);

}  // namespace moro
