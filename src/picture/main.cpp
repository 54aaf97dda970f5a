// moro-cli-map: draws a map document (JSON on stdin, as `moro-cli map --output=-` prints it)
// into a PNG, SVG or PDF file with cairo. moro-cli runs it for `map --output=FILE.png|svg|pdf`,
// so that moro-cli itself never links cairo.
//
//   moro-cli-map --output=PATH --format=png|svg|pdf [--size=WxH] [--log]  < map.json
//
// Exit status: 0 written; 1 the document is not a map document; 2 bad arguments; 3 the file
// cannot be written. On failure: one line on stderr, and no file (the picture is drawn into a
// temporary in the target's directory and renamed over the target only when complete).
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <fcntl.h>
#include <fontconfig/fontconfig.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "map_document.hpp"
#include "render.hpp"

namespace {

constexpr int kBadDocument = 1, kBadArguments = 2, kCannotWrite = 3;

struct Failure {
  int code;
  std::string message;
};

struct Arguments {
  std::string output, format;
  int width = 800, height = 600;
  bool log = false;
};

int parse_size_part(const std::string& s, const std::string& all) {
  if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos)
    throw Failure{kBadArguments, "--size: expected WxH (e.g. 800x600), got '" + all + "'"};
  const int v = std::stoi(s);
  if (v < 100 || v > 10000)
    throw Failure{kBadArguments,
                  "--size: expected each of W and H in 100..10000, got '" + all + "'"};
  return v;
}

Arguments parse_arguments(int argc, char** argv) {
  Arguments a;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    const auto value = [&](const char* prefix) -> const char* {
      const size_t n = std::strlen(prefix);
      return arg.compare(0, n, prefix) == 0 ? argv[k] + n : nullptr;
    };
    if (const char* v = value("--output=")) {
      a.output = v;
    } else if (const char* v = value("--format=")) {
      a.format = v;
    } else if (const char* v = value("--size=")) {
      const std::string s = v;
      const size_t x = s.find('x');
      if (x == std::string::npos)
        throw Failure{kBadArguments, "--size: expected WxH (e.g. 800x600), got '" + s + "'"};
      a.width = parse_size_part(s.substr(0, x), s);
      a.height = parse_size_part(s.substr(x + 1), s);
    } else if (arg == "--log") {
      a.log = true;
    } else {
      throw Failure{kBadArguments, "unknown argument '" + arg +
                                       "' (usage: moro-cli-map --output=PATH "
                                       "--format=png|svg|pdf [--size=WxH] [--log] < map.json)"};
    }
  }
  if (a.output.empty()) throw Failure{kBadArguments, "--output=PATH is required"};
  if (a.format != "png" && a.format != "svg" && a.format != "pdf")
    throw Failure{kBadArguments, "--format: expected png, svg or pdf, got '" + a.format + "'"};
  return a;
}

// A fresh file next to `path` (same directory, so rename() cannot cross file systems).
std::string make_temporary(const std::string& path) {
  const size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  std::string tmp = dir + "." + base + ".tmp-XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) throw Failure{kCannotWrite, "cannot write " + path + ": " + std::strerror(errno)};
  // mkstemp's 0600 would stay on the picture after the rename: give it a new file's mode.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  ::close(fd);
  return tmp;
}

void draw(const moro::picture::MapDocument& d, const Arguments& a, const std::string& file) {
  moro::picture::RenderOptions ro;
  ro.width = a.width;
  ro.height = a.height;
  ro.log_scale = a.log;
  cairo_surface_t* surface =
      a.format == "png"   ? cairo_image_surface_create(CAIRO_FORMAT_RGB24, a.width, a.height)
      : a.format == "svg" ? cairo_svg_surface_create(file.c_str(), a.width, a.height)
                          : cairo_pdf_surface_create(file.c_str(), a.width, a.height);
  cairo_t* cr = cairo_create(surface);
  moro::picture::render_map(cr, d, ro);
  cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  if (status == CAIRO_STATUS_SUCCESS && a.format == "png")
    status = cairo_surface_write_to_png(surface, file.c_str());
  cairo_surface_finish(surface);
  if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    throw Failure{kCannotWrite,
                  "cannot write " + a.output + ": cairo: " + cairo_status_to_string(status)};
}

// The temporary being drawn, removed if a signal (moro-cli interrupted by Ctrl-C, a job killed)
// ends the helper before the rename: no half-written picture is left behind then either.
char g_temporary[4096] = "";

void remove_temporary_and_die(int sig) {
  if (g_temporary[0] != '\0') ::unlink(g_temporary);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

// cairo and fontconfig keep font caches until exit; freeing them keeps LeakSanitizer (the
// sanitizer build of the tests) quiet about memory that is not leaked in any useful sense.
struct ReleaseFontCaches {
  ~ReleaseFontCaches() {
    cairo_debug_reset_static_data();
    FcFini();
  }
};

}  // namespace

int main(int argc, char** argv) {
  const ReleaseFontCaches release;
  std::string temporary;
  try {
    const Arguments a = parse_arguments(argc, argv);
    const std::string input{std::istreambuf_iterator<char>(std::cin),
                            std::istreambuf_iterator<char>()};
    moro::picture::MapDocument d;
    try {
      d = moro::picture::parse_map_document(input);
    } catch (const std::runtime_error& e) {
      throw Failure{kBadDocument, e.what()};
    }
    if (a.log && d.measure == "rank")
      throw Failure{kBadArguments, "--log: not for the rank measure (its colours are discrete)"};
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) ::signal(sig, remove_temporary_and_die);
    temporary = make_temporary(a.output);
    if (temporary.size() < sizeof g_temporary)
      std::memcpy(g_temporary, temporary.c_str(), temporary.size() + 1);
    draw(d, a, temporary);
    if (std::rename(temporary.c_str(), a.output.c_str()) != 0)
      throw Failure{kCannotWrite, "cannot write " + a.output + ": " + std::strerror(errno)};
    g_temporary[0] = '\0';
    return 0;
  } catch (const Failure& f) {
    if (!temporary.empty()) std::remove(temporary.c_str());
    std::cerr << "moro-cli-map: error: " << f.message << "\n";
    return f.code;
  } catch (const std::exception& e) {
    if (!temporary.empty()) std::remove(temporary.c_str());
    std::cerr << "moro-cli-map: error: internal: " << e.what() << "\n";
    return kCannotWrite;
  }
}
