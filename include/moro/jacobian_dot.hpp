// The time derivative of a target's Jacobian at (q, qd), Jdot = dJ/dt = sum_j dJ/dq_j qd_j, read
// from one forward pass by the analytic recursion (no finite differences).
#pragma once

#include <Eigen/Core>

#include "moro/frames.hpp"
#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "moro/robot.hpp"

namespace moro {

// Jdot (6 x n) of the target's Jacobian in `frame` (frames.hpp), columns after the target's link
// zero. qd: n joint rates (rad/s revolute, length/s prismatic). With w the angular velocity of
// frame {i-1} (sum of z_{j-1} qd_j over revolute j < i), z' = w x z_{i-1}, p the target, o_{i-1}
// the origin of frame {i-1}: revolute column i [z' x (p - o) + z x (p' - o'); z'], prismatic
// [z'; 0] (World). Local: [R^T 0; 0 R^T] (Jdot - [w_t]x J, per 3-row block), w_t the angular
// velocity of the target's frame, R its rotation. Spatial: linear rows Jdot_v + p' x J_w + p x
// Jdot_w, angular Jdot_w. Resizes Jdot if needed, allocates nothing else. Throws
// std::invalid_argument for qd of the wrong size or a target link outside 1..n.
void jacobian_dot(const Robot& robot, const Frames& frames, const Eigen::VectorXd& qd,
                  const Target& target, JacobianFrame frame, Jacobian& Jdot);
Jacobian jacobian_dot(const Robot& robot, const Frames& frames, const Eigen::VectorXd& qd,
                      const Target& target, JacobianFrame frame);

// The bias acceleration Jdot qd of xdd = J qdd + Jdot qd (6 values, rows vx..wz in the frame of
// Jdot): the derivative of [v; w] = J qd along the motion when qdd = 0.
Eigen::Matrix<double, 6, 1> jacobian_dot_qd(const Jacobian& Jdot, const Eigen::VectorXd& qd);

}  // namespace moro
