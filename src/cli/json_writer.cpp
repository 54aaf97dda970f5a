#include "json_writer.hpp"

#include <charconv>
#include <cmath>

namespace moro::cli {

void append_number(std::string& out, double v, int precision) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  v += 0.0;  // -0 prints as 0
  char buf[40];
  const auto res = precision > 0
                       ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision)
                       : std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

void JsonWriter::separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_.push_back(',');
    first_.back() = false;
  }
}

JsonWriter& JsonWriter::begin_object() {
  separate();
  out_.push_back('{');
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::end_object() {
  out_.push_back('}');
  first_.pop_back();
  return *this;
}

JsonWriter& JsonWriter::begin_array() {
  separate();
  out_.push_back('[');
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::end_array() {
  out_.push_back(']');
  first_.pop_back();
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
  separate();
  write_string(name);
  out_.push_back(':');
  after_key_ = true;
  return *this;
}

void JsonWriter::number(double v) { append_number(out_, v, precision_); }

JsonWriter& JsonWriter::value(double v) {
  separate();
  number(v);
  return *this;
}

JsonWriter& JsonWriter::value(long v) {
  separate();
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out_.append(buf, res.ptr);
  return *this;
}

JsonWriter& JsonWriter::value(int v) { return value(static_cast<long>(v)); }
JsonWriter& JsonWriter::value(unsigned long v) {
  separate();
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out_.append(buf, res.ptr);
  return *this;
}

JsonWriter& JsonWriter::value(bool v) {
  separate();
  out_ += v ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view s) {
  separate();
  write_string(s);
  return *this;
}

void JsonWriter::write_string(std::string_view s) {
  out_.push_back('"');
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out_ += "\\\""; break;
      case '\\': out_ += "\\\\"; break;
      case '\n': out_ += "\\n"; break;
      case '\t': out_ += "\\t"; break;
      case '\r': out_ += "\\r"; break;
      default:
        if (c < 0x20) {
          static const char* hex = "0123456789abcdef";
          out_ += "\\u00";
          out_.push_back(hex[c >> 4]);
          out_.push_back(hex[c & 15]);
        } else {
          out_.push_back(ch);
        }
    }
  }
  out_.push_back('"');
}

JsonWriter& JsonWriter::null() {
  separate();
  out_ += "null";
  return *this;
}

JsonWriter& JsonWriter::vector(const Eigen::Ref<const Eigen::VectorXd>& v) {
  separate();
  out_.push_back('[');
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) out_.push_back(',');
    number(v(i));
  }
  out_.push_back(']');
  return *this;
}

JsonWriter& JsonWriter::matrix(const Eigen::Ref<const Eigen::MatrixXd>& M) {
  separate();
  out_.push_back('[');
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    out_ += r ? ",[" : "[";
    for (Eigen::Index c = 0; c < M.cols(); ++c) {
      if (c) out_.push_back(',');
      number(M(r, c));
    }
    out_.push_back(']');
  }
  out_.push_back(']');
  return *this;
}

JsonWriter& JsonWriter::columns(const Eigen::Ref<const Eigen::MatrixXd>& M) {
  return matrix(M.transpose());
}

JsonWriter& JsonWriter::strings(const std::vector<std::string>& items) {
  begin_array();
  for (const auto& s : items) value(std::string_view(s));
  return end_array();
}

JsonWriter& JsonWriter::integers(const std::vector<int>& items) {
  begin_array();
  for (int i : items) value(i);
  return end_array();
}

}  // namespace moro::cli
