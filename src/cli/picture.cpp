// PLACEHOLDER: the picture part's picture.cpp replaces this file at the merge.
#include "picture.hpp"

#include <cctype>
#include <cstdio>
#include <stdexcept>

#include "errors.hpp"

namespace moro::cli {

std::string picture_format(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos) return "";
  std::string e = path.substr(dot + 1);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == "png" || e == "svg" || e == "pdf" ? e : "";
}

void parse_picture_size(const std::string& text, PictureOptions& o) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 100 ||
      w > 10000 || h < 100 || h > 10000)
    throw UsageError("--size: expected WxH, each 100..10000, got '" + text.substr(0, 40) + "'");
  o.width = w;
  o.height = h;
}

void draw_map(const std::string&, const PictureOptions&) {
  throw std::runtime_error("map: pictures are not available in this build (placeholder)");
}

}  // namespace moro::cli
