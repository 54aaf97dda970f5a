// moro-cli singularities: check configurations for singularity (--q or stdin), or search the
// joint space for the arm's singular families (--search). See docs/singularities.md.
#include <charconv>
#include <chrono>
#include <cstdio>
#include <memory>

#include "colour.hpp"
#include "commands.hpp"
#include "errors.hpp"
#include "json_writer.hpp"
#include "moro/analysis.hpp"
#include "moro/singularities.hpp"
#include "progress.hpp"
#include "table.hpp"
#include "task_options.hpp"
#include "thresholds.hpp"

namespace moro::cli {
namespace {

struct SingularityCliOptions : AnalysisOptions {
  bool search = false;
  int samples = 200;
  std::uint64_t seed = 1;
  bool fail_if_singular = false;
  bool timing = false;
  bool verbose = false;
  ThresholdOptions thresholds;
  const CLI::Option* threads = nullptr;  // --threads (common options): given or not
};

// The geometric facts shown by default: the most characteristic few (the library ranks them).
constexpr size_t kShownFacts = 3;

std::vector<std::string> fact_texts(const std::vector<GeometricFact>& facts, size_t limit) {
  std::vector<std::string> out;
  for (size_t i = 0; i < facts.size() && i < limit; ++i) out.push_back(describe(facts[i]));
  return out;
}

std::string plural(size_t count, const std::string& one, const std::string& many) {
  return std::to_string(count) + " " + (count == 1 ? one : many);
}

std::string joint_name(int j) {
  return "q" + std::to_string(j);
}

std::string joints_text(const std::vector<int>& js) {
  if (js.empty()) return "none";
  std::string s;
  for (size_t i = 0; i < js.size(); ++i) s += (i ? ", " : "") + joint_name(js[i]);
  return s;
}

// Revolute joint values in degrees when --deg (configurations and solved values alike).
double shown(const Robot& robot, bool deg, int j, double x) {
  return deg && robot.is_revolute(j) ? x * 180.0 / M_PI : x;
}
Eigen::VectorXd shown(const Robot& robot, bool deg, const Eigen::VectorXd& q) {
  Eigen::VectorXd out = q;
  for (int j = 1; j <= robot.dof(); ++j) out(j - 1) = shown(robot, deg, j, q(j - 1));
  return out;
}

SingularityOptions singularity_options(const Robot& robot, const SingularityCliOptions& o) {
  SingularityOptions so;
  so.task = resolve_task(o.task);
  so.target = resolve_target(robot, o.target, false);
  so.frame = resolve_frame(o.target);
  so.tol = resolve_tolerance(o.task.tol, "--tol");
  return so;
}

// Check mode, everything per run: the robot, the task and target, the tolerance, rank_max.
struct CheckSetup {
  Robot robot;
  SingularityOptions so;
  TaskAnalysis analysis;  // the prototype every record copies
  int rank_max = 0;
  std::vector<std::string> rows;
  std::string task_text;  // --task as given
  int p = 0;
};

CheckSetup setup_check(const SingularityCliOptions& o) {
  Robot robot = load(o.common);
  const SingularityOptions so = singularity_options(robot, o);
  TaskAnalysis analysis(robot, so.task, so.target, so.frame,
                        TolerancePolicy{so.tol, so.relative_tolerance});
  const int rank_max = analysis.rank_max();
  return {std::move(robot), so,          std::move(analysis), rank_max,
          so.task.names(),  o.task.task, o.common.precision};
}

struct Check : StreamHooks {
  struct Record {
    TaskAnalysis a;
    SingularityCheck r;
    Violations violations = 0;
  };
  CheckSetup s;
  bool fail_if_singular = false;
  Thresholds thresholds{ThresholdOptions{}};
  long singular = 0, total = 0;

  std::string table_preamble() const { return analysis_preamble(s.analysis); }

  Record make_record() const { return {s.analysis, {}, 0}; }

  // The check of one configuration: one SVD, read for rank, lost directions and null motions.
  void compute(const Input& in, Record& rec) const {
    rec.r = check_singularity(rec.a, in.q);
    rec.violations = thresholds.check(rec.a);
  }

