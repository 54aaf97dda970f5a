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
// One line on stderr, whatever the message holds (control characters from a bad input line
// become '?', and a runaway message is cut).
int fail(int code, const std::string& message) {
  std::string line = message.size() > 1000 ? message.substr(0, 1000) + "..." : message;
  for (char& ch : line)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f)
      ch = ch == '\n' || ch == '\t' ? ' ' : '?';
  std::fflush(stdout);
  std::fprintf(stderr, "moro-cli: error: %s\n", line.c_str());
  return code;
}

// "unknown subcommand 'X'; expected one of ..." when the first argument names no subcommand.
std::string subcommand_problem(int argc, char** argv, const moro::cli::Registry& registry) {
  std::string names;
  for (const auto& c : registry) names += (names.empty() ? "" : ", ") + c.app->get_name();
  if (argc < 2) return "expected a subcommand (" + names + "), got none";
  const std::string first = argv[1];
  if (first == "-h" || first == "--help" || first == "--version") return "";
  if (!first.empty() && first[0] == '-')
    return "unknown option '" + first + "' before the subcommand; expected a subcommand first (" +
           names + ")";
  for (const auto& c : registry)
    if (c.app->check_name(first)) return "";
  return "unknown subcommand '" + first + "'; expected one of " + names;
}
}  // namespace

// CLI11 takes "--tol= --format=json" as --tol with the value "--format=json", and "--q=" as an
// empty value; neither is what the user meant, for any option.
void check_option_values(const CLI::App& sub) {
  for (const CLI::Option* opt : sub.get_options()) {
    if (opt->get_positional() || opt->get_type_size() == 0) continue;
    for (const std::string& v : opt->results()) {
      if (v.empty())
        throw moro::cli::UsageError(opt->get_name() + ": expected a value, got an empty one");
      if (v.rfind("--", 0) == 0)
        throw moro::cli::UsageError(opt->get_name() + ": expected a value, got the option '" +
                                    v.substr(0, 40) + "'");
    }
  }
}

int main(int argc, char** argv) {
  using namespace moro::cli;
  CLI::App app{
      "moro-cli: differential kinematics of serial manipulators from classic DH tables.\n"
      "Forward kinematics, geometric and point Jacobians, rank, null space and singularities,\n"
      "for one configuration (--q) or a stream of them on stdin (one per line).",
      "moro-cli"};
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
  add_singularities(app, registry);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    const std::string problem = subcommand_problem(argc, argv, registry);
    if (!problem.empty()) return fail(2, problem + " (see 'moro-cli --help')");
    std::string hint;
    for (const Command& c : registry)
      if (c.app->parsed()) hint = " (see 'moro-cli " + c.app->get_name() + " --help')";
    if (hint.empty()) hint = " (see 'moro-cli --help')";
    return fail(2, e.what() + hint);
  }
  try {
    for (const Command& c : registry)
      if (c.app->parsed()) {
        check_option_values(*c.app);
        c.run();
      }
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
