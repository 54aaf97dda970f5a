#include "moro/task_analysis.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace moro {
namespace {

bool has_kind(const Task& task, bool linear) {
  return std::any_of(task.rows.begin(), task.rows.end(),
                     [&](int r) { return linear ? r < 3 : r >= 3; });
}

void check_task(const Task& task) {
  for (int r : task.rows)
    if (r < 0 || r > 5)
      throw std::invalid_argument("expected task rows in 0..5 (vx..wz), got " + std::to_string(r));
}

// D's diagonal: 1 for linear rows, l for angular rows of a mixed task (else all 1).
Eigen::VectorXd row_scales(const Task& task, const TaskScale& s, bool scaled) {
  Eigen::VectorXd d = Eigen::VectorXd::Ones(task.size());
  if (scaled && s.mixed)
    for (int i = 0; i < task.size(); ++i)
      if (task.rows[static_cast<size_t>(i)] >= 3) d(i) = s.length;
  return d;
}

// C's diagonal: 1 for revolute joints, l for prismatic ones of an arm with both (else all 1).
Eigen::VectorXd col_scales(const Robot& robot, const TaskScale& s, bool scaled) {
  Eigen::VectorXd c = Eigen::VectorXd::Ones(robot.dof());
  if (scaled && s.prismatic_scaled)
    for (int j = 1; j <= robot.dof(); ++j)
      if (!robot.is_revolute(j)) c(j - 1) = s.length;
  return c;
}

int count_above(const Eigen::VectorXd& sv, double tol) {
  int r = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv(i) > tol) ++r;
  return r;
}

// The sampled Jacobians of the target (6 x n each), drawn as random_configuration draws them.
std::vector<Jacobian> sample_jacobians(const Robot& robot, const Target& target,
                                       JacobianFrame frame, int samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Frames frames(robot.dof());
  std::vector<Jacobian> out(static_cast<size_t>(std::max(samples, 0)), Jacobian(6, robot.dof()));
  for (Jacobian& J : out) {
    forward(robot, random_configuration(robot, rng), frames);
    jacobian(robot, frames, target, frame, J);
  }
  return out;
}

TaskScale scale_of(const Robot& robot, const std::vector<Jacobian>& Js, const Task& task) {
  TaskScale s;
  bool revolute = false, prismatic = false;
  for (int j = 1; j <= robot.dof(); ++j) (robot.is_revolute(j) ? revolute : prismatic) = true;
  double revolute_linear = 0;
  for (const Jacobian& J : Js)
    for (Eigen::Index c = 0; c < J.cols(); ++c) {
      const double lin = J.col(c).head<3>().stableNorm();
      s.linear = std::max(s.linear, lin);
      s.angular = std::max(s.angular, J.col(c).tail<3>().stableNorm());
      if (robot.is_revolute(static_cast<int>(c) + 1))
        revolute_linear = std::max(revolute_linear, lin);
    }
  // A revolute column's linear part is a length (the lever arm), its angular part and a
  // prismatic column are unit-free: l, the longest lever arm seen, makes them all lengths.
  if (revolute && revolute_linear > 0 && std::isfinite(revolute_linear)) s.length = revolute_linear;
  const bool lin = has_kind(task, true), ang = has_kind(task, false);
  s.mixed = lin && ang;
  s.prismatic_scaled = revolute && prismatic && lin;
  // What a sigma of D J C is measured against: l where the task has linear rows (all columns are
  // then lengths, at most about l long), 1 for an orientation-only task (unit axes).
  s.reference = lin ? (revolute ? s.length : 1.0) : 1.0;
  return s;
}

}  // namespace

TaskScale task_scale(const Robot& robot, const Task& task, const Target& target, int samples,
                     std::uint64_t seed, JacobianFrame frame) {
  check_task(task);
  return scale_of(robot, sample_jacobians(robot, target, frame, samples, seed), task);
}

TaskAnalysis::TaskAnalysis(const Robot& robot, Task task, Target target, TolerancePolicy policy,
                           int samples, std::uint64_t seed, int rank_max_override)
    : TaskAnalysis(robot, std::move(task), target, JacobianFrame::World, policy, samples, seed,
                   rank_max_override) {}

