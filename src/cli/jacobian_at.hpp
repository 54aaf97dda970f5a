// The Jacobian of a target at q, the workspace of a record: computed the same way by every
// Jacobian command (jacobian, point-jacobian, and through TaskJacobian the task commands), so a
// Jacobian frame option (--frame) applies here, once.
#pragma once

#include <Eigen/Core>

#include "moro/analysis.hpp"
#include "moro/frames.hpp"
#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "moro/robot.hpp"

namespace moro::cli {

struct JacobianAt {
  Frames f;
  Jacobian J;  // in `frame`
  JacobianFrame frame = JacobianFrame::World;
  explicit JacobianAt(const Robot& robot, JacobianFrame fr = JacobianFrame::World)
      : f(robot.dof()), J(6, robot.dof()), frame(fr) {}
  void compute(const Robot& robot, const Target& t, const Eigen::VectorXd& q) {
    forward(robot, q, f);
    jacobian(robot, f, t, frame, J);
  }
};

// The --task rows of it.
struct TaskJacobian : JacobianAt {
  Eigen::MatrixXd Jt;
  TaskJacobian(const Robot& robot, const Task& task, JacobianFrame fr = JacobianFrame::World)
      : JacobianAt(robot, fr), Jt(task.size(), robot.dof()) {}
  void compute(const Robot& robot, const Target& t, const Task& task, const Eigen::VectorXd& q) {
    JacobianAt::compute(robot, t, q);
    task_jacobian(J, task, Jt);
  }
};

}  // namespace moro::cli
