#include "json_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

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

#ifndef __SSE2__                                // write16 below has an SSE2 form
inline void write4(char* p, std::uint32_t v) {  // v < 10^4, exactly 4 digits
  std::memcpy(p, kPairs + 2 * (v / 100), 2);
  std::memcpy(p + 2, kPairs + 2 * (v % 100), 2);
}
inline void write8(char* p, std::uint32_t v) {  // v < 10^8, exactly 8 digits
  write4(p, v / 10000);
  write4(p + 4, v % 10000);
}
#endif

constexpr std::uint64_t kPow10[] = {1,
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

// Number of decimal digits of s, 1 <= s < 10^17.
inline int digit_count(std::uint64_t s) {
  const int t = (64 - __builtin_clzll(s)) * 1233 >> 12;  // floor(log10(2^bits))
  return t + (s >= kPow10[t]);
}

// The text is written with stores only, front to back, never read back: a load of bytes just
// stored in other sizes cannot be forwarded from the stores and waits for them (that, and a
// copy of the finished text, was most of the time of a number).

// Writes digits 2..17 of d (d < 10^17, 17 digits with leading zeros) at q[0..16).
inline void write16(char* q, std::uint64_t d) {
  const std::uint64_t r = d % 10000000000000000u;
#ifdef __SSE2__
  // All 16 digits side by side in one register, one 16-byte store: a quarter of the instructions
  // of pairs from a table. Each step splits every number of a lane in two by a multiply-high
  // with a rounded-up reciprocal, exact in the range noted (checked against division on every
  // value of each half, and through the formatted numbers by tests/unit/test_json_number.cpp).
  const __m128i v = _mm_set_epi64x(static_cast<long long>(r % 100000000),
                                   static_cast<long long>(r / 100000000));  // two 8-digit halves
  // 4 + 4 digits: q = v * ceil(2^45 / 10^4) >> 45 for v < 10^8.
  const __m128i q4 = _mm_srli_epi64(_mm_mul_epu32(v, _mm_set1_epi64x(0xd1b71759)), 45);
  const __m128i r4 = _mm_sub_epi32(v, _mm_mul_epu32(q4, _mm_set1_epi64x(10000)));
  // The four 4-digit numbers in order in 16-bit lanes 0-3.
  const __m128i x = _mm_shuffle_epi32(_mm_or_si128(q4, _mm_slli_epi64(r4, 16)), 0xd8);
  // 2 + 2 digits: q = (x * 5243 >> 19) for x < 10^4, as a 16-bit multiply-high by 5243 * 8.
  const __m128i q2 = _mm_srli_epi16(_mm_mulhi_epu16(x, _mm_set1_epi16(-23592)), 6);  // 41944
  const __m128i r2 = _mm_sub_epi16(x, _mm_mullo_epi16(q2, _mm_set1_epi16(100)));
  const __m128i y = _mm_unpacklo_epi16(q2, r2);  // the eight 2-digit numbers in order
  // Tens and units: t = y * 103 >> 10 for y < 100.
  const __m128i t = _mm_srli_epi16(_mm_mullo_epi16(y, _mm_set1_epi16(103)), 10);
  const __m128i u = _mm_sub_epi16(y, _mm_mullo_epi16(t, _mm_set1_epi16(10)));
  const __m128i digits = _mm_or_si128(t, _mm_slli_epi16(u, 8));  // bytes: t0 u0 t1 u1 ...
  _mm_storeu_si128(reinterpret_cast<__m128i*>(q), _mm_add_epi8(digits, _mm_set1_epi8('0')));
#else
  write8(q, static_cast<std::uint32_t>(r / 100000000));
  write8(q + 8, static_cast<std::uint32_t>(r % 100000000));
#endif
}

// Writes the first of the n digits of s (< 10^17) at `first`, the others at rest[0..16), then
// zeros up to rest + 16: the caller's end keeps those an integer needs and leaves the rest out.
__attribute__((always_inline)) inline void write_split(char* first, char* rest, std::uint64_t s,
                                                       int n) {
  const std::uint64_t d = s * kPow10[17 - n];
  *first = static_cast<char>('0' + d / 10000000000000000u);
  write16(rest, d);
}

// The n digits of s (< 10^17) at q, then 17 - n zeros (q needs 17 writable bytes).
__attribute__((always_inline)) inline void write_digits(char* q, std::uint64_t s, int n) {
  write_split(q, q + 1, s, n);
}

// Whether shortest_chars lays out v's digits: v is not 0 and |v| < 2^53 (false for inf and NaN).
inline bool has_shortest_digits(double v) {
  return v != 0 && std::abs(v) < 0x1p53;
}

// Shortest digits of v (has_shortest_digits(v)): v = (-1)^negative * significand * 10^exponent.
struct Decimal {
  std::uint64_t significand;
  int exponent;
  bool negative;
};
inline Decimal decimal(double v) {
  const auto dec = jkj::dragonbox::to_decimal(v);
  return {dec.significand, dec.exponent, dec.is_negative};
}

// The text of `dec` laid out as std::to_chars does; p needs 40 writable bytes.
char* layout(char* p, const Decimal& dec) {
  const std::uint64_t s = dec.significand;
  const int n = digit_count(s);
  const int x = dec.exponent + n - 1;  // v = d.ddd * 10^x
  const int ax = x < 0 ? -x : x;
  const int sci_len = n + (n > 1) + 2 + (ax >= 100 ? 3 : 2);
  const int fixed_len = x >= n - 1 ? x + 1 : x >= 0 ? n + 1 : n + 1 - x;
  *p = '-';  // kept only if negative: no branch on the sign, it is as random as data
  p += dec.negative;
  if (fixed_len <= sci_len && x >= n - 1) {  // an integer below 2^53 (x <= 15): digits, zeros
    write_digits(p, s, n);
    return p + x + 1;
  }
  if (fixed_len <= sci_len && x < 0) {  // 0.000ddd (at most 3 zeros: else scientific is shorter)
    std::memcpy(p, "0.000", 5);
    write_digits(p + 1 - x, s, n);
    return p + 1 - x + n;
  }
  // d.ddd (fixed with x = 0, or scientific) or ddd.ddd: the first x + 1 digits, the point, the
  // rest.
  const int lead = fixed_len <= sci_len ? x + 1 : 1;
  char* end;
  if (lead == 1) {
    write_split(p, p + 2, s, n);
    p[1] = '.';
    end = n > 1 ? p + n + 1 : p + 1;
  } else {  // |v| >= 10 with a fraction: the integer part and the fraction apart
    const std::uint64_t scale = kPow10[n - lead];
    write_digits(p, s / scale, lead);
    write_digits(p + lead, s % scale + scale, n - lead + 1);  // a leading 1 keeps the zeros
    p[lead] = '.';                                            // over that 1
    end = p + n + 1;
  }
  if (fixed_len <= sci_len) return end;
  *end++ = 'e';
  *end++ = x < 0 ? '-' : '+';
  if (ax >= 100) *end++ = static_cast<char>('0' + ax / 100);
  std::memcpy(end, kPairs + 2 * (ax % 100), 2);
  return end + 2;
}

// The text std::to_chars(first, last, v) writes (shortest round-trip digits, fixed or scientific
// whichever is shorter, fixed on ties), with the digits from Dragonbox. Returns nullptr where
// that text is not simply the digits laid out: zero, and |v| >= 2^53 (fixed there prints the
// exact integer, not digits and zeros). p needs 40 writable bytes; the text is at most 24.
char* shortest_chars(char* p, double v) {
  return has_shortest_digits(v) ? layout(p, decimal(v)) : nullptr;
}
}  // namespace
#endif

