// moro-cli nullspace: an orthonormal basis of the joint velocities that move nothing in the task,
// and optionally the null-space component of a given joint velocity.
#include <memory>

#include "commands.hpp"
#include "errors.hpp"
#include "json_writer.hpp"
#include "moro/analysis.hpp"
#include "moro/jacobian.hpp"
#include "moro/task_analysis.hpp"
#include "table.hpp"
#include "task_options.hpp"

namespace moro::cli {

namespace {
struct NullOptions : AnalysisOptions {
  std::string project;
};

// Everything per run: robot, task, target, tolerance, rank_max (estimated once), --project.
struct NullSetup {
  Robot robot;
  Target t;
  Task task;
  std::optional<double> tol;
  TaskAnalysis analysis;              // the prototype every record copies
  std::optional<Eigen::VectorXd> qd;  // --project, as given
  // With --deg, QD and its projection are in deg/s for revolute joints; the projector works in
  // rad/s, so that mixed revolute/prismatic arms keep the metric of J.
  Eigen::VectorXd rate_unit;
  std::vector<std::string> names;
  int p = 0;
};

NullSetup setup_nullspace(const NullOptions& o) {
  Robot robot = load(o.common);
  const Target t = resolve_target(robot, o.target, false);
  const Task task = resolve_task(o.task);
  const std::optional<double> tol = resolve_tolerance(o.task.tol, "--tol");
  std::optional<Eigen::VectorXd> qd;
  if (!o.project.empty())
    qd = parse_vector_option(o.project, "--project", robot.dof(), "joint rates");
  TaskAnalysis analysis(robot, task, t, resolve_frame(o.target), TolerancePolicy{tol});
  Eigen::VectorXd unit = joint_unit(robot, o.common.deg);
  return {std::move(robot),  t, task, tol, std::move(analysis), qd, unit, task.names(),
          o.common.precision};
}

struct Nullspace : StreamHooks {
  struct Record {
    TaskAnalysis a;
    RankInfo info;
    NullSpace ns;
    Eigen::VectorXd projection;
  };
  NullSetup s;

  std::string table_preamble() const { return analysis_preamble(s.analysis); }

  Record make_record() const { return {s.analysis, RankInfo(), NullSpace(), Eigen::VectorXd()}; }

  // The analysis of one configuration: rank, null-space basis, and the projection of --project.
  void compute(const Input& in, Record& r) const {
    r.a.compute(in.q, TaskAnalysis::Needs::Vectors);
    r.info = r.a.info();
    r.ns = r.a.null_space();
    if (s.qd)
      r.projection =
          project_onto_null_space(r.ns, s.qd->cwiseProduct(s.rate_unit)).cwiseQuotient(s.rate_unit);
  }

  void write_json(const Input&, const Record& r, JsonWriter& w) const {
    const RankInfo& info = r.info;
    w.key("task").strings(s.names);
    if (!s.t.is_tool) write_target(w, s.t);
    w.key("frame").value(frame_name(r.a.frame()));
    w.key("rank").value(info.rank).key("rank_max").value(info.rank_max);
    w.key("dimension").value(static_cast<int>(r.ns.basis.cols())).key("basis").columns(r.ns.basis);
    w.key("residual").value(r.ns.residual);
    w.key("tolerance").value(info.tolerance).key("tolerance_source");
    w.value(tolerance_source(s.tol.has_value()));
    w.key("rank_max_method").value(kRankMaxMethod);
    if (s.qd) w.key("qd").vector(*s.qd).key("projection").vector(r.projection);
  }

  void write_table(const Input&, const Record& r, std::string& out) const {
    const int n = s.robot.dof(), p = s.p, dim = static_cast<int>(r.ns.basis.cols());
    out += rank_table(s.task, s.t, r.info, r.a, p);
    out += "null space: dimension " + std::to_string(dim) +
           " = n - rank, residual ||J N|| = " + small_number(r.ns.residual, p) + "\n";
    if (dim > 0) {
      std::vector<std::string> cols;
      for (int i = 1; i <= dim; ++i) cols.push_back("N" + std::to_string(i));
      out += format_matrix(r.ns.basis, joint_labels(n), cols, p);
    }
    if (s.qd) {
      Eigen::MatrixXd both(n, 2);
      both.col(0) = *s.qd;
      both.col(1) = r.projection;
      out += "projection (I - J^+ J) qd:\n" +
             format_matrix(both, joint_labels(n), {"qd", "projection"}, p);
    }
    out += "\n";
  }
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
      "largest-magnitude entry positive; residual = ||J N||_2. Tables state once, at the top,\n"
      "how rank_max was estimated (JSON: rank_max_method \"sampled\").\n\n"
      "Examples:\n"
      "  moro-cli nullspace robots/planar_3r.yaml --q=0.2,0.8,-0.4 --task=vx,vy\n"
      "  moro-cli nullspace robots/kuka_lwr4.yaml --q=0.1,0.2,0.3,0.4,0.5,0.6,0.7 --format=json\n"
      "  moro-cli nullspace robots/kuka_lwr4.yaml --q=0,1,0,1,0,1,0 --project=1,0,0,0,0,0,0");
  registry.push_back({sub, [o]() {
                        Nullspace cmd{{}, setup_nullspace(*o)};
                        run_stream(o->common, cmd.s.robot, cmd);
                      }});
}

}  // namespace moro::cli
