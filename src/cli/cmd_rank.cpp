// moro-cli rank: singular values, rank, rank_max, condition number and manipulability of a task
// Jacobian (of the tool origin or of a point), per configuration.
#include <memory>

#include "colour.hpp"
#include "commands.hpp"
#include "errors.hpp"
#include "json_writer.hpp"
#include "moro/analysis.hpp"
#include "moro/jacobian.hpp"
#include "moro/task_analysis.hpp"
#include "table.hpp"
#include "task_options.hpp"
#include "thresholds.hpp"

namespace moro::cli {

namespace {
struct RankOptions : AnalysisOptions {
  bool directions = false;
  bool ellipsoid = false;
  ThresholdOptions thresholds;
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

// Table lines shared with nullspace: task, singular values, tolerance, rank and rank_max (how
// rank_max was estimated is in the preamble, once per run).
std::string rank_table(const Task& task, const Target& t, const RankInfo& info,
                       const TaskAnalysis& a, int p) {
  std::string s = "task: ";
  const auto names = task.names();
  for (size_t i = 0; i < names.size(); ++i) s += (i ? "," : "") + names[i];
  s += " of the " + describe_target(t, p) + " (" + describe_frame(a.frame(), t) + ")\n";
  s += "singular values (descending):\n" +
       format_matrix(info.singular_values.transpose(), {},
                     labels("sigma", info.singular_values.size()), p);
  s += "tolerance: " + small_number(info.tolerance, p) + " " + tolerance_note(a) + "\n";
  s += "rank: " + std::to_string(info.rank) + "   rank_max: " + std::to_string(info.rank_max) +
       " (" + kRankMaxMethod + ", see the first line)\n";
  return s;
}

namespace {
// Everything per run: the robot, task, target, tolerance and rank_max (estimated once).
struct RankSetup {
  Robot robot;
  Target t;
  Task task;
  std::optional<double> tol;
  TaskAnalysis analysis;  // the prototype every record copies (rank_max and scale sampled once)
  std::vector<std::string> names;
  int p = 0;
  std::string task_fields;  // the JSON fields every record has in common, written once
};

RankSetup setup_rank(const RankOptions& o) {
  Robot robot = load(o.common);
  const Target t = resolve_target(robot, o.target, false);
  const Task task = resolve_task(o.task);
  const std::optional<double> tol = resolve_tolerance(o.task.tol, "--tol");
  const JacobianFrame frame = resolve_frame(o.target);
  TaskAnalysis analysis(robot, task, t, frame, TolerancePolicy{tol});
  RankSetup s{std::move(robot),   t, task, tol, std::move(analysis), task.names(),
              o.common.precision, ""};
  s.task_fields = constant_fields([&](JsonWriter& c) {
    c.key("task").strings(s.names);
    if (!t.is_tool) write_target(c, t);
    c.key("frame").value(frame_name(frame));
    c.key("rank_max").value(s.analysis.rank_max());
  });
  return s;
}

struct RankCmd : StreamHooks {
  struct Record {
    TaskAnalysis a;
    RankInfo info;
    std::optional<double> sigma_min, decision_sigma_min;
    double inverse_condition = 0;
    Eigen::MatrixXd lost;
    // With --ellipsoid, min(m, n) task-space axes each: U columns times sigma, and times 1/sigma
    // for the first `rank` (the others are unbounded: null in JSON).
    Eigen::MatrixXd velocity_axes, force_axes;
    Violations violations = 0;
  };
  RankSetup s;
  bool directions_json = false;
  bool json = false;
  bool ellipsoid = false;
  Thresholds thresholds{ThresholdOptions{}};

  std::string table_preamble() const { return analysis_preamble(s.analysis); }

  Record make_record() const { return {s.analysis, RankInfo(), {}, {}, 0, {}, {}, {}, 0}; }

  // Lines computed at once where only singular values are needed: their SVDs run side by side.
  static constexpr int kMaxBatch = SingularValueSolver::kMaxBatch;
  int batch() const { return needs_vectors() ? 1 : kMaxBatch; }

