#include "moro/orientation.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace moro {

namespace {

// Below this, the axis entries that fix the first angle are round-off: the angle is set to 0.
constexpr double kSnap = 4 * std::numeric_limits<double>::epsilon();
// Below this angle the exp coefficients use their Taylor series (truncation below 1e-17).
constexpr double kSeries = 1e-2;

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

}  // namespace

Orientation parse_orientation(const std::string& text) {
  if (text == "rpy") return Orientation::Rpy;
  if (text == "zyz") return Orientation::Zyz;
  if (text == "exp") return Orientation::Exp;
  throw std::invalid_argument("expected rpy, zyz or exp, got '" + text.substr(0, 40) + "'");
}

const char* orientation_name(Orientation o) {
  switch (o) {
    case Orientation::Zyz:
      return "zyz";
    case Orientation::Exp:
      return "exp";
    case Orientation::Rpy:
      break;
  }
  return "rpy";
}

namespace {

// φ(R) and, where E(φ) is regular, E(φ)⁻¹ from the sines and cosines the extraction already has
// (sin and cos of an atan2 are its arguments over their norm): one pass, three atan2s.
// Returns whether E(φ) is singular (then Einv is not set).
bool angles_and_rate_inverse(const Eigen::Matrix3d& R, Orientation o, Eigen::Vector3d& phi,
                             Eigen::Matrix3d* Einv) {
  switch (o) {
    case Orientation::Rpy: {
      // R = Rz(y) Ry(p) Rx(r): column 0 is (cy cp, sy cp, -sp). Yaw from it (0 where cp is
      // round-off), then roll from Rz(-y) R = Ry(p) Rx(r), whose row 1 is (0, cr, -sr): R(φ)
      // reproduces R whatever yaw round-off picked.
      const double h = std::sqrt(R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0));
      const bool snap = !(h > kSnap);
      const double cy = snap ? 1.0 : R(0, 0) / h, sy = snap ? 0.0 : R(1, 0) / h;
      const double m11 = -sy * R(0, 1) + cy * R(1, 1), m12 = -sy * R(0, 2) + cy * R(1, 2);
      phi << std::atan2(-m12, m11), std::atan2(-R(2, 0), h),
          snap ? 0.0 : std::atan2(R(1, 0), R(0, 0));
      const double r = std::sqrt(h * h + R(2, 0) * R(2, 0));
      const double cp = h / r, sp = -R(2, 0) / r;
      if (cp < kRepresentationTolerance) return true;
      if (Einv) *Einv << cy / cp, sy / cp, 0, -sy, cy, 0, cy * sp / cp, sy * sp / cp, 1;
      return false;
    }
    case Orientation::Zyz: {
      // R = Rz(a) Ry(b) Rz(c): column 2 is (ca sb, sa sb, cb). a from it (0 where sb is
      // round-off), then c from Rz(-a) R = Ry(b) Rz(c), whose row 1 is (sc, cc, 0).
      const double h = std::sqrt(R(0, 2) * R(0, 2) + R(1, 2) * R(1, 2));
      const bool snap = !(h > kSnap);
      const double ca = snap ? 1.0 : R(0, 2) / h, sa = snap ? 0.0 : R(1, 2) / h;
      const double m10 = -sa * R(0, 0) + ca * R(1, 0), m11 = -sa * R(0, 1) + ca * R(1, 1);
      phi << (snap ? 0.0 : std::atan2(R(1, 2), R(0, 2))), std::atan2(h, R(2, 2)),
          std::atan2(m10, m11);
      const double r = std::sqrt(h * h + R(2, 2) * R(2, 2));
      const double sb = h / r, cb = R(2, 2) / r;
      if (sb < kRepresentationTolerance) return true;
      if (Einv) *Einv << -cb * ca / sb, -cb * sa / sb, 1, -sa, ca, 0, ca / sb, sa / sb, 0;
      return false;
    }
    case Orientation::Exp:
      break;
  }
  // Through the unit quaternion (Eigen's branch on the largest diagonal term: accurate near 0 and
  // near π), w >= 0, θ = 2 atan2(|v|, w) in [0, π]; φ = θ v/|v| has no cancellation near 0.
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();  // sin(θ/2); q.w() = cos(θ/2)
  const double t = s == 0 ? 0.0 : 2 * std::atan2(s, q.w());
  phi = s == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d((t / s) * v);
  // ‖φ‖ <= π: never within the tolerance of 2πk, k >= 1.
  if (Einv) {
    // J_l⁻¹ = I - [φ]×/2 + (1 - (θ/2) cot(θ/2))/θ² [φ]×², cot(θ/2) = w/s.
    const double t2 = t * t;
    const double c =
        t < kSeries ? 1.0 / 12 + t2 / 720 + t2 * t2 / 30240 : (1 - (t / 2) * q.w() / s) / t2;
    const Eigen::Matrix3d S = skew(phi);
    *Einv = Eigen::Matrix3d::Identity() - 0.5 * S + c * S * S;
  }
  return false;
}

}  // namespace

