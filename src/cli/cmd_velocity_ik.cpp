// moro-cli velocity-ik: joint velocity for a desired task velocity, by thresholded pseudo-inverse
// or damped least squares, optionally clipped to joint-rate limits.
#include <memory>
#include <optional>

#include "commands.hpp"
#include "configuration.hpp"
#include "errors.hpp"
#include "json_writer.hpp"
#include "moro/analysis.hpp"
#include "moro/jacobian.hpp"
#include "moro/robot_file.hpp"
#include "moro/velocity.hpp"
#include "orientation_options.hpp"
#include "table.hpp"
#include "task_options.hpp"

namespace moro::cli {

namespace {
struct IkOptions : AnalysisOptions {
  // task.tol is the singular-value threshold, given as --sv-tol
  std::string v;
  std::string damping;
  std::string limits;
  std::string residual_tol = "1e-9";
  bool fail_if_unreachable = false;
  OrientationOptions orientation;
};

double number(const std::string& text, const std::string& option) {
  try {
    return evaluate_expression(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(option + ": " + e.what());
  }
}

// "L" (the same symmetric limit for every joint) or n entries, each "L" (-L..L) or "lo:hi".
RateLimits parse_rate_limits(const std::string& text, int n) {
  const std::string opt = "--qd-limits";
  std::vector<std::string> items;
  for (size_t start = 0;;) {
    const size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (items.size() != 1 && static_cast<int>(items.size()) != n)
    throw UsageError(opt + ": expected 1 or " + std::to_string(n) + " limits, got " +
                     std::to_string(items.size()));
  RateLimits r{Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    const std::string& item = items[items.size() == 1 ? 0 : static_cast<size_t>(i)];
    const size_t colon = item.find(':');
    double lo, hi;
    if (colon == std::string::npos) {
      hi = number(item, opt);
      check_magnitudes({hi}, opt + " (q" + std::to_string(i + 1) + ")");
      lo = -hi;
      if (!(hi >= 0) || !std::isfinite(hi))
        throw UsageError(opt + ": expected a finite limit >= 0 for q" + std::to_string(i + 1) +
                         ", got '" + item + "'");
    } else {
      lo = number(item.substr(0, colon), opt);
      hi = number(item.substr(colon + 1), opt);
      check_magnitudes({lo, hi}, opt + " (q" + std::to_string(i + 1) + " lo:hi)");
      if (!(lo <= hi) || std::isnan(lo) || std::isnan(hi))
        throw UsageError(opt + ": expected lo:hi with lo <= hi for q" + std::to_string(i + 1) +
                         ", got '" + item + "'");
    }
    r.lo(i) = lo;
    r.hi(i) = hi;
  }
  return r;
}

std::string joint_list(const std::vector<int>& joints) {
  std::string s;
  for (int j : joints) s += (s.empty() ? "q" : ", q") + std::to_string(j);
  return s.empty() ? "none" : s;
}

// Everything per run: robot, task, target, --v, the solver options and rank_max (once).
struct IkSetup {
  Robot robot;
  Target t;
  Task task;
  std::optional<Eigen::VectorXd> v;  // --v
  VelocityIkOptions opt;
  std::optional<TaskAnalysis> analysis;  // the prototype every record copies (rank decisions)
  Eigen::VectorXd scale;  // joint rates out: rad/s, or deg/s for revolute joints with --deg
  std::vector<std::string> names;
  const char* method = "";
  bool deg = false;
  int p = 0;
  std::optional<Orientation> orientation;  // solve J_A qd = v (rows wx,wy,wz: rates of phi)
};

IkSetup setup_velocity_ik(const IkOptions& o) {
  Robot robot = load(o.common);
  IkSetup s{std::move(robot), {}, {}, {}, {}, {}, {}, {}, "", o.common.deg, o.common.precision, {}};
  s.t = resolve_target(s.robot, o.target, false);
  s.task = resolve_task(o.task);
  s.orientation = resolve_orientation(o.orientation, s.t);
  if (s.orientation && resolve_frame(o.target) != JacobianFrame::World)
    throw UsageError(
        "--orientation: expected --frame=world (J_A is defined from the world-axes "
        "Jacobian), got --frame=" +
        std::string(frame_name(resolve_frame(o.target))));
  const int n = s.robot.dof(), m = s.task.size();
  if (!o.v.empty()) s.v = parse_vector_option(o.v, "--v", m, "task velocity values");
  if (!s.v && !o.common.q.empty())
    throw UsageError("--v: expected a task velocity with --q (per-record \"v\" only on stdin)");
  VelocityIkOptions& opt = s.opt;
  opt.sv_tol = resolve_tolerance(o.task.tol, "--sv-tol");
  opt.residual_tol = *resolve_tolerance(o.residual_tol, "--tol");
  if (!o.damping.empty()) {
    opt.damping = number(o.damping, "--damping");
    if (!(*opt.damping > 0) || !std::isfinite(*opt.damping))
      throw UsageError("--damping: expected a finite lambda > 0, got '" + o.damping + "'");
  }
  if (!o.limits.empty()) opt.limits = parse_rate_limits(o.limits, n);
  s.analysis.emplace(s.robot, s.task, s.t, resolve_frame(o.target), TolerancePolicy{opt.sv_tol});
  opt.rank_max = s.analysis->rank_max();
  s.names = s.task.names();
  s.scale = joint_unit(s.robot, o.common.deg).cwiseInverse();
  if (o.common.deg && opt.limits) {
    opt.limits->lo = opt.limits->lo.cwiseQuotient(s.scale);
    opt.limits->hi = opt.limits->hi.cwiseQuotient(s.scale);
  }
  s.method = opt.damping ? "damped least squares" : "pseudo-inverse";
  return s;
}

struct VelocityIkCmd : StreamHooks {
  struct Record {
    TaskAnalysis a;
    const Eigen::VectorXd* v = nullptr;  // the record's "v", else --v
    VelocityIk ik;
    Eigen::VectorXd qd;  // in the output unit
    RankInfo info;       // of the task Jacobian: condition
    std::optional<double> sigma_min;
    std::optional<AnalyticalAt> an;  // with --orientation
    bool representation_singular() const { return an && an->a.representation_singular; }
  };
  IkSetup s;
  bool fail_if_unreachable = false;
  long unreachable = 0, first_line = -1;

  InputKeys keys() const {
    InputKeys k;
    k.v_size = s.task.size();
    k.v_option = s.v.has_value();
    return k;
  }

  Record make_record() const {
    Record r{*s.analysis, nullptr, {}, {}, {}, {}, {}};
    if (s.orientation) r.an.emplace(s.robot);
    return r;
  }

  // The rank decision of the task analysis (the same as `rank`'s), then the solve with it, and
  // the conditioning of the task Jacobian.
  void compute(const Input& in, Record& r) const {
    r.v = in.v ? &*in.v : &*s.v;
    if (r.an) {  // --orientation: the same analysis of J_A's task rows, or no solve at all
      r.an->compute(s.robot, in.q, *s.orientation);
      if (r.representation_singular()) return;
      r.a.compute_from(r.an->a.J_A, TaskAnalysis::Needs::Values);
    } else {
      r.a.compute(in.q, TaskAnalysis::Needs::Values);
    }
    VelocityIkOptions opt = s.opt;
    opt.rank = r.a.rank();
    r.ik = velocity_ik(r.a.Jt(), *r.v, opt);
    r.ik.tolerance = r.a.tolerance();
    r.qd = r.ik.qd.cwiseProduct(s.scale);
    r.info = r.a.info();
    r.sigma_min = r.a.sigma_min();
  }

  int rank_max() const { return s.analysis->rank_max(); }

  void write_json(const Input&, const Record& r, JsonWriter& w) const {
    const VelocityIk& ik = r.ik;
    w.key("task").strings(s.names);
    if (!s.t.is_tool) write_target(w, s.t);
    w.key("frame").value(frame_name(r.a.frame()));
    if (r.an) write_orientation_json(w, *s.orientation, r.an->a, false);
    if (r.representation_singular()) return write_singular_json(r, w);
    w.key("v").vector(*r.v).key("qd").vector(r.qd).key("achieved").vector(ik.achieved);
    w.key("residual").value(ik.residual).key("within_tol").value(ik.within_tol);
    w.key("residual_tolerance").value(s.opt.residual_tol);
    w.key("rank").value(ik.rank).key("rank_max").value(rank_max());
    w.key("singular").value(ik.rank < rank_max());
    w.key("condition");
    r.info.condition ? w.value(*r.info.condition) : w.null();
    w.key("sigma_min");
    r.sigma_min ? w.value(*r.sigma_min) : w.null();
    w.key("method").value(s.method);
    if (s.opt.damping) w.key("damping").value(*s.opt.damping);
    w.key("sv_tolerance").value(ik.tolerance).key("clipped").integers(ik.clipped);
  }

  // A representation singularity: no J_A, so no solve; the per-record results are null.
  void write_singular_json(const Record& r, JsonWriter& w) const {
    w.key("v").vector(*r.v);
    for (const char* k : {"qd", "achieved", "residual", "within_tol"}) w.key(k).null();
    w.key("residual_tolerance").value(s.opt.residual_tol);
    w.key("rank").null().key("rank_max").value(rank_max());
    for (const char* k : {"singular", "condition", "sigma_min"}) w.key(k).null();
    w.key("method").value(s.method);
    if (s.opt.damping) w.key("damping").value(*s.opt.damping);
    w.key("sv_tolerance").value(s.analysis->tolerance()).key("clipped").integers({});
  }

  void write_table(const Input&, const Record& r, std::string& out) const {
    const int n = s.robot.dof(), m = s.task.size(), p = s.p;
    if (r.an) {
      out += orientation_table(*s.orientation, r.an->a, n, p, false);
      if (r.representation_singular())
        return void(out +=
                    "velocity-ik: none, " + representation_singular_note(*s.orientation) + "\n\n");
    }
    const VelocityIk& ik = r.ik;
    Eigen::MatrixXd tv(m, 2);
    tv.col(0) = *r.v;
    tv.col(1) = ik.achieved;
    out += "velocity-ik (" + std::string(s.method) +
           (s.opt.damping ? ", lambda " + table_number(*s.opt.damping, p) : std::string()) +
           ") for the " + describe_target(s.t, p) + " (" + describe_frame(r.a.frame(), s.t) +
           "):\n";
    out += format_matrix(tv, r.an ? rate_row_names(s.task) : s.names, {"desired", "achieved"}, p);
    out += "joint velocity" + std::string(s.deg ? " (deg/s for revolute joints)" : "") + ":\n" +
           format_matrix(r.qd, joint_labels(n), {}, p);
    out += "residual ||J qd - v||: " + small_number(ik.residual, p) +
           (ik.within_tol ? " (within " : " (NOT within ") + small_number(s.opt.residual_tol, p) +
           ")   rank " + std::to_string(ik.rank) + " of rank_max " + std::to_string(rank_max()) +
           "   clipped: " + joint_list(ik.clipped) + "\n";
    const std::optional<double> smin = r.sigma_min;
    out += "condition: " + (r.info.condition ? table_number(*r.info.condition, p) : "inf") +
           "   sigma_min (sigma_" + std::to_string(rank_max()) +
           "): " + (smin ? small_number(*smin, p) : std::string("none")) + "\n\n";
  }

  struct Observation {
    bool unreachable = false;
  };
  Observation observation(const Input&, const Record& r) const {
    // A singular representation has no solve: not counted as unreachable.
    return {!r.representation_singular() && !r.ik.within_tol};
  }
  void observe(const Input& in, const Observation& o) {
    if (o.unreachable && unreachable++ == 0) first_line = in.line;
  }

  void finish() {
    if (fail_if_unreachable && unreachable > 0)
      throw CheckFailed(
          std::to_string(unreachable) + " configuration(s) with residual above --tol " +
          "(first: " + (first_line > 0 ? "stdin line " + std::to_string(first_line) : "--q") + ")");
  }
};
}  // namespace

void add_velocity_ik(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<IkOptions>();
  CLI::App* sub = app.add_subcommand(
      "velocity-ik", "joint velocity for a desired task velocity (pseudo-inverse or damped LS)");
  add_analysis_options(sub, *o);
  sub->add_option("--v", o->v,
                  "desired task velocity, m comma-separated values in --task row order "
                  "(length/s, rad/s); the same for every configuration, unless a stdin line "
                  "{\"q\": [...], \"v\": [...]} gives its own");
  sub->add_option("--damping", o->damping,
                  "damped least squares with lambda > 0 (gains sigma/(sigma^2+lambda^2)); "
                  "default: pseudo-inverse thresholded at the rank");
  sub->add_option("--qd-limits", o->limits,
                  "joint-rate limits applied by clipping: L (all joints, -L..L) or n entries, "
                  "each L or lo:hi");
  sub->add_option("--tol", o->residual_tol, "within_tol = ||J qd - v|| <= TOL (absolute)")
      ->capture_default_str();
  sub->add_option("--sv-tol", o->task.tol,
                  "singular values above this count towards the rank used by the pseudo-inverse "
                  "(default 1e-10 * S, as in `rank`)");
  sub->add_flag("--fail-if-unreachable", o->fail_if_unreachable,
                "exit 1 if any configuration's residual exceeds --tol (records still written)");
  add_orientation_option(sub, o->orientation,
                         "solve J_A qd = v: rows wx,wy,wz of v are the rates dphi1..dphi3 (tool "
                         "only)");
  sub->footer(
      "Without damping or limits qd is the minimum-norm least-squares solution J^+ v; with\n"
      "--qd-limits each rate is clipped afterwards and `achieved` = J qd shows the effect.\n"
      "condition and sigma_min (sigma_r, r = rank_max) tell how close q is to a singularity.\n"
      "On stdin a line {\"q\": [...], \"v\": [...]} carries its own v (then --v is optional).\n"
      "With --orientation the rows wx,wy,wz of v are rates of phi (J_A qd = v is solved); where\n"
      "E(phi) is singular the record has representation_singular true and null results.\n\n"
      "Examples:\n"
      "  moro-cli velocity-ik robots/planar_3r.yaml --q=0.2,0.8,-0.4 --task=vx,vy --v=0.1,0\n"
      "  moro-cli velocity-ik robots/puma560.yaml --q=0,0.5,-0.3,0,0.4,0 --v=0,0,0.1,0,0,0 \\\n"
      "      --damping=0.01 --qd-limits=2 --format=json");
  registry.push_back({sub, [o]() {
                        VelocityIkCmd cmd{{}, setup_velocity_ik(*o), o->fail_if_unreachable};
                        run_stream(o->common, cmd.s.robot, cmd);
                      }});
}

}  // namespace moro::cli
