#include "common_options.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "colour.hpp"
#include "expect.hpp"
#include "moro/parallel.hpp"

namespace moro::cli {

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

void add_common_options(CLI::App* sub, CommonOptions& o, bool with_q) {
  sub->add_option("ROBOT", o.robot_path,
                  "robot file: a YAML DH table (docs/robot-file.md) or a URDF")
      ->required();
  if (with_q)
    sub->add_option("--q", o.q,
                    "one configuration, comma-separated (rad / length; expressions such as pi/2 "
                    "allowed); without it, configurations are read from stdin, one per line");
  sub->add_option("-f,--format", o.format,
                  "output format: table (for people), json (JSON Lines) or csv (a header, then "
                  "one row per configuration)")
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            return s == "json" || s == "table" || s == "csv"
                       ? ""
                       : "expected json, table or csv, got '" + s.substr(0, 40) + "'";
          },
          "json|table|csv"))
      ->capture_default_str();
  sub->add_flag("--deg", o.deg, "revolute joint values are given (and echoed) in degrees");
  sub->add_option(
         "--precision", o.precision,
         "significant digits of printed numbers, 1..17 (default: JSON round-trip, tables 6)")
      ->check(integer_in(1, 17, "an integer from 1 to 17", "1..17"));
  sub->add_flag("--strict-limits", o.strict_limits,
                "a configuration outside the robot's joint limits is an error (exit 4) instead "
                "of a note");
  sub->add_option("--color", o.color,
                  "colour in tables: auto (on a terminal, unless NO_COLOR is set), always or "
                  "never")
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            return s == "auto" || s == "always" || s == "never"
                       ? ""
                       : "expected auto, always or never, got '" + s.substr(0, 40) + "'";
          },
          "auto|always|never"))
      ->each([](const std::string& mode) { colour::set_mode(mode); })
      ->capture_default_str();
  add_link_options(sub, o);
  if (!with_q) return;
  sub->add_flag("--summary", o.summary,
                "after the records, one summary record: count, and min/max (with their stdin "
                "lines) and mean of every top-level number, count of true of every boolean");
  sub->add_flag("--summary-only", o.summary_only,
                "the --summary record alone, without the records");
  sub->add_option("--expect", o.expect,
                  "golden JSON Lines FILE this command printed earlier (with the same options): "
                  "recompute its records' q and report the differences (exit 1); stdin is not "
                  "read");
  add_tolerance_options(sub, o.atol, o.rtol);
  sub->add_option("--threads", o.threads,
                  "threads computing a stream of configurations, 0 for all cores (default 1); "
                  "the output does not depend on it")
      ->check(integer_in(0, 1024, "an integer from 0 to 1024", "0..1024"));
}

int CommonOptions::stream_threads() const {
  return threads > 0 ? threads : default_threads();
}

void add_link_options(CLI::App* sub, CommonOptions& o) {
  sub->add_option("--base-link", o.base_link,
                  "URDF only: the link the chain starts at, whose frame is the world frame "
                  "(default: the root link)");
  sub->add_option("--tip-link", o.tip_link,
                  "URDF only: the link the chain ends at, whose frame is the tool frame "
                  "(default: the one leaf link)");
}

Eigen::VectorXd joint_unit(const Robot& robot, bool deg) {
  Eigen::VectorXd unit = Eigen::VectorXd::Ones(robot.dof());
  if (deg)
    for (int i = 1; i <= robot.dof(); ++i)
      if (robot.is_revolute(i)) unit(i - 1) = M_PI / 180.0;
  return unit;
}

CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& v) {
        std::uint64_t seed = 0;
        const auto res = std::from_chars(v.data(), v.data() + v.size(), seed);
        return res.ec == std::errc() && res.ptr == v.data() + v.size()
                   ? std::string()
                   : "expected an integer in 0..18446744073709551615, got '" + v.substr(0, 40) +
                         "'";
      },
      "UINT");
}

}  // namespace moro::cli
