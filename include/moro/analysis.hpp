// Task Jacobians and their numerical analysis: rank, singular values, null space
// (docs/analysis.md). A task Jacobian is m x n: m selected rows of the 6 x n geometric Jacobian
// (vx,vy,vz in length/s per joint rate, wx,wy,wz in rad/s per joint rate), n joints.
#pragma once

#include <Eigen/Core>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "moro/jacobian.hpp"
#include "moro/robot.hpp"

namespace moro {

// A selection of Jacobian rows, in the order wanted: 0..5 = vx,vy,vz,wx,wy,wz.
struct Task {
  std::vector<int> rows;
  static Task full() { return {{0, 1, 2, 3, 4, 5}}; }
  int size() const { return static_cast<int>(rows.size()); }
  std::vector<std::string> names() const;
};

// Parses `full`, `position`, `orientation` or a comma list of vx,vy,vz,wx,wy,wz (no repeats,
// blanks around names allowed). Throws std::invalid_argument "expected ..., got '...'".
Task parse_task(const std::string& text);
extern const char* const kRowNames[6];

// The m x n task Jacobian: the rows of J that the task selects, in task order.
Eigen::MatrixXd task_jacobian(const Jacobian& J, const Task& task);
// As above into Jt (no allocation once Jt has the right size).
void task_jacobian(const Jacobian& J, const Task& task, Eigen::MatrixXd& Jt);

// The singular values (descending, min(m, n) of them, in the unit of the entries) of an m x n
// matrix, bit for bit those of Eigen::JacobiSVD<MatrixXd> (same column-pivoting QR of the
// longer side, same two-sided Jacobi rotations, same order), without U or V and without heap
// allocation once sized: 1.1-1.4x faster for min(m, n) <= 6 (a task Jacobian), the Jacobi
// sweeps running on a fixed-size work matrix. Larger or non-finite input goes to JacobiSVD.
class SingularValueSolver {
 public:
  // compute_batch diagonalises up to this many matrices side by side.
  static constexpr int kMaxBatch = 8;

  SingularValueSolver() = default;
  SingularValueSolver(Eigen::Index rows, Eigen::Index cols);
  const Eigen::VectorXd& compute(const Eigen::Ref<const Eigen::MatrixXd>& A);
  const Eigen::VectorXd& values() const { return values_; }
  // solvers[i]->compute(*A[i]) for i < count, the same bits, but the Jacobi sweeps of matrices
  // of equal min(m, n) run side by side in SIMD lanes (up to 8 with AVX, else 2 on x86-64; one
  // after the other elsewhere): a sweep is a chain of divisions and square roots, and a lane adds
  // little to it (6 x 6: 2.1 us per matrix for 8, 6.5 us alone). The solvers must be distinct (a
  // solver given twice keeps the values of its last matrix).
  static void compute_batch(SingularValueSolver* const* solvers, const Eigen::MatrixXd* const* A,
                            int count);

 private:
  // Scales A into the min(m, n)^2 work matrix w and returns its size; -1 when the values were
  // computed by the JacobiSVD fallback (larger or non-finite input).
  int prepare(const Eigen::Ref<const Eigen::MatrixXd>& A, double* w);
  // The values from the diagonal of the diagonalised work matrix.
  void finish(const double* diagonal, int D);
  // The scalar sweep on w (from prepare), then finish.
  void finish_alone(double* w, int D);

  Eigen::MatrixXd scaled_;  // A / max |a_ij|, transposed when A has more columns than rows
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_;
  Eigen::JacobiSVD<Eigen::MatrixXd> fallback_;
  Eigen::VectorXd values_;
  double scale_ = 1;
};

// Singular values and rank of a task Jacobian, as docs/cli.md defines them.
struct RankInfo {
  Eigen::VectorXd singular_values;  // descending, min(m, n) of them
  double tolerance = 0;             // sigma > tolerance counts towards the rank
  bool tolerance_given = false;     // --tol given, else the default of the producer
  int rank = 0;                     // never above rank_max
  int rank_max = 0;
  bool singular = false;            // rank < rank_max
  bool full_rank = false;           // rank == min(m, n) (moro's definition of "not singular")
  std::optional<double> condition;  // sigma_max / sigma_min; none where rank < min(m, n)
  double manipulability = 0;        // sqrt(det(J J^T)); 0 where m > n or rank < m
};

// Rank analysis of a bare m x n matrix Jt. tol: absolute tolerance, or none for the bare-matrix
// default max(m,n)*eps*sigma_max. The counted rank is capped at rank_max. For an arm, use
// TaskAnalysis (task_analysis.hpp): its tolerance is unit-free and never collapses; every
// moro-cli command decides ranks there.
RankInfo analyse_rank(const Eigen::MatrixXd& Jt, std::optional<double> tol, int rank_max);
// As above, from singular values already computed (descending).
RankInfo analyse_rank(const Eigen::VectorXd& singular_values, int m, int n,
                      std::optional<double> tol, int rank_max);
// As above into `out`, reusing its storage (no allocation once sizes match).
void analyse_rank(const Eigen::VectorXd& singular_values, int m, int n, std::optional<double> tol,
                  int rank_max, RankInfo& out);

// The range joint i (1-based) is sampled from: its limits, else (-pi, pi] for revolute joints
// and [-L, L] for prismatic ones, L = max(1, sum of |a| + |d| over the table).
Limits sampling_range(const Robot& robot, int i);
// A configuration drawn uniformly within the sampling ranges.
Eigen::VectorXd random_configuration(const Robot& robot, std::mt19937_64& rng);

// How rank_max was obtained, for the output.
struct RankMax {
  int rank_max = 0;
  int samples = 0;    // configurations asked for
  int evaluated = 0;  // configurations evaluated (stops early once rank_max = min(m, n))
  std::uint64_t seed = 0;
  double relative_tolerance = 0;
  std::string method() const;
};
// The largest rank of the task Jacobian of `target` over seeded generic configurations within the
// limits (deterministic), under the default tolerance policy of TaskAnalysis (task_analysis.hpp):
// sigmas of D J above 1e-10 * S count, S the task's scale over the arm (unit-free).
RankMax estimate_rank_max(const Robot& robot, const Task& task, const Target& target,
                          int samples = 64, std::uint64_t seed = 0x5eed);

// Orthonormal basis of the null space of Jt (n x (n - rank)), columns ordered as the SVD gives
// them, each with its largest-magnitude entry positive (same input, same bytes).
struct NullSpace {
  Eigen::MatrixXd basis;  // n x dimension
  int rank = 0;
  double residual = 0;  // ||Jt * basis||_2 (spectral norm; 0 for an empty basis)
};
// rank: the rank to use (from analyse_rank); the basis spans the right singular vectors beyond it.
NullSpace null_space(const Eigen::MatrixXd& Jt, int rank);
// The null-space component of a joint velocity: (I - Jt^+ Jt) qd = N N^T qd, with Jt^+ the
// pseudo-inverse thresholded at the same rank. qd: n joint rates.
Eigen::VectorXd project_onto_null_space(const NullSpace& ns, const Eigen::VectorXd& qd);

// Gives each column its largest-magnitude entry positive (first such entry on ties).
void fix_signs(Eigen::MatrixXd& vectors);

}  // namespace moro
