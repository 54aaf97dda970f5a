// --link K --point X,Y,Z | --com K, shared by point-jacobian and the analysis commands.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "moro/jacobian.hpp"
#include "moro/robot.hpp"

namespace moro::cli {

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
// "tool origin" or "point [x, y, z] on link K (...)" for table headers.
std::string describe_target(const Target& t, int precision);

}  // namespace moro::cli