  void write_json(const Input&, const Record& rec, JsonWriter& w) const {
    const SingularityCheck& r = rec.r;
    w.key("task").strings(s.rows);
    write_target(w, s.so.target);
    w.key("frame").value(frame_name(s.so.frame));
    w.key("singular").value(r.singular).key("rank").value(r.rank).key("rank_max").value(s.rank_max);
    w.key("tolerance").value(r.tolerance);
    write_sigma_min(w, rec.a, r.sigma_min, r.decision_sigma_min);
    w.key("singular_values").vector(r.singular_values);
    w.key("lost_directions").columns(r.lost_directions);
    w.key("null_motions").columns(r.null_motions);
    thresholds.write_json(w, rec.violations);
  }

  void write_table(const Input&, const Record& rec, std::string& out) const {
    const SingularityCheck& r = rec.r;
    const int p = s.p;
    if (!s.so.target.is_tool) out += "target: " + describe_target(s.so.target, p) + "\n";
    out += (r.singular ? colour::highlight("singular") : std::string("not singular")) + ": rank " +
           std::to_string(r.rank) + " of rank_max " + std::to_string(s.rank_max) + " (task " +
           s.task_text + "; " + describe_frame(s.so.frame, s.so.target) + ")\n";
    out += sigma_min_line(rec.a, r.sigma_min, r.decision_sigma_min, p);
    out += "tolerance: " + small_number(r.tolerance, p) + " " + tolerance_note(rec.a) + "\n";
    out += thresholds.table_line(rec.a, rec.violations, p);
    if (r.lost_directions.cols()) {
      std::vector<std::string> cols;
      for (Eigen::Index i = 0; i < r.lost_directions.cols(); ++i)
        cols.push_back("d" + std::to_string(i + 1));
      out += "lost directions (the arm cannot move along these):\n" +
             format_matrix(r.lost_directions, s.rows, cols, p);
    }
    if (r.null_motions.cols()) {
      std::vector<std::string> cols;
      for (Eigen::Index i = 0; i < r.null_motions.cols(); ++i)
        cols.push_back("n" + std::to_string(i + 1));
      out += "null motions (joint rates that move nothing):\n" +
             format_matrix(r.null_motions, joint_labels(s.robot.dof()), cols, p);
    }
    out += "\n";
  }

  struct Observation {
    Violations violations = 0;
    Thresholds::Measures m;
    bool singular = false;
  };
  Observation observation(const Input&, const Record& rec) const {
    Observation o;
    o.violations = rec.violations;
    if (rec.violations) o.m = Thresholds::measures(rec.a);
    o.singular = rec.r.singular;
    return o;
  }
  void observe(const Input& in, const Observation& o) {
    thresholds.observe(in, o.m, o.violations);
    ++total;
    if (o.singular) ++singular;
  }

