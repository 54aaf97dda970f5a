// --orientation=rpy|zyz|exp: the analytical Jacobian of the tool (docs/conventions.md, "Analytical
// Jacobians"), shared by jacobian, velocity and velocity-ik. With it the angular rows wx,wy,wz of
// the tool Jacobian become the rates φ̇1..φ̇3 of the chosen representation of the tool rotation.
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "json_writer.hpp"
#include "moro/analysis.hpp"
#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "moro/orientation.hpp"
#include "moro/robot.hpp"

namespace moro::cli {

struct OrientationOptions {
  std::string name;  // empty: not given
};
// Adds --orientation; `effect` (a sentence) says what it changes in this command.
void add_orientation_option(CLI::App* sub, OrientationOptions& o, const std::string& effect);
// None without --orientation. Throws UsageError for an unknown name, or for a target other than
// the tool (J_A is of the tool rotation only).
std::optional<Orientation> resolve_orientation(const OrientationOptions& o, const Target& t);

// The workspace of one record: the tool's world Jacobian (computed here, whatever frame the
// command's own J is in) and its analytical Jacobian.
struct AnalyticalAt {
  Frames f;
  Jacobian J;
  AnalyticalJacobian a;
  explicit AnalyticalAt(const Robot& robot) : f(robot.dof()), J(6, robot.dof()) {}
  // From the frames of a forward pass at q the caller did.
  void compute(const Robot& robot, const Frames& frames, Orientation o);
  // From a world tool Jacobian the caller has (no second Jacobian): J_world must be in world
  // axes at the tool origin, whatever frame the command prints.
  void compute_from(const Jacobian& J_world, const Frames& frames, Orientation o);
  // With its own forward pass at q.
  void compute(const Robot& robot, const Eigen::VectorXd& q, Orientation o);
  // The task rows of J_A into Jt; false (Jt untouched) at a representation singularity.
  bool task_rows(const Task& task, Eigen::MatrixXd& Jt) const;
};

// "orientation", "phi", "representation_singular" and, with_J_A, "J_A" (null where singular).
void write_orientation_json(JsonWriter& w, Orientation o, const AnalyticalJacobian& a,
                            bool with_J_A);
// "J", then the orientation keys and "J_A", as w.key("J").matrix(J) and write_orientation_json
// would write them, with the text of the linear rows (the same in J and J_A) formatted once.
// `precision` must be w's.
void write_jacobian_and_analytical_json(JsonWriter& w, const Jacobian& J, Orientation o,
                                        const AnalyticalJacobian& a, int precision);
// Table lines: φ with the representation's formula and, with_J_A, J_A or why there is none.
std::string orientation_table(Orientation o, const AnalyticalJacobian& a, int n, int p,
                              bool with_J_A);
// "representation singularity of <name> (<condition>): no analytical Jacobian" for tables.
std::string representation_singular_note(Orientation o);
// The task's row names for tables: wx, wy, wz become dphi1, dphi2, dphi3.
std::vector<std::string> rate_row_names(const Task& task);

}  // namespace moro::cli
