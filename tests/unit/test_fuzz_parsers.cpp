// A seeded mutation fuzzer over the two text parsers, cheap enough for every test run: whatever
// the bytes, parse_robot returns a valid Robot or throws RobotFileError, and parse_configuration
// returns "" with n finite values or an "expected ..." message. Under ASan/UBSan in CI.
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <typeinfo>
#include <vector>

#include "common.hpp"
#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "moro/robot_file.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_fuzz_parsers {

namespace {

const std::vector<std::string>& robot_seeds() {
  static const std::vector<std::string> seeds = {
      "name: planar_2r\njoints:\n  - {type: revolute, a: 1}\n  - {type: revolute, a: 1}\n",
      "# Stanford-like\nname: arm\nangle_unit: deg\njoints:\n"
      "  - type: revolute\n    alpha: -90\n    d: 0.412\n    limits: [-170, 170]\n"
      "  - type: r\n    alpha: 90\n    d: 0.154\n    com: [0, 0.1, 0]\n"
      "  - type: prismatic\n    theta: -90\n    limits: [0.3, 1.2]\n"
      "  - {type: r, alpha: -90, name: wrist}\n"
      "base: {xyz: [0, 0, 0.5], rpy: [0, 0, 45]}\n"
      "tool: [[1,0,0,0],[0,1,0,0],[0,0,1,0.1],[0,0,0,1]]\n",
      "joints:\n- type: p\n  d: 0.1+0.05\n  com: [0, 0, -0.05]\n- type: r\n  a: sqrt(2)/2\n  "
      "theta: 2*pi/3\n"
      "tool:\n  xyz: [0, 0, 0.2]\n",
      "{joints: [{type: r, a: 0.5, alpha: pi/2}, {type: p, limits: [0, 1]}], base: "
      "[[0,-1,0,1],[1,0,0,2],[0,0,1,3],[0,0,0,1]]}\n",
      // Hostile but valid: names in UTF-8, radian angles beyond 2 pi (warnings), pi in lengths.
      "name: \"Gelenkarm \\u00e9\"\nangle_unit: degrees\njoints:\n"
      "  - {type: r, alpha: 90, d: pi/10, limits: [-170, 170], name: \"\u00e4\"}\n"
      "  - {type: p, theta: 90, limits: [0, pi], com: [1e100, 0, 0]}\n"
      "tool: {xyz: [0, 0, pi], rpy: [0, 90, 0]}\n",
      "angle_unit: radians\njoints:\n  - {type: r, alpha: 90, theta: -7, com: [0, 0, 1e-300]}\n"
      "base: {rpy: [0, 0, 90]}\n",
  };
  return seeds;
}

const char* const kYamlTokens[] = {"[",
                                   "]",
                                   "{",
                                   "}",
                                   ":",
                                   ": ",
                                   "- ",
                                   ",",
                                   "\n",
                                   "\n  ",
                                   "\t",
                                   "---\n",
                                   "...\n",
                                   "&a ",
                                   "*a",
                                   "!!str ",
                                   "!!map ",
                                   "!<x> ",
                                   "? ",
                                   "|\n",
                                   ">-\n",
                                   "'",
                                   "\"",
                                   "\\",
                                   "# c",
                                   "~",
                                   "<<: ",
                                   "%YAML 1.2\n",
                                   "%TAG ! x\n",
                                   "pi/0",
                                   "1e999",
                                   "nan",
                                   ".inf",
                                   "-",
                                   "1,2",
                                   "type",
                                   "joints",
                                   "alpha",
                                   "limits",
                                   "com",
                                   "base",
                                   "tool",
                                   "xyz",
                                   "rpy",
                                   "deg",
                                   "revolute",
                                   "prismatic",
                                   "0x1p3",
                                   "\xef\xbb\xbf",
                                   "\xff\xfe",
                                   "\x01",
                                   "[[[[[[[[",
                                   "]]]]]]]]",
                                   "{a: {b: {c: ",
                                   "\r\n",
                                   " ",
                                   "\"\\u00e9\"",
                                   "sqrt(-1)",
                                   "1e-400",
                                   "9e307*10",
                                   "_pi",
                                   "_e",
                                   "pi/2",
                                   "atan(1)",
                                   "sinh(1)",
                                   "1e308",
                                   "1.7e308",
                                   "-1e101",
                                   "1e100",
                                   "name: ",
                                   "\xc3\x28",
                                   "\xed\xa0\x80",
                                   "\"\\u0085\"",
                                   "\"\\t\"",
                                   "angle_unit: deg\n",
                                   "angle_unit: rad\n"};

std::string mutate(std::string s, std::mt19937_64& rng) {
  auto pick = [&](size_t n) {
    return std::uniform_int_distribution<size_t>(0, n == 0 ? 0 : n - 1)(rng);
  };
  const int rounds = 1 + static_cast<int>(pick(4));
  for (int r = 0; r < rounds; ++r) {
    const size_t at = pick(s.size() + 1);
    switch (pick(7)) {
      case 0:  // flip a bit
        if (!s.empty()) s[pick(s.size())] ^= static_cast<char>(1u << pick(8));
        break;
      case 1:  // insert a random byte
        s.insert(s.begin() + static_cast<long>(at), static_cast<char>(pick(256)));
        break;
      case 2:  // delete a run
        s.erase(std::min(at, s.size()), pick(8) + 1);
        break;
      case 3:  // truncate
        s.resize(std::min(at, s.size()));
        break;
      case 4: {  // duplicate a line
        const size_t b = s.rfind('\n', at == 0 ? 0 : at - 1), e = s.find('\n', at);
        const size_t lb = b == std::string::npos ? 0 : b + 1;
        const std::string line = s.substr(lb, (e == std::string::npos ? s.size() : e + 1) - lb);
        if (line.empty()) break;
        s.insert(lb, line.back() == '\n' ? line : line + "\n");
        break;
      }
      case 5:  // a YAML token
        s.insert(std::min(at, s.size()), kYamlTokens[pick(std::size(kYamlTokens))]);
        break;
      default: {  // splice a piece of another seed
        const std::string& o = robot_seeds()[pick(robot_seeds().size())];
        const size_t b = pick(o.size());
        s.insert(std::min(at, s.size()), o.substr(b, pick(40) + 1));
      }
    }
    if (s.size() > 8192) s.resize(8192);
  }
  return s;
}

std::string escaped(const std::string& s) {
  std::string out;
  for (const unsigned char c : s) {
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  return out;
}

// Whether `s` is one line of valid UTF-8 (checked by decoding, independently of the loader).
bool is_one_line_utf8(const std::string& s) {
  for (size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == '\n' || c == '\r') return false;
    const size_t len = c < 0x80         ? 1
                       : (c >> 5) == 6  ? 2
                       : (c >> 4) == 14 ? 3
                       : (c >> 3) == 30 ? 4
                                        : 0;
    if (len == 0 || i + len > s.size()) return false;
    uint32_t cp = len == 1 ? c : c & (0x7f >> len);
    for (size_t k = 1; k < len; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      if ((b >> 6) != 2) return false;
      cp = (cp << 6) | (b & 0x3f);
    }
    static const uint32_t kMin[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < kMin[len] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return false;
    i += len;
  }
  return true;
}

// Whether `message` starts with "fuzz.yaml:LINE" (a line number, maybe a column after it).
bool names_file_line(const std::string& message) {
  const std::string prefix = "fuzz.yaml:";
  return message.rfind(prefix, 0) == 0 && message.size() > prefix.size() &&
         std::isdigit(static_cast<unsigned char>(message[prefix.size()]));
}

void check_valid_robot(const moro::Robot& robot, const std::string& input) {
  ASSERT_GE(robot.dof(), 1) << escaped(input);
  const moro::Frames f = moro::forward(robot, Eigen::VectorXd::Zero(robot.dof()));
  EXPECT_TRUE(moro::jacobian(robot, f).allFinite()) << escaped(input);
  EXPECT_TRUE(f.T_tool().matrix().allFinite()) << escaped(input);
}

TEST(FuzzParsers, RobotFileMutationsParseOrThrowRobotFileError) {
  std::mt19937_64 rng(0xF00D);
  int accepted = 0, rejected = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int it = 0; it < 4000; ++it) {
    const std::string text = mutate(robot_seeds()[it % robot_seeds().size()], rng);
    std::vector<std::string> warnings;
    try {
      const moro::Robot robot = moro::parse_robot(text, "fuzz.yaml", &warnings);
      ++accepted;
      check_valid_robot(robot, text);
      for (const std::string& w : warnings) {
        ASSERT_TRUE(names_file_line(w)) << escaped(w);
        ASSERT_NE(w.find(": warning: "), std::string::npos) << escaped(w);
        ASSERT_TRUE(is_one_line_utf8(w)) << escaped(w);
      }
    } catch (const moro::RobotFileError& e) {
      ++rejected;
      const std::string what = e.what();
      ASSERT_EQ(what.rfind("fuzz.yaml", 0), 0u) << what;
      ASSERT_EQ(what.find('\n'), std::string::npos) << "not one line: " << escaped(what);
      ASSERT_TRUE(is_one_line_utf8(what)) << escaped(what);
    } catch (const std::exception& e) {
      FAIL() << "unexpected " << typeid(e).name() << ": " << e.what()
             << "\ninput: " << escaped(text);
    }
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(3))
      break;  // slow sanitizer builds
  }
  // Both outcomes occur: the mutations are neither all harmless nor all fatal.
  EXPECT_GT(accepted, 100);
  EXPECT_GT(rejected, 1000);
}

