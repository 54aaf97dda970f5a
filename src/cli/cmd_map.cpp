// moro-cli map: a measure of the task Jacobian over a grid of two joints (the others fixed), with
// the singular set as segments; JSON or CSV of the grid, or a picture drawn by moro-cli-map.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

#include "atomic_file.hpp"
#include "commands.hpp"
#include "configuration.hpp"
#include "errors.hpp"
#include "json_writer.hpp"
#include "moro/map.hpp"
#include "moro/parallel.hpp"
#include "picture.hpp"
#include "progress.hpp"
#include "record_sink.hpp"
#include "stream.hpp"
#include "task_options.hpp"

namespace moro::cli {

namespace {

// The cost of a map per cell, measured on the Puma 560 (--grid=600, --threads=1; docs/cli.md,
// "moro-cli map"): user time, and peak memory of moro-cli (values, indicator, JSON text) plus,
// for a picture, the helper's reading of the document.
constexpr double kMicrosecondsPerCell = 5;  // one core, 6 joints
constexpr double kBytesPerCell = 45;        // JSON output
constexpr double kCsvBytesPerCell = 90;     // CSV: every row repeats x and y
constexpr double kPictureBytesPerCell = 130;

struct MapOptions : AnalysisOptions {
  std::string over;
  std::string range;
  std::string grid = "200";
  std::string measure = "manipulability";
  std::string shard;
  std::string output = "-";
  std::string size;
  int threads = 0;  // 0: all cores
  bool log = false;
};

enum class OutputKind { Json, Csv, Picture };

std::string lower_extension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot + 1);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

OutputKind output_kind(const std::string& path) {
  if (path == "-") return OutputKind::Json;
  const std::string e = lower_extension(path);
  if (e == "json") return OutputKind::Json;
  if (e == "csv") return OutputKind::Csv;
  if (!picture_format(path).empty()) return OutputKind::Picture;
  throw UsageError(
      "--output: expected '-' or a file ending in .json, .csv, .png, .svg or .pdf, got '" +
      path.substr(0, 80) + "'");
}

// "N" or "NxM", each 2..4000.
std::pair<int, int> parse_grid(const std::string& text) {
  auto one = [&](const std::string& s) {
    int v = 0;
    size_t used = 0;
    try {
      v = std::stoi(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (s.empty() || used != s.size() || !std::isdigit(static_cast<unsigned char>(s[0])) || v < 2 ||
        v > 4000)
      throw UsageError("--grid: expected N or NxM points per axis, each 2..4000, got '" +
                       text.substr(0, 40) + "'");
    return v;
  };
  const size_t x = text.find('x');
  if (x == std::string::npos) {
    const int n = one(text);
    return {n, n};
  }
  return {one(text.substr(0, x)), one(text.substr(x + 1))};
}

std::vector<std::string> split_list(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t b = 0;
  while (true) {
    const size_t e = s.find(sep, b);
    out.push_back(s.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) return out;
    b = e + 1;
  }
}

// A joint of --over: "q2", "2" or a joint name from the robot file; 0-based.
int parse_joint(const Robot& robot, const std::string& text) {
  const int n = robot.dof();
  std::string digits = text;
  if (!digits.empty() && (digits[0] == 'q' || digits[0] == 'Q')) digits = digits.substr(1);
  if (!digits.empty() && std::all_of(digits.begin(), digits.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      })) {
    const long v = digits.size() > 6 ? 0 : std::stol(digits);
    if (v >= 1 && v <= n) return static_cast<int>(v - 1);
  } else {
    for (int j = 1; j <= n; ++j)
      if (!text.empty() && robot.joint(j).name == text) return j - 1;
  }
  throw UsageError("--over: expected joints q1..q" + std::to_string(n) +
                   " (or joint names of the robot file), got '" + text.substr(0, 40) + "'");
}

// One number of --range (expressions allowed; with --deg no pi for a revolute joint: it would
// read as degrees; a prismatic joint's values are lengths either way).
double range_number(const std::string& text, bool deg, const std::string& whole) {
  if (deg && text.find("pi") != std::string::npos)
    throw UsageError("--range: with --deg, expected values in degrees (no pi), got '" +
                     whole.substr(0, 60) + "'");
  std::vector<double> v;
  try {
    if (text.find_first_not_of(" \t") == std::string::npos) throw UsageError("");
    v = parse_number_list(text, "--range");
  } catch (const UsageError&) {
    v.clear();
  }
  if (v.size() != 1)
    throw UsageError(
        "--range: expected lo:hi,lo:hi (numbers or expressions such as -pi:pi), got '" +
        whole.substr(0, 60) + "'");
  check_magnitudes(v, "--range");
  return v[0];
}

struct Setup {
  Robot robot;
  Target target;
  Task task;
  JacobianFrame frame = JacobianFrame::World;
  std::optional<double> tol;
  MapSpec spec;
  Eigen::VectorXd q_given;  // as given (deg with --deg)
  Eigen::VectorXd unit;     // rad (or length) per given unit, per joint
  // Written once everything is validated, so that an error stays the one line on stderr.
  std::vector<std::string> notes;
};

std::string unit_name(const Robot& robot, int joint0, bool deg) {
  if (!robot.is_revolute(joint0 + 1)) return "length";
  return deg ? "deg" : "rad";
}

void note(const std::string& s) {
  std::fprintf(stderr, "moro-cli: note: %s\n", s.c_str());
}

MapAxis make_axis(Setup& s, int joint0, const std::string* range, int points,
                  const CommonOptions& c) {
  MapAxis ax;
  ax.joint = joint0;
  ax.points = points;
  const int j = joint0 + 1;
  const double u = s.unit(joint0);
  const std::string qj = "q" + std::to_string(j);
  const auto& limits = s.robot.joint(j).limits;
  ax.unit = u;
  if (range) {
    const std::vector<std::string> lohi = split_list(*range, ':');
    if (lohi.size() != 2)
      throw UsageError(
          "--range: expected lo:hi,lo:hi (numbers or expressions such as -pi:pi), got '" + *range +
          "'");
    const bool deg = c.deg && s.robot.is_revolute(j);
    const double lo = range_number(lohi[0], deg, *range);
    const double hi = range_number(lohi[1], deg, *range);
    if (!(lo < hi))
      throw UsageError("--range: expected lo < hi for " + qj + ", got '" + *range + "'");
    ax.lo = lo;
    ax.hi = hi;
    if (limits && (lo * u < limits->lo - 1e-12 * std::max(1.0, std::abs(limits->lo)) ||
                   hi * u > limits->hi + 1e-12 * std::max(1.0, std::abs(limits->hi)))) {
      const std::string msg = qj + " range [" + number_text(lo) + ", " + number_text(hi) +
                              "] goes beyond its limits [" + number_text(limits->lo / u) + ", " +
                              number_text(limits->hi / u) + "]" + (u != 1.0 ? " (deg)" : "");
      if (c.strict_limits) throw ConfigError("--range: " + msg + " (--strict-limits)");
      s.notes.push_back("map: " + msg);
    }
    return ax;
  }
  if (limits && limits->lo < limits->hi) {
    ax.lo = limits->lo / u;
    ax.hi = limits->hi / u;
    return ax;
  }
  if (!s.robot.is_revolute(j))
    throw UsageError("--range: " + qj +
                     " is a prismatic joint without limits in the robot file: expected --range "
                     "giving its lo:hi");
  ax.lo = c.deg ? -180 : -M_PI;
  ax.hi = c.deg ? 180 : M_PI;
  s.notes.push_back(std::string("map: ") + qj +
                    " has no limits in the robot file: mapped over [-pi, pi]" +
                    (c.deg ? " = [-180, 180] deg" : ""));
  return ax;
}

Setup setup_map(const MapOptions& o, std::pair<int, int> grid, MapMeasure measure) {
  Setup s{load(o.common), {}, {}, JacobianFrame::World, {}, {}, {}, {}, {}};
  s.target = resolve_target(s.robot, o.target, false);
  s.task = resolve_task(o.task);
  s.tol = resolve_tolerance(o.task.tol, "--tol");
  s.frame = resolve_frame(o.target);
  const int n = s.robot.dof();
  s.unit = joint_unit(s.robot, o.common.deg);
  if (n < 2) throw UsageError("--over: expected a robot of at least 2 joints, got 1");

  const std::vector<std::string> over = split_list(o.over, ',');
  if (over.size() != 2)
    throw UsageError("--over: expected two joints qi,qj (q1..q" + std::to_string(n) + "), got '" +
                     o.over.substr(0, 40) + "'");
  const int jx = parse_joint(s.robot, over[0]), jy = parse_joint(s.robot, over[1]);
  if (jx == jy)
    throw UsageError("--over: expected two different joints, got q" + std::to_string(jx + 1) +
                     " twice");

  std::vector<std::string> ranges;
  if (!o.range.empty()) {
    ranges = split_list(o.range, ',');
    if (ranges.size() != 2)
      throw UsageError(
          "--range: expected lo:hi,lo:hi (numbers or expressions such as -pi:pi), got '" +
          o.range.substr(0, 60) + "'");
  }
  s.spec.x = make_axis(s, jx, ranges.empty() ? nullptr : &ranges[0], grid.first, o.common);
  s.spec.y = make_axis(s, jy, ranges.empty() ? nullptr : &ranges[1], grid.second, o.common);
  s.spec.measure = measure;

  // --q (or its default, all 0) is validated like every --q, except that the two mapped joints'
  // entries are ignored, so their limits do not matter.
  CommonOptions c = o.common;
  const bool implicit = c.q.empty();
  if (implicit)
    for (int j = 0; j < n; ++j) c.q += j ? ",0" : "0";
  c.strict_limits = false;  // checked below, without the mapped joints
  Output sink;              // nothing is written: --q is only parsed and validated
  std::vector<int> outside;
  for_each_input(c, s.robot, {}, sink, nullptr, [&](const Input& in) {
    s.q_given = in.given;
    outside = in.outside_limits;
  });
  for (int j : outside) {
    if (j - 1 == jx || j - 1 == jy) continue;
    const auto& l = *s.robot.joint(j).limits;
    const double u = s.unit(j - 1);
    const std::string msg = std::string(implicit ? "--q (default 0)" : "--q") + ": q" +
                            std::to_string(j) + " = " + number_text(s.q_given(j - 1)) +
                            " outside its limits [" + number_text(l.lo / u) + ", " +
                            number_text(l.hi / u) + "]" + (u != 1.0 ? " (deg)" : "");
    if (o.common.strict_limits) throw ConfigError(msg + " (--strict-limits)");
    s.notes.push_back("map: " + msg);
  }
  s.spec.q = s.q_given.cwiseProduct(s.unit);
  return s;
}

void write_csv(const Setup& s, const MapRows& rows, int precision, std::string& out) {
  const std::string& lx = "q" + std::to_string(s.spec.x.joint + 1);
  const std::string& ly = "q" + std::to_string(s.spec.y.joint + 1);
  out += lx + "," + ly + "," + map_measure_name(s.spec.measure) + "\n";
  const int cols = s.spec.x.points;
  for (int i = rows.row_begin; i < rows.row_end; ++i)
    for (int j = 0; j < cols; ++j) {
      append_number(out, s.spec.x.given(j) + 0.0, precision);
      out += ',';
      append_number(out, s.spec.y.given(i) + 0.0, precision);
      out += ',';
      const double v = rows.values[static_cast<size_t>(i - rows.row_begin) * cols + j];
      if (std::isfinite(v)) append_number(out, v, precision);
      out += '\n';
    }
}

// -0 would print as "-0", which a JSON reader takes for the integer 0: merge_maps could then not
// give back the same text. x + 0.0 is +0 for x = -0 and x otherwise.
double no_negative_zero(double v) {
  return v + 0.0;
}

void write_document(const Setup& s, const TaskAnalysis& a, const MapRows& rows,
                    const std::vector<std::string>& over, bool sharded, const Shard& shard,
                    int precision, std::string& out) {
  JsonWriter w(out, precision);
  const MapSpec& sp = s.spec;
  const int cols = sp.x.points;
  const double ux = s.unit(sp.x.joint), uy = s.unit(sp.y.joint);
  w.begin_object();
  w.key("robot").value(s.robot.name());
  w.key("dof").value(s.robot.dof());
  w.key("over").strings(over);
  w.key("joints").integers({sp.x.joint + 1, sp.y.joint + 1});
  w.key("names").strings({s.robot.joint(sp.x.joint + 1).name, s.robot.joint(sp.y.joint + 1).name});
  w.key("units").strings(
      {unit_name(s.robot, sp.x.joint, ux != 1.0), unit_name(s.robot, sp.y.joint, uy != 1.0)});
  // The whole grid, also in a shard: shards of different maps must not merge.
  w.key("grid").integers({sp.x.points, sp.y.points});
  w.key("range").begin_array();
  for (const MapAxis* ax : {&sp.x, &sp.y})
    w.begin_array().value(no_negative_zero(ax->lo)).value(no_negative_zero(ax->hi)).end_array();
  w.end_array();
  w.key("x").begin_array();
  for (int j = 0; j < cols; ++j) w.value(no_negative_zero(sp.x.given(j)));
  w.end_array();
  w.key("y").begin_array();
  for (int i = rows.row_begin; i < rows.row_end; ++i) w.value(no_negative_zero(sp.y.given(i)));
  w.end_array();
  w.key("measure").value(map_measure_name(sp.measure));
  w.key("task").strings(s.task.names());
  write_target(w, s.target);
  w.key("frame").value(frame_name(s.frame));
  w.key("q").vector((s.q_given.array() + 0.0).matrix());
  std::vector<std::string> q_units;
  for (int j = 0; j < s.robot.dof(); ++j)
    q_units.push_back(unit_name(s.robot, j, s.unit(j) != 1.0));
  w.key("q_units").strings(q_units);
  w.key("rank_max").value(a.rank_max());
  w.key("tolerance").value(a.tolerance());
  w.key("values").begin_array();
  for (int i = rows.row_begin; i < rows.row_end; ++i) {
    w.begin_array();
    for (int j = 0; j < cols; ++j)
      w.value(no_negative_zero(rows.values[static_cast<size_t>(i - rows.row_begin) * cols + j]));
    w.end_array();
  }
  w.end_array();
  w.key("singular_segments").begin_array();
  for (const MapSegment& g : rows.singular)
    w.begin_array()
        .value(no_negative_zero(g.x0 / ux))
        .value(no_negative_zero(g.y0 / uy))
        .value(no_negative_zero(g.x1 / ux))
        .value(no_negative_zero(g.y1 / uy))
        .end_array();
  w.end_array();
  if (sharded) {
    w.key("shard").value(shard.text());
    w.key("rows").integers({rows.row_begin, rows.row_end});
  }
  w.end_object();
}

void run_map(const MapOptions& o, const std::vector<CLI::Option*>& picture_only) {
  // Usage first, before the robot is read.
  if (o.over.empty()) throw UsageError("--over: expected two joints qi,qj, got none");
  MapMeasure measure;
  try {
    measure = parse_map_measure(o.measure);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--measure: ") + e.what());
  }
  const std::pair<int, int> grid = parse_grid(o.grid);
  const OutputKind kind = output_kind(o.output);
  Shard shard;
  if (!o.shard.empty()) {
    try {
      shard = parse_shard(o.shard);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--shard: ") + e.what());
    }
    // --shard=1/1 is the whole map but still says which rows it holds.
  }
  const bool sharded = !o.shard.empty();
  PictureOptions picture;
  picture.path = o.output;
  picture.log_scale = o.log;
  if (kind != OutputKind::Picture)
    for (const CLI::Option* opt : picture_only)
      if (opt->count() > 0)
        throw UsageError(opt->get_name() +
                         ": expected a picture --output (.png, .svg or .pdf), got '" +
                         o.output.substr(0, 80) + "'");
  if (kind == OutputKind::Csv && sharded)
    throw UsageError(
        "--shard: expected a JSON --output for a shard (a CSV shard cannot be merged), got '" +
        o.output.substr(0, 80) + "'");
  if (kind == OutputKind::Picture) {
    if (sharded)
      throw UsageError(
          "--shard: expected a JSON --output for a shard (draw the merged map: moro-cli merge "
          "SHARDS... --output=" +
          o.output.substr(0, 80) + "), got '" + o.output.substr(0, 80) + "'");
    if (!o.size.empty()) parse_picture_size(o.size, picture);
    if (o.log && measure == MapMeasure::Rank)
      throw UsageError(
          "--log: expected a measure other than rank (a log scale of ranks means "
          "nothing), got --measure=rank");
  }
  const int threads = o.threads > 0 ? o.threads : default_threads();

  const Setup s = setup_map(o, grid, measure);
  for (const std::string& n : s.notes) note(n);
  const TaskAnalysis prototype(s.robot, s.task, s.target, s.frame, TolerancePolicy{s.tol});
  const auto [row_begin, row_end] = shard_range(s.spec.y.points, shard);
  const double cells = static_cast<double>(row_end - row_begin) * s.spec.x.points;
  if (cells > 1e6) {
    // Measured (docs/cli.md, "moro-cli map"): per cell, about kMicrosecondsPerCell of one core
    // for a 6-joint arm and kBytesPerCell of memory at round-trip precision (values, indicator
    // and the JSON text); a picture's helper needs about 2.5 times the JSON text again.
    const double mb = cells *
                      (kind == OutputKind::Picture ? kPictureBytesPerCell
                       : kind == OutputKind::Csv   ? kCsvBytesPerCell
                                                   : kBytesPerCell) /
                      1e6;
    const double sec = cells * kMicrosecondsPerCell * 1e-6 * s.robot.dof() / 6 / threads;
    note("map: " + number_text(cells) + " cells: expect about " + number_text(std::ceil(mb)) +
         " MB of memory and " + number_text(std::ceil(sec)) + " s on " + std::to_string(threads) +
         " thread" + (threads == 1 ? "" : "s") + " (a smaller --grid is quicker)");
  }
  if (map_measure_identically_zero(prototype, measure))
    note(std::string("map: ") + map_measure_name(measure) +
         (measure == MapMeasure::Condition ? " is undefined" : " is 0") +
         " at every cell: the task has " + std::to_string(prototype.m()) + " rows for " +
         std::to_string(prototype.n()) + " joints and rank at most " +
         std::to_string(prototype.rank_max()) +
         "; choose a task of at most that many rows (e.g. "
         "--task=vx,vy for a planar arm) or --measure=sigma-min");
  const MapRows rows =
      compute_map(prototype, s.spec, static_cast<int>(row_begin), static_cast<int>(row_end),
                  threads, terminal_progress("mapping"));
  if (rows.singular_everywhere)
    note("map: the whole map is singular (rank < rank_max = " +
         std::to_string(prototype.rank_max()) +
         " at every one of the 7 x 7 configurations sampled, " +
         std::to_string(rows.singular_points) + " of " + std::to_string(rows.values.size()) +
         " grid points): nothing to contour, singular_segments is empty; another --q may help");
  else if (prototype.rank_max() < prototype.n())
    // With fewer task directions than joints the singular set of a plane of two joints is
    // generically isolated points (or empty), which a contour cannot show.
    note("map: rank_max = " + std::to_string(prototype.rank_max()) + " < " +
         std::to_string(prototype.n()) +
         " joints: where the singular set is isolated points, they are not drawn in "
         "singular_segments (" +
         std::to_string(rows.singular_points) + " of " + std::to_string(rows.values.size()) +
         " grid points are singular)");
  else if (!sharded && rows.singular.empty() && rows.singular_points > 0)
    note("map: " + std::to_string(rows.singular_points) + " of " +
         std::to_string(rows.values.size()) +
         " grid points are singular but no singular curve was found: isolated singular points "
         "(and curves along the border of the grid) are not drawn");

  const std::vector<std::string> over = split_list(o.over, ',');
  std::string text;
  if (kind == OutputKind::Csv) {
    write_csv(s, rows, o.common.precision, text);
  } else {
    write_document(s, prototype, rows, over, sharded, shard, o.common.precision, text);
  }
  if (kind == OutputKind::Picture) {
    draw_map(text, picture);
    return;
  }
  if (kind == OutputKind::Json) text += '\n';
  if (o.output == "-") {
    Output out;
    out.buffer() = std::move(text);
    out.commit();
    out.flush();
    return;
  }
  try {
    write_file_atomically(o.output, text);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("map: --output: ") + e.what());
  }
}

}  // namespace

