// Arms for the singularity tests, defined here so that the tests do not depend on robots/.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "moro/robot.hpp"

namespace moro::test {

// Planar arm of revolute joints with link lengths a (no limits).
inline Robot planar(const std::vector<double>& a) {
  std::vector<DHJoint> joints;
  for (double ai : a) {
    DHJoint j;
    j.a = ai;
    joints.push_back(j);
  }
  return Robot(joints, "planar");
}

// Puma 560, Corke's classic DH (mdl_puma560) with its joint limits (Wang & Chen 1991).
inline Robot puma560() {
  const double deg = M_PI / 180;
  const double a[6] = {0, 0.4318, 0.0203, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, -M_PI / 2, M_PI / 2, -M_PI / 2, 0};
  const double d[6] = {0, 0, 0.15005, 0.4318, 0, 0};
  const double lim[6][2] = {{-160, 160}, {-45, 225},  {-225, 45},
                            {-110, 170}, {-100, 100}, {-266, 266}};
  std::vector<DHJoint> joints(6);
  for (int i = 0; i < 6; ++i) {
    joints[static_cast<size_t>(i)].a = a[i];
    joints[static_cast<size_t>(i)].alpha = alpha[i];
    joints[static_cast<size_t>(i)].d = d[i];
    joints[static_cast<size_t>(i)].limits = Limits{lim[i][0] * deg, lim[i][1] * deg};
  }
  return Robot(joints, "puma560");
}

// A random revolute/prismatic DH arm: twists often right angles, lengths sometimes zero (the
// structures real arms have), some joints limited.
inline Robot random_arm(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> k(0, 3);
  std::vector<DHJoint> joints(static_cast<size_t>(n));
  for (DHJoint& j : joints) {
    j.alpha = k(rng) == 0 ? u(rng) * M_PI : (k(rng) - 1) * M_PI / 2;
    j.a = k(rng) == 0 ? 0 : u(rng);
    j.d = k(rng) == 0 ? 0 : u(rng);
    j.theta = k(rng) == 0 ? u(rng) : 0;
    if (k(rng) == 0) {
      j.type = JointType::Prismatic;
      j.limits = Limits{-0.5, 0.5};
    } else if (k(rng) == 0) {
      j.limits = Limits{-2.0, 2.5};
    }
  }
  return Robot(joints, "random");
}

}  // namespace moro::test
