#include "moro/frames.hpp"

#include <stdexcept>

namespace moro {

JacobianFrame parse_frame(const std::string& text) {
  if (text == "world") return JacobianFrame::World;
  if (text == "local") return JacobianFrame::Local;
  if (text == "spatial") return JacobianFrame::Spatial;
  throw std::invalid_argument("expected world, local or spatial, got '" + text.substr(0, 40) + "'");
}

const char* frame_name(JacobianFrame frame) {
  switch (frame) {
    case JacobianFrame::Local:
      return "local";
    case JacobianFrame::Spatial:
      return "spatial";
    case JacobianFrame::World:
      break;
  }
  return "world";
}

Eigen::Matrix3d target_rotation(const Frames& frames, const Target& target) {
  return target.is_tool ? frames.T_tool().R : frames.T_wi(target.link).R;
}

void change_frame(JacobianFrame frame, const Eigen::Matrix3d& R, const Eigen::Vector3d& p,
                  Jacobian& J) {
  switch (frame) {
    case JacobianFrame::World:
      return;
    case JacobianFrame::Local: {
      // Column by column with fixed-size temporaries: a 3 x n product would allocate per call.
      const Eigen::Matrix3d Rt = R.transpose();
      for (Eigen::Index c = 0; c < J.cols(); ++c) {
        const Eigen::Vector3d v = J.col(c).head<3>(), w = J.col(c).tail<3>();
        J.col(c).head<3>().noalias() = Rt * v;
        J.col(c).tail<3>().noalias() = Rt * w;
      }
      return;
    }
    case JacobianFrame::Spatial:
      // The velocity of the body point passing through the world origin: v - w x (p - 0).
      for (Eigen::Index c = 0; c < J.cols(); ++c) {
        const Eigen::Vector3d w = J.col(c).tail<3>();
        J.col(c).head<3>() += p.cross(w);
      }
      return;
  }
}

void jacobian(const Robot& robot, const Frames& frames, const Target& target, JacobianFrame frame,
              Jacobian& J) {
  jacobian(robot, frames, target, J);
  if (frame != JacobianFrame::World)
    change_frame(frame, target_rotation(frames, target), target_position(frames, target), J);
}

}  // namespace moro
