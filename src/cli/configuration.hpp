// The one configuration grammar, shared by --q, stdin lines and the number-list options:
//
//   line   := json-object | json-array | fields
//   fields := field ((',' | blanks) field)*       no empty field
//   field  := number                               plain decimal, read with std::from_chars
//           | expression                           (pi/2, 2*0.3; only where `expressions`: --q and
//                                                   the options, up to the next ',')
//   json-object := {"q": [numbers], ...}           "qd" / "v" arrays too where asked for
//   json-array  := [number, number, ...]
//
// Plain numbers take the fast path; an expression is evaluated only when a field is not one.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace moro::cli {

struct Grammar {
  bool expressions = false;  // --q and options: fields may be expressions
  bool qd = false;           // a JSON object may carry "qd" (velocity)
  bool v = false;            // a JSON object may carry "v" (velocity-ik)
  const char* item = "q";    // names values in messages: "for q2"; nullptr: "at position 2"
  // --deg: the fields (revolute joints) given in degrees, where an expression using pi is an
  // error (pi/2 would otherwise be read as pi/2 degrees); nullptr: none.
  const std::vector<bool>* degree_fields = nullptr;
};

struct ParsedLine {
  std::vector<double> q;
  std::optional<std::vector<double>> qd, v;
  bool object = false;  // the line was a JSON object
};

// Parses [begin, end) into out (cleared first). Returns an empty string on success, else what is
// wrong ("expected ..., got ..."). Checks that every value is finite; not the count.
std::string parse_line(const char* begin, const char* end, const Grammar& g, ParsedLine& out);

// Numbers or expressions separated by commas and/or blanks for an option; throws UsageError
// naming `option` (finite values only).
std::vector<double> parse_number_list(const std::string& text, const std::string& option);

// Rejects values of magnitude > 1e100 (as the robot's lengths: keeps every result finite): throws
// UsageError "OPTION: expected values of magnitude <= 1e100, got 1e+200 at position 2".
void check_magnitudes(const std::vector<double>& values, const std::string& option);

// The shortest text that reads back to v (as the JSON writer prints it), for messages.
std::string number_text(double v);

}  // namespace moro::cli
