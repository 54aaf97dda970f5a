// The forward pass and the Jacobian fill have two copies (src/vec3_lanes.hpp): AVX2 registers
// where the CPU has them, the x86-64 baseline elsewhere. Both must give the same bits, so that
// moro's output does not depend on the machine; and each must equal the DH product it replaces.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "../src/vec3_lanes.hpp"  // internal to the library, tested here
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

// Resets the path on every exit of the test.
struct BaselineOnly {
  BaselineOnly() { moro::detail::set_avx2_lanes_for_testing(false); }
  ~BaselineOnly() { moro::detail::set_avx2_lanes_for_testing(true); }
};

TEST(ForwardPaths, SameBitsOnEveryPath) {
#if defined(__x86_64__) && defined(__GNUC__)
  EXPECT_EQ(moro::detail::use_avx2_lanes(), __builtin_cpu_supports("avx2") != 0);
#endif
  if (!moro::detail::use_avx2_lanes()) GTEST_SKIP() << "one path only on this CPU";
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
      std::vector<std::uint64_t> baseline;
      {
        const BaselineOnly guard;
        ASSERT_FALSE(moro::detail::use_avx2_lanes());
        baseline = outputs(robot, q);
      }
      ASSERT_EQ(wide, baseline) << "robot " << r << ", configuration " << k;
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
    if (baseline) moro::detail::set_avx2_lanes_for_testing(false);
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
    moro::detail::set_avx2_lanes_for_testing(true);
  }
}

}  // namespace

}  // namespace unity_test_forward_paths
