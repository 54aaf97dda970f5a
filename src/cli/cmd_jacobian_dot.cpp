// moro-cli jacobian-dot: the time derivative Jdot of the Jacobian of the tool origin or of a point
// at (q, qd), and the bias acceleration Jdot qd.
#include <memory>

#include "commands.hpp"
#include "configuration.hpp"
#include "errors.hpp"
#include "json_writer.hpp"
#include "moro/frames.hpp"
#include "moro/jacobian.hpp"
#include "moro/jacobian_dot.hpp"
#include "moro/kinematics.hpp"
#include "table.hpp"
#include "target_options.hpp"
#include "task_options.hpp"

namespace moro::cli {

namespace {
struct JacobianDotOptions {
  CommonOptions common;
  TargetOptions target;
  std::string qd;  // --frame is in the target options
};

struct JacobianDotCmd : StreamHooks {
  struct Record {
    Frames f;
    Eigen::VectorXd qd;                         // rad/s, length/s
    const Eigen::VectorXd* qd_given = nullptr;  // the record's qd, else --qd (as given)
    Jacobian Jdot;
    Eigen::Matrix<double, 6, 1> Jdot_qd;
    Eigen::Vector3d position;
  };
  Robot robot;
  Target t;
  JacobianFrame frame;
  std::optional<Eigen::VectorXd> qd_option;  // as given
  Eigen::VectorXd unit;                      // rad(/s) per given unit
  std::string fixed;                         // "frame" and the target's link and point (JSON)
  bool deg = false;
  int p = 0;

  JacobianDotCmd(const JacobianDotOptions& o, Robot r)
      : robot(std::move(r)),
        t(resolve_target(robot, o.target, false)),
        frame(resolve_frame(o.target)),
        unit(joint_unit(robot, o.common.deg)),
        deg(o.common.deg),
        p(o.common.precision) {
    if (!o.qd.empty()) qd_option = parse_vector_option(o.qd, "--qd", robot.dof(), "joint rates");
    if (!qd_option && !o.common.q.empty())
      throw UsageError("--qd: expected joint rates with --q (on stdin a line may carry its own)");
    fixed = constant_fields([&](JsonWriter& w) {
      w.key("frame").value(frame_name(frame));
      if (!t.is_tool) w.key("link").value(t.link).key("point").vector(t.point);
    });
  }

  InputKeys keys() const {
    InputKeys k;
    k.qd_size = robot.dof();
    k.qd_option = qd_option.has_value();
    k.qd_after_q = true;
    return k;
  }

  Record make_record() const {
    const int n = robot.dof();
    return {Frames(n),
            Eigen::VectorXd(n),
            nullptr,
            Jacobian(6, n),
            Eigen::Matrix<double, 6, 1>::Zero(),
            Eigen::Vector3d::Zero()};
  }

  void compute(const Input& in, Record& r) const {
    forward(robot, in.q, r.f);
    r.qd_given = in.qd ? &*in.qd : &*qd_option;
    r.qd = r.qd_given->cwiseProduct(unit);
    jacobian_dot(robot, r.f, r.qd, t, frame, r.Jdot);
    r.Jdot_qd.noalias() = r.Jdot * r.qd;
    r.position = target_position(r.f, t);
  }

  void write_json(const Input&, const Record& r, JsonWriter& w) const {
    w.key("qd").vector(*r.qd_given).fields(fixed);
    w.key("position").vector(r.position).key("Jdot").matrix(r.Jdot);
    w.key("Jdot_qd").vector(r.Jdot_qd);
  }

  void write_table(const Input&, const Record& r, std::string& s) const {
    s += "Jdot of the " + describe_target(t, p) + " at " + format_vector(r.position, p) +
         " for qd = " + format_vector(*r.qd_given, p) + (deg ? " (deg/s)" : "") + ", " + axes() +
         ":\n" + format_matrix(r.Jdot, row_labels(), joint_labels(robot.dof()), p) +
         "Jdot qd (the bias acceleration, qdd = 0):\n" +
         format_matrix(r.Jdot_qd, row_labels(), {}, p) + "\n";
  }

  std::string axes() const { return describe_frame(frame, t); }
};
}  // namespace

void add_jacobian_dot(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<JacobianDotOptions>();
  CLI::App* sub = app.add_subcommand(
      "jacobian-dot",
      "time derivative Jdot of the tool origin's or a point's Jacobian at (q, qd), and Jdot qd");
  add_common_options(sub, o->common);
  add_target_options(sub, o->target);
  sub->add_option("--qd", o->qd,
                  "joint velocity, n comma-separated rates (rad/s revolute, length/s prismatic; "
                  "deg/s with --deg); the same for every configuration, unless a stdin line gives "
                  "its own");
  sub->footer(
      "Jdot = dJ/dt at (q, qd), J the 6 x n Jacobian of the tool origin (default) or of the point\n"
      "--link=K --point=X,Y,Z / --com=K, in --frame; Jdot qd is the bias acceleration in\n"
      "d/dt [v; w] = J qdd + Jdot qd. On stdin a line holds q then qd (2n numbers), or is\n"
      "{\"q\": [...], \"qd\": [...]}; a line of n numbers takes --qd.\n\n"
      "Examples:\n"
      "  moro-cli jacobian-dot robots/planar_2r.yaml --q=0,pi/2 --qd=1,1\n"
      "  moro-cli jacobian-dot robots/puma560.yaml --q=0,0.5,-0.3,0,0.4,0 --qd=0,1,0,0,0,0 "
      "--frame=local --format=json\n"
      "  echo '0 1.5 1 0' | moro-cli jacobian-dot robots/planar_2r.yaml --link=1 --point=0.5,0,0");
  registry.push_back({sub, [o]() {
                        JacobianDotCmd cmd(*o, load(o->common));
                        run_stream(o->common, cmd.robot, cmd);
                      }});
}

}  // namespace moro::cli
