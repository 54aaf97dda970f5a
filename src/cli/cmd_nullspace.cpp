// moro-cli nullspace: an orthonormal basis of the joint velocities that move nothing in the task,
// and optionally the null-space component of a given joint velocity.
#include <memory>

#include "commands.hpp"
#include "errors.hpp"
#include "json_writer.hpp"
#include "moro/analysis.hpp"
#include "moro/jacobian.hpp"
#include "table.hpp"
#include "task_options.hpp"

namespace moro::cli {

namespace {
struct NullOptions : AnalysisOptions {
  std::string project;
};
}  // namespace

void add_nullspace(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<NullOptions>();
  CLI::App* sub = app.add_subcommand(
      "nullspace", "orthonormal basis of the null space of a task Jacobian (n - rank vectors)");
  add_analysis_options(sub, *o);
  add_tol_option(sub, o->task);
  sub->add_option("--project", o->project,
                  "joint velocity QD (n rates): also give its null-space component "
                  "(I - J^+ J) QD as `projection` (deg/s for revolute joints with --deg)");
  sub->footer(
      "The basis spans the joint velocities qd with J qd = 0 for the --task rows (rank as in\n"
      "`moro-cli rank`, same --tol). Each vector is unit length, mutually orthogonal, with its\n"
      "largest-magnitude entry positive; residual = ||J N||_2.\n\n"
      "Examples:\n"
      "  moro-cli nullspace robots/planar_3r.yaml --q=0.2,0.8,-0.4 --task=vx,vy\n"
      "  moro-cli nullspace robots/kuka_lwr4.yaml --q=0.1,0.2,0.3,0.4,0.5,0.6,0.7 --format=json\n"
      "  moro-cli nullspace robots/kuka_lwr4.yaml --q=0,1,0,1,0,1,0 --project=1,0,0,0,0,0,0");
  registry.push_back(
      {sub, [o]() {
         const Robot robot = load(o->common);
         const Target t = resolve_target(robot, o->target, false);
         const Task task = resolve_task(o->task);
         const std::optional<double> tol = resolve_tolerance(o->task.tol, "--tol");
         const int n = robot.dof(), p = o->common.precision;
         std::optional<Eigen::VectorXd> qd;
         if (!o->project.empty())
           qd = parse_vector_option(o->project, "--project", n, "joint rates");
         // With --deg, QD and its projection are in deg/s for revolute joints; the projector
         // works in rad/s, so that mixed revolute/prismatic arms keep the metric of J.
         const Eigen::VectorXd rate_unit = joint_unit(robot, o->common.deg);
         auto projection = [&](const NullSpace& ns) -> Eigen::VectorXd {
           return project_onto_null_space(ns, qd->cwiseProduct(rate_unit)).cwiseQuotient(rate_unit);
         };
         const RankMax rm = estimate_rank_max(robot, task, t);
         const std::string method = rm.method();
         const std::vector<std::string> names = task.names();
         Output out;
         Frames f(n);
         Jacobian J(6, n);
         Eigen::MatrixXd Jt(task.size(), n);
         RankAnalyser analyser(task.size(), n);
         JsonWriter w(out.buffer(), p);
         const bool json = o->common.fmt() == Format::Json;
         for_each_configuration(o->common, robot, out, [&](const Configuration& c) {
           forward(robot, c.q, f);
           jacobian(robot, f, t, J);
           task_jacobian(J, task, Jt);
           const RankInfo& info = analyser.analyse(Jt, tol, rm.rank_max);
           const NullSpace ns = null_space(Jt, info.rank);
           const int dim = static_cast<int>(ns.basis.cols());
           if (json) {
             w.begin_object().key("q").vector(c.given).key("task").strings(names);
             if (!t.is_tool) write_target(w, t);
             w.key("rank").value(info.rank).key("rank_max").value(info.rank_max);
             w.key("dimension").value(dim).key("basis").columns(ns.basis);
             w.key("residual").value(ns.residual);
             w.key("tolerance")
                 .value(info.tolerance)
                 .key("tolerance_source")
                 .value(tolerance_source(info));
             w.key("rank_max_method").value(method);
             if (qd) w.key("qd").vector(*qd).key("projection").vector(projection(ns));
             w.end_object().end_line();
             return;
           }
           std::string& s = out.buffer();
           s += table_header(robot, o->common, c) + rank_table(task, t, info, method, p);
           s += "null space: dimension " + std::to_string(dim) +
                " = n - rank, residual ||J N|| = " + small_number(ns.residual, p) + "\n";
           if (dim > 0) {
             std::vector<std::string> cols;
             for (int i = 1; i <= dim; ++i) cols.push_back("N" + std::to_string(i));
             s += format_matrix(ns.basis, joint_labels(n), cols, p);
           }
           if (qd) {
             Eigen::MatrixXd both(n, 2);
             both.col(0) = *qd;
             both.col(1) = projection(ns);
             s += "projection (I - J^+ J) qd:\n" +
                  format_matrix(both, joint_labels(n), {"qd", "projection"}, p);
           }
           s += "\n";
         });
       }});
}

}  // namespace moro::cli