TEST(FuzzParsers, HostileRobotFilesAreOneLineErrorsAtTheirLine) {
  // The seeds themselves are valid robots; the radian one warns three times (alpha, theta, rpy).
  std::vector<std::string> warnings;
  for (const std::string& seed : robot_seeds())
    EXPECT_NO_THROW(moro::parse_robot(seed, "fuzz.yaml", &warnings)) << escaped(seed);
  EXPECT_EQ(warnings.size(), 3u);
  // Each text and the line (counted by hand) of its one fault.
  const std::vector<std::pair<std::string, int>> cases = {
      {"angle_unit: deg\njoints:\n  - {type: r, alpha: pi/2}\n", 3},
      {"angle_unit: deg\njoints:\n  - type: r\n    theta: 2*atan(1)\n", 4},
      {"angle_unit: deg\njoints:\n  - {type: r, limits: [-pi, 170]}\n", 3},
      {"joints:\n  - {type: r, a: _pi}\n", 2},
      {"joints:\n  - {type: r, d: sinh(1)}\n", 2},
      {"joints:\n  - {type: r, limits: [-1e308, 1e308]}\n", 2},
      {"joints:\n  - {type: r}\n  - {type: r, com: [0, 0, 1.7e308]}\n", 3},
      {"joints:\n  - {type: r}\ntool: {xyz: [1e200, 0, 0]}\n", 3},
      {"joints:\n  - {type: r}\n\nbase:\n  - [1,0,0,0]\n  - [0,1,0,0]\n  - [0,0,1,1e300]\n"
       "  - [0,0,0,1]\n",
       7},
      {"joints:\n  - {type: r}\nbase: [[0.5,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]\n", 3},
      {"name: \xff\njoints:\n  - {type: r}\n", 1},
      {"joints:\n  - {type: r, name: a\xc3\x28}\n", 2},
      {"joints:\n  - {type: r}\n  - {type: r, name: \"\\u0001\"}\n", 3},
      {"joints:\n  - {type: r, name: \"x\\ty\"}\n", 2},
      {"joints:\n  - {type: r, \xff\xfe: 1}\n", 2},
      {"angle_unit: gr\xc3\n\njoints:\n  - {type: r}\n", 1},
  };
  for (const auto& [text, line] : cases) {
    try {
      moro::parse_robot(text, "fuzz.yaml");
      ADD_FAILURE() << "accepted: " << escaped(text);
    } catch (const moro::RobotFileError& e) {
      const std::string what = e.what();
      const std::string prefix = "fuzz.yaml:" + std::to_string(line) + ":";
      EXPECT_EQ(what.rfind(prefix, 0), 0u) << escaped(what);
      EXPECT_TRUE(is_one_line_utf8(what)) << escaped(what);
      EXPECT_LT(what.size(), 400u) << escaped(what);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "unexpected " << typeid(e).name() << ": " << e.what();
    }
  }
}

