// moro-cli rank: singular values, rank, rank_max, condition number and manipulability of a task
// Jacobian (of the tool origin or of a point), per configuration.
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
struct RankOptions : AnalysisOptions {
  bool directions = false;
};

std::vector<std::string> labels(const char* stem, Eigen::Index count, Eigen::Index first = 1) {
  std::vector<std::string> out;
  for (Eigen::Index i = first; i < first + count; ++i) out.push_back(stem + std::to_string(i));
  return out;
}

std::string yes_no(bool b) {
  return b ? "yes" : "no";
}
}  // namespace

// Table lines shared with nullspace: task, singular values, tolerance, rank and rank_max.
std::string rank_table(const Task& task, const Target& t, const RankInfo& info,
                       const std::string& rank_max_method, int p) {
  std::string s = "task: ";
  const auto names = task.names();
  for (size_t i = 0; i < names.size(); ++i) s += (i ? "," : "") + names[i];
  s += " of the " + describe_target(t, p) + "\n";
  s += "singular values (descending):\n" +
       format_matrix(info.singular_values.transpose(), {},
                     labels("sigma", info.singular_values.size()), p);
  s += "tolerance: " + small_number(info.tolerance, p) + " (" +
       (info.tolerance_given ? "given by --tol" : "default max(m,n)*eps*sigma_max") + ")\n";
  s += "rank: " + std::to_string(info.rank) + "   rank_max: " + std::to_string(info.rank_max) +
       " (" + rank_max_method + ")\n";
  return s;
}

void add_rank(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<RankOptions>();
  CLI::App* sub = app.add_subcommand(
      "rank", "singular values, rank, rank_max, condition and manipulability of a task Jacobian");
  add_analysis_options(sub, *o);
  add_tol_option(sub, o->task);
  sub->add_flag("--lost-directions", o->directions,
                "JSON: add lost_directions, the m - rank task-space unit vectors the arm cannot "
                "move in at q (tables always show them)");
  sub->footer(
      "The task Jacobian is the --task rows of the Jacobian of the tool origin, or of the point\n"
      "--link=K --point=X,Y,Z / --com=K. rank counts singular values above the tolerance;\n"
      "rank_max is the largest rank of the task anywhere in the joint limits, estimated once\n"
      "from seeded random configurations (rank_max_method says how). singular = rank < rank_max;\n"
      "full_rank = rank == min(m,n) (moro's notion). condition is null where rank < min(m,n);\n"
      "manipulability = sqrt(det(J J^T)), 0 where m > n or rank < m. See docs/analysis.md.\n\n"
      "Examples:\n"
      "  moro-cli rank robots/planar_2r.yaml --q=0,pi/2 --task=vx,vy\n"
      "  moro-cli rank robots/puma560.yaml --q=0,0,0,0,0,0 --format=json\n"
      "  moro-cli rank robots/ur5.yaml --task=position --format=json < configurations.txt");
  registry.push_back(
      {sub, [o]() {
         const Robot robot = load(o->common);
         const Target t = resolve_target(robot, o->target, false);
         const Task task = resolve_task(o->task);
         const std::optional<double> tol = resolve_tolerance(o->task.tol, "--tol");
         const RankMax rm = estimate_rank_max(robot, task, t);
         const std::string method = rm.method();
         const std::vector<std::string> names = task.names();
         const int n = robot.dof(), p = o->common.precision;
         Output out;
         Frames f(n);
         Jacobian J(6, n);
         Eigen::MatrixXd Jt(task.size(), n);
         RankAnalyser analyser(task.size(), n);
         JsonWriter w(out.buffer(), p);
         const bool json = o->common.fmt() == Format::Json;
         // Same in every record (rank_max too: it belongs to the robot and task, not to q).
         const std::string task_fields = constant_fields([&](JsonWriter& c) {
           c.key("task").strings(names);
           if (!t.is_tool) write_target(c, t);
           c.key("rank_max").value(rm.rank_max);
         });
         const std::string method_fields = constant_fields([&](JsonWriter& c) {
           c.key("tolerance_source").value(tol ? "given" : "default: max(m,n)*eps*sigma_max");
           c.key("rank_max_method").value(method);
         });
         for_each_configuration(o->common, robot, out, [&](const Configuration& c) {
           forward(robot, c.q, f);
           jacobian(robot, f, t, J);
           task_jacobian(J, task, Jt);
           const RankInfo& info = analyser.analyse(Jt, tol, rm.rank_max);
           if (json) {
             w.begin_object().key("q").vector(c.given);
             append_fields(out.buffer(), task_fields);
             w.key("rank").value(info.rank);
             w.key("singular").value(info.singular).key("full_rank").value(info.full_rank);
             w.key("singular_values").vector(info.singular_values);
             w.key("tolerance").value(info.tolerance);
             w.key("condition");
             if (info.condition)
               w.value(*info.condition);
             else
               w.null();
             w.key("manipulability").value(info.manipulability);
             append_fields(out.buffer(), method_fields);
             if (o->directions) w.key("lost_directions").columns(lost_directions(Jt, info.rank));
             w.end_object().end_line();
             return;
           }
           std::string& s = out.buffer();
           s += table_header(robot, o->common, c) + rank_table(task, t, info, method, p);
           s += "singular: " + yes_no(info.singular) + " (rank " + (info.singular ? "<" : "=") +
                " rank_max)   full rank: " + yes_no(info.full_rank) + " (rank " +
                (info.full_rank ? "=" : "<") +
                " min(m,n) = " + std::to_string(std::min(task.size(), n)) + ")\n";
           s += "condition: " + (info.condition ? table_number(*info.condition, p) : "inf") +
                "   manipulability: " + table_number(info.manipulability, p) + "\n";
           const Eigen::MatrixXd lost = lost_directions(Jt, info.rank);
           if (lost.cols() > 0)
             s += "lost directions (task-space unit vectors the arm cannot move in here):\n" +
                  format_matrix(lost, names, labels("u", lost.cols(), info.rank + 1), p);
           s += "\n";
         });
       }});
}

}  // namespace moro::cli
