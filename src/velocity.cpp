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

// The binary exponent of the largest |entry| (as std::ilogb); 0 for all-zero or non-finite
// input, which is then left unscaled.
int exponent_of_max(const Eigen::Ref<const Eigen::MatrixXd>& a) {
  if (a.size() == 0 || !a.allFinite()) return 0;
  const double mx = a.cwiseAbs().maxCoeff();
  return mx > 0 ? std::ilogb(mx) : 0;
}

// a * 2^e, entry by entry (exact unless an entry leaves the normal range).
Eigen::MatrixXd scale(const Eigen::Ref<const Eigen::MatrixXd>& a, int e) {
  return a.unaryExpr([e](double t) { return std::scalbn(t, e); });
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
  if (options.rank && !(*options.rank >= 0 && *options.rank <= std::min(m, n)))
    throw std::invalid_argument("expected a rank in 0.." + std::to_string(std::min(m, n)) +
                                ", got " + std::to_string(*options.rank));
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
  out.rank = options.rank ? *options.rank : info.rank;
  out.tolerance = info.tolerance;
  // qd = V g(Sigma) U^T v, g = 1/sigma on the rank (pseudo-inverse) or sigma/(sigma^2+lambda^2)
  // (damped, every sigma > 0; g = 0 for sigma = 0). Every factor is a mantissa of order 1 times
  // a power of two, so nothing overflows or underflows unless the result itself does:
  // v = 2^ev v' (|v'| < 2), sigma = 2^a s and lambda = 2^b l (s, l in [1, 2)), and
  //   a >= b: g = 2^-a      s / (s^2 + (2^(b-a) l)^2)
  //   a <  b: g = 2^(a-2b)  s / ((2^(a-b) s)^2 + l^2)
  // where only the smaller square can underflow (harmlessly: it is added to one >= 1). Scaling
  // by powers of two is exact, so in ordinary ranges the digits are those of the plain formulas.
  const int ev = exponent_of_max(v);
  const Eigen::VectorXd w = svd.matrixU().transpose() * scale(v, -ev);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(sigma.size());
  Eigen::VectorXi x = Eigen::VectorXi::Zero(sigma.size());  // coefficient i is c(i) * 2^x(i)
  Eigen::VectorXd h = Eigen::VectorXd::Zero(sigma.size());  // sigma * g, in [0, 1]
  for (Eigen::Index i = 0; i < sigma.size(); ++i) {
    const double s = sigma(i);
    if (!(s > 0) || !std::isfinite(s) || (!options.damping && i >= out.rank)) continue;
    const int a = std::ilogb(s);
    const double sh = std::scalbn(s, -a);
    if (!options.damping) {
      c(i) = w(i) / sh;
      x(i) = ev - a;
      h(i) = 1;
      continue;
    }
    const double lambda = *options.damping;
    const int b = std::ilogb(lambda);
    if (a >= b) {
      const double lh = std::scalbn(lambda, -a);
      c(i) = w(i) * (sh / (sh * sh + lh * lh));
      x(i) = ev - a;
      h(i) = sh * sh / (sh * sh + lh * lh);
    } else {
      const double lh = std::scalbn(lambda, -b), sl = std::scalbn(s, -b);
      c(i) = w(i) * (sh / (sl * sl + lh * lh));
      x(i) = ev + a - 2 * b;
      h(i) = sl * sl / (sl * sl + lh * lh);
    }
  }
  // One common exponent for all coefficients: the largest; the others shrink (relative to the
  // largest they are below round-off when they underflow).
  int E = 0;
  bool any = false;
  for (Eigen::Index i = 0; i < c.size(); ++i)
    if (c(i) != 0 && std::isfinite(c(i))) {
      const int e = x(i) + std::ilogb(c(i));
      E = any ? std::max(E, e) : e;
      any = true;
    }
  for (Eigen::Index i = 0; i < c.size(); ++i) c(i) = std::scalbn(c(i), x(i) - E);
  out.qd = scale(svd.matrixV() * c, E);
  if (options.limits) {
    for (int i = 0; i < n; ++i) {
      const double c = std::min(std::max(out.qd(i), options.limits->lo(i)), options.limits->hi(i));
      if (c != out.qd(i)) out.clipped.push_back(i + 1);
      out.qd(i) = c;
    }
  }
  // achieved = Jt qd = 2^(ej+eq) Jt' qd', the products of mantissas of order 1. Where qd itself
  // overflowed (a gain beyond the range: sigma or lambda near the smallest doubles) and was not
  // clipped, Jt qd = U (sigma g) U^T v instead, with sigma g in [0, 1]: finite, not inf * 0.
  if (out.qd.allFinite()) {
    const int ej = exponent_of_max(Jt), eq = exponent_of_max(out.qd);
    out.achieved = scale(scale(Jt, -ej) * scale(out.qd, -eq), ej + eq);
  } else {
    out.achieved = scale(svd.matrixU() * h.cwiseProduct(w), ev);
  }
  out.residual = (out.achieved - v).stableNorm();
  out.within_tol = out.residual <= options.residual_tol;
  return out;
}

}  // namespace moro
