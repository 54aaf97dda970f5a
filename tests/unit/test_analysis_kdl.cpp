// Rank, singular values and null spaces of task Jacobians checked against an independent
// implementation: Orocos KDL's Jacobian solver (its own chain of DH frames) and its Householder
// SVD (svd_eigen_HH), over the published robots in robots/ and random DH tables. KDL is
// required (tests/CMakeLists.txt), so this oracle cannot vanish silently.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/utilities/svd_eigen_HH.hpp>
#include <random>

#include "kdl_chain.hpp"
#include "moro/analysis.hpp"
#include "moro/frames.hpp"
#include "moro/kinematics.hpp"
#include "moro/robot_file.hpp"
#include "moro/task_analysis.hpp"
#include "random_robot.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_analysis_kdl {

namespace {
using moro::Robot;

using moro::test::kdl_chain;
using moro::test::to_kdl;

// 6 x n geometric Jacobian from KDL (zero columns after k).
Eigen::MatrixXd kdl_jacobian(const Robot& r, const Eigen::VectorXd& q, int k,
                             const KDL::Frame& tip) {
  const KDL::Chain chain = kdl_chain(r, k, tip);
  KDL::ChainJntToJacSolver solver(chain);
  KDL::JntArray qk(static_cast<unsigned>(k));
  for (int i = 0; i < k; ++i) qk(static_cast<unsigned>(i)) = q(i);
  KDL::Jacobian J(static_cast<unsigned>(k));
  EXPECT_GE(solver.JntToJac(qk, J), 0);
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(6, r.dof());
  out.leftCols(k) = J.data;
  return out;
}

// Singular values (descending) and an orthonormal basis of the row space of A (m x n), from
// KDL's SVD of whichever of A, A^T has at least as many rows as columns. `rank` counts sigmas
// above rel * scale (scale: the larger of sigma_max and `scale`).
struct KdlSvd {
  Eigen::VectorXd sigma;
  Eigen::MatrixXd row_space;
};
KdlSvd kdl_svd(const Eigen::MatrixXd& A, int rank) {
  const bool tall = A.rows() >= A.cols();
  const Eigen::MatrixXd B = tall ? A : Eigen::MatrixXd(A.transpose());
  Eigen::MatrixXd U(B.rows(), B.cols()), V(B.cols(), B.cols());
  Eigen::VectorXd S(B.cols()), tmp(B.cols());
  EXPECT_EQ(KDL::svd_eigen_HH(B, U, S, V, tmp), 0);
  std::vector<int> order(static_cast<size_t>(S.size()));
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return S(a) > S(b); });
  KdlSvd out;
  out.sigma.resize(S.size());
  // Row space of A: columns of V (A tall) or of U (A^T tall) for the `rank` largest sigmas.
  const Eigen::MatrixXd& W = tall ? V : U;
  out.row_space.resize(A.cols(), rank);
  for (Eigen::Index i = 0; i < S.size(); ++i) {
    out.sigma(i) = S(order[static_cast<size_t>(i)]);
    if (i < rank) out.row_space.col(i) = W.col(order[static_cast<size_t>(i)]);
  }
  return out;
}

int robust_rank(const Eigen::VectorXd& sigma, double scale) {
  int r = 0;
  for (Eigen::Index i = 0; i < sigma.size(); ++i)
    if (sigma(i) > 1e-8 * std::max(scale, sigma.size() ? sigma(0) : 0.0)) ++r;
  return r;
}

std::vector<Robot> robots_under_test() {
  std::vector<Robot> out;
  for (const auto& e : std::filesystem::directory_iterator(MORO_SOURCE_DIR "/robots"))
    if (e.path().extension() == ".yaml") out.push_back(moro::load_robot(e.path().string()));
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-1, 1);
  const double twists[] = {0, M_PI / 2, -M_PI / 2, M_PI, 0.7};
  for (int k = 0; k < 30; ++k) {
    std::vector<moro::DHJoint> js(static_cast<size_t>(1 + rng() % 8));
    for (auto& j : js) {
      j.a = rng() % 3 ? u(rng) : 0.0;
      j.d = rng() % 3 ? u(rng) : 0.0;
      j.alpha = twists[rng() % 5];
      j.theta = u(rng);
      if (rng() % 4 == 0) j.type = moro::JointType::Prismatic;
    }
    const Eigen::Isometry3d base(
        Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), 1).normalized()));
    out.emplace_back(js, "random", base);
  }
  return out;
}

