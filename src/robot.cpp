#include "moro/robot.hpp"

#include <cmath>
#include <stdexcept>

#include "moro/number_text.hpp"

namespace moro {

namespace {
constexpr double kRigidTol = 1e-9;
constexpr const char* kRigidTolText = "1e-9";  // as the docs write it (to_chars says 1e-09)

std::string joint_label(size_t row) {
  return "joint " + std::to_string(row + 1);
}

constexpr double kMaxMagnitude = kMaxModelMagnitude;

void check_finite(double v, size_t row, const char* field) {
  if (!std::isfinite(v) || std::abs(v) > kMaxMagnitude)
    throw std::invalid_argument(joint_label(row) + " " + field +
                                ": expected a finite number of magnitude <= " +
                                kMaxModelMagnitudeText + ", got " + number_text(v));
}
}  // namespace

void exact_sincos(double x, double& s, double& c) {
  const double quarter = x / (M_PI / 2);
  const double k = std::round(quarter);
  if (std::abs(x - k * (M_PI / 2)) < 1e-12 && std::abs(k) < 1e6) {
    const long m = static_cast<long>(k) % 4;
    const long r = m < 0 ? m + 4 : m;
    static constexpr double kS[4] = {0, 1, 0, -1};
    static constexpr double kC[4] = {1, 0, -1, 0};
    s = kS[r];
    c = kC[r];
    return;
  }
  s = std::sin(x);
  c = std::cos(x);
}

void check_rigid(const Eigen::Matrix4d& T, const std::string& what) {
  if (!T.allFinite())
    throw std::invalid_argument(what + ": expected finite entries, got NaN or inf");
  const Eigen::RowVector4d last = T.row(3);
  if (last != Eigen::RowVector4d(0, 0, 0, 1))
    throw std::invalid_argument(what + ": expected last row [0, 0, 0, 1], got [" +
                                number_text(last(0)) + ", " + number_text(last(1)) + ", " +
                                number_text(last(2)) + ", " + number_text(last(3)) + "]");
  const double far = T.topRightCorner<3, 1>().cwiseAbs().maxCoeff();
  if (far > kMaxMagnitude)
    throw std::invalid_argument(what + ": expected a translation of magnitude <= " +
                                kMaxModelMagnitudeText + ", got " + number_text(far));
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const double err = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (err > kRigidTol)
    throw std::invalid_argument(
        what +
        ": expected an orthonormal rotation, got one with |R^T R - I| = " + number_text(err) +
        " > " + kRigidTolText + " (write entries such as sqrt(2)/2 in full, or use {xyz, rpy})");
  const double det = R.determinant();
  if (det < 0)
    throw std::invalid_argument(what + ": expected a rotation with determinant +1, got " +
                                number_text(det) + " (a reflection)");
}

Robot::Robot(std::vector<DHJoint> joints, std::string name, const Eigen::Isometry3d& base,
             const Eigen::Isometry3d& tool, Convention convention)
    : joints_(std::move(joints)),
      name_(std::move(name)),
      base_(base),
      tool_(tool),
      convention_(convention) {
  if (joints_.empty()) throw std::invalid_argument("expected at least one joint, got none");
  check_rigid(base_.matrix(), "base");
  check_rigid(tool_.matrix(), "tool");
  has_base_ = base_.matrix() != Eigen::Matrix4d::Identity();
  has_tool_ = tool_.matrix() != Eigen::Matrix4d::Identity();
  chain_.reserve(joints_.size());
  for (size_t i = 0; i < joints_.size(); ++i) {
    const DHJoint& j = joints_[i];
    check_finite(j.a, i, "a");
    check_finite(j.alpha, i, "alpha");
    check_finite(j.d, i, "d");
    check_finite(j.theta, i, "theta");
    if (j.limits) {
      check_finite(j.limits->lo, i, "limits");
      check_finite(j.limits->hi, i, "limits");
      if (j.limits->lo > j.limits->hi)
        throw std::invalid_argument(joint_label(i) + " limits: expected min <= max, got [" +
                                    number_text(j.limits->lo) + ", " + number_text(j.limits->hi) +
                                    "]");
    }
    if (j.com)
      for (Eigen::Index k = 0; k < 3; ++k) check_finite((*j.com)(k), i, "com");
    Trig t{};
    exact_sincos(j.alpha, t.sa, t.ca);
    exact_sincos(j.theta, t.st, t.ct);
    using detail::ChainRow;
    unsigned flags = 0;
    if (j.type == JointType::Prismatic) flags |= ChainRow::kPrismatic;
    if (j.type == JointType::Revolute && !(t.st == 0 && t.ct == 1)) flags |= ChainRow::kOffset;
    if (t.sa == 0)
      flags |= ChainRow::kTwistSin0;
    else if (t.ca == 0)
      flags |= ChainRow::kTwistCos0;
    if (j.a != 0) flags |= ChainRow::kHasA;
    if (j.type == JointType::Revolute && j.d != 0) flags |= ChainRow::kHasD;
    chain_.push_back(ChainRow{t, j.a, j.d, flags});
  }
}

const DHJoint& Robot::joint(int i) const {
  if (i < 1 || i > dof())
    throw std::out_of_range("expected a joint number in 1.." + std::to_string(dof()) + ", got " +
                            std::to_string(i));
  return joints_[static_cast<size_t>(i - 1)];
}

void Robot::check_configuration_size(Eigen::Index size) const {
  if (size != dof())
    throw std::invalid_argument("expected " + std::to_string(dof()) + " joint values, got " +
                                std::to_string(size));
}

}  // namespace moro