void add_map(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<MapOptions>();
  CLI::App* sub = app.add_subcommand(
      "map", "a measure of the task Jacobian over a grid of two joints, with the singular set");
  add_common_options(sub, o->common, /*with_q=*/false);
  sub->get_option("--precision")
      ->description(
          "significant digits of the numbers written (JSON, CSV), 1..17 (default: JSON "
          "round-trip, the shortest text that reads back as the same number)");
  // The output's kind comes from --output's extension; a map has no table to colour.
  sub->remove_option(sub->get_option("--format"));
  sub->remove_option(sub->get_option("--color"));
  sub->add_option(
      "--q", o->common.q,
      "where the other joints are fixed, n comma-separated values (rad / length; "
      "expressions allowed; the two mapped joints' entries are ignored; default all 0)");
  add_task_option(sub, o->task);
  add_tol_option(sub, o->task);
  add_target_options(sub, o->target);
  sub->add_option("--over", o->over,
                  "the two joints mapped, qi,qj (1-based, or joint names): qi along x (columns), "
                  "qj along y (rows)")
      ->required();
  sub->add_option("--range", o->range,
                  "lo:hi,lo:hi of the two joints (expressions such as -pi:pi allowed; default: "
                  "their joint limits, [-pi, pi] for a revolute joint without)");
  sub->add_option("--grid", o->grid,
                  "points per axis, end points included: N, or NxM (N along x, "
                  "M along y), each 2..4000")
      ->capture_default_str();
  sub->add_option("--measure", o->measure,
                  "manipulability, sigma-min, inverse-condition, condition or rank")
      ->capture_default_str();
  sub->add_option("--threads", o->threads,
                  "threads (default: all cores); results do not depend on it")
      ->check(integer_in(1, 1024, "an integer from 1 to 1024", "1..1024"));
  sub->add_option("--shard", o->shard,
                  "compute only rows part K of N (JSON output; combine with moro-cli merge)");
  sub->add_option("--output,-o", o->output,
                  "'-' (JSON on stdout), FILE.json, FILE.csv, or a picture FILE.png, .svg, .pdf")
      ->capture_default_str();
  std::vector<CLI::Option*> picture_only;
  picture_only.push_back(sub->add_option("--size", o->size,
                                         "picture size WxH (pixels for PNG, points for SVG/PDF; "
                                         "default 800x600)"));
  picture_only.push_back(
      sub->add_flag("--log", o->log, "picture: colour by log10 of the value (not for rank)"));
  sub->footer(
      "Each cell is one SVD of the task Jacobian at q with qi = x, qj = y. The singular set\n"
      "(rank < rank_max) is the zero level of a signed indicator (a minor of the task Jacobian)\n"
      "contoured on the grid and refined onto the set along the cell edges; only crossings that\n"
      "are singular are drawn (singular_segments). See docs/cli.md, \"moro-cli map\".\n\n"
      "Examples:\n"
      "  moro-cli map robots/planar_2r.yaml --over=q1,q2 --task=vx,vy --grid=50\n"
      "  moro-cli map robots/puma560.yaml --over=q2,q3 --q=0,0,0,0,0.5,0 --output=puma.png\n"
      "  moro-cli map robots/ur5.yaml --over=q2,q3 --measure=sigma-min --output=ur5.csv\n"
      "  moro-cli map robots/puma560.yaml --over=q2,q3 --q=0,0,0,0,0.5,0 --shard=1/4 > part1.json");
  registry.push_back({sub, [o, picture_only]() { run_map(*o, picture_only); }});
}

}  // namespace moro::cli
