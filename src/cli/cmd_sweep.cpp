// PLACEHOLDER: moro-cli sweep (being written in the same change).
#include "commands.hpp"

namespace moro::cli {
void add_sweep(CLI::App&, Registry&) {}
}  // namespace moro::cli
