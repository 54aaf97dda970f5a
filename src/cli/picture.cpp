#include "picture.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <vector>

#include "errors.hpp"
#include "helper_process.hpp"

namespace moro::cli {

namespace {
constexpr const char* kMapHelper = "moro-cli-map";
constexpr int kHelperBadArguments = 2;  // src/picture/main.cpp

// "800" of "800x600"; -1 unless all digits (at most 5) in 100..10000.
int size_part(const std::string& s) {
  if (s.empty() || s.size() > 5 ||
      !std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; }))
    return -1;
  const int v = std::stoi(s);
  return v >= 100 && v <= 10000 ? v : -1;
}
}  // namespace

std::string picture_format(const std::string& path) {
  const size_t dot = path.rfind('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == "png" || ext == "svg" || ext == "pdf" ? ext : "";
}

void parse_picture_size(const std::string& text, PictureOptions& o) {
  const size_t x = text.find('x');
  const int w = x == std::string::npos ? -1 : size_part(text.substr(0, x));
  const int h = x == std::string::npos ? -1 : size_part(text.substr(x + 1));
  if (w < 0 || h < 0)
    throw UsageError(
        "--size: expected WxH with W and H integers in 100..10000 (e.g. 800x600), got '" + text +
        "'");
  o.width = w;
  o.height = h;
}

void draw_map(const std::string& map_json, const PictureOptions& o) {
  const std::string format = picture_format(o.path);
  if (format.empty())
    throw UsageError("--output: expected a .png, .svg or .pdf file for a picture, got '" + o.path +
                     "'");
  std::string searched;
  const std::string helper = find_helper(kMapHelper, &searched);
  if (helper.empty())
    throw std::runtime_error(std::string("cannot write ") + o.path + ": pictures need the helper " +
                             kMapHelper + " (not found in " + searched +
                             "): build with cairo (libcairo2-dev)");
  std::vector<std::string> args{
      "--output=" + o.path, "--format=" + format,
      "--size=" + std::to_string(o.width) + "x" + std::to_string(o.height)};
  if (o.log_scale) args.push_back("--log");
  const HelperRun run = run_helper(helper, args, map_json);
  if (run.exit_code == 0) return;
  std::string message = run.err.substr(0, run.err.find('\n'));
  for (const std::string prefix : {"moro-cli-map: error: ", "moro-cli-map: "})
    if (message.compare(0, prefix.size(), prefix) == 0) {
      message.erase(0, prefix.size());
      break;
    }
  if (message.empty())
    message = kMapHelper + std::string(" failed (exit status ") + std::to_string(run.exit_code) +
              ") without a message";
  if (run.exit_code == kHelperBadArguments) throw UsageError(message);
  // The helper's "cannot write PATH: why" already names the file.
  if (message.compare(0, 13, "cannot write ") == 0) throw std::runtime_error(message);
  throw std::runtime_error("cannot write " + o.path + ": " + message);
}

}  // namespace moro::cli
