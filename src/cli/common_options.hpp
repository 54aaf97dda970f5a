// The options every subcommand takes (ROBOT, --q, --format, --deg, --precision, --strict-limits)
// and the subcommand registry.
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "moro/robot.hpp"
#include "robot_source.hpp"

namespace moro::cli {

enum class Format { Table, Json, Csv };

struct CommonOptions {
  std::string robot_path;
  std::string q;  // empty: read configurations from stdin
  std::string format = "table";
  bool deg = false;
  int precision = 0;  // 0: JSON round-trip digits, table 6 significant digits
  bool strict_limits = false;
  std::string color = "auto";  // tables: auto, always or never (colour.hpp)
  std::string base_link;       // URDF only: the chain's first link (default: the root link)
  std::string tip_link;        // URDF only: the chain's last link (default: the one leaf link)
  bool summary = false;        // one summary record after the records (summary.hpp)
  bool summary_only = false;   // the summary record alone
  std::string expect;          // --expect=FILE: compare with these golden records (expect.hpp)
  double atol = 1e-9, rtol = 0;
  int threads = 1;  // --threads: workers of a stdin stream (stream.hpp); 0: all cores

  // The stream's worker count: --threads, or all cores for 0 (parallel.hpp default_threads).
  int stream_threads() const;

  Format fmt() const {
    return format == "json" ? Format::Json : format == "csv" ? Format::Csv : Format::Table;
  }
};

// Adds ROBOT, --q, -f/--format, --deg, --precision, --strict-limits, --color, --base-link,
// --tip-link, and with --q the options of a stream: --summary, --summary-only, --expect, --atol,
// --rtol, --threads.
void add_common_options(CLI::App* sub, CommonOptions& o, bool with_q = true);

// Adds --base-link and --tip-link (for URDF robot files) alone, for subcommands without the rest.
void add_link_options(CLI::App* sub, CommonOptions& o);

// CLI11 validator: an integer in lo..hi, message "expected `what`, got '...'".
CLI::Validator integer_in(int lo, int hi, const std::string& what, const std::string& name);
// CLI11 validator of a seed: an unsigned 64-bit integer (0 .. 2^64-1), nothing else.
CLI::Validator seed_validator();

// A subcommand: its CLI11 node and what runs when it was chosen.
struct Command {
  CLI::App* app;
  std::function<void()> run;
};
using Registry = std::vector<Command>;

// Radians (or length units) per unit of a user-given joint value or rate: pi/180 for revolute
// joints with --deg, else 1 (n values). Multiply to get rad(/s); divide to echo in deg(/s).
Eigen::VectorXd joint_unit(const Robot& robot, bool deg);

}  // namespace moro::cli
