// --link K --point X,Y,Z | --com K, shared by point-jacobian and the analysis commands.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "moro/frames.hpp"
#include "moro/jacobian.hpp"
#include "moro/robot.hpp"

namespace moro::cli {

struct TargetOptions {
  int link = 0;
  std::string point;
  int com = 0;
  std::string frame = "world";  // --frame
  // Set by add_target_options: tell "--com=0" from no --com.
  CLI::Option* link_option = nullptr;
  CLI::Option* com_option = nullptr;
  bool is_com() const { return com_option ? com_option->count() > 0 : com != 0; }
};
// --link/--point, --com and --frame.
void add_target_options(CLI::App* sub, TargetOptions& t);
// --frame=world|local|spatial alone (jacobian, whose target is always the tool).
void add_frame_option(CLI::App* sub, TargetOptions& t);
// The frame --frame names. Throws UsageError "--frame: expected world, local or spatial, ...".
JacobianFrame resolve_frame(const TargetOptions& t);
// How a Jacobian in `frame` is expressed, for table headers: "frame world: world axes", "frame
// local: tool axes" (axes of frame {K} for a point), "frame spatial: world axes, v of the body
// point at the world origin".
std::string describe_frame(JacobianFrame frame, const Target& t);
// The target the options name (the tool when none given, unless `required`). Throws UsageError.
Target resolve_target(const Robot& robot, const TargetOptions& t, bool required);
// "tool origin" or "point [x, y, z] on link K (...)" for table headers.
std::string describe_target(const Target& t, int precision);

}  // namespace moro::cli