TEST(AnalysisVsKdl, PublishedAndRandomRobots) {
  const std::vector<Robot> robots = robots_under_test();
  ASSERT_GE(robots.size(), 40u);
  const moro::Task tasks[] = {moro::Task::full(), moro::parse_task("position"),
                              moro::parse_task("orientation"), moro::parse_task("vx,vy"),
                              moro::parse_task("wz,vx,vy")};
  std::mt19937_64 rng(99);
  int compared = 0;
  for (const Robot& r : robots) {
    const int n = r.dof();
    // The tool origin, and a point on a middle link.
    const int k = (n + 1) / 2;
    const Eigen::Vector3d pk(0.1, -0.2, 0.05);
    const moro::Target targets[] = {moro::Target::tool(), moro::Target::on_link(k, pk)};
    for (const moro::Target& target : targets) {
      const KDL::Frame tip =
          target.is_tool ? to_kdl(r.tool()) : KDL::Frame(KDL::Vector(pk.x(), pk.y(), pk.z()));
      const int links = target.is_tool ? n : k;
      for (const moro::Task& task : tasks) {
        moro::TaskAnalysis analysis(r, task, target);
        const int rank_max = analysis.rank_max();
        for (int s = 0; s < 4; ++s) {
          const Eigen::VectorXd q = moro::random_configuration(r, rng);
          analysis.compute(q);
          const Eigen::MatrixXd Jk = kdl_jacobian(r, q, links, tip);
          // The Jacobian itself, entry by entry.
          const double jscale = std::max(1.0, Jk.cwiseAbs().maxCoeff());
          for (Eigen::Index i = 0; i < 6; ++i)
            for (Eigen::Index j = 0; j < n; ++j)
              ASSERT_NEAR(analysis.J()(i, j), Jk(i, j), 1e-12 * jscale)
                  << "J(" << i << "," << j << ")";
          Eigen::MatrixXd Jkt(task.size(), n);
          for (int i = 0; i < task.size(); ++i)
            Jkt.row(i) = Jk.row(task.rows[static_cast<size_t>(i)]);
          const double scale = std::max(1.0, Jk.colwise().norm().maxCoeff());
          const int rank_kdl = robust_rank(kdl_svd(Jkt, 0).sigma, scale);
          const KdlSvd ref = kdl_svd(Jkt, rank_kdl);
          const moro::RankInfo info = analysis.info();
          SCOPED_TRACE(r.name() + " task " + std::to_string(task.size()) + " rows, link " +
                       std::to_string(links) + ", sample " + std::to_string(s));
          // At a random (generic) configuration the rank is rank_max.
          ASSERT_EQ(info.rank, rank_kdl);
          ASSERT_EQ(rank_max, rank_kdl);
          ASSERT_EQ(info.singular_values.size(), ref.sigma.size());
          const double smax = ref.sigma.size() ? ref.sigma(0) : 0.0;
          for (Eigen::Index i = 0; i < ref.sigma.size(); ++i)
            EXPECT_NEAR(info.singular_values(i), ref.sigma(i),
                        1e-9 * ref.sigma(i) + 1e-13 * std::max(smax, 1.0))
                << "sigma" << i + 1;
          const moro::NullSpace ns = analysis.null_space();
          ASSERT_EQ(ns.basis.cols(), n - rank_kdl);
          // Same space: the orthogonal projectors onto the null spaces agree.
          const Eigen::MatrixXd P_ours = ns.basis * ns.basis.transpose();
          const Eigen::MatrixXd P_ref =
              Eigen::MatrixXd::Identity(n, n) - ref.row_space * ref.row_space.transpose();
          EXPECT_LT((P_ours - P_ref).norm(), 1e-8);
          ++compared;
        }
      }
    }
  }
  EXPECT_GE(compared, 40 * 2 * 5 * 4);
}

}  // namespace

namespace {
// The frames of --frame against KDL: its solver's result is the world Jacobian at the tip
// ("hybrid"); changeBase(R^T) gives the tip's own axes (local), changeRefPoint(-p) the reference
// point at the world origin (spatial). The tool (tip = the robot's tool) and a point on link k
// (tip = a translation in frame {k}, so the tip frame's axes are {k}'s).
TEST(FramesVsKdl, LocalAndSpatialOnRandomRobots) {
  std::mt19937_64 rng(83);
  for (int r = 0; r < 10; ++r) {
    const Robot robot = moro::test::random_robot(rng);
    const Eigen::VectorXd q = moro::test::random_q(robot, rng);
    const int n = robot.dof();
    const int k = 1 + static_cast<int>(rng() % static_cast<unsigned>(n));
    const Eigen::Vector3d point = Eigen::Vector3d::Random();
    const moro::Target targets[] = {moro::Target::tool(), moro::Target::on_link(k, point)};
    moro::Frames f(n);
    moro::forward(robot, q, f);
    for (const moro::Target& t : targets) {
      const int links = t.is_tool ? n : t.link;
      const KDL::Frame tip = t.is_tool ? to_kdl(robot.tool())
                                       : KDL::Frame(KDL::Vector(point.x(), point.y(), point.z()));
      const KDL::Chain chain = kdl_chain(robot, links, tip);
      KDL::ChainJntToJacSolver solver(chain);
      KDL::ChainFkSolverPos_recursive fk(chain);
      KDL::JntArray qk(static_cast<unsigned>(links));
      for (int i = 0; i < links; ++i) qk(static_cast<unsigned>(i)) = q(i);
      KDL::Jacobian hybrid(static_cast<unsigned>(links));
      ASSERT_GE(solver.JntToJac(qk, hybrid), 0);
      KDL::Frame pose;
      ASSERT_GE(fk.JntToCart(qk, pose), 0);
      KDL::Jacobian local(hybrid.columns()), spatial(hybrid.columns());
      KDL::changeBase(hybrid, pose.M.Inverse(), local);
      KDL::changeRefPoint(hybrid, -pose.p, spatial);
      const double scale = 1 + pose.p.Norm() + robot.base().translation().norm();
      for (const auto& [frame, kdl] : {std::pair{moro::JacobianFrame::Local, &local},
                                       std::pair{moro::JacobianFrame::Spatial, &spatial}}) {
        moro::Jacobian J(6, n);
        moro::jacobian(robot, f, t, frame, J);
        EXPECT_LT((J.leftCols(links) - kdl->data).cwiseAbs().maxCoeff(), 1e-12 * scale)
            << "robot " << r << (t.is_tool ? " tool " : " point ") << moro::frame_name(frame);
        if (links < n) {
          EXPECT_EQ(J.rightCols(n - links).cwiseAbs().maxCoeff(), 0);
        }
      }
    }
  }
}
}  // namespace

}  // namespace unity_test_analysis_kdl
