#include "map_document.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace moro::picture {

namespace {
using nlohmann::json;

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("map document: " + what);
}

std::string kind(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array of " + std::to_string(v.size());
  return "an object";
}

const json& key(const json& doc, const char* name) {
  const auto it = doc.find(name);
  if (it == doc.end()) fail(std::string("missing key '") + name + "'");
  return *it;
}

std::string text(const json& doc, const char* name) {
  const json& v = key(doc, name);
  if (!v.is_string()) fail(std::string("'") + name + "': expected a string, got " + kind(v));
  return v.get<std::string>();
}

double finite(const json& v, const std::string& where) {
  if (!v.is_number()) fail(where + ": expected a number, got " + kind(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(where + ": expected a finite number");
  return d;
}

std::vector<double> numbers(const json& doc, const char* name, size_t min_size) {
  const json& v = key(doc, name);
  if (!v.is_array() || v.size() < min_size)
    fail(std::string("'") + name + "': expected an array of at least " + std::to_string(min_size) +
         " numbers, got " + kind(v));
  std::vector<double> out;
  for (size_t k = 0; k < v.size(); ++k)
    out.push_back(finite(v[k], std::string("'") + name + "'[" + std::to_string(k) + "]"));
  return out;
}

std::array<std::string, 2> two_texts(const json& doc, const char* name) {
  const json& v = key(doc, name);
  if (!v.is_array() || v.size() != 2 || !v[0].is_string() || !v[1].is_string())
    fail(std::string("'") + name + "': expected an array of 2 strings, got " + kind(v));
  return {v[0].get<std::string>(), v[1].get<std::string>()};
}

// Strictly ascending or strictly descending: each grid value the centre of its own cell.
void check_monotonic(const std::vector<double>& a, const char* name) {
  if (!std::isfinite(a.back() - a.front()))
    fail(std::string("'") + name + "': the range from first to last value overflows");
  if (a.size() < 2) return;
  const bool up = a[1] > a[0];
  for (size_t k = 1; k < a.size(); ++k)
    if (up ? !(a[k] > a[k - 1]) : !(a[k] < a[k - 1]))
      fail(std::string("'") + name +
           "': expected strictly ascending or descending values, not at [" + std::to_string(k) +
           "]");
}
}  // namespace

MapDocument parse_map_document(const std::string& input) {
  const json doc = json::parse(input, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) fail("not valid JSON");
  if (!doc.is_object()) fail("expected one JSON object, got " + kind(doc));
  if (doc.contains("shard"))
    fail("this is one shard's document (shard " +
         (doc["shard"].is_string() ? doc["shard"].get<std::string>() : kind(doc["shard"])) +
         "): merge the shards first (moro-cli merge)");
  MapDocument d;
  d.robot = text(doc, "robot");
  const double dof = finite(key(doc, "dof"), "'dof'");
  if (dof < 2 || dof > 1000 || dof != std::floor(dof))
    fail("'dof': expected an integer of at least 2");
  d.dof = static_cast<int>(dof);
  d.over = two_texts(doc, "over");
  d.names = two_texts(doc, "names");
  d.units = two_texts(doc, "units");
  for (const std::string& u : d.units)
    if (u != "rad" && u != "deg" && u != "length")
      fail("'units': expected \"rad\", \"deg\" or \"length\", got \"" + u + "\"");
  const std::vector<double> joints = numbers(doc, "joints", 2);
  if (joints.size() != 2) fail("'joints': expected 2 joint indices");
  for (int k = 0; k < 2; ++k) {
    if (joints[k] < 1 || joints[k] > d.dof || joints[k] != std::floor(joints[k]))
      fail("'joints': expected indices 1.." + std::to_string(d.dof));
    d.joints[k] = static_cast<int>(joints[k]);
  }
  if (d.joints[0] == d.joints[1]) fail("'joints': expected two different joints");
  d.x = numbers(doc, "x", 1);
  d.y = numbers(doc, "y", 1);
  check_monotonic(d.x, "x");
  check_monotonic(d.y, "y");
  d.measure = text(doc, "measure");
  if (d.measure != "manipulability" && d.measure != "sigma-min" &&
      d.measure != "inverse-condition" && d.measure != "condition" && d.measure != "rank")
    fail(
        "'measure': expected manipulability, sigma-min, inverse-condition, condition or rank, "
        "got \"" +
        d.measure + "\"");
  const json& task = key(doc, "task");
  if (!task.is_array()) fail("'task': expected an array of strings, got " + kind(task));
  for (const json& t : task) {
    if (!t.is_string()) fail("'task': expected an array of strings, got " + kind(t) + " in it");
    d.task.push_back(t.get<std::string>());
  }
  d.target = text(doc, "target");
  if (doc.contains("link")) {
    // A link is named in the robot file, or numbered (0 the base, k after joint k).
    const json& link = doc["link"];
    if (link.is_number_integer())
      d.link = std::to_string(link.get<long>());
    else if (link.is_string())
      d.link = link.get<std::string>();
    else
      fail("'link': expected a link name or number, got " + kind(link));
  }
  if (doc.contains("point")) d.point = numbers(doc, "point", 1);
  d.frame = text(doc, "frame");
  d.q = numbers(doc, "q", 0);
  if (d.q.size() != static_cast<size_t>(d.dof))
    fail("'q': expected " + std::to_string(d.dof) + " values (dof), got " +
         std::to_string(d.q.size()));

  if (doc.contains("q_units")) {
    const json& qu = doc["q_units"];
    if (!qu.is_array() || qu.size() != d.q.size())
      fail("'q_units': expected an array of " + std::to_string(d.q.size()) + " units, got " +
           kind(qu));
    for (const json& u : qu) {
      if (!u.is_string() || (u != "rad" && u != "deg" && u != "length"))
        fail("'q_units': expected \"rad\", \"deg\" or \"length\", got " + u.dump().substr(0, 20));
      d.q_units.push_back(u.get<std::string>());
    }
  } else {
    const bool deg = d.units[0] == "deg" || d.units[1] == "deg";
    d.q_units.assign(d.q.size(), deg ? "deg" : "rad");
  }

  const json& values = key(doc, "values");
  if (!values.is_array() || values.size() != d.y.size())
    fail("'values': expected " + std::to_string(d.y.size()) + " rows (len(y)), got " +
         kind(values));
  d.values.reserve(d.x.size() * d.y.size());
  for (size_t i = 0; i < values.size(); ++i) {
    const json& row = values[i];
    const std::string where = "'values'[" + std::to_string(i) + "]";
    if (!row.is_array() || row.size() != d.x.size())
      fail(where + ": expected " + std::to_string(d.x.size()) + " values (len(x)), got " +
           kind(row));
    for (size_t j = 0; j < row.size(); ++j)
      d.values.push_back(row[j].is_null() ? std::numeric_limits<double>::quiet_NaN()
                                          : finite(row[j], where + "[" + std::to_string(j) + "]"));
  }

  const json& segments = key(doc, "singular_segments");
  if (!segments.is_array())
    fail("'singular_segments': expected an array of [x0, y0, x1, y1], got " + kind(segments));
  for (size_t k = 0; k < segments.size(); ++k) {
    const json& s = segments[k];
    const std::string where = "'singular_segments'[" + std::to_string(k) + "]";
    if (!s.is_array() || s.size() != 4) fail(where + ": expected [x0, y0, x1, y1], got " + kind(s));
    d.segments.push_back(
        {finite(s[0], where), finite(s[1], where), finite(s[2], where), finite(s[3], where)});
  }
  return d;
}

std::string fixed_joints_line(const MapDocument& d) {
  std::string s;
  for (int k = 1; k <= d.dof; ++k) {
    if (k == d.joints[0] || k == d.joints[1]) continue;
    char value[32];
    std::snprintf(value, sizeof value, "%.6g", d.q[static_cast<size_t>(k - 1)] + 0.0);
    std::string v = value;
    if (v[0] == '-') v = "\u2212" + v.substr(1);
    const std::string& u = d.q_units[static_cast<size_t>(k - 1)];
    s += (s.empty() ? "" : ", ") + std::string("q") + std::to_string(k) + " = " + v +
         (u == "length" ? " (length)" : " " + u);
  }
  return s;
}

}  // namespace moro::picture
