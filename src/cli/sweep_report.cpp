#include "sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "json_writer.hpp"
#include "table.hpp"

namespace moro::cli {

namespace {
constexpr double kLevels[] = {0.01, 0.05, 0.25, 0.5, 0.75, 0.95, 0.99};
constexpr const char* kLevelKeys[] = {"0.01", "0.05", "0.25", "0.5", "0.75", "0.95", "0.99"};
constexpr const char* kSketchMethod =
    "sketch: log histogram, bins of relative width 1e-3 (each quantile within 5e-4 relative of a "
    "value whose rank is off by at most one bin's count)";

using nlohmann::json;

std::string key_text(double v) {
  std::string s;
  append_number(s, v, 0);
  return s;
}

// q of an extreme in output units: deg for revolute joints with --deg.
Eigen::VectorXd shown_q(const SweepReport& r, long long index) {
  Eigen::VectorXd q = r.q_of.at(index);
  if (r.spec.at("deg").get<bool>()) {
    const json& rev = r.spec.at("revolute");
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

json extreme_json(const SweepExtreme& e, const SweepReport& r) {
  if (e.index < 0) return nullptr;
  json q = json::array();
  const Eigen::VectorXd& v = r.q_of.at(e.index);
  for (Eigen::Index j = 0; j < v.size(); ++j) q.push_back(v(j));
  return {
      {"value", std::isinf(e.value) ? json(nullptr) : json(e.value)}, {"index", e.index}, {"q", q}};
}

// Everything merge needs, at full precision whatever --precision is.
json sketch_json(const SweepReport& r) {
  const SweepSummary& s = r.summary;
  json measures = json::object();
  for (int m = 0; m < kSweepMeasures; ++m) {
    const MeasureSummary& ms = s.measures[m];
    json bins = json::array();
    for (const auto& [k, c] : ms.sketch.sorted()) {
      bins.push_back(k);
      bins.push_back(c);
    }
    json exact = json::array();
    for (double v : ms.exact) exact.push_back(std::isinf(v) ? json(nullptr) : json(v));
    measures[sweep_measure_name(m)] = {{"count", ms.count},
                                       {"exact", exact},
                                       {"bins", bins},
                                       {"min", extreme_json(ms.min, r)},
                                       {"max", extreme_json(ms.max, r)}};
  }
  json out = {{"version", 1},           {"spec", r.spec},   {"count", s.count},
              {"singular", s.singular}, {"above", s.above}, {"exact_mode", s.exact_mode},
              {"measures", measures}};
  if (s.workspace) {
    const bool any = s.count > 0;
    out["workspace"] = {{"min", any ? json{s.lo(0), s.lo(1), s.lo(2)} : json(nullptr)},
                        {"max", any ? json{s.hi(0), s.hi(1), s.hi(2)} : json(nullptr)},
                        {"voxel", s.voxel},
                        {"origin", {s.origin(0), s.origin(1), s.origin(2)}},
                        {"voxel_deltas", delta_encode(s.sorted_voxels())}};
  }
  return out;
}

double number_or_inf(const json& j) {
  return j.is_null() ? INFINITY : j.get<double>();
}

SweepExtreme read_extreme(const json& j, std::map<long long, Eigen::VectorXd>& q_of) {
  SweepExtreme e;
  if (j.is_null()) return e;
  e.value = number_or_inf(j.at("value"));
  e.index = j.at("index").get<long long>();
  const std::vector<double> q = j.at("q").get<std::vector<double>>();
  q_of[e.index] = Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
  return e;
}
}  // namespace

bool is_sweep_document(const json& doc) {
  return doc.is_object() && doc.contains("count") && doc.contains("quantiles");
}

std::string sweep_json(const SweepReport& r, int p) {
  const json& spec = r.spec;
  const SweepSummary& s = r.summary;
  std::string out;
  JsonWriter w(out, p);
  w.begin_object();
  w.key("robot").value(spec.at("robot").get<std::string>());
  w.key("task").strings(spec.at("task").get<std::vector<std::string>>());
  const json& target = spec.at("target");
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
  const json& spec = r.spec;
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
    out += "shard " + r.shard->text() + ": configurations " + std::to_string(b) + " to " +
           std::to_string(e - 1) + " (JSON output carries what merge needs)\n";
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
           (spec.at("voxel").is_null() ? " (default: reach / 100)" : " (--voxel)") + "\n";
  }
  return out;
}

SweepReport report_from_document(const json& doc) {
  if (!doc.contains("sketch"))
    throw std::runtime_error(
        "a sweep summary without \"sketch\": only shard outputs (sweep --shard=K/N "
        "--format=json) can be merged");
  try {
    const json& k = doc.at("sketch");
    if (k.at("version").get<int>() != 1)
      throw std::runtime_error("sketch version " + k.at("version").dump() + ", expected 1");
    SweepReport r;
    r.spec = k.at("spec");
    r.shard = parse_shard(doc.at("shard").get<std::string>());
    SweepSummary& s = r.summary;
    s.exact_mode = k.at("exact_mode").get<bool>();
    s.count = k.at("count").get<std::uint64_t>();
    s.singular = k.at("singular").get<std::uint64_t>();
    s.above = k.at("above").get<std::vector<std::uint64_t>>();
    for (int m = 0; m < kSweepMeasures; ++m) {
      const json& j = k.at("measures").at(sweep_measure_name(m));
      MeasureSummary& ms = s.measures[m];
      ms.sketch = LogHistogram(m == static_cast<int>(SweepMeasure::Rank));
      ms.count = j.at("count").get<std::uint64_t>();
      for (const json& v : j.at("exact")) ms.exact.push_back(number_or_inf(v));
      const json& bins = j.at("bins");
      if (bins.size() % 2) throw std::runtime_error("odd \"bins\" list");
      for (size_t i = 0; i < bins.size(); i += 2)
        ms.sketch.set(bins[i].get<int>(), bins[i + 1].get<std::uint64_t>());
      ms.min = read_extreme(j.at("min"), r.q_of);
      ms.max = read_extreme(j.at("max"), r.q_of);
    }
    if (k.contains("workspace")) {
      const json& ws = k.at("workspace");
      s.workspace = true;
      s.voxel = ws.at("voxel").get<double>();
      const std::vector<double> o = ws.at("origin").get<std::vector<double>>();
      s.origin = Eigen::Vector3d(o.at(0), o.at(1), o.at(2));
      if (!ws.at("min").is_null()) {
        const std::vector<double> lo = ws.at("min").get<std::vector<double>>();
        const std::vector<double> hi = ws.at("max").get<std::vector<double>>();
        s.lo = Eigen::Vector3d(lo.at(0), lo.at(1), lo.at(2));
        s.hi = Eigen::Vector3d(hi.at(0), hi.at(1), hi.at(2));
      }
      std::uint64_t key = 0;
      for (const json& d : ws.at("voxel_deltas")) s.voxels.insert(key += d.get<std::uint64_t>());
    }
    return r;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("a malformed \"sketch\": ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("\"shard\": ") + e.what());
  }
}

}  // namespace moro::cli
