// The singularity check and the building blocks of the search: evaluator, Gauss-Newton
// projection onto the singular set, lost directions, 1-joint root finding.
#include "moro/singularities.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>

#include "singularity_detail.hpp"

namespace moro {
namespace detail {

Evaluator::Evaluator(const Robot& robot, const SingularityOptions& opts, int rank_max)
    : robot_(robot),
      opts_(opts),
      rank_max_(rank_max),
      frames_(robot.dof()),
      J_(6, robot.dof()),
      Jt_(opts.task.size(), robot.dof()) {
  for (int j = 1; j <= robot.dof(); ++j) {
    ranges_.push_back(sampling_range(robot, j));
    wraps_.push_back(robot.is_revolute(j) && !robot.joint(j).limits);
  }
}

const Eigen::MatrixXd& Evaluator::task_J(const Eigen::VectorXd& q) {
  forward(robot_, q, frames_);
  jacobian(robot_, frames_, opts_.target, J_);
  for (int r = 0; r < m(); ++r) Jt_.row(r) = J_.row(opts_.task.rows[static_cast<size_t>(r)]);
  return Jt_;
}

const Eigen::VectorXd& Evaluator::sigmas(const Eigen::VectorXd& q) {
  svd_values_.compute(task_J(q), 0);
  return svd_values_.singularValues();
}

double Evaluator::tolerance(const Eigen::VectorXd& sv) const {
  if (opts_.tol) return *opts_.tol;
  return opts_.relative_tolerance * (sv.size() ? sv(0) : 0.0);
}

int Evaluator::rank(const Eigen::VectorXd& sv) const {
  const double tol = tolerance(sv);
  int r = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv(i) > tol) ++r;
  return std::min(r, rank_max_);
}

double Evaluator::level(const Eigen::VectorXd& q, int k) {
  const Eigen::VectorXd& sv = sigmas(q);
  if (k >= sv.size()) return 0;
  const double tol = tolerance(sv);
  if (tol <= 0) return sv(k) > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  return sv(k) / tol;
}

double Evaluator::normalise(int j, double x) const {
  const Limits r = range(j);
  if (wraps(j)) {
    x = std::remainder(x, 2 * M_PI);  // [-pi, pi]
    return x <= -M_PI ? M_PI : x;
  }
  return std::clamp(x, r.lo, r.hi);
}

double Evaluator::project(Eigen::VectorXd& q, int k, const std::vector<bool>& free, int max_iter) {
  const int mm = m(), nn = n();
  if (k >= std::min(mm, nn)) return 0;
  // Central differences of the Jacobian: h^2 truncation and eps/h round-off both ~1e-11.
  const double h = 1e-6;
  Eigen::MatrixXd C((mm - k) * (nn - k), nn);
  Eigen::VectorXd c((mm - k) * (nn - k)), qt(nn);
  auto relative = [&](const Eigen::VectorXd& x) {
    const Eigen::VectorXd& sv = sigmas(x);
    return sv(0) > 0 ? sv(k) / sv(0) : 0.0;
  };
  double best = relative(q);
  for (int it = 0; it < max_iter && best > 1e-15; ++it) {
    svd_vectors_.compute(task_J(q), Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::MatrixXd U2 = svd_vectors_.matrixU().rightCols(mm - k);
    const Eigen::MatrixXd V2 = svd_vectors_.matrixV().rightCols(nn - k);
    const Eigen::MatrixXd block = U2.transpose() * Jt_ * V2;
    c = Eigen::Map<const Eigen::VectorXd>(block.data(), block.size());
    C.setZero();
    for (int j = 0; j < nn; ++j) {
      if (!free[static_cast<size_t>(j)]) continue;
      qt = q;
      qt(j) += h;
      Jp_ = task_J(qt);
      qt(j) -= 2 * h;
      Jm_ = task_J(qt);
      const Eigen::MatrixXd dblock = U2.transpose() * (Jp_ - Jm_) * V2 / (2 * h);
      C.col(j) = Eigen::Map<const Eigen::VectorXd>(dblock.data(), dblock.size());
    }
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(C);
    cod.setThreshold(1e-10);
    Eigen::VectorXd step = -cod.solve(c);
    // A Gauss-Newton step is only trusted within about a radian (the model is trigonometric).
    const double len = step.norm();
    if (!(len > 0) || !std::isfinite(len)) break;
    if (len > 0.5) step *= 0.5 / len;
    bool accepted = false;
    for (int ls = 0; ls < 8 && !accepted; ++ls, step *= 0.5) {
      for (int j = 0; j < nn; ++j) qt(j) = normalise(j + 1, q(j) + step(j));
      const double v = relative(qt);
      if (v < best) {
        best = v;
        q = qt;
        accepted = true;
      }
    }
    if (!accepted) break;
  }
  return best;
}

double snap_value(const Evaluator& ev, int j, double x) {
  const double unit = ev.robot().is_revolute(j) ? M_PI / 2 : 1.0;
  const double k = std::round(x / unit);
  if (ev.robot().is_revolute(j) ? std::abs(x - k * unit) < 1e-10 : std::abs(x) < 1e-10)
    x = ev.robot().is_revolute(j) ? k * unit : 0.0;
  if (x == 0) x = 0.0;  // no -0
  if (ev.wraps(j) && x <= -M_PI) x = M_PI;
  return x;
}

std::vector<double> solve_joint(Evaluator& ev, Eigen::VectorXd q, int j, int k, int scan) {
  const Limits r = ev.range(j);
  const bool wrap = ev.wraps(j);
  const double lo = wrap ? -M_PI : r.lo, hi = wrap ? M_PI : r.hi;
  if (!(hi > lo)) {
    q(j - 1) = lo;
    return ev.level(q, k) <= 1 ? std::vector<double>{lo} : std::vector<double>{};
  }
  // Minimise sigma_{k+1}/sigma_max; its zeros are V-shaped minima.
  auto f = [&](double x) {
    q(j - 1) = x;
    const Eigen::VectorXd& sv = ev.sigmas(q);
    return k < sv.size() && sv(0) > 0 ? sv(k) / sv(0) : 0.0;
  };
  const int N = wrap ? scan : scan + 1;
  const double dx = (hi - lo) / scan;
  std::vector<double> xs(static_cast<size_t>(N)), fs(static_cast<size_t>(N));
  for (int i = 0; i < N; ++i) {
    xs[static_cast<size_t>(i)] = lo + i * dx;
    fs[static_cast<size_t>(i)] = f(xs[static_cast<size_t>(i)]);
  }
  std::vector<double> found;
  for (int i = 0; i < N; ++i) {
    const int ip = i - 1, in = i + 1;
    const bool has_p = wrap || ip >= 0, has_n = wrap || in < N;
    const double fp = has_p ? fs[static_cast<size_t>((ip + N) % N)] : INFINITY;
    const double fn = has_n ? fs[static_cast<size_t>(in % N)] : INFINITY;
    const double fi = fs[static_cast<size_t>(i)];
    if (!(fi <= fp && fi < fn)) continue;
    // Golden-section search on the bracket around the sampled minimum.
    double a = has_p ? xs[static_cast<size_t>(i)] - dx : xs[static_cast<size_t>(i)];
    double b = has_n ? xs[static_cast<size_t>(i)] + dx : xs[static_cast<size_t>(i)];
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = f(x1), f2 = f(x2);
    for (int it = 0; it < 80 && b - a > 1e-13; ++it) {
      if (f1 < f2) {
        b = x2;
        x2 = x1;
        f2 = f1;
        x1 = b - g * (b - a);
        f1 = f(x1);
      } else {
        a = x1;
        x1 = x2;
        f1 = f2;
        x2 = a + g * (b - a);
        f2 = f(x2);
      }
    }
    double x = f1 < f2 ? x1 : x2;
    if (fi < std::min(f1, f2)) x = xs[static_cast<size_t>(i)];
    x = snap_value(ev, j, wrap ? ev.normalise(j, x) : std::clamp(x, lo, hi));
    q(j - 1) = x;
    if (ev.level(q, k) <= 1) found.push_back(x);
  }
  std::sort(found.begin(), found.end());
  std::vector<double> out;
  for (double x : found)
    if (out.empty() || x - out.back() > 1e-7) out.push_back(x);
  if (wrap && out.size() > 1 && out.front() + 2 * M_PI - out.back() < 1e-7) out.erase(out.begin());
  return out;
}

Eigen::MatrixXd lost_directions_at(Evaluator& ev, const Eigen::VectorXd& q, std::uint64_t seed) {
  const int r = ev.rank_max(), mm = ev.m();
  const int rank = ev.rank_at(q);
  if (rank >= r) return Eigen::MatrixXd(mm, 0);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(ev.task_J(q), Eigen::ComputeFullU);
  Eigen::MatrixXd Ns = svd.matrixU().rightCols(mm - rank);
  if (r < mm) {
    // Remove the directions no configuration reaches: the left null space at a regular
    // configuration close by (1e-6 away: regular, yet with the same unreachable directions
    // to within 1e-6).
    std::mt19937_64 rng(seed);
    for (int attempt = 0; attempt < 8; ++attempt) {
      Eigen::VectorXd qg = q;
      for (int j = 0; j < ev.n(); ++j) qg(j) += 1e-6 * (2 * uniform01(rng) - 1);
      if (ev.rank_at(qg) < r) continue;
      Eigen::JacobiSVD<Eigen::MatrixXd> g(ev.task_J(qg), Eigen::ComputeFullU);
      const Eigen::MatrixXd Ng = g.matrixU().rightCols(mm - r);
      const Eigen::MatrixXd M = Ns - Ng * (Ng.transpose() * Ns);
      Eigen::JacobiSVD<Eigen::MatrixXd> p(M, Eigen::ComputeThinU);
      Ns = p.matrixU().leftCols(r - rank);
      break;
    }
    if (Ns.cols() != r - rank) Ns = Ns.leftCols(r - rank).eval();
  }
  fix_signs(Ns);
  return Ns;
}

}  // namespace detail

SingularityCheck check_singularity(const Robot& robot, const Eigen::VectorXd& q,
                                   const SingularityOptions& opts, int rank_max) {
  robot.check_configuration_size(q.size());
  detail::Evaluator ev(robot, opts, rank_max);
  SingularityCheck out;
  out.singular_values = ev.sigmas(q);
  out.tolerance = ev.tolerance(out.singular_values);
  out.rank = ev.rank(out.singular_values);
  out.rank_max = rank_max;
  out.singular = out.rank < rank_max;
  if (rank_max > 0) out.sigma_min = out.singular_values(rank_max - 1);
  out.lost_directions = detail::lost_directions_at(ev, q, 0x5eed);
  out.null_motions = null_space(ev.task_J(q), out.rank).basis;
  return out;
}

}  // namespace moro