  bool needs_vectors() const { return !json || directions_json || ellipsoid; }

  // The analysis of one configuration: one SVD (values only unless lost directions or the
  // ellipsoids are shown).
  void compute(const Input& in, Record& r) const {
    r.a.compute(in.q, needs_vectors() ? TaskAnalysis::Needs::Vectors : TaskAnalysis::Needs::Values);
    fill(r);
  }

  // compute() on each, the same results, their values-only SVDs side by side (the stream calls it
  // only where batch() > 1, i.e. values only).
  void compute_batch(const Input* const* in, Record* const* r, int count) const {
    TaskAnalysis* a[kMaxBatch] = {};
    const Eigen::VectorXd* q[kMaxBatch] = {};
    for (int k = 0; k < count; ++k) {
      a[k] = &r[k]->a;
      q[k] = &in[k]->q;
    }
    TaskAnalysis::compute_values_batch(a, q, count);
    for (int k = 0; k < count; ++k) fill(*r[k]);
  }

  // The record's fields from its analysis of the configuration.
  void fill(Record& r) const {
    const bool lost = !json || directions_json;
    r.info = r.a.info();
    r.sigma_min = r.a.sigma_min();
    r.inverse_condition = r.a.inverse_condition();
    if (lost) r.lost = r.a.lost_directions();
    r.violations = thresholds.check(r.a);
    if (ellipsoid) {
      const Eigen::VectorXd& sv = r.a.singular_values();
      const Eigen::Index k = sv.size();
      r.velocity_axes = r.a.U().leftCols(k) * sv.asDiagonal();
      const Eigen::Index bounded = std::min<Eigen::Index>(r.a.rank(), k);
      r.force_axes = r.a.U().leftCols(bounded) * sv.head(bounded).cwiseInverse().asDiagonal();
    }
  }

  void write_json(const Input&, const Record& r, JsonWriter& w) const {
    const RankInfo& info = r.info;
    append_fields(w, s.task_fields);
    w.key("rank").value(info.rank);
    w.key("singular").value(info.singular).key("full_rank").value(info.full_rank);
    w.key("singular_values").vector(info.singular_values);
    w.key("tolerance").value(info.tolerance);
    w.key("condition");
    if (info.condition)
      w.value(*info.condition);
    else
      w.null();
    w.key("inverse_condition").value(r.inverse_condition);
    w.key("manipulability").value(info.manipulability);
    write_sigma_min(w, r.a, r.sigma_min, r.decision_sigma_min);
    w.key("tolerance_source").value(tolerance_source(s.tol.has_value()));
    w.key("rank_max_method").value(kRankMaxMethod);
    if (directions_json) w.key("lost_directions").columns(r.lost);
    if (ellipsoid) {
      w.key("velocity_ellipsoid").columns(r.velocity_axes).key("force_ellipsoid").begin_array();
      for (Eigen::Index i = 0; i < r.velocity_axes.cols(); ++i)
        i < r.force_axes.cols() ? w.vector(r.force_axes.col(i)) : w.null();
      w.end_array();
    }
    thresholds.write_json(w, r.violations);
  }

