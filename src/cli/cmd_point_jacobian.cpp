// moro-cli point-jacobian: the Jacobian of a point fixed to link k, or of its centre of mass.
#include <memory>

#include "commands.hpp"
#include "errors.hpp"
#include "json_writer.hpp"
#include "moro/jacobian.hpp"
#include "table.hpp"

namespace moro::cli {

namespace {
struct PointOptions {
  CommonOptions common;
  TargetOptions target;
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
                        const Robot robot = load(o->common);
                        const Target t = resolve_target(robot, o->target, true);
                        Output out;
                        Frames f(robot.dof());
                        Jacobian J(6, robot.dof());
                        JsonWriter w(out.buffer(), o->common.precision);
                        const bool json = o->common.fmt() == Format::Json;
                        const int p = o->common.precision;
                        for_each_configuration(o->common, robot, out, [&](const Configuration& c) {
                          forward(robot, c.q, f);
                          jacobian(robot, f, t, J);
                          const Eigen::Vector3d pos = target_position(f, t);
                          if (json) {
                            w.begin_object().key("q").vector(c.given).key("link").value(t.link);
                            w.key("point").vector(t.point).key("position").vector(pos);
                            w.key("J").matrix(J).end_object().end_line();
                          } else {
                            const std::string k = std::to_string(t.link);
                            out.buffer() +=
                                table_header(robot, o->common, c) + "link " + k +
                                (o->target.is_com() ? ", centre of mass " : ", point ") +
                                format_vector(t.point, p) + " (in frame {" + k +
                                "}), world position " + format_vector(pos, p) + "\n" +
                                "J (v of the point, w of link " + k + ", world axes):\n" +
                                format_matrix(J, row_labels(), joint_labels(robot.dof()), p) + "\n";
                          }
                        });
                      }});
}

}  // namespace moro::cli
