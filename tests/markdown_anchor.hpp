// GitHub's anchor of a Markdown heading, shared by the docs tests of both test programs.
#pragma once

#include <string>

namespace moro::test {

// Lower case, spaces to '-', punctuation dropped (non-ASCII bytes kept).
inline std::string anchor(const std::string& heading) {
  std::string a;
  for (unsigned char c : heading) {
    if (c >= 'A' && c <= 'Z')
      a += static_cast<char>(c - 'A' + 'a');
    else if (c == ' ')
      a += '-';
    else if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c >= 0x80)
      a += static_cast<char>(c);
  }
  return a;
}

}  // namespace moro::test
