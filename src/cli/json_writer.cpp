#include "json_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#ifdef MORO_HAVE_DRAGONBOX
#include <dragonbox/dragonbox.h>
#endif

namespace moro::cli {

#ifdef MORO_HAVE_DRAGONBOX
namespace {
constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

inline void write4(char* p, std::uint32_t v) {  // v < 10^4, exactly 4 digits
  std::memcpy(p, kPairs + 2 * (v / 100), 2);
  std::memcpy(p + 2, kPairs + 2 * (v % 100), 2);
}
inline void write8(char* p, std::uint32_t v) {  // v < 10^8, exactly 8 digits
  write4(p, v / 10000);
  write4(p + 4, v % 10000);
}

// Number of decimal digits of s, 1 <= s < 10^17.
inline int digit_count(std::uint64_t s) {
  static constexpr std::uint64_t kPow10[] = {1,
                                             10,
                                             100,
                                             1000,
                                             10000,
                                             100000,
                                             1000000,
                                             10000000,
                                             100000000,
                                             1000000000,
                                             10000000000,
                                             100000000000,
                                             1000000000000,
                                             10000000000000,
                                             100000000000000,
                                             1000000000000000,
                                             10000000000000000,
                                             100000000000000000};
  const int t = (64 - __builtin_clzll(s)) * 1233 >> 12;  // floor(log10(2^bits))
  return t + (s >= kPow10[t]);
}

// Writes the n digits of s (< 10^17) to q[0..n): 17 zero-padded digits ending at q + n, so the
// padding lands in q[n-17..0), which the caller overwrites or ignores. Stores only: reading
// back bytes just stored in other sizes would stall on store forwarding.
inline void write_digits(char* q, std::uint64_t s, int n) {
  char* d = q + n - 17;
  d[0] = static_cast<char>('0' + s / 10000000000000000u);
  write8(d + 1, static_cast<std::uint32_t>(s / 100000000 % 100000000));
  write8(d + 9, static_cast<std::uint32_t>(s % 100000000));
}

// The text std::to_chars(first, last, v) writes (shortest round-trip digits, fixed or scientific
// whichever is shorter, fixed on ties), with the digits from Dragonbox: about 27 ns a number
// against 45 for libstdc++'s Ryu path. Returns nullptr where that text is not simply the digits
// laid out: zero, and |v| >= 2^53 (fixed there prints the exact integer, not digits and zeros).
// p must have 17 writable bytes before it and 32 after.
char* shortest_chars(char* p, double v) {
  if (v == 0 || std::abs(v) >= 0x1p53) return nullptr;
  const auto dec = jkj::dragonbox::to_decimal(v);
  const std::uint64_t s = dec.significand;
  const int n = digit_count(s);
  const int x = dec.exponent + n - 1;  // v = d.ddd * 10^x
  const int ax = x < 0 ? -x : x;
  const int sci_len = n + (n > 1) + 2 + (ax >= 100 ? 3 : 2);
  const int fixed_len = x >= n - 1 ? x + 1 : x >= 0 ? n + 1 : n + 1 - x;
  char* const start = p;
  p += dec.is_negative;
  char* end;
  if (fixed_len <= sci_len && x >= n - 1) {  // an integer below 2^53: its digits, then zeros
    write_digits(p, s, n);
    for (int i = n; i <= x; ++i) p[i] = '0';
    end = p + x + 1;
  } else if (fixed_len <= sci_len && x >= 0) {  // ddd.ddd: digits moved left by one for the point
    write_digits(p + 1, s, n);
    for (int i = 0; i <= x; ++i) p[i] = p[i + 1];
    p[x + 1] = '.';
    end = p + n + 1;
  } else if (fixed_len <= sci_len) {  // 0.000ddd (at most 3 zeros: else scientific is shorter)
    write_digits(p + 1 - x, s, n);
    p[0] = '0';
    p[1] = '.';
    for (int i = 2; i < 1 - x; ++i) p[i] = '0';
    end = p + 1 - x + n;
  } else {  // d.ddde+xx
    write_digits(p + 1, s, n);
    p[0] = p[1];
    if (n > 1) {
      p[1] = '.';
      end = p + n + 1;
    } else {
      end = p + 1;
    }
    *end++ = 'e';
    *end++ = x < 0 ? '-' : '+';
    if (ax >= 100) *end++ = static_cast<char>('0' + ax / 100);
    *end++ = static_cast<char>('0' + ax / 10 % 10);
    *end++ = static_cast<char>('0' + ax % 10);
  }
  *start = dec.is_negative ? '-' : *start;  // no branch on the sign: it is as random as data
  return end;
}
}  // namespace
#endif

namespace {
// Writes the text of v (as append_number) at dst and returns its end. The text is at most 48
// bytes (24 in the shortest form); dst needs room for it and for at least 32 bytes.
inline char* put_number(char* dst, double v, int precision) {
  if (!std::isfinite(v)) {
    std::memcpy(dst, "null", 4);
    return dst + 4;
  }
  v += 0.0;      // -0 prints as 0
  if (v == 0) {  // structural zeros are common in Jacobians; to_chars' slow path for them
    *dst = '0';
    return dst + 1;
  }
  char space[80];
  char* const buf = space + 24;  // room before it for shortest_chars' digit padding
  char* end = nullptr;
#ifdef MORO_HAVE_DRAGONBOX
  if (precision == 0) end = shortest_chars(buf, v);
#endif
  if (!end)
    end = precision > 0 ? std::to_chars(buf, buf + 48, v, std::chars_format::general, precision).ptr
                        : std::to_chars(buf, buf + 48, v).ptr;
  // A fixed-size copy (two 16-byte moves) instead of one of the text's length.
  std::memcpy(dst, buf, 32);
  if (end - buf > 32) std::memcpy(dst + 32, buf + 32, static_cast<size_t>(end - buf - 32));
  return dst + (end - buf);
}

// Numbers of a row per append: one bounds check and copy into the string instead of one per
// number (the appends were 11% of a JSON Jacobian stream).
constexpr Eigen::Index kRowChunk = 16;
constexpr size_t kNumberRoom = 56;  // per number: a comma and at most 48 bytes of text
}  // namespace

void append_number(std::string& out, double v, int precision) {
  char text[kNumberRoom];
  out.append(text, static_cast<size_t>(put_number(text, v, precision) - text));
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
  // A short key without escapes goes out in one append with its quotes and colon: a record has
  // a dozen keys, and appending them a character at a time was 10% of a rank stream.
  constexpr size_t kShort = 48;
  separate();
  if (name.size() <= kShort && plain_text(name)) {
    char buf[kShort + 3];
    char* p = buf;
    *p++ = '"';
    std::memcpy(p, name.data(), name.size());
    p += name.size();
    *p++ = '"';
    *p++ = ':';
    out_.append(buf, static_cast<size_t>(p - buf));
  } else {
    write_string(name);
    out_.push_back(':');
  }
  after_key_ = true;
  return *this;
}

void JsonWriter::number(double v) {
  append_number(out_, v, precision_);
}

JsonWriter& JsonWriter::value(double v) {
  separate();
  number(v);
  return *this;
}

JsonWriter& JsonWriter::value(long v) {
  separate();
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out_.append(buf, static_cast<size_t>(res.ptr - buf));
  return *this;
}

JsonWriter& JsonWriter::value(int v) {
  return value(static_cast<long>(v));
}
JsonWriter& JsonWriter::value(unsigned long v) {
  separate();
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out_.append(buf, static_cast<size_t>(res.ptr - buf));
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

bool JsonWriter::plain_text(std::string_view s) {
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == '"' || c == '\\') return false;
  }
  return true;
}

