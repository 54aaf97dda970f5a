#include "common.hpp"

#include <poll.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>

#include "errors.hpp"
#include "moro/robot_file.hpp"
#include "table.hpp"

namespace moro::cli {

namespace {
// Validators whose messages read "--option: expected ..., got '...'" (CLI11 adds the name).
CLI::Validator integer_in(int lo, int hi, const std::string& what, const std::string& name) {
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        int v = 0;
        const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
        if (res.ec != std::errc() || res.ptr != s.data() + s.size() || v < lo || v > hi)
          return "expected " + what + ", got '" + s.substr(0, 40) + "'";
        return "";
      },
      name);
}
}  // namespace

void add_common_options(CLI::App* sub, CommonOptions& o, bool with_q) {
  sub->add_option("ROBOT", o.robot_path, "robot file (YAML DH table, see docs/robot-file.md)")
      ->required();
  if (with_q)
    sub->add_option("--q", o.q,
                    "one configuration, comma-separated (rad / length; expressions such as pi/2 "
                    "allowed); without it, configurations are read from stdin, one per line");
  sub->add_option("--format", o.format, "output format: table (for people) or json (JSON Lines)")
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            return s == "json" || s == "table"
                       ? ""
                       : "expected json or table, got '" + s.substr(0, 40) + "'";
          },
          "json|table"))
      ->capture_default_str();
  sub->add_flag("--deg", o.deg, "revolute joint values are given (and echoed) in degrees");
  sub->add_option(
         "--precision", o.precision,
         "significant digits of printed numbers, 1..17 (default: JSON round-trip, tables 6)")
      ->check(integer_in(1, 17, "an integer from 1 to 17", "1..17"));
}

Robot load(const CommonOptions& o) {
  return load_robot(o.robot_path);
}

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

// One decimal number at p ('+' allowed before a digit or '.'); advances p past it. Underflow
// (1e-400) gives what strtod gives (0 or a subnormal), like --q; overflow is an error.
std::string number_at(const char*& p, const char* end, double& v) {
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
    return p == end || *p == ',' ? "expected a number, got an empty field"
                                 : "expected a number, got '" + token_at(p, end) + "'";
  }
  if (res.ptr < end && !is_blank(*res.ptr) && *res.ptr != ',')
    return "expected a number, got '" + token_at(p, end) + "'";
  p = res.ptr;
  return "";
}

