// PLACEHOLDER: moro-cli map (being written in the same change).
#include "commands.hpp"

namespace moro::cli {
void add_map(CLI::App&, Registry&) {}
}  // namespace moro::cli