Eigen::Vector3d orientation_angles(const Eigen::Matrix3d& R, Orientation o) {
  Eigen::Vector3d phi;
  angles_and_rate_inverse(R, o, phi, nullptr);
  return phi;
}

Eigen::Matrix3d orientation_matrix(const Eigen::Vector3d& phi, Orientation o) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  switch (o) {
    case Orientation::Rpy:
      return (AngleAxisd(phi(2), Vector3d::UnitZ()) * AngleAxisd(phi(1), Vector3d::UnitY()) *
              AngleAxisd(phi(0), Vector3d::UnitX()))
          .toRotationMatrix();
    case Orientation::Zyz:
      return (AngleAxisd(phi(0), Vector3d::UnitZ()) * AngleAxisd(phi(1), Vector3d::UnitY()) *
              AngleAxisd(phi(2), Vector3d::UnitZ()))
          .toRotationMatrix();
    case Orientation::Exp:
      break;
  }
  const double t = phi.norm();
  if (t == 0) return Eigen::Matrix3d::Identity();
  return AngleAxisd(t, phi / t).toRotationMatrix();
}

Eigen::Matrix3d orientation_rate_matrix(const Eigen::Vector3d& phi, Orientation o) {
  Eigen::Matrix3d E;
  switch (o) {
    case Orientation::Rpy: {
      const double sp = std::sin(phi(1)), cp = std::cos(phi(1));
      const double sy = std::sin(phi(2)), cy = std::cos(phi(2));
      E << cy * cp, -sy, 0, sy * cp, cy, 0, -sp, 0, 1;
      return E;
    }
    case Orientation::Zyz: {
      const double sa = std::sin(phi(0)), ca = std::cos(phi(0));
      const double sb = std::sin(phi(1)), cb = std::cos(phi(1));
      E << 0, -sa, ca * sb, 0, ca, sa * sb, 1, 0, cb;
      return E;
    }
    case Orientation::Exp:
      break;
  }
  const double t = phi.norm(), t2 = t * t;
  double a, b;  // (1 - cos θ)/θ², (θ - sin θ)/θ³
  if (t < kSeries) {
    a = 0.5 - t2 / 24 + t2 * t2 / 720;
    b = 1.0 / 6 - t2 / 120 + t2 * t2 / 5040;
  } else {
    const double s = std::sin(t / 2);
    a = 2 * s * s / t2;
    b = (t - std::sin(t)) / (t2 * t);
  }
  const Eigen::Matrix3d S = skew(phi);
  return Eigen::Matrix3d::Identity() + a * S + b * S * S;
}

bool representation_singular(const Eigen::Vector3d& phi, Orientation o) {
  switch (o) {
    case Orientation::Rpy:
      return std::abs(std::cos(phi(1))) < kRepresentationTolerance;
    case Orientation::Zyz:
      return std::abs(std::sin(phi(1))) < kRepresentationTolerance;
    case Orientation::Exp:
      break;
  }
  const double t = phi.norm(), k = std::round(t / (2 * M_PI));
  return k >= 1 && std::abs(t - 2 * M_PI * k) < kRepresentationTolerance;
}

void analytical_jacobian(const Jacobian& J, const Eigen::Matrix3d& R, Orientation o,
                         AnalyticalJacobian& out) {
  Eigen::Matrix3d Einv;
  out.representation_singular = angles_and_rate_inverse(R, o, out.phi, &Einv);
  if (out.representation_singular) {
    out.J_A.resize(6, 0);
    return;
  }
  out.J_A.resize(6, J.cols());
  out.J_A.topRows<3>() = J.topRows<3>();
  out.J_A.bottomRows<3>().noalias() = Einv * J.bottomRows<3>();
}

AnalyticalJacobian analytical_jacobian(const Jacobian& J, const Eigen::Matrix3d& R, Orientation o) {
  AnalyticalJacobian out;
  analytical_jacobian(J, R, o, out);
  return out;
}

}  // namespace moro
