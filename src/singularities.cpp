// The singularity check and the building blocks of the search: the evaluator (decisions of the
// task analysis), lost directions, 1-joint root finding.
#include "moro/singularities.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "singularity_detail.hpp"

namespace moro {
namespace detail {

Evaluator::Evaluator(const Robot& robot, const SingularityOptions& opts, int rank_max)
    : opts_(opts),
      analysis_(robot, opts.task, opts.target, opts.frame,
                TolerancePolicy{opts.tol, opts.relative_tolerance}, 64, 0x5eed, rank_max) {
  for (int j = 1; j <= robot.dof(); ++j) {
    ranges_.push_back(sampling_range(robot, j));
    wraps_.push_back(robot.is_revolute(j) && !robot.joint(j).limits);
    const Limits& r = ranges_.back();
    const double w = (r.hi - r.lo) / (2 * M_PI);
    units_.push_back(robot.is_revolute(j) || !(w > 0) || !std::isfinite(w) ? 1.0 : w);
  }
}

const Eigen::MatrixXd& Evaluator::task_J(const Eigen::VectorXd& q) {
  // The matrix alone: the Gauss-Newton steps difference it, no SVD of it is needed.
  analysis_.compute(q, TaskAnalysis::Needs::Matrix);
  Jd_ = analysis_.decision_matrix();
  return Jd_;
}

const Eigen::VectorXd& Evaluator::sigmas(const Eigen::VectorXd& q) {
  // The decision values alone: where units mix, those of Jt itself are not needed here.
  analysis_.compute(q, TaskAnalysis::Needs::DecisionValues);
  return analysis_.decision_values();
}

double Evaluator::tolerance() const {
  return analysis_.tolerance();
}

int Evaluator::rank(const Eigen::VectorXd& sv) const {
  const double tol = analysis_.tolerance();
  int r = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv(i) > tol) ++r;
  return r;  // as TaskAnalysis::rank(): not capped
}

double Evaluator::level(const Eigen::VectorXd& q, int k) {
  const Eigen::VectorXd& sv = sigmas(q);
  if (k >= sv.size()) return 0;
  const double tol = analysis_.tolerance();
  if (tol <= 0) return sv(k) > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  return sv(k) / tol;
}

double Evaluator::relative_sigma(const Eigen::VectorXd& q, int k) {
  const Eigen::VectorXd& sv = sigmas(q);
  return k < sv.size() ? sv(k) / analysis_.scale().reference : 0.0;
}

double Evaluator::normalise(int j, double x) const {
  const Limits r = range(j);
  if (wraps(j)) {
    x = std::remainder(x, 2 * M_PI);  // [-pi, pi]
    return x <= -M_PI ? M_PI : x;
  }
  return std::clamp(x, r.lo, r.hi);
}

double snap_value(const Evaluator& ev, int j, double x) {
  const double unit = ev.robot().is_revolute(j) ? M_PI / 2 : 1.0;
  const double k = std::round(x / unit);
  if (ev.robot().is_revolute(j) ? std::abs(x - k * unit) < 1e-10 : std::abs(x) < 1e-10 * ev.unit(j))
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
    return ev.relative_sigma(q, k);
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
    for (int it = 0; it < 80 && b - a > 1e-13 * ev.unit(j); ++it) {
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

Eigen::MatrixXd lost_directions_at(Evaluator& ev, const Eigen::VectorXd& q, std::uint64_t) {
  TaskAnalysis& a = ev.analysis();
  a.compute(q, TaskAnalysis::Needs::Vectors);
  return a.lost_directions();
}

}  // namespace detail

SingularityCheck check_singularity(TaskAnalysis& analysis, const Eigen::VectorXd& q) {
  analysis.compute(q, TaskAnalysis::Needs::Vectors);
  SingularityCheck out;
  out.singular_values = analysis.singular_values();
  out.tolerance = analysis.tolerance();
  out.rank = analysis.rank();
  out.rank_max = analysis.rank_max();
  out.singular = analysis.singular();
  out.sigma_min = analysis.sigma_min();
  out.decision_sigma_min = analysis.decision_sigma_min();
  out.lost_directions = analysis.lost_directions();
  out.null_motions = analysis.null_space().basis;
  return out;
}

SingularityCheck check_singularity(const Robot& robot, const Eigen::VectorXd& q,
                                   const SingularityOptions& opts, int rank_max) {
  robot.check_configuration_size(q.size());
  TaskAnalysis analysis(robot, opts.task, opts.target, opts.frame,
                        TolerancePolicy{opts.tol, opts.relative_tolerance}, 64, 0x5eed, rank_max);
  return check_singularity(analysis, q);
}

}  // namespace moro
