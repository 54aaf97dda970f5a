// moro-cli sweep: the rank measures of a task Jacobian over seeded random samples (or a grid) of
// the joint space, summarised: singular fraction, condition thresholds, quantiles, extremes and
// optionally the workspace. Shards (--shard=K/N) and threads give the summary one process would.
#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "errors.hpp"
#include "moro/number_text.hpp"
#include "moro/parallel.hpp"
#include "moro/sweep.hpp"
#include "moro/task_analysis.hpp"
#include "progress.hpp"
#include "record_sink.hpp"
#include "sweep_report.hpp"
#include "target_options.hpp"
#include "task_options.hpp"

namespace moro::cli {

namespace {
struct SweepOptions : AnalysisOptions {
  long long samples = 100000;
  int grid = 0;
  std::uint64_t seed = 1;
  std::string thresholds = "17,30";
  bool workspace = false;
  std::string voxel;
  int threads = 0;
  std::string shard;
  long long exact_limit = 100000;
  CLI::Option* samples_option = nullptr;
  CLI::Option* grid_option = nullptr;
};

// "17,30": positive finite numbers, plain decimals.
std::vector<double> parse_thresholds(const std::string& text) {
  std::vector<double> out;
  size_t start = 0;
  for (int i = 1;; ++i) {
    const size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? comma : comma - start);
    double v = 0;
    const auto res = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || res.ec != std::errc() || res.ptr != item.data() + item.size() ||
        !std::isfinite(v) || v <= 0)
      throw UsageError("--thresholds: expected positive numbers separated by commas, got '" +
                       item.substr(0, 40) + "' at position " + std::to_string(i));
    // A repeat would print the same JSON key twice (parsers keep one).
    for (size_t r = 0; r < out.size(); ++r)
      if (out[r] == v)
        throw UsageError("--thresholds: '" + item.substr(0, 40) + "' at position " +
                         std::to_string(i) + " repeats position " + std::to_string(r + 1));
    out.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

SweepReport run(const SweepOptions& o) {
  if (o.samples_option->count() && o.grid_option->count())
    throw UsageError("--grid: not with --samples (a grid of K points per joint, or N samples)");
  if (o.samples < 1 || o.samples > (1LL << 62))
    throw UsageError("--samples: expected an integer in 1..2^62, got " + std::to_string(o.samples));
  if (o.grid_option->count() && o.grid < 2)
    throw UsageError("--grid: expected at least 2 points per joint, got " + std::to_string(o.grid));
  SweepSpec spec;
  spec.seed = o.seed;
  spec.samples = o.samples;
  spec.grid = o.grid_option->count() ? o.grid : 0;
  spec.thresholds = parse_thresholds(o.thresholds);
  spec.workspace = o.workspace;
  spec.exact_limit = o.exact_limit;
  if (!o.voxel.empty()) {
    if (!o.workspace) throw UsageError("--voxel: only with --workspace");
    spec.voxel = parse_vector_option(o.voxel, "--voxel", 1, "length")(0);
    if (!(spec.voxel > 0)) throw UsageError("--voxel: expected a positive length, got " + o.voxel);
  }
  const int threads = o.threads > 0 ? o.threads : default_threads();
  Shard shard;
  if (!o.shard.empty()) try {
      shard = parse_shard(o.shard);
    } catch (const std::invalid_argument& e) {
      throw UsageError("--shard: " + std::string(e.what()));
    }

  Robot robot = load(o.common);
  long long total = 0;
  try {
    total = sweep_count(robot, spec);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--grid: " + std::string(e.what()));
  }
  for (int j = 1; j <= robot.dof(); ++j)
    if (!robot.joint(j).limits && !robot.is_revolute(j))
      throw UsageError("joint " + std::to_string(j) +
                       " is prismatic and has no limits: sweep needs limits for it (add "
                       "limits: [lo, hi] to the robot file)");
  const Target t = resolve_target(robot, o.target, false);
  const Task task = resolve_task(o.task);
  const std::optional<double> tol = resolve_tolerance(o.task.tol, "--tol");
  const JacobianFrame frame = resolve_frame(o.target);
  const TaskAnalysis analysis(robot, task, t, frame, TolerancePolicy{tol});
  if (spec.workspace && spec.voxel > 0 && spec.voxel < default_voxel(robot, t) * 100 / 1e5)
    throw UsageError("--voxel: expected at least the arm's reach / 100000 (" +
                     number_text(default_voxel(robot, t) / 1000) + "), got " + o.voxel);

  SweepReport r;
  nlohmann::json target = {{"target", t.is_tool ? "tool" : "point"}};
  if (!t.is_tool) {
    target["link"] = t.link;
    target["point"] = {t.point(0), t.point(1), t.point(2)};
  }
  nlohmann::json revolute = nlohmann::json::array();
  for (int j = 1; j <= robot.dof(); ++j) revolute.push_back(robot.is_revolute(j));
  r.spec = {{"robot", robot.name().empty() ? o.common.robot_path : robot.name()},
            {"task", task.names()},
            {"target", target},
            {"target_text", describe_target(t, 0)},
            {"frame", frame_name(frame)},
            {"rank_max", analysis.rank_max()},
            {"tolerance", analysis.tolerance()},
            {"tolerance_source", tolerance_source(tol.has_value())},
            {"seed", spec.seed},
            {"samples", spec.grid ? nlohmann::json(nullptr) : nlohmann::json(spec.samples)},
            {"grid", spec.grid ? nlohmann::json(spec.grid) : nlohmann::json(nullptr)},
            {"configurations", total},
            {"thresholds", spec.thresholds},
            {"exact_limit", spec.exact_limit},
            {"workspace", spec.workspace},
            {"voxel", spec.voxel > 0 ? nlohmann::json(spec.voxel) : nlohmann::json(nullptr)},
            {"revolute", revolute},
            {"deg", o.common.deg}};
  if (!o.shard.empty()) r.shard = shard;
  // Notes only once every input is known to be good: an error stays the one line on stderr.
  for (int j = 1; j <= robot.dof(); ++j)
    if (!robot.joint(j).limits)
      std::cerr << "moro-cli: note: sweep: q" << j
                << " has no limits in the robot file: swept over [-pi, pi]\n";
  const auto progress = terminal_progress("sweeping");
  r.summary = run_sweep(analysis, spec, shard, threads, progress);
  if (progress) progress(1.0);
  const SweepSampler sampler(robot, spec);
  for (const MeasureSummary& m : r.summary.measures)
    for (const SweepExtreme* e : {&m.min, &m.max})
      if (e->index >= 0) r.q_of[e->index] = sweep_configuration(robot, spec, e->index);
  return r;
}
}  // namespace

void add_sweep(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* sub = app.add_subcommand(
      "sweep", "rank measures of a task Jacobian over the joint space, summarised");
  add_common_options(sub, o->common, /*with_q=*/false);
  // One summary, not a stream of configurations: no CSV rows, every sample is within the limits
  // (nothing for --strict-limits to refuse), and the table has no colours.
  sub->remove_option(sub->get_option("--format"));
  sub->remove_option(sub->get_option("--strict-limits"));
  sub->remove_option(sub->get_option("--color"));
  sub->get_option("--deg")->description(
      "the q of min and max (where the extremes are) in degrees for revolute joints");
  sub->add_option("-f,--format", o->common.format, "output format: table (for people) or json")
      ->check(CLI::Validator(
          [](std::string& v) -> std::string {
            return v == "table" || v == "json"
                       ? ""
                       : "expected table or json (a sweep prints one summary, not CSV rows), "
                         "got '" +
                             v.substr(0, 40) + "'";
          },
          "table|json"))
      ->capture_default_str();
  add_task_option(sub, o->task);
  add_target_options(sub, o->target);
  add_tol_option(sub, o->task);
  o->samples_option =
      sub->add_option("--samples", o->samples,
                      "uniform random configurations within the joint limits, 1..2^62")
          ->check(CLI::Validator(
              [](std::string& v) {
                long long n = 0;
                const auto res = std::from_chars(v.data(), v.data() + v.size(), n);
                return res.ec == std::errc() && res.ptr == v.data() + v.size() && n >= 1 &&
                               n <= (1LL << 62)
                           ? std::string()
                           : "expected an integer in 1..2^62, got '" + v.substr(0, 40) + "'";
              },
              "1..2^62"))
          ->capture_default_str();
  o->grid_option =
      sub->add_option(
             "--grid", o->grid,
             "instead of --samples: K >= 2 points per joint, ends included (K^n configurations)")
          ->check(integer_in(2, 1 << 30, "an integer of at least 2", "K >= 2"));
  sub->add_option("--seed", o->seed, "seed of the samples (0 .. 2^64-1)")
      ->check(seed_validator())
      ->capture_default_str();
  sub->add_option("--thresholds", o->thresholds,
                  "condition thresholds, comma-separated, no repeats: condition_above gives the "
                  "fraction above each (an infinite condition, rank < min(m,n), counts as above)")
      ->capture_default_str();
  sub->add_flag("--workspace", o->workspace,
                "add the target positions' bounding box and the number of occupied voxels "
                "(world frame)");
  sub->add_option("--voxel", o->voxel,
                  "with --workspace: voxel edge, length units (default: the arm's reach / 100)");
  sub->add_option("--threads", o->threads, "worker threads (default: all cores)")
      ->check(integer_in(1, 1024, "an integer from 1 to 1024", "1..1024"));
  sub->add_option("--shard", o->shard,
                  "compute part K of N (K/N) and add the \"sketch\" merge needs to the JSON");
  sub->add_option("--exact-limit", o->exact_limit,
                  "exact quantiles for at most this many configurations, else the log-histogram "
                  "sketch (0: always the sketch; at most 1000000)")
      ->check(CLI::Range(0LL, kMaxExactLimit))
      ->capture_default_str();
  sub->footer(
      "Configuration i of a random sweep is a function of (seed, i) only (docs/cli.md gives the\n"
      "formula), so shards, threads and reruns see the same samples; the summary does not depend\n"
      "on --threads or on how the run was cut into --shard parts (moro-cli merge puts shards\n"
      "together). singular = rank < rank_max; condition is infinite where rank < min(m,n)\n"
      "(everywhere when rank_max < min(m,n): a note says so). --workspace counts the voxels the\n"
      "samples hit: a lower bound of the reachable set's, growing with N.\n"
      "Joints without limits are swept over [-pi, pi]. Scaling out: docs/scaling.md.\n\n"
      "Examples:\n"
      "  moro-cli sweep robots/planar_2r.yaml --samples=1000 --task=vx,vy\n"
      "  moro-cli sweep robots/puma560.yaml --samples=1000000 --format=json\n"
      "  moro-cli sweep robots/ur5.yaml --grid=5 --task=position --workspace\n"
      "  moro-cli sweep robots/puma560.yaml --shard=3/8 --format=json > part3.json");
  registry.push_back({sub, [o]() {
                        const SweepReport r = run(*o);
                        Output out;
                        out.buffer() = o->common.fmt() == Format::Json
                                           ? sweep_json(r, o->common.precision)
                                           : sweep_table(r, o->common.precision);
                        out.commit();
                        out.flush();
                      }});
}

}  // namespace moro::cli
