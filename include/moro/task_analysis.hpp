// The task analysis: one definition of rank and singularity for a task Jacobian, one tolerance
// policy, one code path (docs/analysis.md, docs/theory.md). Built once per robot, task and target
// (it samples the arm for rank_max and for the task's scale); compute(q) then does one forward
// pass and one SVD of the task Jacobian, and rank, sigma_min, condition, lost directions and the
// null space are queries on it. Where the task or the arm mixes units the rank is decided on
// D Jt C (see TaskScale); that SVD is only computed where the one of Jt cannot settle the decision
// (within a factor |D||C| |D^-1||C^-1| of the tolerance, i.e. right next to a singularity).
// Used by rank, nullspace, velocity-ik and singularities.
#pragma once

#include <Eigen/Core>
#include <Eigen/SVD>
#include <cstdint>
#include <optional>

#include "moro/analysis.hpp"
#include "moro/frames.hpp"
#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "moro/robot.hpp"

namespace moro {

// The scales that make the rank decision free of the length unit, fixed per robot/task/target.
// Decisions are made on D J C: D = diag(1 for linear rows, l for angular rows) when the task mixes
// both, C = diag(1 for revolute joints, l for prismatic ones) when the arm has both and the task
// has linear rows. Every entry of D J C is then a length (rank is unchanged by D and C).
struct TaskScale {
  double length = 1;   // l: the longest revolute lever arm seen (largest linear column norm)
  bool mixed = false;  // the task has linear and angular rows (D != I)
  bool prismatic_scaled = false;  // C != I
  // S: the unit of the decision values (l for tasks with linear rows, else 1).
  double reference = 1;
  double linear = 0;   // largest linear column norm of the 6 x n Jacobian over the samples
  double angular = 0;  // largest angular column norm over the samples
};

// How singular values are compared: sigma > tolerance counts towards the rank.
struct TolerancePolicy {
  std::optional<double> tol;  // absolute, on the singular values of J itself (--tol)
  // The default tolerance is relative * S: unit-free, and it never collapses where the
  // configuration's own sigma_max is round-off (a one-row task of an arm stretched along it).
  double relative = 1e-10;
};

class TaskAnalysis {
 public:
  // Which parts of the SVD compute() must give: values only (rank, sigma_min, condition) or also
  // the singular vectors (lost directions, null space). Two cheaper modes for searches:
  // DecisionValues gives rank() and decision_values() only (not the values of Jt where they
  // differ); Matrix gives J(), Jt() and decision_matrix() only (no SVD at all).
  enum class Needs { Values, Vectors, DecisionValues, Matrix };

  // Samples `samples` seeded configurations within the limits (deterministic) for the scale and
  // rank_max. rank_max_override >= 0: use it instead of the sampled rank_max. The analysis keeps
  // its own copy of the robot, so it cannot go stale. Throws std::invalid_argument on a bad task
  // row or target link. `frame`: the frame of the 6 x n Jacobian the task rows are taken from
  // (docs/conventions.md), applied everywhere the analysis evaluates it (the samples for the
  // scale and rank_max, compute(q), the configuration near q in lost_directions).
  TaskAnalysis(const Robot& robot, Task task, Target target, TolerancePolicy policy = {},
               int samples = 64, std::uint64_t seed = 0x5eed, int rank_max_override = -1);
  TaskAnalysis(const Robot& robot, Task task, Target target, JacobianFrame frame,
               TolerancePolicy policy = {}, int samples = 64, std::uint64_t seed = 0x5eed,
               int rank_max_override = -1);

  // Per run: robot, task (m rows), joints (n), rank_max, scale and tolerance.
  const Robot& robot() const { return robot_; }
  const Task& task() const { return task_; }
  const Target& target() const { return target_; }
  JacobianFrame frame() const { return frame_; }
  int m() const { return task_.size(); }
  int n() const { return robot_.dof(); }
  int rank_max() const { return rank_max_.rank_max; }
  const RankMax& rank_max_info() const { return rank_max_; }
  const TaskScale& scale() const { return scale_; }
  // Absolute tolerance the decision values are compared with (constant per run).
  double tolerance() const { return tolerance_; }
  bool tolerance_given() const { return policy_.tol.has_value(); }
  // Whether decisions are made on D J C (under the default tolerance, D or C != I) rather than J.
  bool decides_scaled() const { return scaled_; }

  // One forward pass, the target's Jacobian and one SVD of the decision matrix at q (n values,
  // rad / length). Throws std::invalid_argument if q has the wrong size.
  void compute(const Eigen::Ref<const Eigen::VectorXd>& q, Needs needs = Needs::Vectors);
  // As compute(), from the 6 x n Jacobian of the target computed by the caller, already in
  // frame() (not changed again).
  void compute_from(const Jacobian& J, Needs needs = Needs::Vectors);
  // analyses[i]->compute(*q[i], Needs::Values) for i < count, the same results bit for bit,
  // with the SVDs of Jt side by side in SIMD lanes (SingularValueSolver::compute_batch): about 3x
  // less time per SVD of a 6 x 6 Jacobian for 8 of them (an SVD of D Jt C, needed right next to
  // a singularity of a mixed task, is computed alone). The analyses must be distinct. Throws
  // std::invalid_argument before computing anything if a q has the wrong size.
  static void compute_values_batch(TaskAnalysis* const* analyses, const Eigen::VectorXd* const* q,
                                   int count);

