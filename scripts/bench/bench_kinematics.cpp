// Micro-benchmarks of one forward pass and the Jacobians of a 6-joint arm (a Puma 560 DH table),
// with Orocos KDL's recursive solvers on the same chain for comparison (built with KDL only).
// The configuration changes every iteration (a ring of seeded random configurations) so that
// nothing is constant-folded; results go through benchmark::DoNotOptimize.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "bench_robots.hpp"
#include "moro/analysis.hpp"
#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "moro/robot.hpp"
#include "moro/singularities.hpp"
#include "moro/task_analysis.hpp"

#ifdef MORO_BENCH_KDL
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#endif

namespace {

using moro_bench::DHRow;
using moro_bench::kPi;
using moro_bench::kPuma;
constexpr int kDof = 6;
constexpr int kRing = 1024;  // configurations cycled through; a power of two

// kDof x kRing seeded configurations, uniform in [-pi, pi).
Eigen::MatrixXd make_configurations() {
  std::mt19937_64 rng(20240607);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  Eigen::MatrixXd Q(kDof, kRing);
  for (int k = 0; k < kRing; ++k)
    for (int i = 0; i < kDof; ++i) Q(i, k) = u(rng);
  return Q;
}

const moro::Robot& puma() {
  static const moro::Robot robot = moro_bench::make_robot(kPuma, "puma560-bench");
  return robot;
}
const Eigen::MatrixXd& configurations() {
  static const Eigen::MatrixXd Q = make_configurations();
  return Q;
}

void BM_Forward(benchmark::State& state) {
  const moro::Robot& robot = puma();
  const Eigen::MatrixXd& Q = configurations();
  moro::Frames f(kDof);
  int k = 0;
  for (auto _ : state) {
    moro::forward(robot, Q.col(k), f);
    benchmark::DoNotOptimize(&f.T_tool());
    benchmark::ClobberMemory();
    k = (k + 1) & (kRing - 1);
  }
}
BENCHMARK(BM_Forward);

void BM_ForwardJacobian(benchmark::State& state) {
  const moro::Robot& robot = puma();
  const Eigen::MatrixXd& Q = configurations();
  moro::Frames f(kDof);
  moro::Jacobian J(6, kDof);
  int k = 0;
  for (auto _ : state) {
    moro::forward(robot, Q.col(k), f);
    moro::jacobian(robot, f, J);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    k = (k + 1) & (kRing - 1);
  }
}
BENCHMARK(BM_ForwardJacobian);

// Point Jacobian of a point on link 3 (a centre-of-mass-like offset), after its forward pass.
void BM_ForwardJPoint(benchmark::State& state) {
  const moro::Robot& robot = puma();
  const Eigen::MatrixXd& Q = configurations();
  const Eigen::Vector3d p(-0.0203, -0.0141, 0.070);
  moro::Frames f(kDof);
  moro::Jacobian J(6, kDof);
  int k = 0;
  for (auto _ : state) {
    moro::forward(robot, Q.col(k), f);
    moro::J_point(robot, f, p, 3, J);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    k = (k + 1) & (kRing - 1);
  }
}
BENCHMARK(BM_ForwardJPoint);

// The rank SVD alone (moro::analyse_rank of a bare 6 x 6 Jacobian), Jacobians computed
// beforehand.
void BM_AnalyseRank(benchmark::State& state) {
  const moro::Robot& robot = puma();
  const Eigen::MatrixXd& Q = configurations();
  std::vector<Eigen::MatrixXd> Js;
  moro::Frames f(kDof);
  for (int k = 0; k < kRing; ++k) {
    moro::forward(robot, Q.col(k), f);
    Js.emplace_back(moro::jacobian(robot, f));
  }
  int k = 0;
  for (auto _ : state) {
    moro::RankInfo info = moro::analyse_rank(Js[static_cast<size_t>(k)], std::nullopt, 6);
    benchmark::DoNotOptimize(info.rank);
    benchmark::DoNotOptimize(info.singular_values.data());
    k = (k + 1) & (kRing - 1);
  }
}
BENCHMARK(BM_AnalyseRank);

// What `moro-cli rank` does per configuration: forward pass, Jacobian, one SVD (values only).
void BM_TaskAnalysisValues(benchmark::State& state) {
  moro::TaskAnalysis a(puma(), moro::Task::full(), moro::Target::tool());
  const Eigen::MatrixXd& Q = configurations();
  int k = 0;
  for (auto _ : state) {
    a.compute(Q.col(k), moro::TaskAnalysis::Needs::Values);
    benchmark::DoNotOptimize(a.rank());
    k = (k + 1) & (kRing - 1);
  }
}
BENCHMARK(BM_TaskAnalysisValues);

// What `moro-cli singularities --q` does per configuration: the same, with U and V, then lost
// directions and null motions read from that one SVD.
void BM_SingularityCheck(benchmark::State& state) {
  moro::TaskAnalysis a(puma(), moro::Task::full(), moro::Target::tool());
  const Eigen::MatrixXd& Q = configurations();
  int k = 0;
  for (auto _ : state) {
    const moro::SingularityCheck c = moro::check_singularity(a, Q.col(k));
    benchmark::DoNotOptimize(c.null_motions.data());
    k = (k + 1) & (kRing - 1);
  }
}
BENCHMARK(BM_SingularityCheck);

// For comparison: the same singular values from a fixed-size 6 x 6 JacobiSVD (no heap, loops
// unrolled), what a 6-joint full-task analysis could use instead of the dynamic-size one.
void BM_JacobiSVDFixed6x6(benchmark::State& state) {
  const moro::Robot& robot = puma();
  const Eigen::MatrixXd& Q = configurations();
  std::vector<Eigen::Matrix<double, 6, 6>> Js(kRing);
  moro::Frames f(kDof);
  for (int k = 0; k < kRing; ++k) {
    moro::forward(robot, Q.col(k), f);
    Js[static_cast<size_t>(k)] = moro::jacobian(robot, f);
  }
  int k = 0;
  for (auto _ : state) {
    Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>, Eigen::NoQRPreconditioner> svd(
        Js[static_cast<size_t>(k)]);
    benchmark::DoNotOptimize(svd.singularValues().data());
    k = (k + 1) & (kRing - 1);
  }
}
BENCHMARK(BM_JacobiSVDFixed6x6);

#ifdef MORO_BENCH_KDL
KDL::Chain make_kdl_puma() {
  KDL::Chain chain;
  for (const DHRow& r : kPuma)
    chain.addSegment(
        KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(r.a, r.alpha, r.d, r.theta)));
  return chain;
}

