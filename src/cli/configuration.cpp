#include "configuration.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "errors.hpp"
#include "json_writer.hpp"
#include "moro/robot_file.hpp"

namespace moro::cli {

namespace {
inline bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

// The token starting at b, up to a blank, a comma or e, quoted in messages (at most 40 chars).
std::string token_at(const char* b, const char* e) {
  const char* t = b;
  while (t < e && !is_blank(*t) && *t != ',') ++t;
  return std::string(b, static_cast<size_t>(std::min<long>(t - b, 40)));
}

std::string where(const Grammar& g, size_t index) {
  return g.item ? std::string(" for ") + g.item + std::to_string(index + 1)
                : " at position " + std::to_string(index + 1);
}

std::string not_finite(const Grammar& g, const std::string& token, double v, size_t index) {
  return "expected finite values, got '" + token + "' (" + (std::isnan(v) ? "NaN" : "infinity") +
         ")" + where(g, index);
}

// One plain decimal number at p ('+' allowed before a digit or '.'); advances p past it.
// Underflow (1e-400) gives what strtod gives (0 or a subnormal); overflow is an error.
// `fallback` is set when the field is not a plain number (an expression may still read it).
std::string number_at(const char*& p, const char* end, double& v, bool& fallback) {
  fallback = false;
  const char* first = p;
  if (end - first > 1 && *first == '+' &&
      (std::isdigit(static_cast<unsigned char>(first[1])) || first[1] == '.'))
    ++first;
  const auto res = std::from_chars(first, end, v);
  if (res.ec == std::errc::result_out_of_range) {
    const std::string digits(first, res.ptr);
    v = std::strtod(digits.c_str(), nullptr);
    if (!std::isfinite(v)) return "expected a finite number, got '" + token_at(p, end) + "'";
  } else if (res.ec != std::errc()) {
    fallback = p < end && *p != ',';
    return p == end || *p == ',' ? "expected a number, got an empty field"
                                 : "expected a number, got '" + token_at(p, end) + "'";
  }
  if (res.ptr < end && !is_blank(*res.ptr) && *res.ptr != ',') {
    fallback = true;
    return "expected a number, got '" + token_at(p, end) + "'";
  }
  p = res.ptr;
  return "";
}

// fields (see the grammar); commas only inside a JSON array.
std::string parse_fields(const char* p, const char* end, const Grammar& g, std::vector<double>& out,
                         bool commas_only) {
  while (p < end && is_blank(*p)) ++p;
  if (p == end) return "";
  for (;;) {
    double v;
    const char* start = p;
    bool fallback;
    std::string err = number_at(p, end, v, fallback);
    if (!err.empty()) {
      if (!(fallback && g.expressions)) return err;
      const char* comma = start;
      while (comma < end && *comma != ',') ++comma;
      const char* last = comma;
      while (last > start && is_blank(last[-1])) --last;
      try {
        const size_t i = out.size();
        const bool deg = g.degree_fields && i < g.degree_fields->size() && (*g.degree_fields)[i];
        v = evaluate_expression(std::string(start, last),
                                deg ? ExpressionUnits::Degrees : ExpressionUnits::Plain, "--deg");
      } catch (const std::invalid_argument& e) {
        return e.what();
      }
      p = comma;
    }
    if (!std::isfinite(v)) return not_finite(g, token_at(start, end), v, out.size());
    out.push_back(v);
    while (p < end && is_blank(*p)) ++p;
    if (p == end) return "";
    if (*p == ',') {
      ++p;
      while (p < end && is_blank(*p)) ++p;
      if (p == end) return "expected a number after the last ',', got an empty field";
    } else if (commas_only) {
      return "expected ',' between the numbers of a JSON array, got '" + token_at(p, end) + "'";
    }
  }
}

// nlohmann's message without its "[json.exception...] parse error at line 1, column N: " prefix.
std::string json_reason(const std::string& what) {
  std::string r = what.substr(what.find("] ") == std::string::npos ? 0 : what.find("] ") + 2);
  const size_t col = r.find("column ");
  if (col != std::string::npos && r.find(": ", col) != std::string::npos)
    r = r.substr(r.find(": ", col) + 2);
  return r;
}

// The array under `key` of a JSON object line into out; "" or what is wrong.
std::string json_numbers(const nlohmann::json& j, const char* key, std::vector<double>& out) {
  const auto it = j.find(key);
  if (!it->is_array())
    return std::string("expected a \"") + key + "\" array, got \"" + key +
           "\": " + it->dump().substr(0, 40);
  for (const auto& v : *it) {
    if (!v.is_number())
      return std::string("expected numbers in \"") + key + "\", got " + v.dump().substr(0, 40);
    out.push_back(v.get<double>());
  }
  return "";
}

std::string parse_object(const char* begin, const char* end, const Grammar& g, ParsedLine& out) {
  nlohmann::json j;
  int q_keys = 0, qd_keys = 0, v_keys = 0;  // nlohmann keeps the last of duplicate keys
  const nlohmann::json::parser_callback_t count =
      [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        if (depth == 1 && event == nlohmann::json::parse_event_t::key) {
          if (parsed == "q") ++q_keys;
          if (g.qd && parsed == "qd") ++qd_keys;
          if (g.v && parsed == "v") ++v_keys;
        }
        return true;
      };
  try {
    j = nlohmann::json::parse(begin, end, count);
  } catch (const nlohmann::json::exception& e) {
    return "expected a JSON object {\"q\": [...]}, got invalid JSON (" + json_reason(e.what()) +
           ")";
  }
  if (q_keys > 1) return "expected one \"q\" in the JSON object, got " + std::to_string(q_keys);
  if (qd_keys > 1) return "expected one \"qd\" in the JSON object, got " + std::to_string(qd_keys);
  if (v_keys > 1) return "expected one \"v\" in the JSON object, got " + std::to_string(v_keys);
  const auto it = j.find("q");
  if (it == j.end() || !it->is_array())
    return "expected a JSON object with a \"q\" array, got " +
           std::string(it == j.end() ? "no \"q\"" : "\"q\": " + it->dump().substr(0, 40));
  std::string err = json_numbers(j, "q", out.q);
  if (err.empty() && qd_keys) err = json_numbers(j, "qd", out.qd.emplace());
  if (err.empty() && v_keys) err = json_numbers(j, "v", out.v.emplace());
  return err;
}
}  // namespace

std::string parse_line(const char* begin, const char* end, const Grammar& g, ParsedLine& out) {
  out.q.clear();
  out.qd.reset();
  out.v.reset();
  out.object = false;
  while (begin < end && is_blank(*begin)) ++begin;
  while (end > begin && is_blank(end[-1])) --end;
  if (begin < end && *begin == '{') {
    out.object = true;
    return parse_object(begin, end, g, out);
  }
  if (begin < end && *begin == '[') {
    if (end[-1] != ']') return "expected a JSON array ending in ']'";
    return parse_fields(begin + 1, end - 1, g, out.q, true);
  }
  return parse_fields(begin, end, g, out.q, false);
}

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  Grammar g;
  g.expressions = true;
  g.item = nullptr;
  ParsedLine parsed;
  const char* b = text.data();
  const char* e = b + text.size();
  std::string err = parse_fields(b, e, g, parsed.q, false);
  if (err.empty() && parsed.q.empty()) err = "expected a number, got an empty value";
  if (!err.empty()) throw UsageError(option + ": " + err);
  return parsed.q;
}

void check_magnitudes(const std::vector<double>& values, const std::string& option) {
  for (size_t i = 0; i < values.size(); ++i)
    if (std::abs(values[i]) > 1e100)
      throw UsageError(option + ": expected values of magnitude <= 1e100, got " +
                       number_text(values[i]) + " at position " + std::to_string(i + 1));
}

std::string number_text(double v) {
  std::string s;
  append_number(s, v, 0);
  return s;
}

}  // namespace moro::cli