  void write_table(const Input&, const Record& r, std::string& out) const {
    const RankInfo& info = r.info;
    const int p = s.p;
    out += rank_table(s.task, s.t, info, r.a, p);
    out += "singular: " + (info.singular ? colour::highlight(yes_no(true)) : yes_no(false)) +
           " (rank " + (info.singular ? "<" : "=") +
           " rank_max)   full rank: " + yes_no(info.full_rank) + " (rank " +
           (info.full_rank ? "=" : "<") +
           " min(m,n) = " + std::to_string(std::min(s.task.size(), s.robot.dof())) + ")\n";
    out += "condition: " + (info.condition ? table_number(*info.condition, p) : "inf") +
           "   inverse condition: " + table_number(r.inverse_condition, p) +
           "   manipulability: " + table_number(info.manipulability, p) + "\n" +
           sigma_min_line(r.a, r.sigma_min, r.decision_sigma_min, p) +
           thresholds.table_line(r.a, r.violations, p);
    if (r.lost.cols() > 0)
      out +=
          "lost directions (task-space unit vectors the arm cannot move in here, but can "
          "elsewhere):\n" +
          format_matrix(r.lost, s.names, labels("d", r.lost.cols()), p);
    if (ellipsoid) {
      const Eigen::Index k = r.velocity_axes.cols(), bounded = r.force_axes.cols();
      out += "velocity ellipsoid (principal axes: U columns times sigma):\n" +
             format_matrix(r.velocity_axes, s.names, labels("e", k), p);
      out += "force ellipsoid (principal axes: U columns over sigma";
      if (bounded < k)
        out += "; e" + std::to_string(bounded + 1) +
               (bounded + 1 < k ? "..e" + std::to_string(k) : "") + " unbounded";
      out += "):\n";
      if (bounded > 0) out += format_matrix(r.force_axes, s.names, labels("e", bounded), p);
    }
    out += "\n";
  }

  struct Observation {
    Violations violations = 0;
    Thresholds::Measures m;
  };
  Observation observation(const Input&, const Record& r) const {
    return r.violations ? Observation{r.violations, Thresholds::measures(r.a)} : Observation{};
  }
  void observe(const Input& in, const Observation& o) { thresholds.observe(in, o.m, o.violations); }
  void finish() const { thresholds.finish("rank"); }
};
}  // namespace

void add_rank(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<RankOptions>();
  CLI::App* sub = app.add_subcommand(
      "rank", "singular values, rank, rank_max, condition and manipulability of a task Jacobian");
  add_analysis_options(sub, *o);
  add_tol_option(sub, o->task);
  sub->add_flag("--lost-directions", o->directions,
                "JSON: add lost_directions, the rank_max - rank task-space unit vectors the arm "
                "cannot move in at q but can elsewhere (tables always show them)");
  sub->add_flag("--ellipsoid", o->ellipsoid,
                "add the principal axes of the velocity ellipsoid (U columns times sigma) and of "
                "the force ellipsoid (U columns over sigma, null beyond the rank)");
  add_threshold_options(sub, o->thresholds);
  sub->footer(
      "The task Jacobian is the --task rows of the Jacobian of the tool origin, or of the point\n"
      "--link=K --point=X,Y,Z / --com=K. rank counts singular values above the tolerance;\n"
      "rank_max is the largest rank of the task anywhere in the joint limits, estimated once\n"
      "from seeded random configurations (JSON rank_max_method \"sampled\"; tables say how on\n"
      "their first line). singular = rank < rank_max;\n"
      "full_rank = rank == min(m,n) (moro's notion). condition is null where rank < min(m,n),\n"
      "inverse_condition (sigma_min / sigma_max) is 0 there;\n"
      "manipulability = sqrt(det(J J^T)), 0 where m > n or rank < m. See docs/analysis.md.\n\n"
      "Examples:\n"
      "  moro-cli rank robots/planar_2r.yaml --q=0,pi/2 --task=vx,vy\n"
      "  moro-cli rank robots/puma560.yaml --q=0,0,0,0,0,0 --format=json\n"
      "  moro-cli rank robots/ur5.yaml --task=position --format=json < configurations.txt\n"
      "  moro-cli rank robots/ur5.yaml --task=position --max-condition=30 --fail-on-violation\n"
      "      --summary < path.txt   (thresholds: docs/cli.md, \"Thresholds along a path\")");
  registry.push_back(
      {sub, [o]() {
         Thresholds thresholds(o->thresholds);  // usage errors before the robot is read
         RankCmd cmd{{},           setup_rank(*o), o->directions, o->common.fmt() != Format::Table,
                     o->ellipsoid, thresholds};
         run_stream(o->common, cmd.s.robot, cmd);
       }});
}

}  // namespace moro::cli
