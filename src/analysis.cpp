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
  const std::string expected =
      "expected full, position, orientation or a comma list of vx,vy,vz,wx,wy,wz, got '";
  Task t;
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? comma : comma - start);
    const size_t b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    item = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    const auto* it = std::find_if(std::begin(kRowNames), std::end(kRowNames),
                                  [&](const char* n) { return item == n; });
    if (it == std::end(kRowNames)) throw std::invalid_argument(expected + text + "'");
    const int row = static_cast<int>(it - std::begin(kRowNames));
    if (std::find(t.rows.begin(), t.rows.end(), row) != t.rows.end())
      throw std::invalid_argument("expected each task row at most once, got '" + item +
                                  "' twice in '" + text + "'");
    t.rows.push_back(row);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return t;
}

Eigen::MatrixXd task_jacobian(const Jacobian& J, const Task& task) {
  Eigen::MatrixXd Jt;
  task_jacobian(J, task, Jt);
  return Jt;
}

void task_jacobian(const Jacobian& J, const Task& task, Eigen::MatrixXd& Jt) {
  Jt.resize(task.size(), J.cols());
  for (int r = 0; r < task.size(); ++r) Jt.row(r) = J.row(task.rows[static_cast<size_t>(r)]);
}

void analyse_rank(const Eigen::VectorXd& sv, int m, int n, std::optional<double> tol, int rank_max,
                  RankInfo& info) {
  info.singular_values = sv;
  const double smax = sv.size() ? sv(0) : 0.0;
  info.tolerance_given = tol.has_value();
  info.tolerance = tol ? *tol : std::max(m, n) * std::numeric_limits<double>::epsilon() * smax;
  int r = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv(i) > info.tolerance) ++r;
  info.rank_max = rank_max;
  info.rank = std::min(r, rank_max);
  info.singular = info.rank < rank_max;
  const int k = std::min(m, n);
  info.full_rank = info.rank == k;
  info.condition.reset();
  if (info.full_rank && k > 0 && sv(k - 1) > 0) info.condition = smax / sv(k - 1);
  // sqrt(det(J J^T)) is the product of the m singular values (all of them when m <= n).
  info.manipulability = 0;
  if (m <= n && info.rank == m) {
    double prod = 1;
    for (int i = 0; i < m; ++i) prod *= sv(i);
    info.manipulability = prod;
  }
}

RankInfo analyse_rank(const Eigen::VectorXd& sv, int m, int n, std::optional<double> tol,
                      int rank_max) {
  RankInfo info;
  analyse_rank(sv, m, n, tol, rank_max, info);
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
  os << "sampled: the largest rank at " << samples << " seeded random configuration"
     << (samples == 1 ? "" : "s") << " within the joint limits (seed " << seed
     << "), sigma counted above " << relative_tolerance << " * S";
  return os.str();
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
  if (rank < 0 || rank > std::min(Jt.rows(), n))
    throw std::invalid_argument("expected a rank in 0..min(m, n), got " + std::to_string(rank));
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jt, Eigen::ComputeFullV);
  NullSpace ns;
  ns.rank = rank;
  ns.basis = svd.matrixV().rightCols(n - rank);
  fix_signs(ns.basis);
  if (ns.basis.cols() > 0 && Jt.rows() > 0) {
    const Eigen::MatrixXd JN = Jt * ns.basis;
    ns.residual = Eigen::JacobiSVD<Eigen::MatrixXd>(JN).singularValues()(0);
  }
  return ns;
}

Eigen::VectorXd project_onto_null_space(const NullSpace& ns, const Eigen::VectorXd& qd) {
  if (qd.size() != ns.basis.rows())
    throw std::invalid_argument("expected " + std::to_string(ns.basis.rows()) +
                                " joint rates, got " + std::to_string(qd.size()));
  return ns.basis * (ns.basis.transpose() * qd);
}

}  // namespace moro
