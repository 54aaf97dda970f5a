// PLACEHOLDER (part C, sweep branch): trivial bodies so that merge links before the picture code
// of the map command lands; the real src/cli/picture.cpp replaces this file at merge.
#include "picture.hpp"

#include <stdexcept>

namespace moro::cli {

std::string picture_format(const std::string&) {
  return "";
}

void parse_picture_size(const std::string&, PictureOptions&) {}

void draw_map(const std::string&, const PictureOptions&) {
  throw std::runtime_error("pictures are not built yet (placeholder)");
}

}  // namespace moro::cli
