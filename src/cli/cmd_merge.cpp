// PLACEHOLDER: moro-cli merge (being written in the same change).
#include "commands.hpp"

namespace moro::cli {
void add_merge(CLI::App&, Registry&) {}
}  // namespace moro::cli