// n numbers in one of the accepted layouts, then perhaps one byte spoilt.
std::string near_valid_line(int n, std::mt19937_64& rng) {
  static const char* const kNumbers[] = {"0",  "-1", "2.5", "+3",   "1e-3",
                                         ".5", "5.", "-0",  "1E+2", "123456789"};
  static const char* const kSeparators[] = {",", ", ", " ", "\t", " , "};
  const int style = static_cast<int>(rng() % 3);
  std::string line = style == 1 ? "[" : style == 2 ? "{\"q\": [" : "";
  for (int i = 0; i < n; ++i) {
    if (i > 0) line += style == 0 ? kSeparators[rng() % std::size(kSeparators)] : ", ";
    line += kNumbers[rng() % std::size(kNumbers)];
  }
  line += style == 1 ? "]" : style == 2 ? "]}" : "";
  if (rng() % 3 == 0) line[rng() % line.size()] = static_cast<char>(rng() % 256);
  return line;
}

std::string random_configuration_line(std::mt19937_64& rng) {
  static const char* const kTokens[] = {"0",
                                        "1",
                                        "-2.5",
                                        "+3",
                                        "1e-3",
                                        "1e999",
                                        "-1e999",
                                        "nan",
                                        "inf",
                                        "-inf",
                                        ".5",
                                        "5.",
                                        "0x10",
                                        "1e",
                                        "e5",
                                        "-",
                                        "+",
                                        ".",
                                        ",",
                                        ", ",
                                        " ",
                                        "\t",
                                        "  ",
                                        ",,",
                                        "[",
                                        "]",
                                        "{",
                                        "}",
                                        "\"q\"",
                                        ":",
                                        "\"q\":",
                                        "null",
                                        "true",
                                        "\"1\"",
                                        "[1",
                                        "1]",
                                        "{\"q\": [",
                                        "]}",
                                        "\r",
                                        "\xff",
                                        "1,2,3",
                                        "[0, 0]",
                                        "{\"q\": [0.1, 0.2]}",
                                        "\"\\u0000\"",
                                        "[[[[",
                                        "]]]]"};
  std::string line;
  const size_t count = std::uniform_int_distribution<size_t>(0, 12)(rng);
  for (size_t i = 0; i < count; ++i)
    line += kTokens[std::uniform_int_distribution<size_t>(0, std::size(kTokens) - 1)(rng)];
  if (std::bernoulli_distribution(0.2)(rng) && !line.empty())
    line[std::uniform_int_distribution<size_t>(0, line.size() - 1)(rng)] =
        static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
  return line;
}

