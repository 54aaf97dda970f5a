// moro::SingularValueSolver against Eigen's JacobiSVD (the algorithm it reproduces): the same
// singular values to the bit on random, rank-deficient, scaled and degenerate matrices of every
// task shape (1..6 rows, 1..9 columns, both QR paths); and the cheaper TaskAnalysis modes give
// the decision values and matrices of the full one.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "../src/batch_lanes.hpp"  // internal to the library, tested here
#include "moro/analysis.hpp"
#include "moro/task_analysis.hpp"
#include "test_singularities_robots.hpp"

namespace unity_test_singular_values {

using namespace moro;

namespace {

void expect_bits(const Eigen::MatrixXd& A, SingularValueSolver& solver, const std::string& what) {
  const Eigen::VectorXd eigen = Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues();
  const Eigen::VectorXd& ours = solver.compute(A);
  ASSERT_EQ(ours.size(), eigen.size()) << what;
  EXPECT_EQ(std::memcmp(ours.data(), eigen.data(), sizeof(double) * eigen.size()), 0)
      << what << "\nours  " << ours.transpose() << "\neigen " << eigen.transpose();
}

}  // namespace

TEST(SingularValueSolver, BitIdenticalToJacobiSVD) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  SingularValueSolver solver;  // reused across shapes: sizes change between calls
  for (int m = 1; m <= 6; ++m)
    for (int n = 1; n <= 9; ++n)
      for (int t = 0; t < 12; ++t) {
        Eigen::MatrixXd A(m, n);
        for (Eigen::Index i = 0; i < A.size(); ++i) A.data()[i] = g(rng);
        const int r = t % 4;  // 1: rank 1, 2: rank <= 2, 3: a repeated column
        if (r == 1) A = A.col(0) * A.row(0).cwiseAbs();
        if (r == 2 && m > 2) A.row(m - 1) = A.row(0) - 2 * A.row(1);
        if (r == 3 && n > 1) A.col(n - 1) = A.col(0);
        if (t >= 8) A *= t == 8 ? 1e-200 : t == 9 ? 1e200 : 1.0;
        if (t == 11) A.col(0).setZero();
        expect_bits(A, solver,
                    std::to_string(m) + "x" + std::to_string(n) + " case " + std::to_string(t));
      }
  expect_bits(Eigen::MatrixXd::Zero(6, 6), solver, "zero 6x6");
  expect_bits(Eigen::MatrixXd::Zero(3, 7), solver, "zero 3x7");
  expect_bits(Eigen::MatrixXd::Identity(6, 6), solver, "identity");
}

TEST(SingularValueSolver, BatchGivesTheBitsOfJacobiSVD) {
  // Batches of every count mix sizes (min(m, n) = 1 .. 6, both QR paths), so lanes of one size
  // are grouped, a lone size takes the scalar sweep, and padding lanes appear; among them
  // rank-deficient, scaled, wide-ranging, symmetric, zero, non-finite and 7 x 7 matrices (the
  // JacobiSVD fallback; the values of a matrix with a NaN are undefined, so only their count is
  // compared).
  std::mt19937_64 rng(17);
  std::normal_distribution<double> g;
  std::vector<Eigen::MatrixXd> pool;
  for (int t = 0; t < 400; ++t) {
    const int m = 1 + static_cast<int>(rng() % 6), n = t % 3 ? m : 1 + static_cast<int>(rng() % 9);
    Eigen::MatrixXd A(m, n);
    for (Eigen::Index i = 0; i < A.size(); ++i) A.data()[i] = g(rng);
    if (t % 5 == 1) A = A.col(0) * A.row(0);
    if (t % 5 == 2 && n > 1) A.col(n - 1) = 0.5 * A.col(0);
    if (t % 7 == 3) A *= t % 2 ? 1e-150 : 1e150;
    if (t % 11 == 4) A.setZero();
    if (t % 17 == 6 && m == n) A += A.transpose().eval();  // symmetric blocks: no first rotation
    if (t % 19 == 7)  // entries over 330 decades: subnormal once scaled by the largest
      for (Eigen::Index i = 0; i < A.size(); ++i)
        A.data()[i] *= std::pow(10.0, -static_cast<double>(rng() % 330));
    if (t % 13 == 5) A(0, 0) = std::numeric_limits<double>::quiet_NaN();
    pool.push_back(A);
  }
  pool.push_back(Eigen::MatrixXd::Random(7, 7));
  const int capacity = SingularValueSolver::kMaxBatch + 3;
  std::vector<SingularValueSolver> solvers(static_cast<size_t>(capacity));
  // Two lanes (SSE2), four and eight (AVX, where the CPU has it: else two again).
  struct Restore {
    ~Restore() { detail::set_batch_lanes_for_testing(0); }
  } restore;
  const int widest = detail::batch_lanes();
#if defined(__x86_64__)
  EXPECT_EQ(widest, __builtin_cpu_supports("avx") ? 8 : 2);
#endif
  for (const int lanes : {2, 4, 8}) {
    detail::set_batch_lanes_for_testing(lanes);
    EXPECT_EQ(detail::batch_lanes(), std::min(lanes, widest));
    for (int round = 0; round < 120; ++round) {
      const int count = 1 + round % capacity;
      std::vector<SingularValueSolver*> s;
      std::vector<const Eigen::MatrixXd*> A;
      for (int i = 0; i < count; ++i) {
        // Every other round draws from the 6 x 6 matrices only: full groups of one size.
        const Eigen::MatrixXd* a = &pool[rng() % pool.size()];
        while (round % 2 && a->rows() * a->cols() != 36) a = &pool[rng() % pool.size()];
        A.push_back(a);
        s.push_back(&solvers[static_cast<size_t>(i)]);
      }
      if (round == 0) A[0] = &pool.back();
      SingularValueSolver::compute_batch(s.data(), A.data(), count);
      for (int i = 0; i < count; ++i) {
        const Eigen::VectorXd eigen = Eigen::JacobiSVD<Eigen::MatrixXd>(*A[i]).singularValues();
        const Eigen::VectorXd& ours = s[static_cast<size_t>(i)]->values();
        ASSERT_EQ(ours.size(), eigen.size()) << round << " " << i;
        if (!A[i]->allFinite()) continue;
        EXPECT_EQ(std::memcmp(ours.data(), eigen.data(), sizeof(double) * eigen.size()), 0)
            << lanes << " lanes, round " << round << ", matrix " << i << " of " << count << ", "
            << A[i]->rows() << "x" << A[i]->cols() << "\nours  " << ours.transpose() << "\neigen "
            << eigen.transpose();
      }
    }
  }
}