  // Queries on the last compute().
  const Frames& frames() const { return frames_; }   // after compute(q) only
  const Jacobian& J() const { return J_; }           // 6 x n, in frame()
  const Eigen::MatrixXd& Jt() const { return Jt_; }  // m x n task Jacobian
  // The m x n matrix the rank is decided on: D Jt C, or Jt itself when not scaled.
  const Eigen::MatrixXd& decision_matrix() const { return scaled_ ? Jd_ : Jt_; }
  // The singular values of Jt, descending, min(m, n) (those docs/cli.md reports, as numpy gives).
  const Eigen::VectorXd& singular_values() const;
  // The left singular vectors of Jt (m x m, columns in the order of singular_values(); the
  // last m - min(m, n) span what Jt cannot reach). Needs::Vectors only: valid after
  // compute(q, Needs::Vectors) or compute_from(J, Needs::Vectors).
  const Eigen::MatrixXd& U() const;
  // sigma_min(m, n) / sigma_max of Jt: 0 where rank < min(m, n) (never infinite), 0 for m or n = 0.
  double inverse_condition() const;
  // The values the rank is decided on: those of D Jt C (== singular_values() unless scaled;
  // their SVD is computed on first use where compute() could decide without it).
  const Eigen::VectorXd& decision_values();
  // The number of decision values above the tolerance. Not capped at rank_max: outside the
  // sampled limits a configuration can exceed it (it is then not singular).
  int rank() const { return rank_; }
  bool singular() const { return rank_ < rank_max(); }
  bool full_rank() const { return rank_ == std::min(m(), n()); }
  // sigma_{rank_max} of Jt (how far, in the 2-norm, Jt is from losing a direction); none when
  // rank_max = 0.
  std::optional<double> sigma_min() const;
  // sigma_{rank_max} of the decision matrix: the value compared with tolerance() (== sigma_min()
  // unless decides_scaled()).
  std::optional<double> decision_sigma_min();
  // sigma_max / sigma_min(m, n) of Jt; none where rank < min(m, n) (infinite).
  std::optional<double> condition() const;
  // sqrt(det(Jt Jt^T)) = the product of the m singular values; 0 where m > n or rank < m.
  double manipulability() const;
  // The classic rank record (singular values of Jt, tolerance, rank, condition, ...).
  RankInfo info() const;

  // Needs::Vectors only. Unit task-space directions (m x (rank_max - rank), orthonormal, rows as
  // the task) the arm cannot move along here but can at generic configurations. After
  // compute_from() (no q to look near) directions no configuration reaches are included.
  Eigen::MatrixXd lost_directions();
  // Orthonormal joint rates that move nothing: n x (n - rank), signs as fix_signs; residual
  // ||Jt N||_2.
  NullSpace null_space() const;

 private:
  // The task Jacobian (and D Jt C) of J_, and the flags of a new configuration.
  void prepare_matrices(Needs needs);
  // The rank once the values of Jt are known (the SVD of D Jt C only where they cannot settle it).
  void decide_from_plain();

  Robot robot_;
  Task task_;
  Target target_;
  JacobianFrame frame_ = JacobianFrame::World;
  TolerancePolicy policy_;
  TaskScale scale_;
  RankMax rank_max_;
  double tolerance_ = 0;
  bool scaled_ = false;
  Eigen::VectorXd row_scale_, col_scale_;  // D (m) and C (n)
  Frames frames_;
  Jacobian J_;
  Eigen::MatrixXd Jt_, Jd_;                            // task Jacobian and the decision matrix D Jt
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_, svd_plain_;  // with U and V (Needs::Vectors)
  SingularValueSolver plain_values_, scaled_values_;   // values only, of Jt and of D Jt C
  bool have_vectors_ = false;
  bool have_plain_ = false;      // the values of Jt are of the current configuration
  bool have_scaled_ = false;     // the values of D Jt C are of the current configuration
  bool vectors_scaled_ = false;  // the singular vectors to use are svd_'s (else svd_plain_'s)
  double bound_ = 1, inverse_bound_ = 1;  // |D| |C| and |D^-1| |C^-1|
  int rank_ = 0;
  Eigen::VectorXd q_;
  bool have_q_ = false;
};

// The scale of a task over the arm (see TaskScale) from `samples` seeded configurations, of the
// Jacobian in `frame`.
TaskScale task_scale(const Robot& robot, const Task& task, const Target& target, int samples = 64,
                     std::uint64_t seed = 0x5eed, JacobianFrame frame = JacobianFrame::World);

}  // namespace moro
