// Micro-benchmarks of the rank analysis: the singular values of task Jacobians from Eigen's
// JacobiSVD (values only) against moro::SingularValueSolver (the same bits, fixed-size sweeps),
// on a Puma 560's 6 x 6 Jacobians, 3 x 6 position tasks and 6 x 7 Jacobians of a 7-joint arm;
// and what `moro-cli rank` does per configuration. Before timing, every solver result is checked
// to equal JacobiSVD's bit for bit on every matrix of the ring (else the comparison is void:
// abort).
#include <benchmark/benchmark.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "bench_robots.hpp"
#include "moro/analysis.hpp"
#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "moro/robot.hpp"
#include "moro/task_analysis.hpp"

namespace {

using moro_bench::kPi;
using moro_bench::kPuma;
using moro_bench::kSeven;
using moro_bench::make_robot;
constexpr int kRing = 1024;  // configurations cycled through; a power of two

const moro::Robot& puma() {
  static const moro::Robot robot = make_robot(kPuma, "puma560-bench");
  return robot;
}
const moro::Robot& seven() {
  static const moro::Robot robot = make_robot(kSeven, "seven-bench");
  return robot;
}

// n x kRing seeded configurations, uniform in [-pi, pi); every 8th one has q5 = 0 (a wrist
// singularity of both arms), so that the ring has rank-deficient matrices too.
Eigen::MatrixXd make_configurations(int n) {
  std::mt19937_64 rng(20240607);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  Eigen::MatrixXd Q(n, kRing);
  for (int k = 0; k < kRing; ++k)
    for (int i = 0; i < n; ++i) Q(i, k) = (k % 8 == 0 && i == 4) ? 0.0 : u(rng);
  return Q;
}

// The task rows (all, or the first three) of each ring configuration's tool Jacobian.
std::vector<Eigen::MatrixXd> ring(const moro::Robot& robot, int rows) {
  const Eigen::MatrixXd Q = make_configurations(robot.dof());
  std::vector<Eigen::MatrixXd> out;
  moro::Frames f(robot.dof());
  for (int k = 0; k < kRing; ++k) {
    moro::forward(robot, Q.col(k), f);
    out.emplace_back(moro::jacobian(robot, f).topRows(rows));
  }
  return out;
}

const std::vector<Eigen::MatrixXd>& matrices(int which) {
  static const std::vector<Eigen::MatrixXd> full6 = ring(puma(), 6), position = ring(puma(), 3),
                                            full7 = ring(seven(), 6);
  return which == 0 ? full6 : which == 1 ? position : full7;
}

// The alternative measured against it (not used by moro: its values differ from JacobiSVD's in
// the last bits, which would change printed output): one-sided (Hestenes) Jacobi on the columns
// of A (its rows when A is wide), rotations until every pair is orthogonal to eps, values the
// column norms. Fewer divisions and square roots per rotation than the two-sided 2x2 SVD.
template <int L, int D>
void one_sided_jacobi(double* a, double* sv) {  // a: L x D column-major, D <= L
  const double eps = std::numeric_limits<double>::epsilon();
  for (int sweep = 0; sweep < 40; ++sweep) {
    bool rotated = false;
    for (int p = 0; p < D - 1; ++p)
      for (int q = p + 1; q < D; ++q) {
        double* x = a + p * L;
        double* y = a + q * L;
        double alpha = 0, beta = 0, gamma = 0;
        for (int i = 0; i < L; ++i) {
          alpha += x[i] * x[i];
          beta += y[i] * y[i];
          gamma += x[i] * y[i];
        }
        if (!(std::abs(gamma) > eps * std::sqrt(alpha * beta))) continue;
        rotated = true;
        const double zeta = (beta - alpha) / (2 * gamma);
        const double t = std::copysign(1.0, zeta) / (std::abs(zeta) + std::sqrt(1 + zeta * zeta));
        const double c = 1 / std::sqrt(1 + t * t), s = c * t;
        for (int i = 0; i < L; ++i) {
          const double xi = x[i], yi = y[i];
          x[i] = c * xi - s * yi;
          y[i] = s * xi + c * yi;
        }
      }
    if (!rotated) break;
  }
  for (int j = 0; j < D; ++j) {
    double n2 = 0;
    for (int i = 0; i < L; ++i) n2 += a[j * L + i] * a[j * L + i];
    sv[j] = std::sqrt(n2);
  }
  std::sort(sv, sv + D, [](double u, double v) { return u > v; });
}

// 6 x 6 and 3 x 6 (rows orthogonalised: the columns of A^T).
Eigen::VectorXd one_sided_values(const Eigen::MatrixXd& A) {
  double w[36], sv[6];
  if (A.rows() == 6 && A.cols() == 6) {
    Eigen::Map<Eigen::Matrix<double, 6, 6>> W(w);
    W = A;
    one_sided_jacobi<6, 6>(w, sv);
    return Eigen::Map<Eigen::VectorXd>(sv, 6);
  }
  Eigen::Map<Eigen::Matrix<double, 6, 3>> W(w);
  W = A.transpose();
  one_sided_jacobi<6, 3>(w, sv);
  return Eigen::Map<Eigen::VectorXd>(sv, 3);
}

void check_identical() {
  for (int which = 0; which < 3; ++which) {
    std::vector<moro::SingularValueSolver> batch(4);
    moro::SingularValueSolver* s[4] = {&batch[0], &batch[1], &batch[2], &batch[3]};
    const std::vector<Eigen::MatrixXd>& As = matrices(which);
    for (size_t k = 0; k + 4 <= As.size(); k += 4) {
      const Eigen::MatrixXd* A[4] = {&As[k], &As[k + 1], &As[k + 2], &As[k + 3]};
      moro::SingularValueSolver::compute_batch(s, A, 4);
      for (int i = 0; i < 4; ++i) {
        const Eigen::VectorXd eigen = Eigen::JacobiSVD<Eigen::MatrixXd>(*A[i]).singularValues();
        if (batch[static_cast<size_t>(i)].values() != eigen) {
          std::fprintf(stderr, "compute_batch differs from JacobiSVD\n");
          std::abort();
        }
      }
    }
    moro::SingularValueSolver solver;
    for (const Eigen::MatrixXd& A : matrices(which)) {
      const Eigen::VectorXd eigen = Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues();
      const Eigen::VectorXd& ours = solver.compute(A);
      if (ours.size() != eigen.size() ||
          std::memcmp(ours.data(), eigen.data(), sizeof(double) * eigen.size()) != 0) {
        std::fprintf(stderr, "SingularValueSolver differs from JacobiSVD on a %dx%d matrix\n",
                     static_cast<int>(A.rows()), static_cast<int>(A.cols()));
        std::abort();
      }
    }
  }
}

// Arg: 0 = Puma 6 x 6, 1 = Puma position 3 x 6, 2 = 7-joint arm 6 x 7.
void BM_JacobiSVDValues(benchmark::State& state) {
  const std::vector<Eigen::MatrixXd>& As = matrices(static_cast<int>(state.range(0)));
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(As[0].rows(), As[0].cols(), 0);
  int k = 0;
  for (auto _ : state) {
    svd.compute(As[static_cast<size_t>(k)], 0);
    benchmark::DoNotOptimize(svd.singularValues().data());
    k = (k + 1) & (kRing - 1);
  }
}
BENCHMARK(BM_JacobiSVDValues)->Arg(0)->Arg(1)->Arg(2);

void BM_SingularValueSolver(benchmark::State& state) {
  const std::vector<Eigen::MatrixXd>& As = matrices(static_cast<int>(state.range(0)));
  moro::SingularValueSolver solver(As[0].rows(), As[0].cols());
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.compute(As[static_cast<size_t>(k)]).data());
    k = (k + 1) & (kRing - 1);
  }
}
BENCHMARK(BM_SingularValueSolver)->Arg(0)->Arg(1)->Arg(2);

