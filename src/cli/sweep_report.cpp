#include "sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "json_writer.hpp"
#include "table.hpp"

namespace moro::cli {

namespace {
using Json = nlohmann::json;

constexpr double kLevels[] = {0.01, 0.05, 0.25, 0.5, 0.75, 0.95, 0.99};
constexpr const char* kLevelKeys[] = {"0.01", "0.05", "0.25", "0.5", "0.75", "0.95", "0.99"};
constexpr const char* kSketchMethod =
    "sketch: log histogram, bins of relative width 1e-3 over [1e-300, 1e300] (each quantile "
    "within 5e-4 relative of a value whose rank is off by at most one bin's count; values "
    "beyond that range are counted in its end bins)";
constexpr const char* kVoxelsNote =
    "voxels the samples hit: a lower bound of the reachable set's count, growing with the "
    "number of samples until every reachable voxel is hit";

// For a whole random sweep: the first index of its last tenth and how many samples that is.
std::optional<std::pair<long long, long long>> last_tenth(const SweepReport& r) {
  if ((r.shard && !r.shard->whole()) || !r.spec.at("grid").is_null()) return std::nullopt;
  const long long total = r.spec.at("configurations").get<long long>();
  const long long tail = total / 10 + (total % 10 != 0);
  return std::make_pair(total - tail, tail);
}

// Why condition is infinite at every configuration, when it is; empty otherwise.
std::string condition_note(const Json& spec) {
  const size_t m = spec.at("task").size(), n = spec.at("revolute").size();
  const int rank_max = spec.at("rank_max").get<int>();
  if (static_cast<size_t>(rank_max) >= std::min(m, n)) return "";
  return "condition is infinite at every configuration: rank_max " + std::to_string(rank_max) +
         " < min(m, n) = " + std::to_string(std::min(m, n)) +
         ", the task has a direction the arm can never move in; that is not singular (rank < "
         "rank_max)";
}

std::string key_text(double v) {
  std::string s;
  append_number(s, v, 0);
  return s;
}

// q of an extreme in output units: deg for revolute joints with --deg.
Eigen::VectorXd shown_q(const SweepReport& r, long long index) {
  Eigen::VectorXd q = r.q_of.at(index);
  if (r.spec.at("deg").get<bool>()) {
    const Json& rev = r.spec.at("revolute");
    for (Eigen::Index j = 0; j < q.size(); ++j)
      if (rev.at(static_cast<size_t>(j)).get<bool>()) q(j) *= 180.0 / M_PI;
  }
  return q;
}

double fraction(std::uint64_t part, std::uint64_t whole) {
  return whole ? static_cast<double>(part) / static_cast<double>(whole) : NAN;
}

void write_extremes(JsonWriter& w, const SweepReport& r, bool max) {
  w.begin_object();
  for (int m = 0; m < kSweepMeasures; ++m) {
    const MeasureSummary& ms = r.summary.measures[m];
    const SweepExtreme& e = max ? ms.max : ms.min;
    w.key(sweep_measure_name(m));
    if (e.index < 0) {
      w.null();
      continue;
    }
    w.begin_object().key("value").value(e.value).key("q").vector(shown_q(r, e.index));
    w.end_object();
  }
  w.end_object();
}

std::vector<std::uint64_t> delta_encode(const std::vector<std::uint64_t>& sorted) {
  std::vector<std::uint64_t> out;
  out.reserve(sorted.size());
  std::uint64_t prev = 0;
  for (std::uint64_t v : sorted) {
    out.push_back(v - prev);
    prev = v;
  }
  return out;
}

Json extreme_json(const SweepExtreme& e, const SweepReport& r) {
  if (e.index < 0) return nullptr;
  Json q = Json::array();
  const Eigen::VectorXd& v = r.q_of.at(e.index);
  for (Eigen::Index j = 0; j < v.size(); ++j) q.push_back(v(j));
  return {
      {"value", std::isinf(e.value) ? Json(nullptr) : Json(e.value)}, {"index", e.index}, {"q", q}};
}

// Everything merge needs, at full precision whatever --precision is.
Json sketch_json(const SweepReport& r) {
  const SweepSummary& s = r.summary;
  Json measures = Json::object();
  for (int m = 0; m < kSweepMeasures; ++m) {
    const MeasureSummary& ms = s.measures[m];
    Json bins = Json::array();
    for (const auto& [k, c] : ms.sketch.sorted()) {
      bins.push_back(k);
      bins.push_back(c);
    }
    Json exact = Json::array();
    for (double v : ms.exact) exact.push_back(std::isinf(v) ? Json(nullptr) : Json(v));
    measures[sweep_measure_name(m)] = {{"count", ms.count},
                                       {"exact", exact},
                                       {"bins", bins},
                                       {"min", extreme_json(ms.min, r)},
                                       {"max", extreme_json(ms.max, r)}};
  }
  Json out = {{"version", 1},           {"spec", r.spec},   {"count", s.count},
              {"singular", s.singular}, {"above", s.above}, {"exact_mode", s.exact_mode},
              {"measures", measures}};
  if (s.workspace) {
    const bool any = s.count > 0;
    out["workspace"] = {{"min", any ? Json{s.lo(0), s.lo(1), s.lo(2)} : Json(nullptr)},
                        {"max", any ? Json{s.hi(0), s.hi(1), s.hi(2)} : Json(nullptr)},
                        {"voxel", s.voxel},
                        {"origin", {s.origin(0), s.origin(1), s.origin(2)}},
                        {"voxel_deltas", delta_encode(s.sorted_voxels())}};
    Json first = Json::array();
    for (std::uint64_t key : s.sorted_voxels()) first.push_back(s.voxels.at(key));
    out["workspace"]["voxel_first"] = first;
  }
  return out;
}

// Reading a shard back: every field merge uses is checked against the shard's spec, so a damaged
// or hand-edited line is refused (exit 4 naming it) rather than merged into wrong numbers.
// Integers are checked for type and range before get<>() (a float cast out of range is UB).
std::string where(const std::string& path) {
  return "\"" + path + "\"";
}

[[noreturn]] void bad_field(const std::string& path, const std::string& expected, const Json& got) {
  std::string text = got.dump();
  if (text.size() > 40) text = text.substr(0, 40) + "...";
  throw std::runtime_error(where(path) + ": expected " + expected + ", got " + text);
}

const Json& field(const Json& obj, const std::string& path, const char* key) {
  if (!obj.is_object()) bad_field(path, "an object", obj);
  const auto it = obj.find(key);
  if (it == obj.end())
    throw std::runtime_error(where(path) + ": expected a key \"" + key + "\", got none");
  return *it;
}

std::uint64_t unsigned_of(const Json& j, const std::string& path,
                          std::uint64_t hi = std::numeric_limits<std::uint64_t>::max()) {
  if (!j.is_number_unsigned() || j.get<std::uint64_t>() > hi)
    bad_field(path, "an integer in 0.." + std::to_string(hi), j);
  return j.get<std::uint64_t>();
}

long long integer_of(const Json& j, const std::string& path, long long lo, long long hi) {
  bool ok = false;
  if (j.is_number_unsigned())
    ok = j.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi) && lo <= j.get<long long>();
  else if (j.is_number_integer())
    ok = j.get<long long>() >= lo && j.get<long long>() <= hi;
  if (!ok) bad_field(path, "an integer in " + std::to_string(lo) + ".." + std::to_string(hi), j);
  return j.get<long long>();
}

double number_of(const Json& j, const std::string& path) {
  if (!j.is_number()) bad_field(path, "a number", j);
  return j.get<double>();
}

// A non-negative value, or null for infinity (how the sketch writes an infinite condition).
double value_of(const Json& j, const std::string& path) {
  if (j.is_null()) return INFINITY;
  if (!j.is_number() || !(j.get<double>() >= 0)) bad_field(path, "a number >= 0 or null", j);
  return j.get<double>();
}

bool bool_of(const Json& j, const std::string& path) {
  if (!j.is_boolean()) bad_field(path, "true or false", j);
  return j.get<bool>();
}

void string_at(const Json& obj, const std::string& path, const char* key) {
  if (!field(obj, path, key).is_string()) bad_field(path + "." + key, "a string", obj.at(key));
}

const Json& array_of(const Json& j, const std::string& path, size_t size = 0) {
  if (!j.is_array() || (size && j.size() != size))
    bad_field(path, size ? "an array of " + std::to_string(size) : std::string("an array"), j);
  return j;
}

Eigen::Vector3d point_of(const Json& j, const std::string& path) {
  array_of(j, path, 3);
  Eigen::Vector3d p;
  for (int c = 0; c < 3; ++c) p(c) = number_of(j[c], path + "[" + std::to_string(c) + "]");
  if (!p.allFinite()) bad_field(path, "finite numbers", j);
  return p;
}

// Every key sweep_json and sweep_table read, with its type, and the counts consistent.
void check_spec(const Json& spec) {
  const std::string s = "sketch.spec";
  for (const char* key : {"robot", "target_text", "frame", "tolerance_source"})
    string_at(spec, s, key);
  const Json& task = array_of(field(spec, s, "task"), s + ".task");
  for (const Json& t : task)
    if (!t.is_string()) bad_field(s + ".task", "an array of strings", task);
  const Json& target = field(spec, s, "target");
  string_at(target, s + ".target", "target");
  if (target.contains("link")) {
    integer_of(target.at("link"), s + ".target.link", 0, 1 << 20);
    point_of(field(target, s + ".target", "point"), s + ".target.point");
  }
  const Json& revolute = array_of(field(spec, s, "revolute"), s + ".revolute");
  if (revolute.empty()) bad_field(s + ".revolute", "one entry per joint", revolute);
  for (size_t j = 0; j < revolute.size(); ++j)
    bool_of(revolute[j], s + ".revolute[" + std::to_string(j) + "]");
  integer_of(field(spec, s, "rank_max"), s + ".rank_max", 0, 6);
  if (!(number_of(field(spec, s, "tolerance"), s + ".tolerance") >= 0))
    bad_field(s + ".tolerance", "a number >= 0", spec.at("tolerance"));
  unsigned_of(field(spec, s, "seed"), s + ".seed");
  const long long total =
      integer_of(field(spec, s, "configurations"), s + ".configurations", 1, 1LL << 62);
  const Json& samples = field(spec, s, "samples");
  const Json& grid = field(spec, s, "grid");
  if (grid.is_null()) {
    if (integer_of(samples, s + ".samples", 1, 1LL << 62) != total)
      bad_field(s + ".samples", "the configurations, " + std::to_string(total), samples);
  } else {
    const long long k = integer_of(grid, s + ".grid", 2, 1 << 30);
    if (!samples.is_null()) bad_field(s + ".samples", "null with a grid", samples);
    long long c = 1;  // grid^joints, stopping once beyond total (c <= 2^62 / k: no overflow)
    for (size_t j = 0; j < revolute.size() && c <= total; ++j)
      c = c > total / k ? total + 1 : c * k;
    if (c != total) bad_field(s + ".configurations", "grid^joints", spec.at("configurations"));
  }
  const Json& thresholds = array_of(field(spec, s, "thresholds"), s + ".thresholds");
  for (const Json& t : thresholds)
    if (!t.is_number() || !(t.get<double>() > 0) || !std::isfinite(t.get<double>()))
      bad_field(s + ".thresholds", "positive numbers", thresholds);
  for (size_t a = 0; a < thresholds.size(); ++a)
    for (size_t b = 0; b < a; ++b)
      if (thresholds[a].get<double>() == thresholds[b].get<double>())
        bad_field(s + ".thresholds", "no repeats", thresholds);
  integer_of(field(spec, s, "exact_limit"), s + ".exact_limit", 0, kMaxExactLimit);
  bool_of(field(spec, s, "workspace"), s + ".workspace");
  const Json& voxel = field(spec, s, "voxel");
  if (!voxel.is_null() && !(number_of(voxel, s + ".voxel") > 0))
    bad_field(s + ".voxel", "a positive length or null", voxel);
  bool_of(field(spec, s, "deg"), s + ".deg");
}

SweepExtreme read_extreme(const Json& j, const std::string& path, long long begin, long long end,
                          size_t dof, std::map<long long, Eigen::VectorXd>& q_of) {
  SweepExtreme e;
  if (j.is_null()) return e;
  e.value = value_of(field(j, path, "value"), path + ".value");
  e.index = integer_of(field(j, path, "index"), path + ".index", begin, end - 1);
  const Json& q = array_of(field(j, path, "q"), path + ".q", dof);
  Eigen::VectorXd v(static_cast<Eigen::Index>(dof));
  for (size_t i = 0; i < dof; ++i) v(static_cast<Eigen::Index>(i)) = number_of(q[i], path + ".q");
  if (!v.allFinite()) bad_field(path + ".q", "finite numbers", q);
  const auto [it, inserted] = q_of.emplace(e.index, v);
  if (!inserted && it->second != v)
    throw std::runtime_error(where(path + ".q") + ": sample " + std::to_string(e.index) +
                             " has another q elsewhere in the shard");
  return e;
}
}  // namespace