// The configuration grammar (src/cli/configuration.hpp) with a count check, as the stream driver
// uses it: "" or what is wrong.
std::string parse_configuration(const std::string& line, int n, std::vector<double>& out,
                                const moro::cli::Grammar& g = {}) {
  moro::cli::ParsedLine parsed;
  std::string err = moro::cli::parse_line(line.data(), line.data() + line.size(), g, parsed);
  out = parsed.q;
  if (err.empty() && static_cast<int>(out.size()) != n)
    err = "expected " + std::to_string(n) + " joint values, got " + std::to_string(out.size());
  return err;
}

TEST(FuzzParsers, ConfigurationLinesParseOrSayWhatIsExpected) {
  std::mt19937_64 rng(0xBEEF);
  int accepted = 0, rejected = 0;
  std::vector<double> out;
  for (int it = 0; it < 20000; ++it) {
    const int n = std::uniform_int_distribution<int>(1, 9)(rng);
    const std::string line = it % 2 ? random_configuration_line(rng) : near_valid_line(n, rng);
    moro::cli::Grammar g;  // every grammar variant: --q (expressions), qd/v keys
    g.expressions = it % 3 == 0;
    g.qd = it % 5 == 0;
    g.v = it % 7 == 0;
    const std::string err = parse_configuration(line, n, out, g);
    if (err.empty()) {
      ++accepted;
      ASSERT_EQ(static_cast<int>(out.size()), n) << escaped(line);
      for (const double v : out) ASSERT_TRUE(std::isfinite(v)) << escaped(line);
    } else {
      ++rejected;
      ASSERT_EQ(err.rfind("expected ", 0), 0u) << err << "\ninput: " << escaped(line);
    }
  }
  EXPECT_GT(accepted, 100);
  EXPECT_GT(rejected, 1000);
}

