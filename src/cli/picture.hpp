// Pictures of maps (PNG, SVG, PDF), drawn by the helper executable moro-cli-map (src/picture/,
// cairo), which moro-cli runs only when a picture is asked for: moro-cli itself never links cairo
// (its shared libraries would cost every call start-up time; docs/performance.md).
#pragma once

#include <string>

namespace moro::cli {

struct PictureOptions {
  std::string path;  // the file to write; its extension gives the format
  int width = 800;   // pixels (PNG) or points (SVG, PDF)
  int height = 600;
  bool log_scale = false;  // colour by log10 of the value (not for the rank measure)
};

// "png", "svg" or "pdf" from the path's extension (case-insensitive), else "".
std::string picture_format(const std::string& path);

// Parses --size=WxH (each 100..10000). Throws UsageError "--size: expected WxH ..., got '...'".
void parse_picture_size(const std::string& text, PictureOptions& o);

// Draws `map_json` (one map document, as `map --output=-` prints it; docs/cli.md) into o.path.
// Throws std::runtime_error (exit 5) when the helper is missing, fails, or the file cannot be
// written, with the helper's one-line message.
void draw_map(const std::string& map_json, const PictureOptions& o);

}  // namespace moro::cli
