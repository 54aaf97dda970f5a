// libFuzzer target: a configuration line (first byte: joint count 1..9) parses to n finite values
// or yields an "expected ..." message; never a throw, crash or sanitizer report.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int n = 1 + data[0] % 9;
  const char* begin = reinterpret_cast<const char*>(data + 1);
  std::vector<double> out;
  const std::string err = moro::cli::parse_configuration(begin, begin + (size - 1), n, out);
  if (err.empty()) {
    if (static_cast<int>(out.size()) != n) std::abort();
    for (const double v : out)
      if (!std::isfinite(v)) std::abort();
  } else if (err.rfind("expected ", 0) != 0) {
    std::abort();
  }
  return 0;
}