bool is_sweep_document(const Json& doc) {
  return doc.is_object() && doc.contains("count") && doc.contains("quantiles");
}

std::string sweep_json(const SweepReport& r, int p) {
  const Json& spec = r.spec;
  const SweepSummary& s = r.summary;
  std::string out;
  JsonWriter w(out, p);
  w.begin_object();
  w.key("robot").value(spec.at("robot").get<std::string>());
  w.key("task").strings(spec.at("task").get<std::vector<std::string>>());
  const Json& target = spec.at("target");
  w.key("target").value(target.at("target").get<std::string>());
  if (target.contains("link")) {
    const std::vector<double> pt = target.at("point").get<std::vector<double>>();
    w.key("link").value(target.at("link").get<int>());
    w.key("point").vector(Eigen::Map<const Eigen::VectorXd>(pt.data(), 3));
  }
  w.key("frame").value(spec.at("frame").get<std::string>());
  w.key("rank_max").value(spec.at("rank_max").get<int>());
  w.key("tolerance").value(spec.at("tolerance").get<double>());
  w.key("tolerance_source").value(spec.at("tolerance_source").get<std::string>());
  w.key("seed").value(static_cast<unsigned long>(spec.at("seed").get<std::uint64_t>()));
  if (spec.at("grid").is_null())
    w.key("samples").value(static_cast<long>(spec.at("samples").get<long long>()));
  else
    w.key("grid").value(spec.at("grid").get<int>());
  w.key("shard");
  if (r.shard)
    w.value(r.shard->text());
  else
    w.null();
  w.key("count").value(static_cast<unsigned long>(s.count));
  w.key("singular_fraction").value(fraction(s.singular, s.count));
  w.key("condition_above").begin_object();
  const std::vector<double> thresholds = spec.at("thresholds").get<std::vector<double>>();
  for (size_t t = 0; t < thresholds.size(); ++t)
    w.key(key_text(thresholds[t])).value(fraction(s.above[t], s.count));
  w.end_object();
  if (const std::string note = condition_note(spec); !note.empty())
    w.key("condition_note").value(note);
  w.key("quantile_method").value(s.exact_mode ? "exact" : kSketchMethod);
  w.key("quantiles").begin_object();
  for (int m = 0; m < kSweepMeasures; ++m) {
    w.key(sweep_measure_name(m)).begin_object();
    for (size_t l = 0; l < std::size(kLevels); ++l)
      w.key(kLevelKeys[l]).value(s.measures[m].quantile(kLevels[l], s.exact_mode));
    w.end_object();
  }
  w.end_object();
  w.key("min");
  write_extremes(w, r, false);
  w.key("max");
  write_extremes(w, r, true);
  w.key("angle_unit").value(spec.at("deg").get<bool>() ? "deg" : "rad");
  if (s.workspace) {
    w.key("workspace").begin_object();
    if (s.count > 0)
      w.key("min").vector(s.lo).key("max").vector(s.hi);
    else
      w.key("min").null().key("max").null();
    w.key("voxel").value(s.voxel).key("voxels").value(static_cast<unsigned long>(s.voxels.size()));
    w.key("voxels_note").value(kVoxelsNote);
    // How converged the count is: the fraction of the last tenth of the samples (the last
    // ceil(C/10) indices) that hit a voxel no earlier sample had. Of whole random sweeps only.
    if (const auto tail = last_tenth(r)) {
      w.key("voxels_new_in_last_tenth")
          .value(static_cast<double>(s.voxels_first_hit_from(tail->first)) /
                 static_cast<double>(tail->second));
    }
    w.end_object();
  }
  if (r.shard) {
    w.end_object();
    out.pop_back();  // reopen the object for the sketch, written at full precision
    out += ",\"sketch\":" + sketch_json(r).dump() + "}";
  } else {
    w.end_object();
  }
  out += '\n';
  return out;
}

