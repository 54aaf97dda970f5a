// Lines of a file descriptor (stdin), read in large blocks for streams of configurations.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace moro::cli {

// Longest stdin line taken as a configuration; a longer one is an error as soon as it is seen.
constexpr size_t kMaxLine = 1 << 20;

// Each read returns what is available, so a producer writing one line at a time is served at
// once. `idle` runs before a read that would wait (the results so far go out then, so the tool
// works as a filter in a live pipeline).
class LineReader {
 public:
  LineReader(int fd, std::function<void()> idle);

  // The next line [b, e) without its '\n'; false at end of input. `too_long` when the line
  // exceeds kMaxLine (its rest is not read). Throws std::runtime_error on a read error.
  bool next(const char*& b, const char*& e, bool& too_long);

 private:
  int fd_;
  std::function<void()> idle_;
  std::vector<char> buf_;
  size_t pos_ = 0, end_ = 0;
  bool eof_ = false;
};

}  // namespace moro::cli