TEST(SingularValueSolver, ClosedFormOfAScaledRotation) {
  // Q diag(s) R^T with orthogonal Q, R: the values are s, sorted descending.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  Eigen::MatrixXd X(6, 6), Y(7, 7);
  for (Eigen::Index i = 0; i < X.size(); ++i) X.data()[i] = g(rng);
  for (Eigen::Index i = 0; i < Y.size(); ++i) Y.data()[i] = g(rng);
  const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(X).householderQ();
  const Eigen::MatrixXd R = Eigen::HouseholderQR<Eigen::MatrixXd>(Y).householderQ();
  Eigen::VectorXd s(6);
  s << 0.5, 3, 1e-9, 2, 0, 1;
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(6, 7);
  S.diagonal() = s;
  SingularValueSolver solver;
  const Eigen::VectorXd& v = solver.compute(Q * S * R.transpose());
  const double expected[6] = {3, 2, 1, 0.5, 1e-9, 0};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(v(i), expected[i], 1e-14) << i;
}

TEST(TaskAnalysis, CheapModesGiveTheFullModesValues) {
  // A mixed task of an arm with a prismatic joint: decisions are made on D Jt C.
  std::vector<DHJoint> joints(4);
  joints[0].d = 0.4;
  joints[0].alpha = M_PI / 2;
  joints[1].a = 0.3;
  joints[2].type = JointType::Prismatic;
  joints[2].alpha = M_PI / 2;
  joints[2].limits = Limits{0, 0.5};
  joints[3].alpha = -M_PI / 2;
  const Robot robot(joints, "rrpr");
  for (const char* task : {"full", "position", "vx,vy,wz"}) {
    TaskAnalysis full(robot, parse_task(task), Target::tool());
    TaskAnalysis cheap = full, matrix = full;
    std::mt19937_64 rng(11);
    for (int t = 0; t < 40; ++t) {
      Eigen::VectorXd q = random_configuration(robot, rng);
      if (t % 4 == 0) q(1) = 0;  // arm stretched: rank drops
      full.compute(q, TaskAnalysis::Needs::Vectors);
      cheap.compute(q, TaskAnalysis::Needs::DecisionValues);
      matrix.compute(q, TaskAnalysis::Needs::Matrix);
      const Eigen::VectorXd a = full.decision_values(), b = cheap.decision_values();
      ASSERT_EQ(a.size(), b.size());
      EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * a.size()), 0) << task << t;
      EXPECT_EQ(full.rank(), cheap.rank()) << task << t;
      EXPECT_TRUE(full.decision_matrix() == matrix.decision_matrix()) << task << t;
    }
  }
}

}  // namespace unity_test_singular_values
