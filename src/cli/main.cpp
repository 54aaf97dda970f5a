// moro-cli: parses the command line, runs the chosen subcommand, and maps every error kind to
// its documented exit code, here and only here.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <new>

#include "commands.hpp"
#include "errors.hpp"
#include "moro/robot_file.hpp"

namespace {
int fail(int code, const std::string& message) {
  std::fflush(stdout);
  std::fprintf(stderr, "moro-cli: error: %s\n", message.c_str());
  return code;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace moro::cli;
  CLI::App app{
      "moro-cli: differential kinematics of serial manipulators from classic DH tables.\n"
      "Forward kinematics, geometric and point Jacobians, rank, null space and singularities,\n"
      "for one configuration (--q) or a stream of them on stdin (one per line)."};
  app.set_version_flag("--version", MORO_VERSION);
  app.require_subcommand(1, 1);
  app.footer(
      "Run 'moro-cli COMMAND --help' for a command's options and examples.\n"
      "Exit status: 0 ok, 1 a requested check failed, 2 usage error, 3 invalid robot file,\n"
      "4 invalid configuration, 5 I/O or internal error.");
  Registry registry;
  add_fk(app, registry);
  add_jacobian(app, registry);
  add_point_jacobian(app, registry);
  add_rank(app, registry);
  add_nullspace(app, registry);
  add_velocity(app, registry);
  add_velocity_ik(app, registry);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::string hint;
    for (const Command& c : registry)
      if (c.app->parsed()) hint = " (see 'moro-cli " + c.app->get_name() + " --help')";
    if (hint.empty()) hint = " (see 'moro-cli --help')";
    return fail(2, e.what() + hint);
  }
  try {
    for (const Command& c : registry)
      if (c.app->parsed()) c.run();
  } catch (const moro::RobotFileError& e) {
    return fail(3, e.what());
  } catch (const ConfigError& e) {
    return fail(4, e.what());
  } catch (const UsageError& e) {
    return fail(2, e.what());
  } catch (const CheckFailed& e) {
    return fail(1, e.what());
  } catch (const std::invalid_argument& e) {
    return fail(2, e.what());
  } catch (const std::bad_alloc&) {
    return fail(5, "out of memory");
  } catch (const std::exception& e) {
    return fail(5, e.what());
  }
  return 0;
}
