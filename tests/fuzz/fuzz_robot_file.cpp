// libFuzzer target: robot-file text either loads into a valid Robot or is rejected with a one-line
// RobotFileError naming the source. Any other exception, crash or sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "moro/robot_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const moro::Robot robot = moro::parse_robot(text, "fuzz.yaml");
    const moro::Frames f = moro::forward(robot, Eigen::VectorXd::Zero(robot.dof()));
    if (!moro::jacobian(robot, f).allFinite() || !f.T_tool().matrix().allFinite()) std::abort();
  } catch (const moro::RobotFileError& e) {
    const std::string what = e.what();
    if (what.rfind("fuzz.yaml", 0) != 0 || what.find('\n') != std::string::npos) std::abort();
  }
  return 0;
}
