// The forward pass and the Jacobian fill have two copies (src/vec3_lanes.hpp): AVX2 registers
// where the CPU has them, the x86-64 baseline elsewhere. Both must give the same bits, so that
// moro's output does not depend on the machine: the bits of the Eigen column formulas they
// replace; and each must equal the product of the DH transforms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "../src/sincos.hpp"  // internal to the library, tested here
#include "../src/vec3_lanes.hpp"
#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "random_robot.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_forward_paths {

namespace {

using moro::Convention;
using moro::Frames;
using moro::Jacobian;
using moro::Robot;

// Every value a forward pass and a Jacobian produce, as bits.
std::vector<std::uint64_t> outputs(const Robot& robot, const Eigen::VectorXd& q) {
  const Frames f = moro::forward(robot, q);
  std::vector<double> v;
  auto add = [&v](const double* p, int n) { v.insert(v.end(), p, p + n); };
  for (int i = 0; i <= robot.dof(); ++i) {
    add(f.T_wi(i).R.data(), 9);
    add(f.T_wi(i).p.data(), 3);
  }
  add(f.T_tool().R.data(), 9);
  add(f.T_tool().p.data(), 3);
  const Jacobian J = moro::jacobian(robot, f);
  add(J.data(), static_cast<int>(J.size()));
  const int link = 1 + static_cast<int>(q.size()) / 2;
  const Jacobian Jp = moro::J_point(robot, f, Eigen::Vector3d(0.1, -0.2, 0.3), link);
  add(Jp.data(), static_cast<int>(Jp.size()));
  std::vector<std::uint64_t> bits(v.size());
  std::memcpy(bits.data(), v.data(), v.size() * sizeof(double));
  return bits;
}

// The same values computed with Eigen's Vector3d, one expression per column as the forward pass
// and the Jacobian wrote them before they went into SIMD registers (commit 8199efc): the column
// formulas of docs/theory.md, skipping only products with an exact 0 or 1 of the row's
// constants. The vector copies must give these bits exactly, so that an edit changing the order
// of the operations on both paths fails here, not only in scripts/output_md5.sh.
std::vector<std::uint64_t> eigen_outputs(const Robot& robot, const Eigen::VectorXd& q) {
  const int n = robot.dof();
  std::vector<double> sq(static_cast<size_t>(n)), cq(sq.size());
  moro::detail::sincos_batch_sse2(q.data(), sq.data(), cq.data(), n);
  std::vector<moro::Pose> T(static_cast<size_t>(n) + 1);
  T[0].R = robot.base().linear();
  T[0].p = robot.base().translation();
  for (int i = 0; i < n; ++i) {
    const moro::DHJoint& j = robot.joint(i + 1);
    const moro::Robot::Trig& t = robot.trig(i);
    double ct = t.ct, st = t.st, d = j.d;
    if (j.type == moro::JointType::Revolute) {
      const double s = sq[static_cast<size_t>(i)], c = cq[static_cast<size_t>(i)];
      const bool offset = !(t.st == 0 && t.ct == 1);
      ct = offset ? c * t.ct - s * t.st : c;
      st = offset ? s * t.ct + c * t.st : s;
    } else {
      d = q[i] + j.d;
    }
    const moro::Pose& a = T[static_cast<size_t>(i)];
    moro::Pose& b = T[static_cast<size_t>(i) + 1];
    const Eigen::Vector3d x0 = a.R.col(0), y0 = a.R.col(1), z0 = a.R.col(2);
    b.p = a.p;
    if (robot.convention() == Convention::Classic) {  // Rz(theta) then Rx(alpha)
      const Eigen::Vector3d x = ct * x0 + st * y0, yr = ct * y0 - st * x0;
      b.R.col(0) = x;
      b.R.col(1) = t.sa == 0   ? Eigen::Vector3d(t.ca * yr)
                   : t.ca == 0 ? Eigen::Vector3d(t.sa * z0)
                               : Eigen::Vector3d(t.ca * yr + t.sa * z0);
      b.R.col(2) = t.sa == 0   ? Eigen::Vector3d(t.ca * z0)
                   : t.ca == 0 ? Eigen::Vector3d(-t.sa * yr)
                               : Eigen::Vector3d(t.ca * z0 - t.sa * yr);
      if (d != 0) b.p += d * z0;
      if (j.a != 0) b.p += j.a * x;
    } else {  // Rx(alpha) then Rz(theta)
      const Eigen::Vector3d y = t.sa == 0   ? Eigen::Vector3d(t.ca * y0)
                                : t.ca == 0 ? Eigen::Vector3d(t.sa * z0)
                                            : Eigen::Vector3d(t.ca * y0 + t.sa * z0);
      const Eigen::Vector3d z = t.sa == 0   ? Eigen::Vector3d(t.ca * z0)
                                : t.ca == 0 ? Eigen::Vector3d(-t.sa * y0)
                                            : Eigen::Vector3d(t.ca * z0 - t.sa * y0);
      b.R.col(0) = ct * x0 + st * y;
      b.R.col(1) = ct * y - st * x0;
      b.R.col(2) = z;
      if (j.a != 0) b.p += j.a * x0;
      if (d != 0) b.p += d * z;
    }
  }
  moro::Pose tool = T.back();
  if (robot.has_tool()) {
    tool.R = T.back().R * robot.tool().linear();
    tool.p = T.back().p + T.back().R * robot.tool().translation();
  }
  const int shift = robot.convention() == Convention::Classic ? 0 : 1;
  auto jacobian = [&](const Eigen::Vector3d& p, int k) {
    Jacobian J = Jacobian::Zero(6, n);
    for (int i = 0; i < k; ++i) {
      const moro::Pose& F = T[static_cast<size_t>(i + shift)];
      const Eigen::Vector3d z = F.R.col(2);
      if (robot.joint(i + 1).type == moro::JointType::Revolute) {
        J.col(i).head<3>() = z.cross(p - F.p);
        J.col(i).tail<3>() = z;
      } else {
        J.col(i).head<3>() = z;
      }
    }
    return J;
  };
  std::vector<double> v;
  auto add = [&v](const double* p, int count) { v.insert(v.end(), p, p + count); };
  for (const moro::Pose& F : T) {
    add(F.R.data(), 9);
    add(F.p.data(), 3);
  }
  add(tool.R.data(), 9);
  add(tool.p.data(), 3);
  const Jacobian J = jacobian(tool.p, n);
  add(J.data(), static_cast<int>(J.size()));
  const int link = 1 + static_cast<int>(q.size()) / 2;
  const moro::Pose& L = T[static_cast<size_t>(link)];
  const Jacobian Jp = jacobian(L.p + L.R * Eigen::Vector3d(0.1, -0.2, 0.3), link);
  add(Jp.data(), static_cast<int>(Jp.size()));
  std::vector<std::uint64_t> bits(v.size());
  std::memcpy(bits.data(), v.data(), v.size() * sizeof(double));
  return bits;
}

// Resets the path on every exit of the test.
struct BaselineOnly {
  BaselineOnly() { moro::detail::set_avx2_lanes_for_testing(false); }
  ~BaselineOnly() { moro::detail::set_avx2_lanes_for_testing(true); }
};

TEST(ForwardPaths, SameBitsOnEveryPathAsTheEigenFormulas) {
#if defined(__x86_64__) && defined(__GNUC__)
  EXPECT_EQ(moro::detail::use_avx2_lanes(), __builtin_cpu_supports("avx2") != 0);
#endif
  const bool two_paths = moro::detail::use_avx2_lanes();
  std::mt19937_64 rng(31);
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_real_distribution<double> angle(-7, 7), huge(-1e7, 1e7);
  int compared = 0;
  for (int r = 0; r < 240; ++r) {
    moro::test::RandomRobotOptions o;
    o.max_joints = 20;  // more than one block of sines and cosines
    o.convention = r % 2 ? Convention::Modified : Convention::Classic;
    const Robot robot = moro::test::random_robot(rng, o);
    for (int k = 0; k < 12; ++k) {
      Eigen::VectorXd q(robot.dof());
      for (Eigen::Index i = 0; i < q.size(); ++i) {
        const int c = kind(rng);
        q[i] = c == 0   ? 0.0
               : c == 1 ? -0.0
               : c == 2 ? huge(rng)
               : c == 3 ? M_PI / 2 * std::uniform_int_distribution<int>(-8, 8)(rng)
                        : angle(rng);
      }
      if (k == 11) q[0] = std::numeric_limits<double>::quiet_NaN();
      const std::vector<std::uint64_t> wide = outputs(robot, q);
      std::vector<std::uint64_t> baseline = wide;
      if (two_paths) {
        const BaselineOnly guard;
        ASSERT_FALSE(moro::detail::use_avx2_lanes());
        baseline = outputs(robot, q);
      }
      ASSERT_EQ(wide, baseline) << "robot " << r << ", configuration " << k;
      ASSERT_EQ(wide, eigen_outputs(robot, q)) << "robot " << r << ", configuration " << k;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 240 * 12);
}

// Each frame is the product of the DH transforms, as docs/theory.md writes them, on both paths.
TEST(ForwardPaths, FramesAreTheDHProducts) {
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (const bool baseline : {false, true}) {
    std::optional<BaselineOnly> guard;
    if (baseline) guard.emplace();
    for (int r = 0; r < 60; ++r) {
      moro::test::RandomRobotOptions o;
      o.convention = r % 2 ? Convention::Modified : Convention::Classic;
      const Robot robot = moro::test::random_robot(rng, o);
      Eigen::VectorXd q(robot.dof());
      for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = angle(rng);
      const Frames f = moro::forward(robot, q);
      Eigen::Matrix4d T = robot.base().matrix();
      for (int i = 1; i <= robot.dof(); ++i) {
        T = T * moro::dh_transform(robot, i, q[i - 1]);
        EXPECT_LT((f.T_wi(i).matrix() - T).cwiseAbs().maxCoeff(), 1e-12)
            << "frame " << i << (baseline ? " (baseline)" : "");
      }
      T = T * robot.tool().matrix();
      EXPECT_LT((f.T_tool().matrix() - T).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

}  // namespace

}  // namespace unity_test_forward_paths
