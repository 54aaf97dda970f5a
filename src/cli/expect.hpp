// --expect=FILE: the stream's configurations come from the records of a golden JSON Lines file,
// and each recomputed record is compared with its golden one (record_compare.hpp) instead of
// being printed. run_stream calls next() through for_each_input, check() once a record's JSON
// text is complete, and finish() after the last record.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "configuration.hpp"
#include "record_compare.hpp"
#include "record_sink.hpp"

namespace moro::cli {

// --atol and --rtol, for --expect and `moro-cli diff`.
void add_tolerance_options(CLI::App* sub, double& atol, double& rtol);

// The records of a JSON Lines file: every line but blank ones and '#' comments, each a JSON
// object, else ConfigError "FILE:LINE: expected ..."; none at all is an error too. A file that
// cannot be read is std::runtime_error (exit 5).
struct JsonRecord {
  long line;
  nlohmann::ordered_json value;
};
std::vector<JsonRecord> read_json_lines(const std::string& path);

class Expect {
 public:
  // Null without --expect (path empty); `json`: the report as JSON Lines.
  static std::unique_ptr<Expect> open(const std::string& path, const Tolerance& tol, bool json);

  // The next golden record's configuration ("q"; "qd" / "v" where present and with_qd / with_v:
  // the command takes them as input) and its line;
  // false after the last. Throws ConfigError "FILE:LINE" for a record without a valid "q".
  bool next(ParsedLine& p, long& line, bool with_qd, bool with_v);
  const std::string& path() const { return path_; }

  // The record just written at out[from..] is compared with the next golden one not yet checked
  // (records are checked in order) and replaced there by its report block (nothing when they
  // agree).
  void check(std::string& out, size_t from);

  // Writes the summary; throws CheckFailed when a record differs.
  void finish(Output& out);

 private:
  Expect(std::string path, const Tolerance& tol, bool json);
  std::string path_;
  Tolerance tol_;
  std::vector<JsonRecord> records_;
  size_t next_ = 0;     // the record next() gives
  size_t checked_ = 0;  // the record check() compares with
  CompareReport report_;
};

}  // namespace moro::cli
