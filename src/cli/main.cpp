// moro-cli: parses the command line, runs the chosen subcommand, and maps every error kind to
// its documented exit code, here and only here.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "errors.hpp"
#include "moro/number_text.hpp"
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
  std::string nearest;
  size_t best = 3;  // at most two edits away
  for (const auto& c : registry) {
    if (c.app->check_name(first)) return "";
    const size_t d = moro::edit_distance(first, c.app->get_name());
    if (d < best) best = d, nearest = c.app->get_name();
  }
  return "unknown subcommand '" + first + "'" +
         (nearest.empty() ? "" : " (did you mean " + nearest + "?)") + "; expected one of " + names;
}
}  // namespace

namespace {

// What CLI11 would accept or misread among the subcommand's arguments, checked before it
// parses them: an unknown option (with the nearest known one), and a flag given a value
// ("--deg=false" would read degrees as radians).
void check_arguments(const CLI::App& sub, int argc, char** argv) {
  auto find = [&sub](const std::string& name) -> const CLI::Option* {
    for (const CLI::Option* o : sub.get_options())
      if (!o->get_positional() && o->check_name(name)) return o;
    return nullptr;
  };
  bool value_next = false;  // the argument is the value of the option before it ("--q -0.5")
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    const bool is_value = value_next;
    value_next = false;
    if (is_value || arg.size() < 2 || arg[0] != '-' || arg == "-h" || arg == "--help") continue;
    const size_t eq = arg.find('=');
    const std::string name = arg.substr(0, eq);
    const CLI::Option* opt = find(name);
    if (!opt && arg[1] != '-' && arg.size() > 2 && find(arg.substr(0, 2)) &&
        find(arg.substr(0, 2))->get_expected_max() != 0)
      continue;  // "-fjson": a short option with its value attached
    if (!opt) {
      std::string best;
      size_t best_d = std::string::npos;
      for (const CLI::Option* o : sub.get_options()) {
        if (o->get_positional()) continue;
        const std::string known = o->get_name();
        // A prefix (--damp for --damping) is as near as a typo.
        const size_t d = known.rfind(name, 0) == 0 ? 1 : moro::edit_distance(name, known);
        if (d < best_d) best_d = d, best = known;
      }
      const bool close = !best.empty() && best_d <= std::max<size_t>(2, name.size() / 3);
      throw moro::cli::UsageError("unknown option '" + name + "'" +
                                  (close ? "; did you mean " + best + "?" : ""));
    }
    if (opt->get_expected_max() == 0) {
      if (eq != std::string::npos)
        throw moro::cli::UsageError(opt->get_name() + " is a flag and takes no value, got '" +
                                    arg.substr(0, 60) + "'");
    } else if (eq == std::string::npos) {
      value_next = true;
    }
  }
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
  // `moro-cli --version` alone prints what CLI11's version flag prints, without first building
  // every subcommand's options (4.4M instructions, more than a one-configuration Jacobian).
  if (argc == 2 && std::string_view(argv[1]) == "--version") {
    std::cout << MORO_VERSION << '\n';
    return 0;
  }
  CLI::App app{
      "moro-cli: differential kinematics of serial manipulators from classic DH tables.\n"
      "Forward kinematics, geometric and point Jacobians, rank, null space and singularities,\n"
      "for one configuration (--q) or a stream of them on stdin (one per line).",
      "moro-cli"};
  app.set_version_flag("--version", MORO_VERSION);
  app.require_subcommand(1, 1);
  app.footer(
      "Run 'moro-cli COMMAND --help' for a command's options and examples. On stdin, lines\n"
      "starting with # are comments; configurations outside the joint limits are noted\n"
      "(outside_limits), or refused with --strict-limits.\n"
      "Exit status: 0 ok, 1 a requested check failed, 2 usage error, 3 invalid robot file,\n"
      "4 invalid configuration, 5 I/O or internal error.");
  Registry registry;
  using Add = void (*)(CLI::App&, Registry&);
  static const std::pair<const char*, Add> kSubcommands[] = {
      {"fk", add_fk},
      {"jacobian", add_jacobian},
      {"point-jacobian", add_point_jacobian},
      {"jacobian-dot", add_jacobian_dot},
      {"rank", add_rank},
      {"nullspace", add_nullspace},
      {"velocity", add_velocity},
      {"velocity-ik", add_velocity_ik},
      {"singularities", add_singularities},
      {"map", add_map},
      {"sweep", add_sweep},
      {"merge", add_merge},
      {"convert", add_convert},
      {"check", add_check},
      {"diff", add_diff},
      {"completion", add_completion},
  };
  // Setting up every subcommand's options is a third of a one-configuration call (CLI11 builds
  // each option's names, validators and help text): when argv[1] names a subcommand, only that
  // one is built. Anything else (--help, --version, a typo, completion, which lists every
  // option) builds them all, so listings and suggestions see every subcommand.
  const std::string first = argc >= 2 ? argv[1] : "";
  Add only = nullptr;
  for (const auto& [name, add] : kSubcommands)
    if (first == name && first != "completion") only = add;
  if (only)
    only(app, registry);
  else
    for (const auto& entry : kSubcommands) entry.second(app, registry);

  const Command* chosen = nullptr;
  if (argc >= 2)
    for (const Command& c : registry)
      if (c.app->check_name(argv[1])) chosen = &c;
  const std::string who = chosen ? chosen->app->get_name() + ": " : "";
  const std::string hint = chosen ? " (see 'moro-cli " + chosen->app->get_name() + " --help')"
                                  : " (see 'moro-cli --help')";
  try {
    if (chosen) check_arguments(*chosen->app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    const std::string problem = subcommand_problem(argc, argv, registry);
    if (!problem.empty()) return fail(2, problem + " (see 'moro-cli --help')");
    return fail(2, who + e.what() + hint);
  } catch (const UsageError& e) {
    return fail(2, who + e.what() + hint);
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
    return fail(2, who + e.what());
  } catch (const CheckFailed& e) {
    return fail(1, e.what());
  } catch (const std::invalid_argument& e) {
    // The library's own checks: every user-caused path is a UsageError, ConfigError or
    // RobotFileError before it gets there, so this is a bug.
    return fail(5, "internal error: " + std::string(e.what()));
  } catch (const std::bad_alloc&) {
    return fail(5, "out of memory");
  } catch (const std::exception& e) {
    return fail(5, e.what());
  }
  return 0;
}
