// One function per subcommand: adds its options to the app and registers what it runs.
#pragma once

#include <CLI/CLI.hpp>

#include "common.hpp"

namespace moro::cli {

void add_fk(CLI::App& app, Registry& registry);
void add_jacobian(CLI::App& app, Registry& registry);
void add_point_jacobian(CLI::App& app, Registry& registry);
void add_jacobian_dot(CLI::App& app, Registry& registry);
void add_rank(CLI::App& app, Registry& registry);
void add_nullspace(CLI::App& app, Registry& registry);
void add_velocity(CLI::App& app, Registry& registry);
void add_velocity_ik(CLI::App& app, Registry& registry);
void add_singularities(CLI::App& app, Registry& registry);
void add_map(CLI::App& app, Registry& registry);
void add_sweep(CLI::App& app, Registry& registry);
void add_merge(CLI::App& app, Registry& registry);
void add_convert(CLI::App& app, Registry& registry);
void add_check(CLI::App& app, Registry& registry);
void add_diff(CLI::App& app, Registry& registry);
void add_completion(CLI::App& app, Registry& registry);

}  // namespace moro::cli
