// moro-cli velocity: the task velocity J qd of the tool origin or of a point for a joint velocity.
#include <memory>

#include "commands.hpp"
#include "errors.hpp"
#include "json_writer.hpp"
#include "moro/analysis.hpp"
#include "moro/jacobian.hpp"
#include "moro/velocity.hpp"
#include "table.hpp"
#include "task_options.hpp"

namespace moro::cli {

namespace {
struct VelocityOptions : AnalysisOptions {
  std::string qd;
};
}  // namespace

void add_velocity(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<VelocityOptions>();
  CLI::App* sub = app.add_subcommand(
      "velocity", "task velocity J qd (v of the tool origin or a point, w of its link)");
  add_analysis_options(sub, *o);
  sub->add_option("--qd", o->qd,
                  "joint velocity, n comma-separated rates (rad/s revolute, length/s prismatic; "
                  "deg/s with --deg); the same for every configuration")
      ->required();
  sub->footer(
      "v (vx,vy,vz) is the velocity of the tool origin or of the point, w (wx,wy,wz) the angular\n"
      "velocity of its link, in world axes; --task picks and orders the rows.\n\n"
      "Examples:\n"
      "  moro-cli velocity robots/planar_2r.yaml --q=0,pi/2 --qd=1,0 --task=vx,vy\n"
      "  moro-cli velocity robots/puma560.yaml --q=0,0,0,0,0,0 --qd=0,1,0,0,0,0 --format=json");
  registry.push_back(
      {sub, [o]() {
         const Robot robot = load(o->common);
         const Target t = resolve_target(robot, o->target, false);
         const Task task = resolve_task(o->task);
         const int n = robot.dof(), p = o->common.precision;
         const Eigen::VectorXd qd_given = parse_vector_option(o->qd, "--qd", n, "joint rates");
         const Eigen::VectorXd qd = qd_given.cwiseProduct(joint_unit(robot, o->common.deg));
         const std::vector<std::string> names = task.names();
         Output out;
         Frames f(n);
         Jacobian J(6, n);
         Eigen::MatrixXd Jt(task.size(), n);
         JsonWriter w(out.buffer(), p);
         const bool json = o->common.fmt() == Format::Json;
         for_each_configuration(o->common, robot, out, [&](const Configuration& c) {
           forward(robot, c.q, f);
           jacobian(robot, f, t, J);
           task_jacobian(J, task, Jt);
           const Eigen::VectorXd v = task_velocity(Jt, qd);
           if (json) {
             w.begin_object().key("q").vector(c.given).key("qd").vector(qd_given);
             w.key("task").strings(names);
             write_target(w, t);
             w.key("position").vector(target_position(f, t)).key("v").vector(v);
             w.end_object().end_line();
             return;
           }
           out.buffer() += table_header(robot, o->common, c) + "velocity of the " +
                           describe_target(t, p) + " for qd = " + format_vector(qd_given, p) +
                           (o->common.deg ? " (deg/s)" : "") + ", world axes:\n" +
                           format_matrix(v, names, {}, p) + "\n";
         });
       }});
}

}  // namespace moro::cli
