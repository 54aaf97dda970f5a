#include "common.hpp"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstring>

#include "errors.hpp"
#include "moro/robot_file.hpp"
#include "table.hpp"

namespace moro::cli {

void add_common_options(CLI::App* sub, CommonOptions& o, bool with_q) {
  sub->add_option("ROBOT", o.robot_path, "robot file (YAML DH table, see docs/robot-file.md)")
      ->required();
  if (with_q)
    sub->add_option("--q", o.q,
                    "one configuration, comma-separated (rad / length; expressions such as pi/2 "
                    "allowed); without it, configurations are read from stdin, one per line");
  sub->add_option("--format", o.format, "output format: table (for people) or json (JSON Lines)")
      ->check(CLI::IsMember({"json", "table"}))
      ->capture_default_str();
  sub->add_flag("--deg", o.deg, "revolute joint values are given (and echoed) in degrees");
  sub->add_option("--precision", o.precision,
                  "significant digits of printed numbers (default: JSON round-trip, tables 6)")
      ->check(CLI::Range(1, 17));
}

Robot load(const CommonOptions& o) { return load_robot(o.robot_path); }

namespace {
inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::string token_error(const char* b, const char* e) {
  std::string t(b, static_cast<size_t>(std::min<long>(e - b, 40)));
  return "expected a number, got '" + t + "'";
}

// Numbers separated by commas and/or blanks, strictly: no empty fields.
std::string parse_plain(const char* p, const char* end, std::vector<double>& out, bool commas_only) {
  while (p < end && is_blank(*p)) ++p;
  if (p == end) return "";
  for (;;) {
    const char* start = p;
    if (p < end && *p == '+') ++p;
    double v;
    const auto res = std::from_chars(p, end, v);
    const char* stop = res.ptr;
    if (res.ec == std::errc::result_out_of_range) return "expected a finite number, got '" + std::string(start, stop) + "'";
    if (res.ec != std::errc() ) {
      const char* tok_end = start;
      while (tok_end < end && !is_blank(*tok_end) && *tok_end != ',') ++tok_end;
      return token_error(start, tok_end);
    }
    out.push_back(v);
    p = stop;
    while (p < end && is_blank(*p)) ++p;
    if (p == end) return "";
    if (*p == ',') {
      ++p;
      while (p < end && is_blank(*p)) ++p;
      if (p == end) return "expected a number after ','";
    } else if (commas_only || p == stop) {
      const char* tok_end = start;
      while (tok_end < end && !is_blank(*tok_end) && *tok_end != ',') ++tok_end;
      return token_error(start, tok_end);
    }
  }
}
}  // namespace

std::string parse_configuration(const char* begin, const char* end, int n, std::vector<double>& out) {
  out.clear();
  while (begin < end && is_blank(*begin)) ++begin;
  while (end > begin && is_blank(end[-1])) --end;
  if (begin < end && *begin == '{') {
    const auto j = nlohmann::json::parse(begin, end, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return "expected a JSON object {\"q\": [...]}, got invalid JSON";
    const auto it = j.find("q");
    if (it == j.end() || !it->is_array()) return "expected a JSON object with a \"q\" array";
    for (const auto& v : *it) {
      if (!v.is_number()) return "expected numbers in \"q\", got " + v.dump();
      out.push_back(v.get<double>());
    }
  } else if (begin < end && *begin == '[') {
    if (end[-1] != ']') return "expected a JSON array ending in ']'";
    const std::string err = parse_plain(begin + 1, end - 1, out, true);
    if (!err.empty()) return err;
  } else {
    const std::string err = parse_plain(begin, end, out, false);
    if (!err.empty()) return err;
  }
  if (static_cast<int>(out.size()) != n)
    return "expected " + std::to_string(n) + " joint values, got " + std::to_string(out.size());
  for (size_t i = 0; i < out.size(); ++i)
    if (!std::isfinite(out[i]))
      return "expected finite joint values, got " + std::string(std::isnan(out[i]) ? "NaN" : "infinity") +
             " for q" + std::to_string(i + 1);
  return "";
}

void to_radians(const Robot& robot, bool deg, Configuration& c) {
  c.q = c.given;
  if (!deg) return;
  for (int i = 1; i <= robot.dof(); ++i)
    if (robot.is_revolute(i)) c.q(i - 1) *= M_PI / 180.0;
}

void Output::flush() {
  if (mark_ == 0) return;
  if (std::fwrite(buf_.data(), 1, mark_, stdout) != mark_ || std::fflush(stdout) != 0)
    throw std::runtime_error(std::string("cannot write to standard output: ") + std::strerror(errno));
  buf_.erase(0, mark_);
  mark_ = 0;
}

void for_each_configuration(const CommonOptions& o, const Robot& robot, Output& out,
                            const std::function<void(const Configuration&)>& fn) {
  const int n = robot.dof();
  Configuration c;
  auto run = [&]() {
    to_radians(robot, o.deg, c);
    try {
      fn(c);
    } catch (...) {
      out.rollback();
      out.flush();
      throw;
    }
    out.commit();
  };
  if (!o.q.empty()) {
    std::vector<double> values;
    try {
      values = parse_number_list(o.q, "--q");
    } catch (const UsageError& e) {
      throw ConfigError(e.what());
    }
    if (static_cast<int>(values.size()) != n)
      throw ConfigError("--q: expected " + std::to_string(n) + " joint values for " +
                        o.robot_path + ", got " + std::to_string(values.size()));
    c.given = Eigen::Map<const Eigen::VectorXd>(values.data(), n);
    run();
    out.flush();
    return;
  }
  if (isatty(STDIN_FILENO))
    throw UsageError(
        "no configuration given: pass --q=Q, or pipe configurations on stdin, one per line (e.g. "
        "printf '0 0 0 0 0 0\\n' | moro-cli jacobian ROBOT)");
  char* line = nullptr;
  size_t cap = 0;
  ssize_t len;
  long lineno = 0;
  std::vector<double> values;
  c.given.resize(n);
  struct Free {
    char** p;
    ~Free() { std::free(*p); }
  } guard{&line};
  while ((len = getline(&line, &cap, stdin)) >= 0) {
    ++lineno;
    const char* b = line;
    const char* e = line + len;
    while (b < e && is_blank(*b)) ++b;
    if (b == e) continue;
    if (len > (1 << 20)) {
      out.flush();
      throw ConfigError("stdin:" + std::to_string(lineno) + ": expected a configuration, got a line of " +
                        std::to_string(len) + " bytes");
    }
    const std::string err = parse_configuration(b, e, n, values);
    if (!err.empty()) {
      out.flush();
      throw ConfigError("stdin:" + std::to_string(lineno) + ": " + err);
    }
    c.line = lineno;
    c.given = Eigen::Map<const Eigen::VectorXd>(values.data(), n);
    run();
  }
  if (std::ferror(stdin)) {
    out.flush();
    throw ConfigError("stdin: read error: " + std::string(std::strerror(errno)));
  }
  out.flush();
}

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const size_t b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    item = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    if (item.empty())
      throw UsageError(option + ": expected comma-separated numbers, got an empty value in '" + text + "'");
    try {
      out.push_back(evaluate_expression(item));
    } catch (const std::invalid_argument& ex) {
      throw UsageError(option + ": " + ex.what());
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void add_target_options(CLI::App* sub, TargetOptions& t) {
  auto* link = sub->add_option("--link", t.link, "link K (1..n) the point is fixed to");
  auto* point = sub->add_option("--point", t.point, "the point's coordinates X,Y,Z in frame {K}");
  auto* com = sub->add_option("--com", t.com, "the centre of mass of link K (its `com` in the file)");
  link->needs(point);
  point->needs(link);
  com->excludes(link);
  com->excludes(point);
}

Target resolve_target(const Robot& robot, const TargetOptions& t, bool required) {
  const int n = robot.dof();
  auto check = [&](int k, const char* opt) {
    if (k < 1 || k > n)
      throw UsageError(std::string(opt) + ": expected a link in 1.." + std::to_string(n) + ", got " +
                       std::to_string(k));
  };
  if (t.com != 0 || (!t.point.empty() || t.link != 0)) {
    if (!t.point.empty() || t.link != 0) {
      check(t.link, "--link");
      const auto p = parse_number_list(t.point, "--point");
      if (p.size() != 3)
        throw UsageError("--point: expected 3 coordinates X,Y,Z, got " + std::to_string(p.size()));
      return Target::on_link(t.link, Eigen::Vector3d(p[0], p[1], p[2]));
    }
    check(t.com, "--com");
    try {
      return Target::com_of(robot, t.com);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--com: ") + e.what());
    }
  }
  if (required) throw UsageError("expected --link=K --point=X,Y,Z or --com=K, got neither");
  return Target::tool();
}

std::string describe_target(const Target& t, int precision) {
  if (t.is_tool) return "tool origin";
  return "point " + format_vector(t.point, precision) + " on link " + std::to_string(t.link) +
         " (coordinates in frame {" + std::to_string(t.link) + "})";
}

std::string table_header(const Robot& robot, const CommonOptions& o, const Configuration& c) {
  std::string h = "robot: " + (robot.name().empty() ? o.robot_path : robot.name()) + " (" +
                  std::to_string(robot.dof()) + " joints)   q = " +
                  format_vector(c.given, o.precision) + (o.deg ? " (deg)" : "");
  if (c.line) h += "   [stdin line " + std::to_string(c.line) + "]";
  return h + "\n";
}

}  // namespace moro::cli
