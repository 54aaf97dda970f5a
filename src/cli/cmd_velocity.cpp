// moro-cli velocity: the task velocity J qd of the tool origin or of a point for a joint velocity.
#include <memory>
#include <optional>

#include "commands.hpp"
#include "errors.hpp"
#include "json_writer.hpp"
#include "moro/analysis.hpp"
#include "moro/jacobian.hpp"
#include "moro/velocity.hpp"
#include "orientation_options.hpp"
#include "table.hpp"
#include "task_options.hpp"

namespace moro::cli {

namespace {
struct VelocityOptions : AnalysisOptions {
  std::string qd;
  OrientationOptions orientation;
};

struct Velocity : StreamHooks {
  struct Record {
    TaskJacobian tj;
    const Eigen::VectorXd* qd_given = nullptr;  // the record's "qd", else --qd
    Eigen::VectorXd v;
    Eigen::Vector3d position;
    AnalyticalAt an;  // --orientation: v = J_A qd (v empty at a representation singularity)
  };
  Robot robot;
  Target t;
  Task task;
  JacobianFrame frame;
  std::optional<Eigen::VectorXd> qd_option;  // as given
  Eigen::VectorXd unit;                      // rad(/s) per given unit
  std::vector<std::string> names;
  bool deg = false;
  int p = 0;
  std::optional<Orientation> orientation;

  // Setup: everything per run.
  Velocity(const VelocityOptions& o, Robot r)
      : robot(std::move(r)),
        t(resolve_target(robot, o.target, false)),
        task(resolve_task(o.task)),
        frame(resolve_frame(o.target)),
        unit(joint_unit(robot, o.common.deg)),
        names(task.names()),
        deg(o.common.deg),
        p(o.common.precision) {
    if (!o.qd.empty()) qd_option = parse_vector_option(o.qd, "--qd", robot.dof(), "joint rates");
    orientation = resolve_orientation(o.orientation, t);
    if (orientation && frame != JacobianFrame::World)
      throw UsageError(
          "--orientation: expected --frame=world (J_A is defined from the world-axes "
          "Jacobian), got --frame=" +
          std::string(frame_name(frame)));
    if (!qd_option && !o.common.q.empty())
      throw UsageError("--qd: expected joint rates with --q (per-record \"qd\" only on stdin)");
  }

  InputKeys keys() const {
    InputKeys k;
    k.qd_size = robot.dof();
    k.qd_option = qd_option.has_value();
    return k;
  }

  Record make_record() const {
    return {TaskJacobian(robot, task, frame), nullptr, Eigen::VectorXd(), Eigen::Vector3d::Zero(),
            AnalyticalAt(robot)};
  }

  void compute(const Input& in, Record& r) const {
    r.tj.compute(robot, t, task, in.q);
    r.qd_given = in.qd ? &*in.qd : &*qd_option;
    if (orientation) r.an.compute(robot, r.tj.f, *orientation);
    if (orientation && !r.an.task_rows(task, r.tj.Jt))
      r.v.resize(0);
    else
      r.v = task_velocity(r.tj.Jt, r.qd_given->cwiseProduct(unit));
    r.position = target_position(r.tj.f, t);
  }

  void write_json(const Input&, const Record& r, JsonWriter& w) const {
    w.key("qd").vector(*r.qd_given).key("task").strings(names);
    write_target(w, t);
    w.key("frame").value(frame_name(frame));
    w.key("position").vector(r.position);
    if (orientation) write_orientation_json(w, *orientation, r.an.a, false);
    w.key("v");
    r.v.size() ? w.vector(r.v) : w.null();
  }

  void write_table(const Input&, const Record& r, std::string& s) const {
    if (orientation) return orientation_write_table(r, s);
    s += "velocity of the " + describe_target(t, p) + " for qd = " + format_vector(*r.qd_given, p) +
         (deg ? " (deg/s)" : "") + " (" + describe_frame(frame, t) + "):\n" +
         format_matrix(r.v, names, {}, p) + "\n";
  }

  // --orientation: phi, then v with rows dphi1..dphi3 for wx..wz, or why there is none.
  void orientation_write_table(const Record& r, std::string& s) const {
    s += "velocity of the tool origin for qd = " + format_vector(*r.qd_given, p) +
         (deg ? " (deg/s)" : "") + ", v = J_A qd:\n" +
         orientation_table(*orientation, r.an.a, 0, p, false) +
         (r.v.size() ? format_matrix(r.v, rate_row_names(task), {}, p)
                     : "v: none, " + representation_singular_note(*orientation) + "\n") +
         "\n";
  }
};
}  // namespace

void add_velocity(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<VelocityOptions>();
  CLI::App* sub = app.add_subcommand(
      "velocity", "task velocity J qd (v of the tool origin or a point, w of its link)");
  add_analysis_options(sub, *o);
  sub->add_option("--qd", o->qd,
                  "joint velocity, n comma-separated rates (rad/s revolute, length/s prismatic; "
                  "deg/s with --deg); the same for every configuration, unless a stdin line "
                  "{\"q\": [...], \"qd\": [...]} gives its own");
  add_orientation_option(sub, o->orientation,
                         "v = J_A qd: rows wx,wy,wz become the rates dphi1..dphi3 (tool only)");
  sub->footer(
      "v (vx,vy,vz) is the velocity of the tool origin or of the point, w (wx,wy,wz) the angular\n"
      "velocity of its link, in world axes (--frame=local: the axes of the frame the target is\n"
      "fixed to; --frame=spatial: v of the body point at the world origin); --task picks and\n"
      "orders the rows. On stdin a line\n"
      "{\"q\": [...], \"qd\": [...]} carries its own joint rates (then --qd is optional).\n"
      "With --orientation the rows wx,wy,wz are the rates of phi (v = J_A qd, --frame=world);\n"
      "where E(phi) is singular the record has representation_singular true and v null.\n\n"
      "Examples:\n"
      "  moro-cli velocity robots/planar_2r.yaml --q=0,pi/2 --qd=1,0 --task=vx,vy\n"
      "  moro-cli velocity robots/puma560.yaml --q=0,0,0,0,0,0 --qd=0,1,0,0,0,0 --format=json\n"
      "  echo '{\"q\": [0, 1.5], \"qd\": [1, 0]}' | moro-cli velocity robots/planar_2r.yaml");
  registry.push_back({sub, [o]() {
                        Velocity cmd(*o, load(o->common));
                        run_stream(o->common, cmd.robot, cmd);
                      }});
}

}  // namespace moro::cli