TaskAnalysis::TaskAnalysis(const Robot& robot, Task task, Target target, JacobianFrame frame,
                           TolerancePolicy policy, int samples, std::uint64_t seed,
                           int rank_max_override)
    : robot_(robot),
      task_(std::move(task)),
      target_(target),
      frame_(frame),
      policy_(policy),
      frames_(robot.dof()),
      J_(6, robot.dof()),
      Jt_(task_.size(), robot.dof()),
      Jd_(task_.size(), robot.dof()),
      svd_(task_.size(), robot.dof(), Eigen::ComputeFullU | Eigen::ComputeFullV),
      svd_plain_(task_.size(), robot.dof(), Eigen::ComputeFullU | Eigen::ComputeFullV),
      plain_values_(task_.size(), robot.dof()),
      scaled_values_(task_.size(), robot.dof()) {
  check_task(task_);
  if (!target_.is_tool && (target_.link < 1 || target_.link > robot_.dof()))
    throw std::invalid_argument("expected a link in 1.." + std::to_string(robot_.dof()) + ", got " +
                                std::to_string(target_.link));
  if (policy_.tol && !(*policy_.tol >= 0 && std::isfinite(*policy_.tol)))
    throw std::invalid_argument("expected a finite tolerance >= 0");
  // The scale and rank_max of the Jacobian the decisions are made on: the spatial one's linear
  // columns carry the lever arm about the world origin, so its scale differs.
  const std::vector<Jacobian> Js = sample_jacobians(robot_, target_, frame_, samples, seed);
  scale_ = scale_of(robot_, Js, task_);
  // rank_max is a property of the arm and the task: always decided under the default policy.
  const double default_tol = policy_.relative * scale_.reference;
  const Eigen::VectorXd d_default = row_scales(task_, scale_, true);
  const Eigen::VectorXd c_default = col_scales(robot_, scale_, true);
  rank_max_.samples = samples;
  rank_max_.seed = seed;
  rank_max_.relative_tolerance = policy_.relative;
  const int cap = std::min(m(), n());
  SingularValueSolver values(m(), n());
  for (const Jacobian& J : Js) {
    if (rank_max_.rank_max >= cap) break;
    task_jacobian(J, task_, Jt_);
    Jd_.noalias() = d_default.asDiagonal() * Jt_ * c_default.asDiagonal();
    rank_max_.rank_max =
        std::max(rank_max_.rank_max, count_above(values.compute(Jd_), default_tol));
    ++rank_max_.evaluated;
  }
  if (rank_max_override >= 0) rank_max_.rank_max = std::min(rank_max_override, cap);
  // A given --tol is absolute on the singular values of J itself, as docs/cli.md says.
  scaled_ = (scale_.mixed || scale_.prismatic_scaled) && !policy_.tol;
  row_scale_ = row_scales(task_, scale_, scaled_);
  col_scale_ = col_scales(robot_, scale_, scaled_);
  bound_ = row_scale_.maxCoeff() * col_scale_.maxCoeff();
  inverse_bound_ = row_scale_.cwiseInverse().maxCoeff() * col_scale_.cwiseInverse().maxCoeff();
  tolerance_ = policy_.tol ? *policy_.tol : default_tol;
}

void TaskAnalysis::compute(const Eigen::Ref<const Eigen::VectorXd>& q, Needs needs) {
  robot_.check_configuration_size(q.size());
  forward(robot_, q, frames_);
  jacobian(robot_, frames_, target_, frame_, J_);
  compute_from(J_, needs);
  q_ = q;
  have_q_ = true;
}

void TaskAnalysis::compute_from(const Jacobian& J, Needs needs) {
  if (J.cols() != n())
    throw std::invalid_argument("expected a 6 x " + std::to_string(n()) + " Jacobian, got 6 x " +
                                std::to_string(J.cols()));
  if (&J != &J_) J_ = J;
  have_q_ = false;
  prepare_matrices(needs);
  if (needs == Needs::Matrix) return;
  if (needs == Needs::DecisionValues && scaled_) {
    scaled_values_.compute(Jd_);
    have_scaled_ = true;
    rank_ = count_above(scaled_values_.values(), tolerance_);
    return;
  }
  // Values only: the JacobiSVD-identical solver (no U, V, no heap); with vectors, JacobiSVD.
  if (have_vectors_)
    svd_plain_.compute(Jt_, Eigen::ComputeFullU | Eigen::ComputeFullV);
  else
    plain_values_.compute(Jt_);
  decide_from_plain();
}