void JsonWriter::write_string(std::string_view s) {
  out_.push_back('"');
  if (plain_text(s)) {
    out_.append(s);
    out_.push_back('"');
    return;
  }
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out_ += "\\\"";
        break;
      case '\\':
        out_ += "\\\\";
        break;
      case '\n':
        out_ += "\\n";
        break;
      case '\t':
        out_ += "\\t";
        break;
      case '\r':
        out_ += "\\r";
        break;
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
  char text[kRowChunk * kNumberRoom];
  for (Eigen::Index i = 0; i < v.size(); i += kRowChunk) {
    char* p = text;
    for (Eigen::Index k = i; k < std::min(v.size(), i + kRowChunk); ++k) {
      if (k) *p++ = ',';
      p = put_number(p, v(k), precision_);
    }
    out_.append(text, static_cast<size_t>(p - text));
  }
  out_.push_back(']');
  return *this;
}

JsonWriter& JsonWriter::matrix(const Eigen::Ref<const Eigen::MatrixXd>& M) {
  separate();
  out_.push_back('[');
  char text[kRowChunk * kNumberRoom + 2];
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    char* p = text;
    if (r) *p++ = ',';
    *p++ = '[';
    for (Eigen::Index c = 0; c < M.cols(); ++c) {
      if (c) *p++ = ',';
      if (c && c % kRowChunk == 0) {  // a long row: flush the chunk
        out_.append(text, static_cast<size_t>(p - text));
        p = text;
      }
      p = put_number(p, M(r, c), precision_);
    }
    *p++ = ']';
    out_.append(text, static_cast<size_t>(p - text));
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
