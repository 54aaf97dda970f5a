// Text for messages (numbers, "did you mean" distances), and the magnitude bound every number of
// a robot model obeys.
#pragma once

#include <cstddef>
#include <string>

namespace moro {

// Lengths and angles beyond this can only be typos; the bound keeps every frame origin and
// Jacobian entry finite (no overflow to inf in forward() or the SVDs).
inline constexpr double kMaxModelMagnitude = 1e100;
// The bound as messages and docs write it (number_text would say 1e+100).
inline constexpr const char* kMaxModelMagnitudeText = "1e100";

// The shortest text that reads back as exactly v (std::to_chars without a precision):
// 0.1 -> "0.1", 1e308 -> "1e+308", -0.75 -> "-0.75"; NaN and infinity as "nan", "inf", "-inf".
std::string number_text(double v);

// Levenshtein distance between a and b, for "did you mean" hints on misspelt keys and options.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace moro
