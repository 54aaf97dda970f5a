#include "moro/analysis.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "batch_lanes.hpp"
#include "jacobi_lanes_packs.hpp"

namespace moro {

const char* const kRowNames[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};

std::vector<std::string> Task::names() const {
  std::vector<std::string> out;
  for (int r : rows) out.emplace_back(kRowNames[r]);
  return out;
}

Task parse_task(const std::string& text) {
  if (text == "full") return Task::full();
  if (text == "position") return {{0, 1, 2}};
  if (text == "orientation") return {{3, 4, 5}};
  const std::string expected =
      "expected full, position, orientation or a comma list of vx,vy,vz,wx,wy,wz, got '";
  Task t;
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? comma : comma - start);
    const size_t b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    item = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    const auto* it = std::find_if(std::begin(kRowNames), std::end(kRowNames),
                                  [&](const char* n) { return item == n; });
    if (it == std::end(kRowNames)) throw std::invalid_argument(expected + text + "'");
    const int row = static_cast<int>(it - std::begin(kRowNames));
    if (std::find(t.rows.begin(), t.rows.end(), row) != t.rows.end())
      throw std::invalid_argument("expected each task row at most once, got '" + item +
                                  "' twice in '" + text + "'");
    t.rows.push_back(row);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return t;
}

Eigen::MatrixXd task_jacobian(const Jacobian& J, const Task& task) {
  Eigen::MatrixXd Jt;
  task_jacobian(J, task, Jt);
  return Jt;
}

void task_jacobian(const Jacobian& J, const Task& task, Eigen::MatrixXd& Jt) {
  Jt.resize(task.size(), J.cols());
  for (int r = 0; r < task.size(); ++r) Jt.row(r) = J.row(task.rows[static_cast<size_t>(r)]);
}

namespace {

// Diagonalises the D x D column-major work matrix w by two-sided Jacobi rotations, the
// floating-point operations of Eigen 3.4's JacobiSVD::compute (step 2) and of the helpers it calls
// (real_2x2_jacobi_svd, JacobiRotation::makeJacobi, apply_rotation_in_the_plane) in their order,
// so that the diagonal is bit-identical. Without FMA contraction (the build's x86-64 baseline)
// Eigen's vectorised rotation gives the same bits as this scalar one.
template <int D>
void jacobi_diagonalise(double* w) {
  auto W = [w](int r, int c) -> double& { return w[c * D + r]; };
  const double precision = 2 * std::numeric_limits<double>::epsilon();
  const double consider_as_zero = (std::numeric_limits<double>::min)();
  double max_diag = 0;
  for (int i = 0; i < D; ++i) max_diag = std::max(max_diag, std::abs(W(i, i)));
  bool finished = false;
  while (!finished) {
    finished = true;
    for (int p = 1; p < D; ++p) {
      for (int q = 0; q < p; ++q) {
        const double threshold = std::max(consider_as_zero, precision * max_diag);
        if (!(std::abs(W(p, q)) > threshold || std::abs(W(q, p)) > threshold)) continue;
        finished = false;
        // real_2x2_jacobi_svd: a rotation making the 2x2 block symmetric, then makeJacobi.
        double m00 = W(p, p), m01 = W(p, q), m10 = W(q, p), m11 = W(q, q);
        double c1, s1;
        const double t = m00 + m11, d = m10 - m01;
        if (std::abs(d) < consider_as_zero) {
          s1 = 0;
          c1 = 1;
        } else {
          const double u = t / d;
          const double tmp = std::sqrt(1.0 + u * u);
          s1 = 1.0 / tmp;
          c1 = u / tmp;
        }
        if (!(c1 == 1 && s1 == 0)) {
          const double x0 = m00, y0 = m10, x1 = m01, y1 = m11;
          m00 = c1 * x0 + s1 * y0;
          m10 = -s1 * x0 + c1 * y0;
          m01 = c1 * x1 + s1 * y1;
          m11 = -s1 * x1 + c1 * y1;
        }
        double cr, sr;
        const double deno = 2 * std::abs(m01);
        if (deno < consider_as_zero) {
          cr = 1;
          sr = 0;
        } else {
          const double tau = (m00 - m11) / deno;
          const double wt = std::sqrt(tau * tau + 1.0);
          const double tt = tau > 0 ? 1.0 / (tau + wt) : 1.0 / (tau - wt);
          const double sign_t = tt > 0 ? 1.0 : -1.0;
          const double n = 1.0 / std::sqrt(tt * tt + 1.0);
          // Eigen's y / |y| is exactly +-1 here (y finite, |y| >= DBL_MIN / 2): one division less.
          sr = -sign_t * std::copysign(1.0, m01) * std::abs(tt) * n;
          cr = n;
        }
        // j_left = rot1 * j_right^T; applied to rows p, q.
        const double cl = c1 * cr - s1 * -sr;
        const double sl = c1 * -sr + s1 * cr;
        if (!(cl == 1 && sl == 0))
          for (int i = 0; i < D; ++i) {
            const double x = W(p, i), y = W(q, i);
            W(p, i) = cl * x + sl * y;
            W(q, i) = -sl * x + cl * y;
          }
        // j_right on columns p, q (Eigen applies its transpose in the plane).
        const double c = cr, s = -sr;
        if (!(c == 1 && s == 0))
          for (int i = 0; i < D; ++i) {
            const double x = W(i, p), y = W(i, q);
            W(i, p) = c * x + s * y;
            W(i, q) = -s * x + c * y;
          }
        max_diag = std::max(max_diag, std::max(std::abs(W(p, p)), std::abs(W(q, q))));
      }
    }
  }
}

// jacobi_diagonalise<D> for D = 2 .. 6 (D = 1 is diagonal already).
void diagonalise(int D, double* w) {
  switch (D) {
    case 2:
      return jacobi_diagonalise<2>(w);
    case 3:
      return jacobi_diagonalise<3>(w);
    case 4:
      return jacobi_diagonalise<4>(w);
    case 5:
      return jacobi_diagonalise<5>(w);
    case 6:
      return jacobi_diagonalise<6>(w);
    default:
      return;
  }
}

}  // namespace

