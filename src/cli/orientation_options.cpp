#include "orientation_options.hpp"

#include "errors.hpp"
#include "table.hpp"

namespace moro::cli {

namespace {
const char* formula(Orientation o) {
  switch (o) {
    case Orientation::Zyz:
      return "zyz: R = Rz(phi1) Ry(phi2) Rz(phi3)";
    case Orientation::Exp:
      return "exp: rotation vector, R = exp([phi]x)";
    case Orientation::Rpy:
      break;
  }
  return "rpy: R = Rz(phi3) Ry(phi2) Rx(phi1), roll, pitch, yaw";
}

const char* singular_condition(Orientation o) {
  switch (o) {
    case Orientation::Zyz:
      return "|sin phi2| < 1e-9";
    case Orientation::Exp:
      return "|phi| within 1e-9 of 2 pi k";
    case Orientation::Rpy:
      break;
  }
  return "|cos phi2| < 1e-9";
}
}  // namespace

void add_orientation_option(CLI::App* sub, OrientationOptions& o, const std::string& effect) {
  sub->add_option("--orientation", o.name,
                  "analytical Jacobian of the tool: rpy (R = Rz(phi3) Ry(phi2) Rx(phi1)), zyz "
                  "(R = Rz(phi1) Ry(phi2) Rz(phi3)) or exp (rotation vector); " +
                      effect)
      ->check(CLI::IsMember({"rpy", "zyz", "exp"}));
}

std::optional<Orientation> resolve_orientation(const OrientationOptions& o, const Target& t) {
  if (o.name.empty()) return std::nullopt;
  Orientation r;
  try {
    r = parse_orientation(o.name);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--orientation: ") + e.what());
  }
  if (!t.is_tool)
    throw UsageError(
        "--orientation: expected the tool origin as the target (the analytical Jacobian is of the "
        "tool rotation), got --link/--point or --com");
  return r;
}

void AnalyticalAt::compute(const Robot& robot, const Frames& frames, Orientation o) {
  jacobian(robot, frames, J);
  analytical_jacobian(J, frames.T_tool().R, o, a);
}

void AnalyticalAt::compute_from(const Jacobian& J_world, const Frames& frames, Orientation o) {
  analytical_jacobian(J_world, frames.T_tool().R, o, a);
}

void AnalyticalAt::compute(const Robot& robot, const Eigen::VectorXd& q, Orientation o) {
  forward(robot, q, f);
  compute(robot, f, o);
}

bool AnalyticalAt::task_rows(const Task& task, Eigen::MatrixXd& Jt) const {
  if (a.representation_singular) return false;
  task_jacobian(a.J_A, task, Jt);
  return true;
}

void write_orientation_json(JsonWriter& w, Orientation o, const AnalyticalJacobian& a,
                            bool with_J_A) {
  w.key("orientation").value(orientation_name(o)).key("phi").vector(a.phi);
  w.key("representation_singular").value(a.representation_singular);
  if (!with_J_A) return;
  w.key("J_A");
  a.representation_singular ? w.null() : w.matrix(a.J_A);
}

namespace {
// The rows of M as JSON, "[..],[..]" (without the enclosing brackets), into `out`.
void rows_text(const Eigen::Ref<const Eigen::MatrixXd>& M, int precision, std::string& out) {
  out.clear();
  JsonWriter(out, precision).matrix(M);
  out.erase(out.size() - 1).erase(0, 1);
}
}  // namespace

void write_jacobian_and_analytical_json(JsonWriter& w, const Jacobian& J, Orientation o,
                                        const AnalyticalJacobian& a, int precision) {
  thread_local std::string linear, angular, text;
  rows_text(J.topRows<3>(), precision, linear);
  rows_text(J.bottomRows<3>(), precision, angular);
  text.assign("\"J\":[").append(linear).append(",").append(angular).append("]");
  w.fields(text);
  write_orientation_json(w, o, a, false);
  if (a.representation_singular) {
    w.key("J_A").null();
    return;
  }
  rows_text(a.J_A.bottomRows<3>(), precision, angular);
  text.assign("\"J_A\":[").append(linear).append(",").append(angular).append("]");
  w.fields(text);
}

std::string representation_singular_note(Orientation o) {
  return std::string("representation singularity of ") + orientation_name(o) + " (" +
         singular_condition(o) + "): no analytical Jacobian";
}

std::string orientation_table(Orientation o, const AnalyticalJacobian& a, int n, int p,
                              bool with_J_A) {
  std::string s = "phi (" + std::string(formula(o)) + "; rad): " + format_vector(a.phi, p) + "\n";
  if (!with_J_A) return s;
  if (a.representation_singular) return s + "J_A: none, " + representation_singular_note(o) + "\n";
  return s + "J_A (rows vx,vy,vz, then the rates of phi1..phi3):\n" +
         format_matrix(a.J_A, rate_row_names(Task::full()), joint_labels(n), p);
}

std::vector<std::string> rate_row_names(const Task& task) {
  static const char* const kNames[6] = {"vx", "vy", "vz", "dphi1", "dphi2", "dphi3"};
  std::vector<std::string> names;
  for (int r : task.rows) names.emplace_back(kNames[r]);
  return names;
}

}  // namespace moro::cli