namespace {
// Writes the text of v (as append_number) at dst and returns its end. The text is at most 48
// bytes (24 in the shortest form); dst needs room for it and for at least 40 bytes.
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
#ifdef MORO_HAVE_DRAGONBOX
  if (precision == 0)
    if (char* end = shortest_chars(dst, v)) return end;
#endif
  return precision > 0 ? std::to_chars(dst, dst + 48, v, std::chars_format::general, precision).ptr
                       : std::to_chars(dst, dst + 48, v).ptr;
}

// Numbers of a row per append: one bounds check and copy into the string instead of one per
// number (the appends were 11% of a JSON Jacobian stream).
constexpr Eigen::Index kRowChunk = 16;
constexpr size_t kNumberRoom = 56;  // per number: a comma and at most 48 bytes of text

// Writes v[0], v[stride], ... (count <= kRowChunk numbers) as "a,b,c" at dst and returns the end;
// dst needs kNumberRoom bytes a number. The shortest digits of all numbers are found first, then
// laid out: a number's place depends on the length of the one before it, so one at a time the
// whole digit search would wait for the number before; found first, the searches overlap.
inline char* put_row(char* dst, const double* v, Eigen::Index count, Eigen::Index stride,
                     int precision) {
#ifdef MORO_HAVE_DRAGONBOX
  if (precision == 0) {
    Decimal dec[kRowChunk];
    bool digits[kRowChunk];
    for (Eigen::Index k = 0; k < count; ++k) {
      const double x = v[k * stride];
      digits[k] = has_shortest_digits(x);  // false for inf and NaN too
      if (digits[k]) dec[k] = decimal(x);
    }
    for (Eigen::Index k = 0; k < count; ++k) {
      if (k) *dst++ = ',';
      dst = digits[k] ? layout(dst, dec[k]) : put_number(dst, v[k * stride], 0);
    }
    return dst;
  }
#endif
  for (Eigen::Index k = 0; k < count; ++k) {
    if (k) *dst++ = ',';
    dst = put_number(dst, v[k * stride], precision);
  }
  return dst;
}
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
  char text[kRowChunk * kNumberRoom + 1];
  for (Eigen::Index i = 0; i < v.size(); i += kRowChunk) {
    char* p = text;
    if (i) *p++ = ',';
    p = put_row(p, v.data() + i * v.innerStride(), std::min(kRowChunk, v.size() - i),
                v.innerStride(), precision_);
    out_.append(text, static_cast<size_t>(p - text));
  }
  out_.push_back(']');
  return *this;
}

JsonWriter& JsonWriter::matrix(const Eigen::Ref<const Eigen::MatrixXd>& M) {
  separate();
  out_.push_back('[');
  char text[kRowChunk * kNumberRoom + 3];
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    char* p = text;
    if (r) *p++ = ',';
    *p++ = '[';
    for (Eigen::Index c = 0; c < M.cols(); c += kRowChunk) {  // a long row: chunk by chunk
      if (c) {
        *p++ = ',';
        out_.append(text, static_cast<size_t>(p - text));
        p = text;
      }
      p = put_row(p, M.data() + r + c * M.outerStride(), std::min(kRowChunk, M.cols() - c),
                  M.outerStride(), precision_);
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