SingularValueSolver::SingularValueSolver(Eigen::Index rows, Eigen::Index cols)
    : scaled_(std::max(rows, cols), std::min(rows, cols)),
      qr_(std::max(rows, cols), std::min(rows, cols)),
      fallback_(rows, cols),
      values_(std::min(rows, cols)) {}

int SingularValueSolver::prepare(const Eigen::Ref<const Eigen::MatrixXd>& A, double* w) {
  const Eigen::Index rows = A.rows(), cols = A.cols(), k = std::min(rows, cols);
  double scale = 0;
  bool finite = true;
  for (Eigen::Index c = 0; c < cols; ++c)
    for (Eigen::Index r = 0; r < rows; ++r) {
      const double a = std::abs(A(r, c));
      finite = finite && std::isfinite(a);
      scale = std::max(scale, a);
    }
  if (k > 6 || !finite) {
    fallback_.compute(A, 0);
    values_ = fallback_.singularValues();
    return -1;
  }
  if (scale == 0) scale = 1;
  scale_ = scale;
  const int D = static_cast<int>(k);
  if (rows == cols) {
    for (int c = 0; c < D; ++c)
      for (int r = 0; r < D; ++r) w[c * D + r] = A(r, c) / scale;
  } else {
    // JacobiSVD's R-SVD step: the column-pivoting QR of the longer side, then the triangle of R
    // (its transpose when A is wide).
    if (rows > cols)
      scaled_ = A / scale;
    else
      scaled_ = A.transpose() / scale;
    qr_.compute(scaled_);
    const Eigen::MatrixXd& R = qr_.matrixQR();
    for (int c = 0; c < D; ++c)
      for (int r = 0; r < D; ++r) {
        const bool upper = r <= c;
        w[c * D + r] = rows > cols ? (upper ? R(r, c) : 0.0) : (r >= c ? R(c, r) : 0.0);
      }
  }
  return D;
}