void TaskAnalysis::compute_values_batch(TaskAnalysis* const* analyses,
                                        const Eigen::VectorXd* const* q, int count) {
  for (int i = 0; i < count; ++i) analyses[i]->robot_.check_configuration_size(q[i]->size());
  SingularValueSolver* solvers[SingularValueSolver::kMaxBatch];
  const Eigen::MatrixXd* Jt[SingularValueSolver::kMaxBatch];
  for (int start = 0; start < count; start += SingularValueSolver::kMaxBatch) {
    const int size = std::min(count - start, SingularValueSolver::kMaxBatch);
    for (int i = 0; i < size; ++i) {
      TaskAnalysis& a = *analyses[start + i];
      forward(a.robot_, *q[start + i], a.frames_);
      jacobian(a.robot_, a.frames_, a.target_, a.frame_, a.J_);
      a.have_q_ = false;
      a.prepare_matrices(Needs::Values);
      solvers[i] = &a.plain_values_;
      Jt[i] = &a.Jt_;
    }
    SingularValueSolver::compute_batch(solvers, Jt, size);
    for (int i = 0; i < size; ++i) {
      TaskAnalysis& a = *analyses[start + i];
      a.decide_from_plain();
      a.q_ = *q[start + i];
      a.have_q_ = true;
    }
  }
}

void TaskAnalysis::prepare_matrices(Needs needs) {
  task_jacobian(J_, task_, Jt_);
  have_vectors_ = needs == Needs::Vectors;
  have_plain_ = have_scaled_ = vectors_scaled_ = false;
  if (scaled_) Jd_.noalias() = row_scale_.asDiagonal() * Jt_ * col_scale_.asDiagonal();
}

void TaskAnalysis::decide_from_plain() {
  have_plain_ = true;
  const Eigen::VectorXd& sv = singular_values();
  if (!scaled_) {
    rank_ = count_above(sv, tolerance_);
    return;
  }
  // sigma_i(D Jt C) lies in [sigma_i(Jt) / (|D^-1| |C^-1|), sigma_i(Jt) |D| |C|]: where every
  // sigma of Jt is clearly above or below the tolerance by that margin, the decision on D Jt C
  // is known without its SVD (the common case; the SVD of Jt is needed for its values anyway).
  bool certain = true;
  int above = 0;
  for (Eigen::Index i = 0; i < sv.size() && certain; ++i) {
    if (sv(i) > tolerance_ * inverse_bound_)
      ++above;
    else
      certain = sv(i) * bound_ <= tolerance_;
  }
  if (certain) {
    rank_ = above;
    return;
  }
  if (have_vectors_)
    svd_.compute(Jd_, Eigen::ComputeFullU | Eigen::ComputeFullV);
  else
    scaled_values_.compute(Jd_);
  have_scaled_ = true;
  vectors_scaled_ = have_vectors_;
  rank_ = count_above(decision_values(), tolerance_);
}

const Eigen::VectorXd& TaskAnalysis::singular_values() const {
  if (!have_plain_)
    throw std::logic_error("singular_values() needs compute(q, Needs::Values or Needs::Vectors)");
  return have_vectors_ ? svd_plain_.singularValues() : plain_values_.values();
}

const Eigen::MatrixXd& TaskAnalysis::U() const {
  if (!have_vectors_) throw std::logic_error("U() needs compute(q, Needs::Vectors)");
  return svd_plain_.matrixU();
}

double TaskAnalysis::inverse_condition() const {
  const int k = std::min(m(), n());
  const Eigen::VectorXd& sv = singular_values();
  if (!full_rank() || k == 0 || !(sv(0) > 0)) return 0;
  return sv(k - 1) / sv(0);
}

const Eigen::VectorXd& TaskAnalysis::decision_values() {
  if (!scaled_) return singular_values();
  if (!have_scaled_) {
    scaled_values_.compute(Jd_);
    have_scaled_ = true;
  }
  return vectors_scaled_ ? svd_.singularValues() : scaled_values_.values();
}

std::optional<double> TaskAnalysis::decision_sigma_min() {
  if (rank_max() == 0) return std::nullopt;
  return decision_values()(rank_max() - 1);
}

std::optional<double> TaskAnalysis::sigma_min() const {
  if (rank_max() == 0) return std::nullopt;
  return singular_values()(rank_max() - 1);
}

std::optional<double> TaskAnalysis::condition() const {
  const int k = std::min(m(), n());
  const Eigen::VectorXd& sv = singular_values();
  if (!full_rank() || k == 0 || !(sv(k - 1) > 0)) return std::nullopt;
  return sv(0) / sv(k - 1);
}

double TaskAnalysis::manipulability() const {
  if (m() > n() || rank_ < m()) return 0;
  const Eigen::VectorXd& sv = singular_values();
  double prod = 1;
  for (int i = 0; i < m(); ++i) prod *= sv(i);
  return prod;
}