std::vector<KDL::JntArray> kdl_configurations() {
  const Eigen::MatrixXd& Q = configurations();
  std::vector<KDL::JntArray> qs;
  for (int k = 0; k < kRing; ++k) {
    KDL::JntArray q(kDof);
    q.data = Q.col(k);
    qs.push_back(q);
  }
  return qs;
}

// KDL's Jacobian (reference point at the tool tip, base axes) and tool pose must equal ours to
// round-off on every configuration of the ring, else the comparison is void: abort.
void check_kdl_agrees() {
  const moro::Robot& robot = puma();
  const Eigen::MatrixXd& Q = configurations();
  const KDL::Chain chain = make_kdl_puma();
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  const auto qs = kdl_configurations();
  moro::Frames f(kDof);
  moro::Jacobian J(6, kDof);
  KDL::Frame T;
  KDL::Jacobian Jk(kDof);
  double worst = 0;
  for (int k = 0; k < kRing; ++k) {
    moro::forward(robot, Q.col(k), f);
    moro::jacobian(robot, f, J);
    if (fk.JntToCart(qs[static_cast<size_t>(k)], T) < 0 ||
        jac.JntToJac(qs[static_cast<size_t>(k)], Jk) < 0) {
      std::fprintf(stderr, "KDL solver failed at configuration %d\n", k);
      std::abort();
    }
    for (int r = 0; r < 3; ++r) {
      worst = std::max(worst, std::abs(T.p(r) - f.T_tool().p(r)));
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(T.M(r, c) - f.T_tool().R(r, c)));
    }
    worst = std::max(worst, (Jk.data - J).cwiseAbs().maxCoeff());
  }
  if (!(worst < 1e-12)) {
    std::fprintf(stderr, "KDL and moro disagree: max |difference| %.3g over %d configurations\n",
                 worst, kRing);
    std::abort();
  }
  std::fprintf(stderr, "KDL check: tool pose and Jacobian agree within %.3g on %d configurations\n",
               worst, kRing);
}

void BM_KDL_ForwardJacobian(benchmark::State& state) {
  const KDL::Chain chain = make_kdl_puma();
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  const auto qs = kdl_configurations();
  KDL::Frame T;
  KDL::Jacobian J(kDof);
  int k = 0;
  for (auto _ : state) {
    fk.JntToCart(qs[static_cast<size_t>(k)], T);
    jac.JntToJac(qs[static_cast<size_t>(k)], J);
    benchmark::DoNotOptimize(&T);
    benchmark::DoNotOptimize(J.data.data());
    benchmark::ClobberMemory();
    k = (k + 1) & (kRing - 1);
  }
}
BENCHMARK(BM_KDL_ForwardJacobian);

void BM_KDL_Forward(benchmark::State& state) {
  const KDL::Chain chain = make_kdl_puma();
  KDL::ChainFkSolverPos_recursive fk(chain);
  const auto qs = kdl_configurations();
  KDL::Frame T;
  int k = 0;
  for (auto _ : state) {
    fk.JntToCart(qs[static_cast<size_t>(k)], T);
    benchmark::DoNotOptimize(&T);
    benchmark::ClobberMemory();
    k = (k + 1) & (kRing - 1);
  }
}
BENCHMARK(BM_KDL_Forward);

void BM_KDL_Jacobian(benchmark::State& state) {
  const KDL::Chain chain = make_kdl_puma();
  KDL::ChainJntToJacSolver jac(chain);
  const auto qs = kdl_configurations();
  KDL::Jacobian J(kDof);
  int k = 0;
  for (auto _ : state) {
    jac.JntToJac(qs[static_cast<size_t>(k)], J);
    benchmark::DoNotOptimize(J.data.data());
    benchmark::ClobberMemory();
    k = (k + 1) & (kRing - 1);
  }
}
BENCHMARK(BM_KDL_Jacobian);
#endif

}  // namespace

int main(int argc, char** argv) {
#ifdef MORO_BENCH_KDL
  check_kdl_agrees();
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
