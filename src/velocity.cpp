#include "moro/velocity.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>
#include <string>

#include "moro/analysis.hpp"

namespace moro {

namespace {
void check_size(Eigen::Index got, Eigen::Index want, const char* what) {
  if (got != want)
    throw std::invalid_argument("expected " + std::to_string(want) + " " + what + ", got " +
                                std::to_string(got));
}
}  // namespace

Eigen::VectorXd task_velocity(const Eigen::MatrixXd& Jt, const Eigen::VectorXd& qd) {
  check_size(qd.size(), Jt.cols(), "joint rates");
  return Jt * qd;
}

VelocityIk velocity_ik(const Eigen::MatrixXd& Jt, const Eigen::VectorXd& v,
                       const VelocityIkOptions& options) {
  const int m = static_cast<int>(Jt.rows()), n = static_cast<int>(Jt.cols());
  check_size(v.size(), m, "task velocity values");
  if (options.damping && !(*options.damping > 0 && std::isfinite(*options.damping)))
    throw std::invalid_argument("expected a damping lambda > 0, got " +
                                std::to_string(*options.damping));
  if (options.limits) {
    check_size(options.limits->lo.size(), n, "lower joint-rate limits");
    check_size(options.limits->hi.size(), n, "upper joint-rate limits");
    for (int i = 0; i < n; ++i)
      if (!(options.limits->lo(i) <= options.limits->hi(i)))
        throw std::invalid_argument(
            "expected joint-rate limits lo <= hi, got " + std::to_string(options.limits->lo(i)) +
            " > " + std::to_string(options.limits->hi(i)) + " for q" + std::to_string(i + 1));
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jt, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const int rank_max = options.rank_max < 0 ? std::min(m, n) : options.rank_max;
  const RankInfo info = analyse_rank(sigma, m, n, options.sv_tol, rank_max);

  VelocityIk out;
  out.rank = info.rank;
  out.tolerance = info.tolerance;
  // qd = V g(Sigma) U^T v, g = 1/sigma on the rank (pseudo-inverse) or sigma/(sigma^2+lambda^2).
  Eigen::VectorXd w = svd.matrixU().transpose() * v;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) {
    const double s = sigma(i);
    if (options.damping)
      w(i) *= s / (s * s + *options.damping * *options.damping);
    else
      w(i) = i < info.rank ? w(i) / s : 0.0;
  }
  out.qd = svd.matrixV() * w;
  if (options.limits) {
    for (int i = 0; i < n; ++i) {
      const double c = std::min(std::max(out.qd(i), options.limits->lo(i)), options.limits->hi(i));
      if (c != out.qd(i)) out.clipped.push_back(i + 1);
      out.qd(i) = c;
    }
  }
  out.achieved = Jt * out.qd;
  out.residual = (out.achieved - v).norm();
  out.within_tol = out.residual <= options.residual_tol;
  return out;
}

}  // namespace moro