void SingularValueSolver::finish(const double* diagonal, int D) {
  values_.resize(D);
  for (int i = 0; i < D; ++i) values_(i) = std::abs(diagonal[i]);
  values_ *= scale_;
  // Selection sort, the first of equal maxima first, stopping at the zeros (as JacobiSVD).
  for (int i = 0; i < D; ++i) {
    int pos = i;
    for (int j = i + 1; j < D; ++j)
      if (values_(j) > values_(pos)) pos = j;
    if (values_(pos) == 0) break;
    if (pos != i) std::swap(values_(i), values_(pos));
  }
}

void SingularValueSolver::finish_alone(double* w, int D) {
  diagonalise(D, w);
  double diagonal[6];
  for (int i = 0; i < D; ++i) diagonal[i] = w[i * D + i];
  finish(diagonal, D);
}

const Eigen::VectorXd& SingularValueSolver::compute(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  double w[36];
  const int D = prepare(A, w);
  if (D >= 0) finish_alone(w, D);
  return values_;
}

namespace detail {
namespace {
std::atomic<int> lanes_override{0};
}
int batch_lanes() {
#ifdef MORO_JACOBI_LANES_X86
#ifdef MORO_AVX_LANES  // jacobi_lanes_avx.cpp is compiled for AVX
  static const int widest = __builtin_cpu_supports("avx") ? 8 : 2;
#else
  static const int widest = 2;
#endif
  const int given = lanes_override.load(std::memory_order_relaxed);
  return given ? std::min(given, widest) : widest;
#else
  return 1;
#endif
}
void set_batch_lanes_for_testing(int lanes) {
  lanes_override.store(lanes, std::memory_order_relaxed);
}
}  // namespace detail

void SingularValueSolver::compute_batch(SingularValueSolver* const* solvers,
                                        const Eigen::MatrixXd* const* A, int count) {
#ifdef MORO_JACOBI_LANES_X86
  const int most = detail::batch_lanes();
  double w[kMaxBatch][36];
  int D[kMaxBatch];
  for (int start = 0; start < count; start += kMaxBatch) {
    const int size = std::min(count - start, kMaxBatch);
    for (int i = 0; i < size; ++i) D[i] = solvers[start + i]->prepare(*A[start + i], w[i]);
    // Lanes of equal size go together, L at a time; a lone one takes the scalar sweep.
    bool done[kMaxBatch] = {};
    for (int i = 0; i < size; ++i) {
      if (done[i] || D[i] < 0) continue;
      int group[kMaxBatch], g = 0;
      for (int j = i; j < size && g < most; ++j)
        if (!done[j] && D[j] == D[i]) group[g++] = j;
      const int L = g <= 2 ? 2 : g <= 4 ? 4 : 8;
      const int d = D[i];
      if (g == 1) {
        solvers[start + i]->finish_alone(w[i], d);
        done[i] = true;
        continue;
      }
      alignas(32) double lanes[36 * 8] = {};  // lanes beyond g stay zero: never rotated
      for (int l = 0; l < g; ++l)
        for (int e = 0; e < d * d; ++e) lanes[e * L + l] = w[group[l]][e];
      if (L == 2)
        detail::jacobi_lanes<detail::Sse2Pack>(d, lanes);
      else
        detail::jacobi_lanes_avx(L, d, lanes);
      for (int l = 0; l < g; ++l) {
        double diagonal[6];
        for (int k = 0; k < d; ++k) diagonal[k] = lanes[(k * d + k) * L + l];
        solvers[start + group[l]]->finish(diagonal, d);
        done[group[l]] = true;
      }
    }
  }
#else
  for (int i = 0; i < count; ++i) solvers[i]->compute(*A[i]);
#endif
}