// The same values, Arg(1) matrices per compute_batch call (SIMD lanes); time per matrix.
void BM_SingularValueBatch(benchmark::State& state) {
  const std::vector<Eigen::MatrixXd>& As = matrices(static_cast<int>(state.range(0)));
  const int count = static_cast<int>(state.range(1));
  std::vector<moro::SingularValueSolver> solvers(static_cast<size_t>(count));
  std::vector<moro::SingularValueSolver*> s;
  for (auto& x : solvers) s.push_back(&x);
  std::vector<const Eigen::MatrixXd*> A(static_cast<size_t>(count));
  int k = 0;
  for (auto _ : state) {
    for (int i = 0; i < count; ++i) A[static_cast<size_t>(i)] = &As[static_cast<size_t>(k + i)];
    moro::SingularValueSolver::compute_batch(s.data(), A.data(), count);
    benchmark::DoNotOptimize(solvers[0].values().data());
    k = (k + count) & (kRing - 1);
  }
  state.SetItemsProcessed(state.iterations() * count);
  state.counters["ns_per_matrix"] =
      benchmark::Counter(static_cast<double>(state.iterations() * count),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SingularValueBatch)
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({0, 4})
    ->Args({0, 8})
    ->Args({1, 4})
    ->Args({2, 4});

void BM_OneSidedJacobi(benchmark::State& state) {
  const std::vector<Eigen::MatrixXd>& As = matrices(static_cast<int>(state.range(0)));
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(one_sided_values(As[static_cast<size_t>(k)]).data());
    k = (k + 1) & (kRing - 1);
  }
}
BENCHMARK(BM_OneSidedJacobi)->Arg(0)->Arg(1);

// The largest difference of the one-sided values from JacobiSVD's, relative to sigma_max.
void report_one_sided() {
  for (int which = 0; which < 2; ++which) {
    double worst = 0;
    int differ = 0;
    for (const Eigen::MatrixXd& A : matrices(which)) {
      const Eigen::VectorXd e = Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues();
      const Eigen::VectorXd o = one_sided_values(A);
      worst = std::max(worst, (e - o).cwiseAbs().maxCoeff() / e(0));
      differ += e != o;
    }
    std::printf("one-sided Jacobi, %s: max |difference| / sigma_max %.3g; %d of %d differ\n",
                which == 0 ? "6x6" : "3x6", worst, differ, kRing);
  }
}

// What `moro-cli rank --format=json` does per configuration of a Puma: forward pass, Jacobian,
// singular values of the full task.
void BM_TaskAnalysisValues(benchmark::State& state) {
  moro::TaskAnalysis a(puma(), moro::Task::full(), moro::Target::tool());
  const Eigen::MatrixXd Q = make_configurations(6);
  int k = 0;
  for (auto _ : state) {
    a.compute(Q.col(k), moro::TaskAnalysis::Needs::Values);
    benchmark::DoNotOptimize(a.rank());
    k = (k + 1) & (kRing - 1);
  }
}
BENCHMARK(BM_TaskAnalysisValues);

}  // namespace

int main(int argc, char** argv) {
  check_identical();
  report_one_sided();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
