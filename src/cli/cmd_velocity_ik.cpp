// moro-cli velocity-ik: joint velocity for a desired task velocity, by thresholded pseudo-inverse
// or damped least squares, optionally clipped to joint-rate limits.
#include <memory>

#include "commands.hpp"
#include "errors.hpp"
#include "json_writer.hpp"
#include "moro/analysis.hpp"
#include "moro/jacobian.hpp"
#include "moro/robot_file.hpp"
#include "moro/velocity.hpp"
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
      lo = -hi;
      if (!(hi >= 0) || !std::isfinite(hi))
        throw UsageError(opt + ": expected a finite limit >= 0 for q" + std::to_string(i + 1) +
                         ", got '" + item + "'");
    } else {
      lo = number(item.substr(0, colon), opt);
      hi = number(item.substr(colon + 1), opt);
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
}  // namespace

void add_velocity_ik(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<IkOptions>();
  CLI::App* sub = app.add_subcommand(
      "velocity-ik", "joint velocity for a desired task velocity (pseudo-inverse or damped LS)");
  add_analysis_options(sub, *o);
  sub->add_option("--v", o->v,
                  "desired task velocity, m comma-separated values in --task row order "
                  "(length/s, rad/s); the same for every configuration")
      ->required();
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
                  "(default max(m,n)*eps*sigma_max, as in `rank`)");
  sub->add_flag("--fail-if-unreachable", o->fail_if_unreachable,
                "exit 1 if any configuration's residual exceeds --tol (records still written)");
  sub->footer(
      "Without damping or limits qd is the minimum-norm least-squares solution J^+ v; with\n"
      "--qd-limits each rate is clipped afterwards and `achieved` = J qd shows the effect.\n\n"
      "Examples:\n"
      "  moro-cli velocity-ik robots/planar_3r.yaml --q=0.2,0.8,-0.4 --task=vx,vy --v=0.1,0\n"
      "  moro-cli velocity-ik robots/puma560.yaml --q=0,0.5,-0.3,0,0.4,0 --v=0,0,0.1,0,0,0 \\\n"
      "      --damping=0.01 --qd-limits=2 --format=json");
  registry.push_back(
      {sub, [o]() {
         const Robot robot = load(o->common);
         const Target t = resolve_target(robot, o->target, false);
         const Task task = resolve_task(o->task);
         const int n = robot.dof(), m = task.size(), p = o->common.precision;
         const Eigen::VectorXd v = parse_vector_option(o->v, "--v", m, "task velocity values");
         VelocityIkOptions opt;
         opt.sv_tol = resolve_tolerance(o->task.tol, "--sv-tol");
         opt.residual_tol = *resolve_tolerance(o->residual_tol, "--tol");
         if (!o->damping.empty()) {
           opt.damping = number(o->damping, "--damping");
           if (!(*opt.damping > 0) || !std::isfinite(*opt.damping))
             throw UsageError("--damping: expected a finite lambda > 0, got '" + o->damping + "'");
         }
         if (!o->limits.empty()) opt.limits = parse_rate_limits(o->limits, n);
         const RankMax rm = estimate_rank_max(robot, task, t);
         opt.rank_max = rm.rank_max;
         const std::vector<std::string> names = task.names();
         // Joint rates come out in rad/s, or deg/s for revolute joints with --deg.
         const Eigen::VectorXd scale = joint_unit(robot, o->common.deg).cwiseInverse();
         if (o->common.deg && opt.limits) {
           opt.limits->lo = opt.limits->lo.cwiseQuotient(scale);
           opt.limits->hi = opt.limits->hi.cwiseQuotient(scale);
         }
         const char* method = opt.damping ? "damped least squares" : "pseudo-inverse";
         Output out;
         Frames f(n);
         Jacobian J(6, n);
         Eigen::MatrixXd Jt(m, n);
         JsonWriter w(out.buffer(), p);
         const bool json = o->common.fmt() == Format::Json;
         long unreachable = 0, first_line = -1;
         for_each_configuration(o->common, robot, out, [&](const Configuration& c) {
           forward(robot, c.q, f);
           jacobian(robot, f, t, J);
           task_jacobian(J, task, Jt);
           const VelocityIk ik = velocity_ik(Jt, v, opt);
           if (!ik.within_tol && unreachable++ == 0) first_line = c.line;
           const Eigen::VectorXd qd = ik.qd.cwiseProduct(scale);
           if (json) {
             w.begin_object().key("q").vector(c.given).key("task").strings(names);
             if (!t.is_tool) write_target(w, t);
             w.key("v").vector(v).key("qd").vector(qd).key("achieved").vector(ik.achieved);
             w.key("residual").value(ik.residual).key("within_tol").value(ik.within_tol);
             w.key("residual_tolerance").value(opt.residual_tol);
             w.key("rank").value(ik.rank).key("rank_max").value(rm.rank_max);
             w.key("singular").value(ik.rank < rm.rank_max);
             w.key("method").value(method);
             if (opt.damping) w.key("damping").value(*opt.damping);
             w.key("sv_tolerance").value(ik.tolerance).key("clipped").integers(ik.clipped);
             w.end_object().end_line();
             return;
           }
           Eigen::MatrixXd tv(m, 2);
           tv.col(0) = v;
           tv.col(1) = ik.achieved;
           std::string& s = out.buffer();
           s += table_header(robot, o->common, c) + "velocity-ik (" + method +
                (opt.damping ? ", lambda " + table_number(*opt.damping, p) : std::string()) +
                ") for the " + describe_target(t, p) + ":\n";
           s += format_matrix(tv, names, {"desired", "achieved"}, p);
           s += "joint velocity" +
                std::string(o->common.deg ? " (deg/s for revolute joints)" : "") + ":\n" +
                format_matrix(qd, joint_labels(n), {}, p);
           s += "residual ||J qd - v||: " + small_number(ik.residual, p) +
                (ik.within_tol ? " (within " : " (NOT within ") +
                small_number(opt.residual_tol, p) + ")   rank " + std::to_string(ik.rank) +
                " of rank_max " + std::to_string(rm.rank_max) +
                "   clipped: " + joint_list(ik.clipped) + "\n\n";
         });
         if (o->fail_if_unreachable && unreachable > 0)
           throw CheckFailed(
               std::to_string(unreachable) + " configuration(s) with residual above --tol " +
               "(first: " + (first_line > 0 ? "stdin line " + std::to_string(first_line) : "--q") +
               ")");
       }});
}

}  // namespace moro::cli
