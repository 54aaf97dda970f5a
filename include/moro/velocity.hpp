// Velocity kinematics of a task: the task velocity J qd of a joint velocity, and joint
// velocities for a desired task velocity (thresholded pseudo-inverse or damped least squares).
// Task Jacobians are m x n as in analysis.hpp; velocities are in world axes (length/s, rad/s).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace moro {

// The task velocity Jt * qd: m values, in task row order. qd: n joint rates.
// Throws std::invalid_argument "expected n joint rates, got k".
Eigen::VectorXd task_velocity(const Eigen::MatrixXd& Jt, const Eigen::VectorXd& qd);

// Bounds lo <= qd <= hi of the joint rates (n each, lo <= hi).
struct RateLimits {
  Eigen::VectorXd lo, hi;
};

struct VelocityIkOptions {
  // Damped least squares with this lambda > 0 (gains sigma/(sigma^2 + lambda^2) for every
  // sigma); none: pseudo-inverse keeping the sigmas that count towards the rank.
  std::optional<double> damping;
  // Singular-value threshold of the pseudo-inverse (the rank tolerance); none: the default
  // max(m,n)*eps*sigma_max of analyse_rank.
  std::optional<double> sv_tol;
  int rank_max = -1;  // caps the rank as in analyse_rank; < 0: min(m, n)
  // A rank decided elsewhere (e.g. by a task analysis shared with other commands): the
  // pseudo-inverse keeps the first `rank` sigmas (those > 0) instead of counting sigma > sv_tol
  // capped at rank_max, and VelocityIk::rank reports it. Must be in 0..min(m, n).
  std::optional<int> rank;
  std::optional<RateLimits> limits;  // applied by clipping, after the solve
  double residual_tol = 1e-9;        // within_tol: ||Jt qd - v||_2 <= residual_tol
};

struct VelocityIk {
  Eigen::VectorXd qd;        // n joint rates
  Eigen::VectorXd achieved;  // Jt * qd, m values
  double residual = 0;       // ||achieved - v||_2
  bool within_tol = false;   // residual <= residual_tol
  int rank = 0;              // rank of Jt (as analyse_rank counts it), or options.rank if given
  double tolerance = 0;      // the singular-value threshold (sv_tol or the default) of the count
  std::vector<int> clipped;  // joints (1-based) whose rate was clipped to a limit
};

// Joint velocity for the desired task velocity v (m values). Without damping and limits it is
// the minimum-norm least-squares solution Jt^+ v. Throws std::invalid_argument on size mismatch,
// damping <= 0 (or not finite), a rank outside 0..min(m, n) or limits with lo > hi.
// For finite Jt and v the results are finite wherever the exact ones are representable: no
// intermediate (gains, U^T v, Jt qd, the residual's norm) overflows or underflows to NaN.
VelocityIk velocity_ik(const Eigen::MatrixXd& Jt, const Eigen::VectorXd& v,
                       const VelocityIkOptions& options);

}  // namespace moro