TEST(FuzzParsers, ConfigurationRoundTripsPrintedDoubles) {
  // Independent of the parser: values printed shortest-round-trip must come back bit for bit.
  std::mt19937_64 rng(0xC0FFEE);
  std::uniform_real_distribution<double> mag(-12, 12);
  std::vector<double> out;
  for (int it = 0; it < 2000; ++it) {
    const int n = std::uniform_int_distribution<int>(1, 9)(rng);
    std::vector<double> q(static_cast<size_t>(n));
    for (double& v : q)
      v = (rng() & 1 ? -1 : 1) * std::pow(10.0, mag(rng)) *
          std::generate_canonical<double, 53>(rng);
    const int style = static_cast<int>(rng() % 4);  // plain commas, blanks, JSON array, JSON object
    std::string line = style == 2 ? "[" : style == 3 ? "{\"q\": [" : "";
    for (int i = 0; i < n; ++i) {
      char buf[32];
      const auto res = std::to_chars(buf, buf + sizeof buf, q[static_cast<size_t>(i)]);
      if (i > 0) line += style == 1 ? " \t " : ", ";
      line.append(buf, res.ptr);
    }
    line += style == 2 ? "]" : style == 3 ? "]}" : "";
    for (const bool expressions : {false, true}) {  // --q reads plain numbers the same way
      moro::cli::Grammar g;
      g.expressions = expressions;
      const std::string err = parse_configuration(line, n, out, g);
      ASSERT_EQ(err, "") << line;
      for (int i = 0; i < n; ++i)
        ASSERT_EQ(out[static_cast<size_t>(i)], q[static_cast<size_t>(i)]) << line;
    }
  }
}

TEST(FuzzParsers, ConfigurationGrammarExpressionsOnlyWhereAllowed) {
  std::vector<double> out;
  moro::cli::Grammar q_option;
  q_option.expressions = true;
  EXPECT_EQ(parse_configuration("pi/2, -pi/4", 2, out, q_option), "");
  EXPECT_EQ(out, (std::vector<double>{M_PI / 2, -M_PI / 4}));
  EXPECT_EQ(parse_configuration("0.5 2*0.25", 2, out, q_option), "");
  EXPECT_EQ(out, (std::vector<double>{0.5, 0.5}));
  // stdin lines are plain numbers only
  EXPECT_NE(parse_configuration("pi/2 0", 2, out), "");
  EXPECT_NE(parse_configuration("1,,2", 2, out, q_option).find("empty"), std::string::npos);
  EXPECT_NE(parse_configuration("nan 0", 2, out, q_option).find("NaN"), std::string::npos);
}

TEST(FuzzParsers, ConfigurationGrammarPerRecordRates) {
  moro::cli::Grammar g;
  g.qd = true;
  moro::cli::ParsedLine p;
  const std::string line = R"({"q": [0.5, 1], "qd": [2, -3], "v": [9]})";
  ASSERT_EQ(moro::cli::parse_line(line.data(), line.data() + line.size(), g, p), "");
  EXPECT_EQ(p.q, (std::vector<double>{0.5, 1}));
  ASSERT_TRUE(p.qd.has_value());
  EXPECT_EQ(*p.qd, (std::vector<double>{2, -3}));
  EXPECT_FALSE(p.v.has_value());  // not asked for: ignored like any other key
  const std::string dup = R"({"q": [0], "qd": [1], "qd": [2]})";
  EXPECT_NE(moro::cli::parse_line(dup.data(), dup.data() + dup.size(), g, p).find("one \"qd\""),
            std::string::npos);
  const std::string bad = R"({"q": [0], "qd": "fast"})";
  EXPECT_EQ(moro::cli::parse_line(bad.data(), bad.data() + bad.size(), g, p).rfind("expected", 0),
            0u);
}

}  // namespace

}  // namespace unity_test_fuzz_parsers
