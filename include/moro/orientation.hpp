// Orientation representations φ of a rotation R and the analytical Jacobian of the tool
// (docs/conventions.md, "Analytical Jacobians"): [ṗ; φ̇] = J_A q̇ with J_A = [I 0; 0 E(φ)⁻¹] J,
// where ω = E(φ) φ̇ (ω in world axes) and J is the geometric Jacobian (world axes, at the tool).
#pragma once

#include <Eigen/Core>
#include <string>

#include "moro/jacobian.hpp"

namespace moro {

enum class Orientation {
  Rpy,  // R = Rz(φ3) Ry(φ2) Rx(φ1), φ = (roll, pitch, yaw): URDF / ROS (fixed axes x, y, z)
  Zyz,  // R = Rz(φ1) Ry(φ2) Rz(φ3): Euler angles about z, then the new y, then the new z
  Exp,  // R = exp([φ]×): the rotation vector (axis times angle), ‖φ‖ in [0, π]
};

// "rpy", "zyz" or "exp". Throws std::invalid_argument "expected rpy, zyz or exp, got '...'".
Orientation parse_orientation(const std::string& text);
const char* orientation_name(Orientation o);

// Where E(φ) is taken as singular (no J_A): rpy |cos φ2| < tol, zyz |sin φ2| < tol, exp ‖φ‖
// within tol of 2πk, k >= 1 (never for the ‖φ‖ <= π that orientation_angles gives).
constexpr double kRepresentationTolerance = 1e-9;

// φ(R) for a rotation matrix R, such that orientation_matrix(φ) reproduces R to round-off, also
// at a representation singularity (one valid φ is picked there). Ranges: rpy φ1, φ3 in [-π, π],
// φ2 in [-π/2, π/2], and φ3 = 0 where cos φ2 = 0 (to round-off); zyz φ1, φ3 in [-π, π], φ2 in
// [0, π], and φ1 = 0 where sin φ2 = 0; exp ‖φ‖ in [0, π].
Eigen::Vector3d orientation_angles(const Eigen::Matrix3d& R, Orientation o);
// R(φ): the rotation the representation describes.
Eigen::Matrix3d orientation_matrix(const Eigen::Vector3d& phi, Orientation o);
// E(φ) with ω = E(φ) φ̇, ω in world axes. rpy: [Rz(φ3)Ry(φ2) e_x | Rz(φ3) e_y | e_z]; zyz:
// [e_z | Rz(φ1) e_y | Rz(φ1)Ry(φ2) e_z]; exp: the left Jacobian of SO(3),
// I + (1 - cos θ)/θ² [φ]× + (θ - sin θ)/θ³ [φ]×², θ = ‖φ‖ (series near 0).
Eigen::Matrix3d orientation_rate_matrix(const Eigen::Vector3d& phi, Orientation o);
// Whether E(φ) is singular within kRepresentationTolerance (see there).
bool representation_singular(const Eigen::Vector3d& phi, Orientation o);

struct AnalyticalJacobian {
  Eigen::Vector3d phi = Eigen::Vector3d::Zero();  // φ(R)
  // E(φ) singular: a representation singularity (a result, not an error, not an arm
  // singularity); J_A is then absent (6 x 0).
  bool representation_singular = false;
  Jacobian J_A;  // 6 x n: rows vx,vy,vz as J, then φ̇1, φ̇2, φ̇3 per joint rate
};

// From the geometric Jacobian J of the tool (6 x n, world axes, at the tool origin) and the
// tool's world rotation R. The second form reuses `out` (no allocation once sized).
AnalyticalJacobian analytical_jacobian(const Jacobian& J, const Eigen::Matrix3d& R, Orientation o);
void analytical_jacobian(const Jacobian& J, const Eigen::Matrix3d& R, Orientation o,
                         AnalyticalJacobian& out);

}  // namespace moro
