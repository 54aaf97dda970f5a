// moro-cli jacobian: the 6 x n geometric Jacobian of the tool origin.
#include <memory>

#include "commands.hpp"
#include "json_writer.hpp"
#include "moro/analysis.hpp"
#include "moro/jacobian.hpp"
#include "table.hpp"

namespace moro::cli {

void add_jacobian(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<CommonOptions>();
  CLI::App* sub = app.add_subcommand(
      "jacobian", "geometric Jacobian of the tool origin (6 x n, rows vx..wz, world axes)");
  add_common_options(sub, *o);
  sub->footer(
      "J maps joint rates to [v; w]: v the velocity of the tool origin, w the angular velocity of\n"
      "the last link, both in world axes (frame {0} when the file has no base).\n\n"
      "Examples:\n"
      "  moro-cli jacobian robots/puma560.yaml --q=0,0.5,-0.3,0,0.4,0\n"
      "  moro-cli jacobian robots/planar_2r.yaml --q=0,90 --deg\n"
      "  moro-cli jacobian robots/ur5.yaml --format=json < configurations.txt");
  registry.push_back({sub, [o]() {
                        const Robot robot = load(*o);
                        Output out;
                        Frames f(robot.dof());
                        Jacobian J(6, robot.dof());
                        JsonWriter w(out.buffer(), o->precision);
                        const bool json = o->fmt() == Format::Json;
                        for_each_configuration(*o, robot, out, [&](const Configuration& c) {
                          forward(robot, c.q, f);
                          jacobian(robot, f, J);
                          if (json) {
                            w.begin_object().key("q").vector(c.given).key("J").matrix(J);
                            w.end_object().end_line();
                          } else {
                            out.buffer() += table_header(robot, *o, c) +
                                            "J (tool origin, world axes):\n" +
                                            format_matrix(J, row_labels(), joint_labels(robot.dof()),
                                                          o->precision) +
                                            "\n";
                          }
                        });
                      }});
}

}  // namespace moro::cli