void analyse_rank(const Eigen::VectorXd& sv, int m, int n, std::optional<double> tol, int rank_max,
                  RankInfo& info) {
  info.singular_values = sv;
  const double smax = sv.size() ? sv(0) : 0.0;
  info.tolerance_given = tol.has_value();
  info.tolerance = tol ? *tol : std::max(m, n) * std::numeric_limits<double>::epsilon() * smax;
  int r = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv(i) > info.tolerance) ++r;
  info.rank_max = rank_max;
  info.rank = std::min(r, rank_max);
  info.singular = info.rank < rank_max;
  const int k = std::min(m, n);
  info.full_rank = info.rank == k;
  info.condition.reset();
  if (info.full_rank && k > 0 && sv(k - 1) > 0) info.condition = smax / sv(k - 1);
  // sqrt(det(J J^T)) is the product of the m singular values (all of them when m <= n).
  info.manipulability = 0;
  if (m <= n && info.rank == m) {
    double prod = 1;
    for (int i = 0; i < m; ++i) prod *= sv(i);
    info.manipulability = prod;
  }
}

RankInfo analyse_rank(const Eigen::VectorXd& sv, int m, int n, std::optional<double> tol,
                      int rank_max) {
  RankInfo info;
  analyse_rank(sv, m, n, tol, rank_max, info);
  return info;
}

RankInfo analyse_rank(const Eigen::MatrixXd& Jt, std::optional<double> tol, int rank_max) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jt);
  return analyse_rank(svd.singularValues(), static_cast<int>(Jt.rows()),
                      static_cast<int>(Jt.cols()), tol, rank_max);
}

Limits sampling_range(const Robot& robot, int i) {
  const DHJoint& j = robot.joint(i);
  if (j.limits) return *j.limits;
  if (j.type == JointType::Revolute) return {-M_PI, M_PI};
  double reach = 0;
  for (const DHJoint& r : robot.joints()) reach += std::abs(r.a) + std::abs(r.d);
  reach = std::max(1.0, reach);
  return {-reach, reach};
}

Eigen::VectorXd random_configuration(const Robot& robot, std::mt19937_64& rng) {
  Eigen::VectorXd q(robot.dof());
  for (int i = 1; i <= robot.dof(); ++i) {
    const Limits r = sampling_range(robot, i);
    // Our own uniform map keeps the stream identical across standard libraries.
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    q(i - 1) = r.lo + u * (r.hi - r.lo);
  }
  return q;
}

std::string RankMax::method() const {
  std::ostringstream os;
  os << "sampled: the largest rank at " << samples << " seeded random configuration"
     << (samples == 1 ? "" : "s") << " within the joint limits (seed " << seed
     << "), sigma counted above " << relative_tolerance << " * S";
  return os.str();
}

void fix_signs(Eigen::MatrixXd& vectors) {
  for (Eigen::Index c = 0; c < vectors.cols(); ++c) {
    Eigen::Index imax = 0;
    for (Eigen::Index r = 1; r < vectors.rows(); ++r)
      if (std::abs(vectors(r, c)) > std::abs(vectors(imax, c)) + 1e-12) imax = r;
    if (vectors(imax, c) < 0) vectors.col(c) *= -1.0;
  }
}

NullSpace null_space(const Eigen::MatrixXd& Jt, int rank) {
  const Eigen::Index n = Jt.cols();
  if (rank < 0 || rank > std::min(Jt.rows(), n))
    throw std::invalid_argument("expected a rank in 0..min(m, n), got " + std::to_string(rank));
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jt, Eigen::ComputeFullV);
  NullSpace ns;
  ns.rank = rank;
  ns.basis = svd.matrixV().rightCols(n - rank);
  fix_signs(ns.basis);
  if (ns.basis.cols() > 0 && Jt.rows() > 0) {
    const Eigen::MatrixXd JN = Jt * ns.basis;
    ns.residual = Eigen::JacobiSVD<Eigen::MatrixXd>(JN).singularValues()(0);
  }
  return ns;
}

Eigen::VectorXd project_onto_null_space(const NullSpace& ns, const Eigen::VectorXd& qd) {
  if (qd.size() != ns.basis.rows())
    throw std::invalid_argument("expected " + std::to_string(ns.basis.rows()) +
                                " joint rates, got " + std::to_string(qd.size()));
  return ns.basis * (ns.basis.transpose() * qd);
}

}  // namespace moro