  void finish() {
    if (fail_if_singular && singular > 0)
      throw CheckFailed(std::to_string(singular) + " of " + std::to_string(total) +
                        " configurations singular (--fail-if-singular)");
    thresholds.finish("singularities");
  }
};

void run_check(const SingularityCliOptions& o) {
  Thresholds thresholds(o.thresholds);  // usage errors before the robot is read
  Check cmd{{}, setup_check(o), o.fail_if_singular, thresholds};
  run_stream(o.common, cmd.s.robot, cmd);
}

void write_family_json(JsonWriter& w, const Robot& robot, const SingularFamily& f, bool deg,
                       const std::vector<std::string>& rows, bool verbose) {
  w.begin_object().key("description").value(describe(robot, f, deg));
  w.key("rank").value(f.rank).key("depends_on").integers(f.depends_on);
  w.key("independent_of").integers(f.independent_of);
  if (f.depends_on.size() == 1) {
    w.key("values").begin_array();
    for (double x : f.values) w.value(shown(robot, deg, f.depends_on[0], x));
    w.end_array();
  }
  if (f.depends_on.size() == 2) {
    const bool curve = !f.curve.empty();
    w.key("kind").value(curve ? "curve" : "points").key(curve ? "curve" : "points").begin_array();
    for (const Eigen::Vector2d& x : curve ? f.curve : f.points)
      w.begin_array()
          .value(shown(robot, deg, f.depends_on[0], x(0)))
          .value(shown(robot, deg, f.depends_on[1], x(1)))
          .end_array();
    w.end_array();
  }
  if (!f.meets.empty()) {
    std::vector<int> meets;
    for (int i : f.meets) meets.push_back(i + 1);
    w.key("meets").integers(meets);
  }
  w.key("examples").begin_array();
  for (const Eigen::VectorXd& q : f.examples) w.vector(shown(robot, deg, q));
  w.end_array();
  w.key("lost_directions").columns(f.lost_directions).key("lost_directions_rows").strings(rows);
  w.key("geometry").strings(fact_texts(f.geometry, kShownFacts));
  if (verbose) w.key("geometry_all").strings(fact_texts(f.geometry, f.geometry.size()));
  w.key("hits").value(f.hits).end_object();
}

std::string family_table(const Robot& robot, const SingularFamily& f, const std::string& title,
                         bool deg, int p, const std::vector<std::string>& rows, bool verbose) {
  std::string s = title + ": " + describe(robot, f, deg) + "\n";
  s += "  rank " + std::to_string(f.rank) + "; depends on " + joints_text(f.depends_on) +
       "; independent of " + joints_text(f.independent_of) + "   (" +
       plural(static_cast<size_t>(f.hits), "start", "starts") + ")\n";
  if (!f.meets.empty()) {
    std::vector<int> meets;
    for (int i : f.meets) meets.push_back(i + 1);
    std::string m;
    for (size_t i = 0; i < meets.size(); ++i) m += (i ? ", " : "") + std::to_string(meets[i]);
    s += std::string(meets.size() == 1 ? "  where it meets family " : "  where families ") + m +
         (meets.size() == 1 ? "\n" : " meet\n");
  }
  if (f.depends_on.size() == 1) {
    Eigen::VectorXd v(static_cast<Eigen::Index>(f.values.size()));
    for (size_t i = 0; i < f.values.size(); ++i)
      v(static_cast<Eigen::Index>(i)) = shown(robot, deg, f.depends_on[0], f.values[i]);
    // Round-trip digits: a value or example copied from the table is singular in check mode.
    s += "  values of q" + std::to_string(f.depends_on[0]) + ": " + format_configuration(v, p) +
         "\n";
  }
  if (f.depends_on.size() == 2) {
    const auto& pts = f.curve.empty() ? f.points : f.curve;
    s += "  " + std::string(f.curve.empty() ? "points" : "curve") + " (" +
         joints_text(f.depends_on) + "): " + plural(pts.size(), "point", "points") + "\n";
    for (size_t i = 0; i < pts.size() && i < 12; ++i)
      s += "    " + table_number(shown(robot, deg, f.depends_on[0], pts[i](0)), p) + ", " +
           table_number(shown(robot, deg, f.depends_on[1], pts[i](1)), p) + "\n";
    if (pts.size() > 12) s += "    ... (--format=json lists them all)\n";
  }
  for (const Eigen::VectorXd& q : f.examples)
    s += "  example: " + format_configuration(shown(robot, deg, q), p) + "\n";
  const size_t shown_facts = verbose ? f.geometry.size() : kShownFacts;
  for (const std::string& g : fact_texts(f.geometry, shown_facts)) s += "  geometry: " + g + "\n";
  if (f.geometry.size() > shown_facts)
    s += "  (" +
         plural(f.geometry.size() - shown_facts, "more geometric fact", "more geometric facts") +
         " with --verbose)\n";
  if (f.lost_directions.cols()) {
    std::vector<std::string> cols;
    for (Eigen::Index i = 0; i < f.lost_directions.cols(); ++i)
      cols.push_back("d" + std::to_string(i + 1));
    s += "  lost directions at the first example:\n" +
         format_matrix(f.lost_directions, rows, cols, p, "    ");
  }
  return s;
}

void run_search(const SingularityCliOptions& o) {
  if (!o.common.q.empty())
    throw UsageError("--search: expected no --q (the search picks configurations)");
  const ThresholdOptions& t = o.thresholds;
  if (!t.max_condition.empty() || !t.min_sigma.empty() || !t.min_manipulability.empty() ||
      t.fail_on_violation || o.common.summary || o.common.summary_only)
    throw UsageError(
        "--search: expected no thresholds, --summary or --summary-only (they apply to checked "
        "configurations)");
  if (!o.common.expect.empty())
    throw UsageError("--search: expected no --expect (golden records are per configuration)");
  // One nested object for the whole search has no rows to flatten.
  if (o.common.fmt() == Format::Csv)
    throw UsageError("--search: expected --format=table or json, got csv");
  // A bound, so that a typo cannot start a search of hours (200 starts take well under 1 s).
  if (o.samples < 1 || o.samples > 1000000)
    throw UsageError("--samples: expected a number in 1..1000000, got " +
                     std::to_string(o.samples));
  const Robot robot = load(o.common);
  SearchOptions so;
  so.singularity = singularity_options(robot, o);
  so.samples = o.samples;
  so.seed = o.seed;
  // The search's result does not depend on its thread count, so it uses every core unless
  // --threads says otherwise (a stream's default is 1: a short stream should not start threads).
  so.threads = o.threads && o.threads->count() > 0 ? o.common.threads : 0;
  so.progress = terminal_progress("searching");
  const auto t0 = std::chrono::steady_clock::now();
  const SearchResult r = search_singularities(robot, so);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool deg = o.common.deg;
  const int p = o.common.precision;
  const std::vector<std::string> rows = so.singularity.task.names();
  const std::string name = robot.name().empty() ? o.common.robot_path : robot.name();
  Output out;
  std::string& s = out.buffer();
  if (o.common.fmt() == Format::Json) {
    JsonWriter w(s, p);
    w.begin_object().key("robot").value(name).key("dof").value(robot.dof());
    w.key("task").strings(rows);
    write_target(w, so.singularity.target);
    w.key("frame").value(frame_name(so.singularity.frame));
    w.key("rank_max").value(r.rank_max);
    w.key("tolerance").value(r.tolerance);
    if (!so.singularity.tol) w.key("relative_tolerance").value(so.singularity.relative_tolerance);
    w.key("seed").value(static_cast<unsigned long>(o.seed)).key("samples").value(o.samples);
    w.key("started").value(r.started);
    if (r.budget_exhausted) w.key("budget_exhausted").value(true);
    w.key("converged").value(r.converged).key("ranges").begin_array();
    for (int j = 1; j <= robot.dof(); ++j) {
      const Limits& l = r.ranges[static_cast<size_t>(j - 1)];
      w.begin_object().key("joint").value(j).key("min").value(shown(robot, deg, j, l.lo));
      w.key("max").value(shown(robot, deg, j, l.hi));
      w.key("assumed").value(static_cast<bool>(r.assumed[static_cast<size_t>(j - 1)])).end_object();
    }
    w.end_array().key("families").begin_array();
    for (const SingularFamily& f : r.families) write_family_json(w, robot, f, deg, rows, o.verbose);
    w.end_array().key("intersections").begin_array();
    for (const SingularFamily& f : r.intersections)
      write_family_json(w, robot, f, deg, rows, o.verbose);
    w.end_array();
    if (o.timing) w.key("time_s").value(seconds);
    w.end_object().end_line();
  } else {
    s += "robot: " + name + " (" + plural(static_cast<size_t>(robot.dof()), "joint", "joints") +
         ")   task: " + o.task.task + "   frame: " + frame_name(so.singularity.frame) +
         "   rank_max: " + std::to_string(r.rank_max) + "\n";
    if (!so.singularity.target.is_tool)
      s += "target: " + describe_target(so.singularity.target, p) + "\n";
    s += "searched " + plural(static_cast<size_t>(r.started), "seeded start", "seeded starts") +
         " (seed " + std::to_string(o.seed) + ") within the joint ranges; " +
         std::to_string(r.converged) + " reached the singular set\n";
    if (r.budget_exhausted)
      s += "  the work budget ran out after " + std::to_string(r.started) + " of " +
           std::to_string(o.samples) + " starts (large arm)\n";
    for (int j = 1; j <= robot.dof(); ++j)
      if (r.assumed[static_cast<size_t>(j - 1)])
        s += "  q" + std::to_string(j) + " has no limits: searched [" +
             table_number(shown(robot, deg, j, r.ranges[static_cast<size_t>(j - 1)].lo), p) + ", " +
             table_number(shown(robot, deg, j, r.ranges[static_cast<size_t>(j - 1)].hi), p) + "]\n";
    s += std::to_string(r.families.size()) + " famil" + (r.families.size() == 1 ? "y" : "ies") +
         "\n";
    for (size_t i = 0; i < r.families.size(); ++i)
      s += "\n" + family_table(robot, r.families[i], "family " + std::to_string(i + 1), deg, p,
                               rows, o.verbose);
    for (size_t i = 0; i < r.intersections.size(); ++i)
      s += "\n" + family_table(robot, r.intersections[i], "intersection " + std::to_string(i + 1),
                               deg, p, rows, o.verbose);
    s += "\ntime: " + table_number(seconds, 3) + " s\n";  // tables are for people: always timed
  }
  out.commit();
  out.flush();
  if (o.fail_if_singular && !r.families.empty())
    throw CheckFailed(plural(r.families.size(), "singular family", "singular families") +
                      " within the joint ranges (--fail-if-singular)");
}

}  // namespace

void add_singularities(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<SingularityCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "singularities",
      "check configurations for singularity, or --search the arm's singular families");
  add_analysis_options(sub, *o);
  sub->add_option("--tol", o->task.tol,
                  "absolute tolerance: sigma <= TOL counts as zero (default 1e-10 * S, the task's "
                  "scale; as in rank)");
  sub->add_flag("--search", o->search,
                "search the joint space (within the limits) for singular families");
  sub->add_option("--samples", o->samples, "--search: number of seeded starts")
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "--search: seed of the starts (0 .. 2^64-1)")
      ->check(seed_validator())
      ->capture_default_str();
  sub->add_flag("--fail-if-singular", o->fail_if_singular,
                "exit 1 if a configuration is singular (with --search: if any family is found)");
  add_threshold_options(sub, o->thresholds);
  o->threads = sub->get_option_no_throw("--threads");
  sub->add_flag("--verbose", o->verbose,
                "--search: list every geometric fact of a family (default: the 3 most telling; "
                "JSON adds geometry_all)");
  sub->add_flag(
      "--timing", o->timing,
      "--search: add the time taken (time_s) to the JSON output; off by default so that the "
      "same seed gives the same bytes (tables always show the time)");
  sub->footer(
      "A configuration is singular for the task when rank J_task(q) < rank_max, i.e. when its\n"
      "rank_max-th singular value is at or below the tolerance. Lost directions are unit "
      "task-space\n"
      "vectors (rows as the task) the arm cannot move along; null motions are unit joint-rate\n"
      "vectors that move nothing. The search is deterministic for a given --seed; its work is\n"
      "bounded (about 3e7 / n Jacobian evaluations of an n-joint arm per 200 starts), so large\n"
      "arms make fewer starts (JSON: started, budget_exhausted). Intersections are where families "
      "meet with a\n"
      "lower rank, each with its own rank and the families it meets. Geometry lists the 3 most\n"
      "characteristic facts per family (--verbose: all).\n\n"
      "Examples:\n"
      "  moro-cli singularities robots/puma560.yaml --q=0,0.5,-0.3,0,0,0\n"
      "  moro-cli singularities robots/planar_2r.yaml --task=vx,vy --search\n"
      "  moro-cli singularities robots/puma560.yaml --search --format=json --seed=7\n"
      "  moro-cli singularities robots/ur5.yaml --search --verbose\n"
      "  moro-cli singularities robots/ur5.yaml --fail-if-singular < path.txt\n"
      "  moro-cli singularities robots/ur5.yaml --task=position --min-sigma=0.01\n"
      "      --fail-on-violation --summary-only < path.txt");
  registry.push_back({sub, [o]() { o->search ? run_search(*o) : run_check(*o); }});
}

}  // namespace moro::cli
