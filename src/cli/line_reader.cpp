#include "line_reader.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace moro::cli {

LineReader::LineReader(int fd, std::function<void()> idle)
    : fd_(fd), idle_(std::move(idle)), buf_(1 << 16) {}

bool LineReader::next(const char*& b, const char*& e, bool& too_long) {
  too_long = false;
  for (;;) {
    const char* data = buf_.data();
    if (const void* nl = std::memchr(data + pos_, '\n', end_ - pos_)) {
      b = data + pos_;
      e = static_cast<const char*>(nl);
      pos_ = static_cast<size_t>(e - data) + 1;
      return true;
    }
    if (eof_) {
      if (pos_ == end_) return false;
      b = data + pos_;
      e = data + end_;
      pos_ = end_;
      return true;
    }
    if (pos_ > 0) {
      std::memmove(buf_.data(), data + pos_, end_ - pos_);
      end_ -= pos_;
      pos_ = 0;
    }
    if (end_ > kMaxLine) {
      too_long = true;
      return true;
    }
    if (end_ == buf_.size()) buf_.resize(buf_.size() * 2);
    pollfd ready{fd_, POLLIN, 0};
    if (::poll(&ready, 1, 0) == 0) idle_();
    const ssize_t got = ::read(fd_, buf_.data() + end_, buf_.size() - end_);
    if (got < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("stdin: read error: " + std::string(std::strerror(errno)));
    }
    if (got == 0) eof_ = true;
    end_ += static_cast<size_t>(got);
  }
}

}  // namespace moro::cli
