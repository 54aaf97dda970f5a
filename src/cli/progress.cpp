#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace moro::cli {

void progress_bar(const char* label, double fraction) {
  const int width = 30, done = static_cast<int>(fraction * width + 0.5);
  if (fraction >= 1.0) {
    std::fputs("\r\033[K", stderr);
  } else {
    std::fprintf(stderr, "\r%s [%.*s%*s] %3d%%", label, done, "##############################",
                 width - done, "", static_cast<int>(fraction * 100));
  }
  std::fflush(stderr);
}

std::function<void(double)> terminal_progress(const char* label) {
  if (!isatty(STDERR_FILENO)) return {};
  return [label](double f) { progress_bar(label, f); };
}

}  // namespace moro::cli