// Numbers separated by commas and/or blanks (commas only inside a JSON array), strictly: no
// empty fields.
std::string parse_plain(const char* p, const char* end, std::vector<double>& out,
                        bool commas_only) {
  while (p < end && is_blank(*p)) ++p;
  if (p == end) return "";
  for (;;) {
    double v;
    const std::string err = number_at(p, end, v);
    if (!err.empty()) return err;
    out.push_back(v);
    while (p < end && is_blank(*p)) ++p;
    if (p == end) return "";
    if (*p == ',') {
      ++p;
      while (p < end && is_blank(*p)) ++p;
      if (p == end) return "expected a number after the last ','";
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
}  // namespace

std::string parse_configuration(const char* begin, const char* end, int n,
                                std::vector<double>& out) {
  out.clear();
  while (begin < end && is_blank(*begin)) ++begin;
  while (end > begin && is_blank(end[-1])) --end;
  if (begin < end && *begin == '{') {
    nlohmann::json j;
    int q_keys = 0;  // nlohmann keeps the last of duplicate keys; a second "q" is ambiguous
    const nlohmann::json::parser_callback_t count_q =
        [&q_keys](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
          if (depth == 1 && event == nlohmann::json::parse_event_t::key && parsed == "q") ++q_keys;
          return true;
        };
    try {
      j = nlohmann::json::parse(begin, end, count_q);
    } catch (const nlohmann::json::exception& e) {
      return "expected a JSON object {\"q\": [...]}, got invalid JSON (" + json_reason(e.what()) +
             ")";
    }
    if (q_keys > 1) return "expected one \"q\" in the JSON object, got " + std::to_string(q_keys);
    const auto it = j.find("q");
    if (it == j.end() || !it->is_array())
      return "expected a JSON object with a \"q\" array, got " +
             std::string(it == j.end() ? "no \"q\"" : "\"q\": " + it->dump().substr(0, 40));
    for (const auto& v : *it) {
      if (!v.is_number()) return "expected numbers in \"q\", got " + v.dump().substr(0, 40);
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
      return "expected finite joint values, got " +
             std::string(std::isnan(out[i]) ? "NaN" : "infinity") + " for q" +
             std::to_string(i + 1);
  return "";
}

Eigen::VectorXd joint_unit(const Robot& robot, bool deg) {
  Eigen::VectorXd unit = Eigen::VectorXd::Ones(robot.dof());
  if (deg)
    for (int i = 1; i <= robot.dof(); ++i)
      if (robot.is_revolute(i)) unit(i - 1) = M_PI / 180.0;
  return unit;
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
    throw std::runtime_error(std::string("cannot write to standard output: ") +
                             std::strerror(errno));
  buf_.erase(0, mark_);
  mark_ = 0;
}

namespace {
// Longest stdin line taken as a configuration; a longer one is an error as soon as it is seen.
constexpr size_t kMaxLine = 1 << 20;

// Lines of a file descriptor, read in large blocks; each read returns what is available, so a
// producer writing one line at a time is served at once. `idle` runs before a read that would
// wait (the results so far go out then, so the tool works as a filter in a live pipeline).
class LineReader {
 public:
  LineReader(int fd, std::function<void()> idle) : fd_(fd), idle_(std::move(idle)), buf_(1 << 16) {}

  // The next line [b, e) without its '\n'; false at end of input. `too_long` when the line
  // exceeds kMaxLine (its rest is not read).
  bool next(const char*& b, const char*& e, bool& too_long) {
    too_long = false;
    for (;;) {
      const char* data = buf_.data();
      if (const void* nl = std::memchr(data + pos_, '\n', end_ - pos_)) {
        b = data + pos_;
        e = static_cast<const char*>(nl);
        pos_ = static_cast<size_t>(e - data) + 1;
        return true;
      }
      if (eof_) {
        if (pos_ == end_) return false;
        b = data + pos_;
        e = data + end_;
        pos_ = end_;
        return true;
      }
      if (pos_ > 0) {
        std::memmove(buf_.data(), data + pos_, end_ - pos_);
        end_ -= pos_;
        pos_ = 0;
      }
      if (end_ > kMaxLine) {
        too_long = true;
        return true;
      }
      if (end_ == buf_.size()) buf_.resize(buf_.size() * 2);
      pollfd ready{fd_, POLLIN, 0};
      if (::poll(&ready, 1, 0) == 0) idle_();
      const ssize_t got = ::read(fd_, buf_.data() + end_, buf_.size() - end_);
      if (got < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error("stdin: read error: " + std::string(std::strerror(errno)));
      }
      if (got == 0) eof_ = true;
      end_ += static_cast<size_t>(got);
    }
  }

 private:
  int fd_;
  std::function<void()> idle_;
  std::vector<char> buf_;
  size_t pos_ = 0, end_ = 0;
  bool eof_ = false;
};
}  // namespace

void for_each_configuration(const CommonOptions& o, const Robot& robot, Output& out,
                            const std::function<void(const Configuration&)>& fn) {
  const int n = robot.dof();
  Configuration c;
  auto run = [&]() {
    for (Eigen::Index i = 0; i < c.given.size(); ++i)
      if (std::abs(c.given(i)) > 1e100) {  // as the robot's lengths: keeps every result finite
        out.flush();
        throw ConfigError((c.line ? "stdin:" + std::to_string(c.line) : std::string("--q")) +
                          ": expected joint values of magnitude <= 1e100, got q" +
                          std::to_string(i + 1) + " = " + std::to_string(c.given(i)));
      }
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
    // CLI11 lets "--q --format=json" take the next option as the value.
    if (o.q.rfind("--", 0) == 0)
      throw UsageError("--q: expected joint values, got the option '" + o.q.substr(0, 40) + "'");
    std::vector<double> values;
    try {
      values = parse_number_list(o.q, "--q");
    } catch (const UsageError& e) {
      throw ConfigError(e.what());
    }
    if (static_cast<int>(values.size()) != n)
      throw ConfigError("--q: expected " + std::to_string(n) + " joint values for " + o.robot_path +
                        ", got " + std::to_string(values.size()));
    c.given = Eigen::Map<const Eigen::VectorXd>(values.data(), n);
    run();
    out.flush();
    return;
  }
  if (isatty(STDIN_FILENO))
    throw UsageError(
        "no configuration given: pass --q=Q, or pipe configurations on stdin, one per line (e.g. "
        "printf '0 0 0 0 0 0\\n' | moro-cli jacobian ROBOT)");
  LineReader reader(STDIN_FILENO, [&out] { out.flush(); });
  const char* b;
  const char* e;
  bool too_long;
  long lineno = 0;
  std::vector<double> values;
  c.given.resize(n);
  try {
    while (reader.next(b, e, too_long)) {
      ++lineno;
      if (too_long)
        throw ConfigError("stdin:" + std::to_string(lineno) +
                          ": expected a configuration, got a line longer than " +
                          std::to_string(kMaxLine) + " bytes");
      while (b < e && is_blank(*b)) ++b;
      if (b == e) continue;
      const std::string err = parse_configuration(b, e, n, values);
      if (!err.empty()) throw ConfigError("stdin:" + std::to_string(lineno) + ": " + err);
      c.line = lineno;
      c.given = Eigen::Map<const Eigen::VectorXd>(values.data(), n);
      run();
    }
  } catch (...) {
    out.flush();  // the complete records before the bad line
    throw;
  }
  out.flush();
}

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const size_t b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    item = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    if (item.empty())
      throw UsageError(option + ": expected comma-separated numbers, got an empty value in '" +
                       text + "'");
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
  // The range 1..n is checked once the robot is loaded.
  const CLI::Validator link = integer_in(-(1 << 30), 1 << 30, "a link number K (an integer)", "K");
  t.link_option =
      sub->add_option("--link", t.link, "link K (1..n) the point is fixed to")->check(link);
  auto* point = sub->add_option("--point", t.point, "the point's coordinates X,Y,Z in frame {K}");
  t.com_option =
      sub->add_option("--com", t.com, "the centre of mass of link K (its `com` in the file)")
          ->check(link);
  t.link_option->needs(point);
  point->needs(t.link_option);
  t.com_option->excludes(t.link_option);
  t.com_option->excludes(point);
}

Target resolve_target(const Robot& robot, const TargetOptions& t, bool required) {
  const int n = robot.dof();
  auto check = [&](int k, const char* opt) {
    if (k < 1 || k > n)
      throw UsageError(std::string(opt) + ": expected a link in 1.." + std::to_string(n) + " (" +
                       std::to_string(n) + " joints), got " + std::to_string(k));
  };
  const bool has_com = t.com_option ? t.com_option->count() > 0 : t.com != 0;
  const bool has_point =
      !t.point.empty() || (t.link_option ? t.link_option->count() > 0 : t.link != 0);
  if (has_point) {
    check(t.link, "--link");
    const auto p = parse_number_list(t.point, "--point");
    if (p.size() != 3)
      throw UsageError("--point: expected 3 coordinates X,Y,Z, got " + std::to_string(p.size()));
    return Target::on_link(t.link, Eigen::Vector3d(p[0], p[1], p[2]));
  }
  if (has_com) {
    check(t.com, "--com");
    if (!robot.joint(t.com).com)
      throw UsageError("--com: expected a centre of mass ('com') for link " +
                       std::to_string(t.com) + " in the robot file, got none");
    return Target::com_of(robot, t.com);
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
                  std::to_string(robot.dof()) +
                  " joints)   q = " + format_vector(c.given, o.precision) + (o.deg ? " (deg)" : "");
  if (c.line) h += "   [stdin line " + std::to_string(c.line) + "]";
  return h + "\n";
}

}  // namespace moro::cli
