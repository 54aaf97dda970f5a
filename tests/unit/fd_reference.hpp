// An independent reference for the forward pass (a plain product of 4x4 DH matrices, built from
// elementary rotations and translations) and central finite differences over it.
#pragma once

#include <Eigen/Geometry>
#include <functional>

#include "moro/robot.hpp"

namespace moro::test {

inline Eigen::Matrix4d Rz(double t) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return M;
}
inline Eigen::Matrix4d Rx(double t) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = Eigen::AngleAxisd(t, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return M;
}
inline Eigen::Matrix4d Tz(double d) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M(2, 3) = d;
  return M;
}
inline Eigen::Matrix4d Tx(double a) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M(0, 3) = a;
  return M;
}

// DH transform of row i (1-based): A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
inline Eigen::Matrix4d reference_A(const Robot& robot, int i, double q_i) {
  const DHJoint& j = robot.joint(i);
  const bool rev = j.type == JointType::Revolute;
  return Rz(rev ? q_i + j.theta : j.theta) * Tz(rev ? j.d : q_i + j.d) * Tx(j.a) * Rx(j.alpha);
}

// World pose of frame {k} (k = 0..n): base * A_1 ... A_k.
inline Eigen::Matrix4d reference_T_wk(const Robot& robot, const Eigen::VectorXd& q, int k) {
  Eigen::Matrix4d T = robot.base().matrix();
  for (int i = 1; i <= k; ++i) T = T * reference_A(robot, i, q(i - 1));
  return T;
}

// World pose of the tool: base * T_0^n * tool.
inline Eigen::Matrix4d reference_T_tool(const Robot& robot, const Eigen::VectorXd& q) {
  return reference_T_wk(robot, q, robot.dof()) * robot.tool().matrix();
}

inline Eigen::Vector3d vee(const Eigen::Matrix3d& S) {
  return Eigen::Vector3d(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1)) / 2;
}

// 6 x n Jacobian by central differences of a pose function: rows 0..2 d p/dq_i, rows 3..5
// vee(dR/dq_i R^T), all in world axes.
inline Eigen::Matrix<double, 6, Eigen::Dynamic> fd_jacobian(
    const std::function<Eigen::Matrix4d(const Eigen::VectorXd&)>& pose, const Eigen::VectorXd& q,
    double h = 1e-6) {
  const Eigen::Index n = q.size();
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
  const Eigen::Matrix3d R = pose(q).topLeftCorner<3, 3>();
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp(i) += h;
    qm(i) -= h;
    const Eigen::Matrix4d Tp = pose(qp), Tm = pose(qm);
    J.col(i).head<3>() = (Tp.topRightCorner<3, 1>() - Tm.topRightCorner<3, 1>()) / (2 * h);
    const Eigen::Matrix3d dR = (Tp.topLeftCorner<3, 3>() - Tm.topLeftCorner<3, 3>()) / (2 * h);
    J.col(i).tail<3>() = vee(dR * R.transpose());
  }
  return J;
}

// A length scale of the robot at q: errors of lengths are judged relative to it.
inline double length_scale(const Robot& robot, const Eigen::VectorXd& q) {
  double s = 1 + robot.base().translation().norm() + robot.tool().translation().norm();
  for (int i = 1; i <= robot.dof(); ++i) {
    const DHJoint& j = robot.joint(i);
    s += std::abs(j.a) + std::abs(j.d) + (robot.is_revolute(i) ? 0.0 : std::abs(q(i - 1)));
  }
  return s;
}

}  // namespace moro::test
