// What every subcommand shares: global options, the robot, configurations from --q or stdin,
// whole-record output buffering, and the point/link target options.
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "moro/jacobian.hpp"
#include "moro/robot.hpp"

namespace moro::cli {

enum class Format { Table, Json };

struct CommonOptions {
  std::string robot_path;
  std::string q;  // empty: read configurations from stdin
  std::string format = "table";
  bool deg = false;
  int precision = 0;  // 0: JSON round-trip digits, table 6 significant digits

  Format fmt() const { return format == "json" ? Format::Json : Format::Table; }
};

// Adds ROBOT, --q, --format, --deg, --precision to a subcommand.
void add_common_options(CLI::App* sub, CommonOptions& o, bool with_q = true);

// A subcommand: its CLI11 node and what runs when it was chosen.
struct Command {
  CLI::App* app;
  std::function<void()> run;
};
using Registry = std::vector<Command>;

// One configuration: as given (echoed in output) and in radians / length units.
struct Configuration {
  Eigen::VectorXd given;
  Eigen::VectorXd q;
  long line = 0;  // stdin line number, 0 for --q
};

// Parses a list of joint values for `robot` (numbers separated by commas or blanks, or a JSON
// array / {"q": [...]}); returns an empty string on success, else what is wrong.
std::string parse_configuration(const char* begin, const char* end, int n,
                                std::vector<double>& out);

// Radians (or length units) per unit of a user-given joint value or rate: pi/180 for revolute
// joints with --deg, else 1 (n values). Multiply to get rad(/s); divide to echo in deg(/s).
Eigen::VectorXd joint_unit(const Robot& robot, bool deg);

// Converts given values to radians (revolute joints) when `deg`; checks finiteness.
void to_radians(const Robot& robot, bool deg, Configuration& c);

// Complete records are written to stdout in large chunks; a failing record leaves nothing.
// flush() throws std::runtime_error when stdout cannot be written.
class Output {
 public:
  Output() { buf_.reserve(1 << 17); }
  std::string& buffer() { return buf_; }
  void commit() {
    mark_ = buf_.size();
    if (buf_.size() >= (1 << 16)) flush();
  }
  void rollback() { buf_.resize(mark_); }
  void flush();

 private:
  std::string buf_;
  size_t mark_ = 0;
};

// Runs fn for each configuration of --q or stdin, in order, committing each record it appends.
// A bad configuration flushes the records before it and throws ConfigError naming its line.
void for_each_configuration(const CommonOptions& o, const Robot& robot, Output& out,
                            const std::function<void(const Configuration&)>& fn);

// Loads the robot file (throws RobotFileError).
Robot load(const CommonOptions& o);

// --link K --point X,Y,Z | --com K, shared by point-jacobian and the analysis commands.
struct TargetOptions {
  int link = 0;
  std::string point;
  int com = 0;
  // Set by add_target_options: tell "--com=0" from no --com.
  CLI::Option* link_option = nullptr;
  CLI::Option* com_option = nullptr;
  bool is_com() const { return com_option ? com_option->count() > 0 : com != 0; }
};
void add_target_options(CLI::App* sub, TargetOptions& t);
// The target the options name (the tool when none given, unless `required`). Throws UsageError.
Target resolve_target(const Robot& robot, const TargetOptions& t, bool required);
// "tool" or "link K point [x, y, z]" for table headers; JSON writers write the fields.
std::string describe_target(const Target& t, int precision);

// Parses "X,Y,Z"-style lists of expressions for an option; throws UsageError naming `option`.
std::vector<double> parse_number_list(const std::string& text, const std::string& option);

// Header line of table output: robot name and configuration.
std::string table_header(const Robot& robot, const CommonOptions& o, const Configuration& c);

}  // namespace moro::cli
