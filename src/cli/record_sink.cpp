#include "record_sink.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace moro::cli {

void Output::flush() {
  if (mark_ == 0) return;
  if (std::fwrite(buf_.data(), 1, mark_, stdout) != mark_ || std::fflush(stdout) != 0)
    throw std::runtime_error(std::string("cannot write to standard output: ") +
                             std::strerror(errno));
  buf_.erase(0, mark_);
  mark_ = 0;
}

}  // namespace moro::cli