std::string sweep_table(const SweepReport& r, int p) {
  const Json& spec = r.spec;
  const SweepSummary& s = r.summary;
  const auto num = [&](double v) { return table_number(v, p); };
  const auto percent = [&](std::uint64_t part) {
    return s.count ? table_number(100.0 * fraction(part, s.count), p > 0 ? p : 4) + "%" : "-";
  };
  std::string out = "sweep of " + spec.at("robot").get<std::string>() + ": ";
  const long long total = spec.at("configurations").get<long long>();
  if (spec.at("grid").is_null())
    out += std::to_string(total) + " uniform random samples within the joint limits (seed " +
           std::to_string(spec.at("seed").get<std::uint64_t>()) + ")\n";
  else
    out += "a grid of " + std::to_string(spec.at("grid").get<int>()) +
           " points per joint (ends included), " + std::to_string(total) + " configurations\n";
  if (r.shard) {
    const auto [b, e] = shard_range(total, *r.shard);
    out += "shard " + r.shard->text() + ": " +
           (e > b ? "configurations " + std::to_string(b) + " to " + std::to_string(e - 1)
                  : "no configurations (more shards than configurations)") +
           " (JSON output carries what merge needs)\n";
  }
  std::string task;
  for (const auto& t : spec.at("task")) task += (task.empty() ? "" : ",") + t.get<std::string>();
  out += "task: " + task + " of the " + spec.at("target_text").get<std::string>() + " (frame " +
         spec.at("frame").get<std::string>() + ")\n";
  out += "rank_max: " + std::to_string(spec.at("rank_max").get<int>()) +
         "   tolerance: " + num(spec.at("tolerance").get<double>()) +
         (spec.at("tolerance_source") == "given" ? " (given by --tol)" : " (default 1e-10 * S)") +
         "\n";
  out += "configurations: " + std::to_string(s.count) +
         "   singular (rank < rank_max): " + std::to_string(s.singular) + " (" +
         percent(s.singular) + ")\n";
  const std::vector<double> thresholds = spec.at("thresholds").get<std::vector<double>>();
  for (size_t t = 0; t < thresholds.size(); ++t)
    out += "condition > " + key_text(thresholds[t]) +
           " (or infinite): " + std::to_string(s.above[t]) + " (" + percent(s.above[t]) + ")\n";
  if (const std::string note = condition_note(spec); !note.empty()) out += "note: " + note + "\n";
  out += std::string("quantiles (") +
         (s.exact_mode ? "exact, numpy's linear method" : kSketchMethod) +
         "; condition inf where rank < min(m,n)):\n";
  // Built cell by cell: format_matrix scales round-off to the largest entry, and an infinite
  // condition would zero every other number.
  std::vector<std::vector<std::string>> cells{{"", "min"}};
  for (const char* k : kLevelKeys) cells[0].push_back(k);
  cells[0].push_back("max");
  for (int m = 0; m < kSweepMeasures; ++m) {
    const MeasureSummary& ms = s.measures[m];
    std::vector<std::string> row{sweep_measure_name(m),
                                 ms.min.index >= 0 ? num(ms.min.value) : "-"};
    for (double level : kLevels)
      row.push_back(ms.count ? num(ms.quantile(level, s.exact_mode)) : "-");
    row.push_back(ms.max.index >= 0 ? num(ms.max.value) : "-");
    cells.push_back(row);
  }
  std::vector<size_t> width(cells[0].size(), 0);
  for (const auto& row : cells)
    for (size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  for (const auto& row : cells) {
    std::string l = "  " + row[0] + std::string(width[0] - row[0].size(), ' ');
    for (size_t c = 1; c < row.size(); ++c)
      l += "  " + std::string(width[c] - row[c].size(), ' ') + row[c];
    out += l + "\n";
  }
  out +=
      "  (sigma_min as the task rows: length per rad for linear rows, 1 for angular ones; "
      "manipulability their product; condition, inverse_condition: 1)\n";
  const bool deg = spec.at("deg").get<bool>();
  if (s.count > 0)
    out += std::string("where the extremes are (q in ") + (deg ? "deg" : "rad") +
           " for revolute joints, length units for prismatic ones; first sample on ties):\n";
  for (int m = 1; m < kSweepMeasures; ++m) {
    const MeasureSummary& ms = s.measures[m];
    if (ms.min.index < 0) continue;
    out += "  min " + std::string(sweep_measure_name(m)) + " " + num(ms.min.value) +
           " at q = " + format_configuration(shown_q(r, ms.min.index), p) + "\n";
    out += "  max " + std::string(sweep_measure_name(m)) + " " + num(ms.max.value) +
           " at q = " + format_configuration(shown_q(r, ms.max.index), p) + "\n";
  }
  if (s.workspace && s.count > 0) {
    out += "workspace of the " + spec.at("target_text").get<std::string>() +
           " (world frame): min " + format_vector(s.lo, p) + " max " + format_vector(s.hi, p) +
           "\n  " + std::to_string(s.voxels.size()) + " occupied voxels of edge " + num(s.voxel) +
           (spec.at("voxel").is_null() ? " (default: reach / 100)" : " (--voxel)") + "\n  (" +
           kVoxelsNote + ")\n";
    if (const auto tail = last_tenth(r))
      out += "  samples of the last tenth that hit a new voxel: " +
             table_number(100.0 * fraction(s.voxels_first_hit_from(tail->first),
                                           static_cast<std::uint64_t>(tail->second)),
                          p > 0 ? p : 4) +
             "% (near 0: the count has converged)\n";
  }
  return out;
}

SweepReport report_from_document(const Json& doc) {
  if (!doc.contains("sketch"))
    throw std::runtime_error(
        "a sweep summary without \"sketch\": only shard outputs (sweep --shard=K/N "
        "--format=json) can be merged");
  try {
    const Json& k = doc.at("sketch");
    if (unsigned_of(field(k, "sketch", "version"), "sketch.version") != 1)
      throw std::runtime_error("sketch version " + k.at("version").dump() + ", expected 1");
    SweepReport r;
    r.spec = field(k, "sketch", "spec");
    check_spec(r.spec);
    const Json& shard = field(doc, "document", "shard");
    if (!shard.is_string()) bad_field("shard", "K/N", shard);
    try {
      r.shard = parse_shard(shard.get<std::string>());
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("\"shard\": ") + e.what());
    }
    const long long total = r.spec.at("configurations").get<long long>();
    const auto [begin, end] = shard_range(total, *r.shard);
    const size_t dof = r.spec.at("revolute").size();
    const size_t thresholds = r.spec.at("thresholds").size();
    SweepSummary& s = r.summary;
    s.exact_mode = bool_of(field(k, "sketch", "exact_mode"), "sketch.exact_mode");
    if (s.exact_mode != (total <= r.spec.at("exact_limit").get<long long>()))
      bad_field("sketch.exact_mode",
                std::string(s.exact_mode ? "false" : "true") + " for " + std::to_string(total) +
                    " configurations and that exact_limit",
                k.at("exact_mode"));
    s.count = unsigned_of(field(k, "sketch", "count"), "sketch.count");
    if (s.count != static_cast<std::uint64_t>(end - begin))
      bad_field("sketch.count",
                std::to_string(end - begin) + " (shard " + r.shard->text() + " of " +
                    std::to_string(total) + " configurations)",
                k.at("count"));
    s.singular = unsigned_of(field(k, "sketch", "singular"), "sketch.singular", s.count);
    const Json& above = array_of(field(k, "sketch", "above"), "sketch.above");
    if (above.size() != thresholds)
      bad_field("sketch.above", "one count per threshold (" + std::to_string(thresholds) + ")",
                above);
    for (const Json& a : above) s.above.push_back(unsigned_of(a, "sketch.above", s.count));
    const Json& measures = field(k, "sketch", "measures");
    const bool has_sigma_min = r.spec.at("rank_max").get<int>() > 0;
    for (int m = 0; m < kSweepMeasures; ++m) {
      const std::string path = std::string("sketch.measures.") + sweep_measure_name(m);
      const Json& j = field(measures, "sketch.measures", sweep_measure_name(m));
      MeasureSummary& ms = s.measures[m];
      ms.sketch = LogHistogram(m == static_cast<int>(SweepMeasure::Rank));
      const std::uint64_t want =
          m == static_cast<int>(SweepMeasure::SigmaMin) && !has_sigma_min ? 0 : s.count;
      ms.count = unsigned_of(field(j, path, "count"), path + ".count");
      if (ms.count != want) bad_field(path + ".count", std::to_string(want), j.at("count"));
      const Json& exact = array_of(field(j, path, "exact"), path + ".exact");
      const Json& bins = array_of(field(j, path, "bins"), path + ".bins");
      if (exact.size() != (s.exact_mode ? ms.count : 0))
        bad_field(path + ".exact", std::to_string(s.exact_mode ? ms.count : 0) + " values", exact);
      for (const Json& v : exact) ms.exact.push_back(value_of(v, path + ".exact"));
      if (bins.size() % 2) bad_field(path + ".bins", "pairs of bin key and count", bins);
      std::uint64_t binned = 0;
      long long previous = std::numeric_limits<long long>::min();
      for (size_t i = 0; i < bins.size(); i += 2) {
        const long long key = integer_of(bins[i], path + ".bins", INT32_MIN, INT32_MAX);
        if (key <= previous) bad_field(path + ".bins", "increasing bin keys", bins[i]);
        previous = key;
        const std::uint64_t c = unsigned_of(bins[i + 1], path + ".bins", s.count);
        if (c == 0) bad_field(path + ".bins", "positive bin counts", bins[i + 1]);
        binned += c;  // at most count per bin and 2^32 bins: cannot wrap
        ms.sketch.set(static_cast<int>(key), c);
      }
      if (binned != (s.exact_mode ? 0 : ms.count))
        throw std::runtime_error(where(path + ".bins") + ": expected counts summing to " +
                                 std::to_string(s.exact_mode ? 0 : ms.count) + ", got " +
                                 std::to_string(binned));
      ms.min = read_extreme(field(j, path, "min"), path + ".min", begin, end, dof, r.q_of);
      ms.max = read_extreme(field(j, path, "max"), path + ".max", begin, end, dof, r.q_of);
      if ((ms.min.index < 0) != (ms.count == 0) || (ms.max.index < 0) != (ms.count == 0))
        bad_field(path + ".min", ms.count ? "the extremes of the values" : "null (no values)",
                  j.at("min"));
      if (ms.count && !(ms.min.value <= ms.max.value))
        bad_field(path + ".max", "at least min", j.at("max"));
    }
    const bool workspace = r.spec.at("workspace").get<bool>();
    if (k.contains("workspace") != workspace)
      throw std::runtime_error(
          std::string("\"sketch.workspace\": expected ") +
          (workspace ? "it (the spec has workspace true)" : "none (the spec has workspace false)") +
          ", got " + (workspace ? "none" : "one"));
    if (workspace) {
      const std::string path = "sketch.workspace";
      const Json& ws = k.at("workspace");
      s.workspace = true;
      s.voxel = number_of(field(ws, path, "voxel"), path + ".voxel");
      const Json& spec_voxel = r.spec.at("voxel");
      if (!(s.voxel > 0) || !std::isfinite(s.voxel) ||
          (!spec_voxel.is_null() && s.voxel != spec_voxel.get<double>()))
        bad_field(path + ".voxel", "the spec's positive voxel edge", ws.at("voxel"));
      s.origin = point_of(field(ws, path, "origin"), path + ".origin");
      const Json& lo = field(ws, path, "min");
      const Json& hi = field(ws, path, "max");
      if (s.count == 0) {
        if (!lo.is_null() || !hi.is_null()) bad_field(path + ".min", "null (no samples)", lo);
      } else {
        s.lo = point_of(lo, path + ".min");
        s.hi = point_of(hi, path + ".max");
        if (!(s.lo.array() <= s.hi.array()).all()) bad_field(path + ".max", "at least min", hi);
      }
      const Json& deltas = array_of(field(ws, path, "voxel_deltas"), path + ".voxel_deltas");
      if (deltas.size() > s.count || (s.count > 0 && deltas.empty()))
        bad_field(path + ".voxel_deltas",
                  "1 to " + std::to_string(s.count) + " voxels (one per sample at most)", deltas);
      const Json& first =
          array_of(field(ws, path, "voxel_first"), path + ".voxel_first", deltas.size());
      if (first.size() != deltas.size())
        bad_field(path + ".voxel_first", "one index per voxel", first);
      std::uint64_t key = 0;
      for (size_t i = 0; i < deltas.size(); ++i) {
        const std::uint64_t d = unsigned_of(deltas[i], path + ".voxel_deltas", (1ULL << 63) - key);
        if (i > 0 && d == 0) bad_field(path + ".voxel_deltas", "increasing voxel keys", deltas[i]);
        s.voxels.emplace(key += d, integer_of(first[i], path + ".voxel_first", begin, end - 1));
      }
    }
    return r;
  } catch (const Json::exception& e) {
    // Only from a check above missing a case; nlohmann's text starts with its own tag.
    const std::string what = e.what();
    throw std::runtime_error("a malformed \"sketch\": " + what.substr(what.find(']') + 1));
  } catch (const std::out_of_range& e) {
    throw std::runtime_error(std::string("a malformed \"sketch\": ") + e.what());
  }
}

}  // namespace moro::cli
