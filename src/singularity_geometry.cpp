// What makes a singular family understandable: the coincidences of joint axes and the target
// point that hold at an example and not at regular configurations next to it; and a one-line
// description of the family.
#include <cmath>
#include <cstdio>
#include <string>

#include "moro/singularities.hpp"
#include "singularity_detail.hpp"

namespace moro {
namespace detail {
namespace {

struct Fact {
  std::string text;
  double measure;  // 0 when the fact holds exactly; dimensionless
};

std::string axes(int i, int j) {
  return "axes " + std::to_string(i) + " and " + std::to_string(j);
}

// Facts about the lines of the joints (axis i: z_{i-1} through o_{i-1}) and the target point.
std::vector<Fact> facts(const Robot& robot, const Frames& F, const Target& target, double L) {
  const int n = robot.dof();
  const Eigen::Vector3d p = target_position(F, target);
  const std::string point = target.is_tool ? "the tool origin" : "the target point";
  std::vector<Fact> out;
  auto z = [&](int i) { return F.z(i - 1); };
  auto o = [&](int i) { return F.r_o(i - 1); };
  auto line_distance = [&](int i, const Eigen::Vector3d& x) {
    return (x - o(i)).cross(z(i)).norm() / L;
  };
  // Unit normal of the plane holding axes i and j, if they are coplanar (to 1e-9).
  auto plane = [&](int i, int j, Eigen::Vector3d& normal) {
    const double cross = z(i).cross(z(j)).norm();
    if (cross < 1e-9) {
      const Eigen::Vector3d w = z(i).cross(o(j) - o(i));
      if (w.norm() < 1e-9 * L) return false;  // collinear: no single plane
      normal = w.normalized();
      return true;
    }
    normal = z(i).cross(z(j)) / cross;
    return std::abs(normal.dot(o(j) - o(i))) < 1e-9 * L;
  };
  for (int i = 1; i <= n; ++i) {
    if (robot.is_revolute(i))
      out.push_back({point + " on axis " + std::to_string(i), line_distance(i, p)});
    for (int j = i + 1; j <= n; ++j) {
      const double cross = z(i).cross(z(j)).norm();
      const bool rr = robot.is_revolute(i) && robot.is_revolute(j);
      if (!rr) {
        out.push_back({"directions of joints " + std::to_string(i) + " and " + std::to_string(j) +
                           " parallel",
                       cross});
        continue;
      }
      out.push_back({axes(i, j) + " parallel", cross});
      out.push_back({axes(i, j) + " collinear", std::max(cross, line_distance(i, o(j)))});
      if (cross > 1e-6)
        out.push_back(
            {axes(i, j) + " intersect", std::abs((o(j) - o(i)).dot(z(i).cross(z(j)))) / cross / L});
      Eigen::Vector3d nrm;
      if (!plane(i, j, nrm)) continue;
      out.push_back({point + " in the plane of " + axes(i, j), std::abs(nrm.dot(p - o(i))) / L});
      for (int l = j + 1; l <= n; ++l)
        if (robot.is_revolute(l))
          out.push_back({"axes " + std::to_string(i) + ", " + std::to_string(j) + " and " +
                             std::to_string(l) + " coplanar",
                         std::max(std::abs(nrm.dot(z(l))), std::abs(nrm.dot(o(l) - o(i))) / L)});
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> geometric_facts(Evaluator& ev, const Eigen::VectorXd& q,
                                         std::uint64_t seed) {
  const Robot& robot = ev.robot();
  const Target& target = ev.options().target;
  double L = robot.tool().translation().norm();
  for (const DHJoint& j : robot.joints()) L += std::abs(j.a) + std::abs(j.d);
  if (!(L > 0)) L = 1;
  const std::vector<Fact> at = facts(robot, forward(robot, q), target, L);
  // A regular configuration close by: what holds there too is structure, not singularity.
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  Eigen::VectorXd qg = q;
  for (int j = 1; j <= ev.n(); ++j)
    qg(j - 1) = ev.normalise(j, q(j - 1) + 1e-2 * (2 * uniform01(rng) - 1));
  const std::vector<Fact> near = facts(robot, forward(robot, qg), target, L);
  std::vector<std::string> out;
  auto holds = [&](const std::string& text) {
    for (const Fact& f : at)
      if (f.text == text) return f.measure <= 1e-8;
    return false;
  };
  for (const Fact& f : at) {
    if (f.measure > 1e-8) continue;
    bool structural = false;
    for (const Fact& g : near) structural = structural || (g.text == f.text && g.measure < 1e-5);
    // Collinear axes are parallel too: say the stronger fact only.
    const size_t at_parallel = f.text.rfind(" parallel");
    if (at_parallel != std::string::npos && f.text.rfind("axes ", 0) == 0 &&
        holds(f.text.substr(0, at_parallel) + " collinear"))
      continue;
    if (!structural) out.push_back(f.text);
  }
  return out;
}

}  // namespace detail

namespace {
std::string format_value(const Robot& robot, int j, double x, bool degrees) {
  char buf[48];
  if (robot.is_revolute(j) && degrees) {
    std::snprintf(buf, sizeof buf, "%.6g°", x * 180 / M_PI + 0.0);
    return buf;
  }
  if (robot.is_revolute(j)) {
    // Multiples of pi/4 by name: k pi / 4 reduced, e.g. "-π/2", "3π/4", "2π".
    const double kd = std::round(x / (M_PI / 4));
    if (std::abs(x - kd * M_PI / 4) < 1e-12 && std::abs(kd) < 1000) {
      long k = static_cast<long>(kd), den = 4;
      while (den > 1 && k % 2 == 0) k /= 2, den /= 2;
      if (k == 0) return "0";
      std::string s = k < 0 ? "-" : "";
      if (std::abs(k) != 1) s += std::to_string(std::abs(k));
      s += "π";
      if (den > 1) s += "/" + std::to_string(den);
      return s;
    }
  }
  std::snprintf(buf, sizeof buf, "%.6g", x + 0.0);
  return buf;
}

std::string joint_list(const std::vector<int>& js) {
  std::string s;
  for (size_t i = 0; i < js.size(); ++i) s += (i ? ", q" : "q") + std::to_string(js[i]);
  return s;
}
}  // namespace

std::string describe(const Robot& robot, const SingularFamily& f, bool degrees) {
  const auto& D = f.depends_on;
  if (D.empty()) return "every configuration";
  const std::string q = "q" + std::to_string(D[0]);
  if (D.size() == 1 && !f.values.empty()) {
    if (f.values.size() == 1) return q + " = " + format_value(robot, D[0], f.values[0], degrees);
    std::string s = q + " ∈ {";
    for (size_t i = 0; i < f.values.size(); ++i)
      s += (i ? ", " : "") + format_value(robot, D[0], f.values[i], degrees);
    return s + "}";
  }
  if (D.size() == 2 && !f.points.empty() && f.points.size() <= 8) {
    std::string s = "(" + joint_list(D) + ") ∈ {";
    for (size_t i = 0; i < f.points.size(); ++i)
      s += std::string(i ? ", " : "") + "(" + format_value(robot, D[0], f.points[i](0), degrees) +
           ", " + format_value(robot, D[1], f.points[i](1), degrees) + ")";
    return s + "}";
  }
  return "condition on " + joint_list(D);
}

}  // namespace moro