RankInfo TaskAnalysis::info() const {
  RankInfo r;
  r.singular_values = singular_values();
  r.tolerance = tolerance_;
  r.tolerance_given = tolerance_given();
  r.rank = rank_;
  r.rank_max = rank_max();
  r.singular = singular();
  r.full_rank = full_rank();
  r.condition = condition();
  r.manipulability = manipulability();
  return r;
}

namespace {
// Orthonormal columns spanning D X (the directions orthogonal to the range of Jt when X spans
// those orthogonal to the range of D Jt); the caller fixes the signs.
Eigen::MatrixXd orthonormal_image(const Eigen::VectorXd& d, const Eigen::MatrixXd& X) {
  if (X.cols() == 0) return X;
  const Eigen::MatrixXd Y = d.asDiagonal() * X;
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(Y);
  Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(Y.rows(), Y.cols());
  return Q;
}
}  // namespace

Eigen::MatrixXd TaskAnalysis::lost_directions() {
  if (!have_vectors_) throw std::logic_error("lost_directions() needs compute(q, Needs::Vectors)");
  const int mm = m(), r = rank_max();
  if (rank_ >= r) return Eigen::MatrixXd(mm, 0);
  Eigen::MatrixXd Ns = vectors_scaled_
                           ? orthonormal_image(row_scale_, svd_.matrixU().rightCols(mm - rank_))
                           : Eigen::MatrixXd(svd_plain_.matrixU().rightCols(mm - rank_));
  if (r < mm && have_q_) {
    // Directions no configuration reaches are not lost here: remove the left null space of a
    // regular configuration close by. Steps are relative to each joint's range (radians for
    // revolute joints, a fraction of the range for prismatic ones).
    Frames f(n());
    Jacobian J(6, n());
    Eigen::MatrixXd Jt(mm, n());
    Eigen::JacobiSVD<Eigen::MatrixXd> g(mm, n(), Eigen::ComputeFullU);
    std::mt19937_64 rng(0x5eed);
    bool removed = false;
    for (double step : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
      for (int attempt = 0; attempt < 2 && !removed; ++attempt) {
        Eigen::VectorXd qg = q_;
        for (int j = 1; j <= n(); ++j) {
          const Limits lim = sampling_range(robot_, j);
          const double unit = robot_.is_revolute(j) ? 1.0 : (lim.hi - lim.lo) / (2 * M_PI);
          qg(j - 1) += step * unit * (2 * (static_cast<double>(rng() >> 11) * 0x1.0p-53) - 1);
        }
        forward(robot_, qg, f);
        jacobian(robot_, f, target_, frame_, J);
        task_jacobian(J, task_, Jt);
        g.compute(row_scale_.asDiagonal() * Jt * col_scale_.asDiagonal(), Eigen::ComputeFullU);
        if (std::min(count_above(g.singularValues(), tolerance_), r) < r) continue;
        const Eigen::MatrixXd Ng = orthonormal_image(row_scale_, g.matrixU().rightCols(mm - r));
        const Eigen::MatrixXd M = Ns - Ng * (Ng.transpose() * Ns);
        Eigen::JacobiSVD<Eigen::MatrixXd> p(M, Eigen::ComputeThinU);
        Ns = p.matrixU().leftCols(r - rank_);
        removed = true;
      }
      if (removed) break;
    }
    // No regular configuration nearby (not seen on any arm): all m - rank directions are
    // reported rather than an arbitrary subset of them.
  }
  fix_signs(Ns);
  return Ns;
}

NullSpace TaskAnalysis::null_space() const {
  if (!have_vectors_) throw std::logic_error("null_space() needs compute(q, Needs::Vectors)");
  NullSpace ns;
  ns.rank = rank_;
  // null(Jt) = C null(D Jt C), orthonormalised in the joint space of Jt.
  ns.basis = vectors_scaled_ ? orthonormal_image(col_scale_, svd_.matrixV().rightCols(n() - rank_))
                             : Eigen::MatrixXd(svd_plain_.matrixV().rightCols(n() - rank_));
  fix_signs(ns.basis);
  if (ns.basis.cols() > 0 && m() > 0) {
    const Eigen::MatrixXd JN = Jt_ * ns.basis;
    ns.residual = Eigen::JacobiSVD<Eigen::MatrixXd>(JN).singularValues()(0);
  }
  return ns;
}

RankMax estimate_rank_max(const Robot& robot, const Task& task, const Target& target, int samples,
                          std::uint64_t seed) {
  return TaskAnalysis(robot, task, target, {}, samples, seed).rank_max_info();
}

}  // namespace moro
