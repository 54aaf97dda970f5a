// Where records go: complete records are written to stdout in large chunks; a failing record
// leaves nothing (commit/rollback), and flush() sends what is complete.
#pragma once

#include <string>

namespace moro::cli {

class Output {
 public:
  Output() { buf_.reserve(1 << 17); }
  std::string& buffer() { return buf_; }
  // The text appended since the last commit/rollback is a complete record.
  void commit() {
    mark_ = buf_.size();
    if (buf_.size() >= (1 << 16)) flush();
  }
  // Drops the text appended since the last commit.
  void rollback() { buf_.resize(mark_); }
  // Writes the committed records; throws std::runtime_error when stdout cannot be written.
  void flush();

 private:
  std::string buf_;
  size_t mark_ = 0;
};

}  // namespace moro::cli
