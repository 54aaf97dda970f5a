// Writing an output file whole or not at all: a temporary in the same directory, renamed onto the
// target once everything is written (a failed write leaves any existing file as it was).
#pragma once

#include <string>

namespace moro::cli {

// Writes `text` to `path` through "PATH.tmp.XXXXXX" and rename(2). Throws std::runtime_error
// "cannot write 'PATH': REASON" (strerror) after removing the temporary.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace moro::cli
