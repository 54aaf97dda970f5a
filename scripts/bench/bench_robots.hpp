// The arms the benchmarks run on, as classic DH rows (metres, radians), and the Robot of a table.
#pragma once

#include <utility>
#include <vector>

#include "moro/robot.hpp"

namespace moro_bench {

struct DHRow {
  double a, alpha, d, theta;
};
constexpr double kPi = 3.14159265358979323846;
// Puma 560, classic DH (Corke, Robotics, Vision and Control, 2nd ed., Table 7.1), metres; a
// tool offset d6 = 0.0563 so that the tool origin is off the wrist centre.
inline const std::vector<DHRow> kPuma = {
    {0, kPi / 2, 0, 0},      {0.4318, 0, 0, 0},   {0.0203, -kPi / 2, 0.15005, 0},
    {0, kPi / 2, 0.4318, 0}, {0, -kPi / 2, 0, 0}, {0, 0, 0.0563, 0}};
// A 7-joint arm (KUKA iiwa-like, metres).
inline const std::vector<DHRow> kSeven = {
    {0, -kPi / 2, 0.34, 0}, {0, kPi / 2, 0, 0}, {0, kPi / 2, 0.4, 0}, {0, -kPi / 2, 0, 0},
    {0, -kPi / 2, 0.4, 0},  {0, kPi / 2, 0, 0}, {0, 0, 0.126, 0}};

// An arm of revolute joints with these rows.
inline moro::Robot make_robot(const std::vector<DHRow>& rows, const char* name) {
  std::vector<moro::DHJoint> joints;
  for (const DHRow& r : rows) {
    moro::DHJoint j;
    j.type = moro::JointType::Revolute;
    j.a = r.a;
    j.alpha = r.alpha;
    j.d = r.d;
    j.theta = r.theta;
    joints.push_back(j);
  }
  return moro::Robot(std::move(joints), name);
}

}  // namespace moro_bench
