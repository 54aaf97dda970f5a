// Internals shared by the singularity check and search: the singular-value evaluator, lost
// directions and geometric facts.
#pragma once

#include <Eigen/Core>
#include <Eigen/SVD>
#include <random>
#include <string>
#include <vector>

#include "moro/kinematics.hpp"
#include "moro/singularities.hpp"
#include "moro/task_analysis.hpp"

namespace moro::detail {

// Evaluates the decision matrix of the task analysis (D Jt C: the task Jacobian with angular rows
// and prismatic columns scaled by the arm's length where units mix, see TaskAnalysis) and its
// singular values at configurations of one robot. Every decision (rank, level) is the
// TaskAnalysis one.
class Evaluator {
 public:
  // rank_max < 0: estimated by the task analysis.
  Evaluator(const Robot& robot, const SingularityOptions& opts, int rank_max);

  const Robot& robot() const { return analysis_.robot(); }
  int m() const { return analysis_.m(); }
  int n() const { return analysis_.n(); }
  int rank_max() const { return analysis_.rank_max(); }
  const SingularityOptions& options() const { return opts_; }
  TaskAnalysis& analysis() { return analysis_; }

  // The decision matrix (m x n) at q.
  const Eigen::MatrixXd& task_J(const Eigen::VectorXd& q);
  // Its singular values at q, descending (min(m, n)).
  const Eigen::VectorXd& sigmas(const Eigen::VectorXd& q);
  // The absolute tolerance of the analysis (constant per run).
  double tolerance() const;
  // Rank as TaskAnalysis counts it (decision values above the tolerance).
  int rank(const Eigen::VectorXd& sv) const;
  int rank_at(const Eigen::VectorXd& q) { return rank(sigmas(q)); }
  // sigma_{k+1} / tolerance at q: <= 1 means rank <= k (k < min(m, n)); large means rank > k.
  double level(const Eigen::VectorXd& q, int k);
  // sigma_{k+1} / S at q (S the task's scale): the unit-free distance that the search minimises.
  double relative_sigma(const Eigen::VectorXd& q, int k);

  // The range searched for joint j (1-based) and whether it wraps around (a revolute joint
  // without limits: (-pi, pi]).
  Limits range(int j) const { return ranges_[static_cast<size_t>(j - 1)]; }
  bool wraps(int j) const { return wraps_[static_cast<size_t>(j - 1)]; }
  // The unit steps of joint j are measured in: 1 rad for a revolute joint, range / 2pi for a
  // prismatic one (so that "0.1" means as much motion for both).
  double unit(int j) const { return units_[static_cast<size_t>(j - 1)]; }
  // Wraps or clamps q_j into its range.
  double normalise(int j, double x) const;

 private:
  SingularityOptions opts_;
  TaskAnalysis analysis_;
  std::vector<Limits> ranges_;
  std::vector<bool> wraps_;
  std::vector<double> units_;
  Eigen::MatrixXd Jd_;
};

// Uniform double in [0, 1) from the generator, identical across standard libraries.
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Unit task-space directions lost at q (m x (rank_max - rank)); see SingularityCheck.
Eigen::MatrixXd lost_directions_at(Evaluator& ev, const Eigen::VectorXd& q, std::uint64_t seed);

// Geometric facts that hold at q but not at a nearby regular configuration.
std::vector<GeometricFact> geometric_facts(Evaluator& ev, const Eigen::VectorXd& q,
                                           std::uint64_t seed);

// Orders facts most characteristic of a family first (see SingularFamily::geometry).
void rank_facts(std::vector<GeometricFact>& facts, const std::vector<int>& depends_on);

// Every value x of joint j in its range with rank <= k at q (q_j replaced by x), sorted.
std::vector<double> solve_joint(Evaluator& ev, Eigen::VectorXd q, int j, int k, int scan = 256);

// A solved value of joint j tidied: revolute multiples of pi/2 (prismatic: 0) within 1e-10
// snap to their exact value; -pi becomes pi on a wrapping joint.
double snap_value(const Evaluator& ev, int j, double x);

}  // namespace moro::detail
