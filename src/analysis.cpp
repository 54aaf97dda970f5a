#include "moro/analysis.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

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
  Task t;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto* it = std::find_if(std::begin(kRowNames), std::end(kRowNames),
                                  [&](const char* n) { return item == n; });
    if (it == std::end(kRowNames))
      throw std::invalid_argument(
          "expected full, position, orientation or a comma list of vx,vy,vz,wx,wy,wz, got '" +
          text + "'");
    const int row = static_cast<int>(it - std::begin(kRowNames));
    if (std::find(t.rows.begin(), t.rows.end(), row) != t.rows.end())
      throw std::invalid_argument("expected each task row at most once, got '" + item +
                                  "' twice in '" + text + "'");
    t.rows.push_back(row);
  }
  if (t.rows.empty() || text.back() == ',')
    throw std::invalid_argument("expected at least one task row, got '" + text + "'");
  return t;
}

Eigen::MatrixXd task_jacobian(const Jacobian& J, const Task& task) {
  Eigen::MatrixXd Jt(task.size(), J.cols());
  for (int r = 0; r < task.size(); ++r) Jt.row(r) = J.row(task.rows[static_cast<size_t>(r)]);
  return Jt;
}

RankInfo analyse_rank(const Eigen::VectorXd& sv, int m, int n, std::optional<double> tol,
                      int rank_max) {
  RankInfo info;
  info.singular_values = sv;
  const double smax = sv.size() ? sv(0) : 0.0;
  info.tolerance_given = tol.has_value();
  info.tolerance =
      tol ? *tol : std::max(m, n) * std::numeric_limits<double>::epsilon() * smax;
  int r = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv(i) > info.tolerance) ++r;
  info.rank_max = rank_max;
  info.rank = std::min(r, rank_max);
  info.singular = info.rank < rank_max;
  const int k = std::min(m, n);
  info.full_rank = info.rank == k;
  if (info.full_rank && k > 0 && sv(k - 1) > 0) info.condition = smax / sv(k - 1);
  if (m <= n && info.rank == m) {
    double prod = 1;
    for (int i = 0; i < m; ++i) prod *= sv(i);
    info.manipulability = prod;
  }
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
  os << "max rank over " << samples << " seeded configurations within the joint limits (seed "
     << seed << ", sigma > " << relative_tolerance << " * sigma_max)";
  return os.str();
}

RankMax estimate_rank_max(const Robot& robot, const Task& task, const Target& target, int samples,
                          std::uint64_t seed) {
  RankMax out;
  out.samples = samples;
  out.seed = seed;
  // Generic sigmas of real arms sit far above 1e-10 sigma_max; round-off sits near 1e-16.
  out.relative_tolerance = 1e-10;
  std::mt19937_64 rng(seed);
  Frames frames(robot.dof());
  Jacobian J(6, robot.dof());
  const int cap = std::min(task.size(), robot.dof());
  for (int s = 0; s < samples && out.rank_max < cap; ++s) {
    forward(robot, random_configuration(robot, rng), frames);
    jacobian(robot, frames, target, J);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(task_jacobian(J, task));
    const Eigen::VectorXd& sv = svd.singularValues();
    int r = 0;
    for (Eigen::Index i = 0; i < sv.size(); ++i)
      if (sv(i) > out.relative_tolerance * sv(0)) ++r;
    out.rank_max = std::max(out.rank_max, r);
  }
  return out;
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
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jt, Eigen::ComputeFullV);
  NullSpace ns;
  ns.rank = rank;
  ns.basis = svd.matrixV().rightCols(n - rank);
  fix_signs(ns.basis);
  ns.residual = ns.basis.cols() ? (Jt * ns.basis).colwise().norm().maxCoeff() : 0.0;
  return ns;
}

}  // namespace moro
