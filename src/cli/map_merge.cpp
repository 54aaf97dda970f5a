#include "map_merge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "errors.hpp"
#include "json_writer.hpp"
#include "moro/map.hpp"

namespace moro::cli {

bool is_map_document(const nlohmann::json& doc) {
  return doc.is_object() && doc.contains("over") && doc.contains("values");
}

namespace {

using Json = nlohmann::json;

enum class FieldKind { String, Integer, Number, Strings, Integers, Numbers, NumberRows };

// The keys of a map document in the order `map` writes them (cmd_map.cpp write_document), so
// that the merge prints the same text as one process. "y", "values" and "singular_segments" are
// concatenated over the shards; the others must agree.
struct Key {
  const char* name;
  FieldKind kind;
  bool optional;
};
constexpr Key kKeys[] = {
    {"robot", FieldKind::String, false},      {"dof", FieldKind::Integer, false},
    {"over", FieldKind::Strings, false},      {"joints", FieldKind::Integers, false},
    {"names", FieldKind::Strings, false},     {"units", FieldKind::Strings, false},
    {"grid", FieldKind::Integers, false},     {"range", FieldKind::NumberRows, false},
    {"x", FieldKind::Numbers, false},         {"y", FieldKind::Numbers, false},
    {"measure", FieldKind::String, false},    {"task", FieldKind::Strings, false},
    {"target", FieldKind::String, false},     {"link", FieldKind::Integer, true},
    {"point", FieldKind::Numbers, true},      {"frame", FieldKind::String, false},
    {"q", FieldKind::Numbers, false},         {"q_units", FieldKind::Strings, false},
    {"rank_max", FieldKind::Integer, false},  {"tolerance", FieldKind::Number, false},
    {"values", FieldKind::NumberRows, false}, {"singular_segments", FieldKind::NumberRows, false},
};

bool concatenated(const std::string& k) {
  return k == "y" || k == "values" || k == "singular_segments";
}

double map_number(const Json& v) {
  return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
}

bool kind_ok(const Json& v, FieldKind kind) {
  auto all = [&](auto pred) { return v.is_array() && std::all_of(v.begin(), v.end(), pred); };
  auto number = [](const Json& e) { return e.is_number() || e.is_null(); };
  switch (kind) {
    case FieldKind::String:
      return v.is_string();
    case FieldKind::Integer:
      return v.is_number_integer();
    case FieldKind::Number:
      return number(v);
    case FieldKind::Strings:
      return all([](const Json& e) { return e.is_string(); });
    case FieldKind::Integers:
      return all([](const Json& e) { return e.is_number_integer(); });
    case FieldKind::Numbers:
      return all(number);
    case FieldKind::NumberRows:
      return all([&](const Json& row) {
        return row.is_array() && std::all_of(row.begin(), row.end(), number);
      });
  }
  return false;
}

void write_value(JsonWriter& w, const Json& v, FieldKind kind) {
  switch (kind) {
    case FieldKind::String:
      w.value(v.get<std::string>());
      return;
    case FieldKind::Integer:
      w.value(v.get<long>());
      return;
    case FieldKind::Number:
      w.value(map_number(v));
      return;
    case FieldKind::Strings:
      w.begin_array();
      for (const Json& e : v) w.value(e.get<std::string>());
      w.end_array();
      return;
    case FieldKind::Integers:
      w.begin_array();
      for (const Json& e : v) w.value(e.get<long>());
      w.end_array();
      return;
    case FieldKind::Numbers:
      w.begin_array();
      for (const Json& e : v) w.value(map_number(e));
      w.end_array();
      return;
    case FieldKind::NumberRows:
      w.begin_array();
      for (const Json& row : v) {
        w.begin_array();
        for (const Json& e : row) w.value(map_number(e));
        w.end_array();
      }
      w.end_array();
      return;
  }
}

struct Part {
  const Json* doc;
  std::string source;
  long long begin = 0, end = 0, k = 1, n = 1;
};

}  // namespace

std::string merge_maps(const std::vector<Json>& docs, const std::vector<std::string>& sources,
                       int precision) {
  if (docs.empty()) throw UsageError("expected map documents, got none");
  std::vector<Part> parts;
  for (size_t d = 0; d < docs.size(); ++d) {
    const Json& doc = docs[d];
    const std::string src = d < sources.size() ? sources[d] : "document " + std::to_string(d + 1);
    if (!is_map_document(doc)) throw UsageError(src + ": expected a map document, got another");
    for (const Key& k : kKeys) {
      if (!doc.contains(k.name)) {
        if (k.optional) continue;
        throw ConfigError(src + ": expected the map key \"" + k.name + "\", got none");
      }
      if (!kind_ok(doc[k.name], k.kind))
        throw ConfigError(src + ": map key \"" + k.name + "\" has the wrong type");
    }
    Part p{&doc, src};
    const long long rows = static_cast<long long>(doc["y"].size());
    if (doc["grid"].size() != 2 || doc["range"].size() != 2 || doc["range"][0].size() != 2 ||
        doc["range"][1].size() != 2 || doc["grid"][0].get<long>() != long(doc["x"].size()) ||
        doc["grid"][1].get<long>() < 2)
      throw ConfigError(src +
                        ": expected \"grid\": [nx, ny] with nx = len(x) and \"range\": "
                        "[[xlo, xhi], [ylo, yhi]]");
    if (doc["values"].size() != doc["y"].size())
      throw ConfigError(src + ": expected one \"values\" row per \"y\", got " +
                        std::to_string(doc["values"].size()) + " and " + std::to_string(rows));
    for (const Json& row : doc["values"])
      if (row.size() != doc["x"].size())
        throw ConfigError(src + ": expected \"values\" rows of " + std::to_string(doc["x"].size()) +
                          " (one per \"x\"), got " + std::to_string(row.size()));
    const bool sharded = doc.contains("shard");
    if (sharded != doc.contains("rows"))
      throw ConfigError(src + ": expected \"shard\" and \"rows\" together, got one of them");
    if (sharded) {
      const Json& r = doc["rows"];
      if (!doc["shard"].is_string() || !r.is_array() || r.size() != 2 ||
          !r[0].is_number_integer() || !r[1].is_number_integer())
        throw ConfigError(src + ": expected \"shard\": \"K/N\" and \"rows\": [begin, end]");
      const std::string s = doc["shard"].get<std::string>();
      const size_t slash = s.find('/');
      try {
        p.k = std::stoll(s.substr(0, slash));
        p.n = std::stoll(s.substr(slash + 1));
      } catch (const std::exception&) {
        p.k = p.n = 0;
      }
      if (slash == std::string::npos || p.k < 1 || p.k > p.n)
        throw ConfigError(src + ": expected \"shard\": \"K/N\", got '" + s.substr(0, 40) + "'");
      p.begin = r[0].get<long long>();
      p.end = r[1].get<long long>();
      if (p.end - p.begin != rows)
        throw ConfigError(src + ": \"rows\" [" + std::to_string(p.begin) + ", " +
                          std::to_string(p.end) + ") do not match its " + std::to_string(rows) +
                          " rows of \"y\"");
    } else {
      p.end = rows;
    }
    parts.push_back(p);
  }
  // One map: every key but the concatenated ones the same as in the first document.
  const Part& first = parts.front();
  for (const Part& p : parts) {
    for (const Key& k : kKeys) {
      if (concatenated(k.name)) continue;
      const bool a = first.doc->contains(k.name), b = p.doc->contains(k.name);
      if (a != b || (a && (*first.doc)[k.name] != (*p.doc)[k.name]))
        throw UsageError(p.source + ": not a part of the same map as " + first.source + " (\"" +
                         k.name + "\" differs)");
    }
    if (p.n != first.n || p.doc->contains("shard") != first.doc->contains("shard"))
      throw UsageError(
          p.source + ": not a part of the same map as " + first.source +
          " (\"shard\" counts differ: " +
          (p.doc->contains("shard") ? (*p.doc)["shard"].get<std::string>() : "none") + " and " +
          (first.doc->contains("shard") ? (*first.doc)["shard"].get<std::string>() : "none") + ")");
  }
  std::vector<const Part*> order;
  for (const Part& p : parts) order.push_back(&p);
  std::stable_sort(order.begin(), order.end(),
                   [](const Part* a, const Part* b) { return a->k < b->k; });
  const long long n = first.n;
  if (!first.doc->contains("shard") && order.size() != 1)
    throw UsageError("expected one unsharded map or the shards of one map, got " +
                     std::to_string(order.size()) + " maps without \"shard\" (" + first.source +
                     ", " + order[1]->source + ", ...)");
  for (size_t i = 1; i < order.size(); ++i)
    if (order[i]->k == order[i - 1]->k)
      throw UsageError(order[i]->source + ": shard " + std::to_string(order[i]->k) + "/" +
                       std::to_string(n) + " given twice (also " + order[i - 1]->source + ")");
  for (long long k = 1, i = 0; k <= n; ++k, ++i)
    if (i >= static_cast<long long>(order.size()) || order[static_cast<size_t>(i)]->k != k)
      throw UsageError("shard " + std::to_string(k) + "/" + std::to_string(n) +
                       " of the map is missing");
  // Rows must tile [0, total) exactly as shard_range cuts it.
  const long long total = order.back()->end;
  for (size_t i = 0; i < order.size(); ++i) {
    const Part& p = *order[i];
    const long long want_begin = (p.k - 1) * total / n, want_end = p.k * total / n;
    if (p.begin != want_begin || p.end != want_end)
      throw UsageError(p.source + ": expected rows [" + std::to_string(want_begin) + ", " +
                       std::to_string(want_end) + ") for shard " + std::to_string(p.k) + "/" +
                       std::to_string(n) + " of " + std::to_string(total) + " rows, got [" +
                       std::to_string(p.begin) + ", " + std::to_string(p.end) + ")");
  }
  // The rows must be the whole grid's y axis ("grid" and "range" agree already): each value
  // within half a cell of its row's, whatever --precision the shards were written with.
  const Json& grid = (*first.doc)["grid"];
  const Json& range = (*first.doc)["range"][1];
  const MapAxis y_axis{0, map_number(range[0]), map_number(range[1]), grid[1].get<int>()};
  if (total != y_axis.points)
    throw UsageError(first.source + ": expected " + std::to_string(y_axis.points) +
                     " rows (\"grid\"), got " + std::to_string(total));
  const double half = 0.5 * std::abs(y_axis.hi - y_axis.lo) / (y_axis.points - 1);
  for (const Part* p : order)
    for (long long i = p->begin; i < p->end; ++i) {
      const double y = map_number((*p->doc)["y"][static_cast<size_t>(i - p->begin)]);
      if (!(std::abs(y - y_axis.given(static_cast<int>(i))) <= half))
        throw UsageError(p->source + ": \"y\" of row " + std::to_string(i) + " is " +
                         std::to_string(y) + ", not the grid's " +
                         std::to_string(y_axis.given(static_cast<int>(i))) +
                         ": not a part of this map");
    }

  std::string out;
  JsonWriter w(out, precision);
  w.begin_object();
  for (const Key& k : kKeys) {
    if (!first.doc->contains(k.name)) continue;
    w.key(k.name);
    if (!concatenated(k.name)) {
      write_value(w, (*first.doc)[k.name], k.kind);
      continue;
    }
    w.begin_array();
    for (const Part* p : order)
      for (const Json& e : (*p->doc)[k.name]) {
        if (k.kind == FieldKind::Numbers) {
          w.value(map_number(e));
        } else {
          w.begin_array();
          for (const Json& v : e) w.value(map_number(v));
          w.end_array();
        }
      }
    w.end_array();
  }
  w.end_object();
  return out;
}

}  // namespace moro::cli
