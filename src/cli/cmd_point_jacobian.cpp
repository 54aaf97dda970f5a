// moro-cli point-jacobian: the Jacobian of a point fixed to link k, or of its centre of mass.
#include <memory>

#include "commands.hpp"
#include "errors.hpp"
#include "jacobian_at.hpp"
#include "json_writer.hpp"
#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "table.hpp"

namespace moro::cli {

namespace {
struct PointOptions {
  CommonOptions common;
  TargetOptions target;
};

struct PointJacobian : StreamHooks {
  struct Record {
    JacobianAt at;
    Eigen::Vector3d position;
  };
  explicit PointJacobian(Robot r) : robot(std::move(r)) {}
  Robot robot;
  Target t;
  JacobianFrame frame = JacobianFrame::World;
  bool com = false;
  int p = 0;

  Record make_record() const { return {JacobianAt(robot, frame), Eigen::Vector3d::Zero()}; }

  void compute(const Input& in, Record& r) const {
    r.at.compute(robot, t, in.q);
    r.position = target_position(r.at.f, t);
  }

  void write_json(const Input&, const Record& r, JsonWriter& w) const {
    w.key("link").value(t.link).key("point").vector(t.point).key("position").vector(r.position);
    w.key("frame").value(frame_name(frame)).key("J").matrix(r.at.J);
  }

  void write_table(const Input&, const Record& r, std::string& s) const {
    const std::string k = std::to_string(t.link);
    s += "link " + k + (com ? ", centre of mass " : ", point ") + format_vector(t.point, p) +
         " (in frame {" + k + "}), world position " + format_vector(r.position, p) + "\n" +
         "J (v of the point, w of link " + k + "; " + describe_frame(frame, t) + "):\n" +
         format_matrix(r.at.J, row_labels(), joint_labels(robot.dof()), p) + "\n";
  }
};
}  // namespace

void add_point_jacobian(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<PointOptions>();
  CLI::App* sub = app.add_subcommand(
      "point-jacobian",
      "Jacobian of a point on link K (6 x n: v of the point, w of link K; zero columns after K)");
  add_common_options(sub, o->common);
  add_target_options(sub, o->target);
  sub->footer(
      "Give the point as --link=K --point=X,Y,Z (coordinates in frame {K}), or --com=K for the\n"
      "centre of mass of link K from the file.\n\n"
      "Examples:\n"
      "  moro-cli point-jacobian robots/planar_2r.yaml --q=0.3,0.4 --link=1 --point=0.5,0,0\n"
      "  moro-cli point-jacobian robots/puma560.yaml --q=0,0,0,0,0,0 --com=2 --format=json");
  registry.push_back({sub, [o]() {
                        PointJacobian cmd(load(o->common));
                        cmd.t = resolve_target(cmd.robot, o->target, true);
                        cmd.com = o->target.is_com();
                        cmd.frame = resolve_frame(o->target);
                        cmd.p = o->common.precision;
                        run_stream(o->common, cmd.robot, cmd);
                      }});
}

}  // namespace moro::cli
