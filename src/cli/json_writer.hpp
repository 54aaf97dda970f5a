// A small, fast JSON Lines writer: appends compact JSON to a string buffer. Numbers print with
// std::to_chars (shortest round-trip, or N significant digits); NaN and infinity print as null.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace moro::cli {

class JsonWriter {
 public:
  // precision: significant digits, or 0 for the shortest text that round-trips.
  JsonWriter(std::string& out, int precision) : out_(out), precision_(precision) {}

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view name);
  JsonWriter& value(double v);
  JsonWriter& value(int v);
  JsonWriter& value(long v);
  JsonWriter& value(unsigned long v);
  JsonWriter& value(bool v);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& null();
  // A vector as a flat array; a matrix as a list of its rows.
  JsonWriter& vector(const Eigen::Ref<const Eigen::VectorXd>& v);
  JsonWriter& matrix(const Eigen::Ref<const Eigen::MatrixXd>& M);
  // A matrix as a list of its columns (e.g. basis vectors).
  JsonWriter& columns(const Eigen::Ref<const Eigen::MatrixXd>& M);
  JsonWriter& strings(const std::vector<std::string>& items);
  JsonWriter& integers(const std::vector<int>& items);
  // Appends fields written beforehand ("k":v,... without braces, see constant_fields) to the
  // open object, after at least one field of it.
  JsonWriter& fields(std::string_view text) {
    out_.push_back(',');
    out_.append(text);
    return *this;
  }
  // Ends the record: a newline after the top-level object.
  void end_line() { out_.push_back('\n'); }

 private:
  void separate();
  void number(double v);
  void write_string(std::string_view s);
  // Nothing in s to escape.
  static bool plain_text(std::string_view s);
  std::string& out_;
  int precision_;
  std::vector<bool> first_;  // per open container: nothing written in it yet
  bool after_key_ = false;
};

// Formats one number as the JSON writer does (for tables and messages too).
void append_number(std::string& out, double v, int precision);

}  // namespace moro::cli
