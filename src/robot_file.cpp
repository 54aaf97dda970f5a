#include "moro/robot_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <initializer_list>
#include <set>
#include <sstream>
#include <system_error>

#include "moro/number_text.hpp"
#include "moro/robot_text.hpp"
#include "robot_document.hpp"

namespace moro {

namespace {

constexpr size_t kMaxFileSize = 16u << 20;

// The length of the valid UTF-8 sequence (RFC 3629: no overlong forms, surrogates or code points
// above U+10FFFF) starting at s[i], or 0 if the bytes there are not one.
size_t utf8_sequence(const std::string& s, size_t i) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  size_t len = 0;
  unsigned char lo = 0x80, hi = 0xbf;
  if (c >= 0xc2 && c <= 0xdf)
    len = 2;
  else if (c == 0xe0)
    len = 3, lo = 0xa0;
  else if ((c >= 0xe1 && c <= 0xec) || c == 0xee || c == 0xef)
    len = 3;
  else if (c == 0xed)
    len = 3, hi = 0x9f;
  else if (c == 0xf0)
    len = 4, lo = 0x90;
  else if (c >= 0xf1 && c <= 0xf3)
    len = 4;
  else if (c == 0xf4)
    len = 4, hi = 0x8f;
  else
    return 0;
  if (i + len > s.size() || b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (size_t k = 2; k < len; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xbf) return 0;
  return len;
}

// Whether the sequence of `len` bytes at s[i] is a C0 or C1 control character or DEL.
bool is_control(const std::string& s, size_t i, size_t len) {
  const auto c = static_cast<unsigned char>(s[i]);
  if (len == 1) return c < 0x20 || c == 0x7f;
  return len == 2 && c == 0xc2 && static_cast<unsigned char>(s[i + 1]) < 0xa0;
}

// Messages are one line of UTF-8: control characters and bytes that are not UTF-8 are shown
// escaped.
std::string one_line(const std::string& text) {
  static const char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const size_t len = utf8_sequence(text, i);
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c == '\t')
      out += "\\t";
    else if (len == 0 || is_control(text, i, len)) {
      for (size_t k = 0; k < std::max<size_t>(len, 1); ++k) {
        const auto b = static_cast<unsigned char>(text[i + k]);
        out += "\\x";
        out += kHex[b >> 4];
        out += kHex[b & 15];
      }
    } else {
      out.append(text, i, len);
    }
    i += std::max<size_t>(len, 1);
  }
  return out;
}

std::string place(const std::string& source, const YAML::Mark& m) {
  std::ostringstream os;
  os << source;
  if (!m.is_null() && m.line >= 0) os << ':' << m.line + 1 << ':' << m.column + 1;
  return os.str();
}

// A scalar as quoted in a message, shortened if long.
std::string shown(const std::string& scalar) {
  return scalar.size() <= 60 ? scalar : scalar.substr(0, 57) + "...";
}

std::string describe(const yaml::Node& node) {
  if (node.is_null()) return "nothing (null)";
  if (node.is_scalar()) return "'" + shown(node.scalar()) + "'";
  if (node.is_sequence()) return "a list";
  if (node.is_map()) return "a mapping";
  return "an undefined value";
}

class Loader {
 public:
  Loader(std::string source, std::vector<std::string>* warnings)
      : source_(std::move(source)), warnings_(warnings) {}

  Robot load(const yaml::Node& root) {
    if (!root.is_map())
      fail(root, "expected a mapping with a 'joints' list at the top, got " + describe(root));
    check_keys(root, {"name", "convention", "angle_unit", "joints", "base", "tool"}, "top level");
    Convention convention = Convention::Classic;
    if (const yaml::Node c = root["convention"]) convention = convention_value(c);
    if (const yaml::Node unit = root["angle_unit"]) {
      const std::string u = scalar(unit, "angle_unit");
      if (u == "deg" || u == "degree" || u == "degrees")
        deg_ = true;
      else if (u != "rad" && u != "radian" && u != "radians")
        fail(unit, "angle_unit: expected rad, radians, deg or degrees, got '" + shown(u) + "'");
    }
    std::string name;
    if (const yaml::Node n = root["name"]) name = text_name(n, "name");
    const yaml::Node joints = root["joints"];
    if (!joints) fail(root, "expected a 'joints' list (one DH row per joint), got none");
    if (!joints.is_sequence() || joints.size() == 0)
      fail(joints, "joints: expected a non-empty list of DH rows, got " + describe(joints));
    std::vector<DHJoint> rows;
    for (size_t i = 0; i < joints.size(); ++i) rows.push_back(joint(joints[i], i + 1));
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity(), tool = base;
    if (const yaml::Node b = root["base"]) base = transform(b, "base");
    if (const yaml::Node t = root["tool"]) tool = transform(t, "tool");
    try {
      return Robot(std::move(rows), name, base, tool, convention);
    } catch (const std::invalid_argument& e) {
      fail(root, e.what());
    }
  }

 private:
  [[noreturn]] void fail(const yaml::Node& node, const std::string& msg) const {
    throw RobotFileError(place(source_, node.mark()) + ": " + one_line(msg));
  }

  void warn(const yaml::Node& node, const std::string& msg) const {
    if (warnings_)
      warnings_->push_back(place(source_, node.mark()) + ": warning: " + one_line(msg));
  }

  void check_keys(const yaml::Node& map, std::initializer_list<const char*> allowed,
                  const std::string& where) const {
    std::set<std::string> seen;
    for (const auto& kv : map) {
      if (!kv.first.is_scalar())
        fail(kv.first, where + ": expected a key name, got " + describe(kv.first));
      const std::string key = kv.first.scalar();
      // yaml-cpp keeps both entries of a repeated key and node[key] reads the first: reject.
      if (!seen.insert(key).second) fail(kv.first, where + ": duplicate key '" + shown(key) + "'");
      if (std::find_if(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; }) !=
          allowed.end()) {
        // An empty value's mark is wherever the next token starts (often the next line): name the
        // key.
        if (kv.second.is_null())
          fail(kv.first, (where == "top level" ? "" : where + ": ") + key +
                             ": expected a value, got nothing (null)");
        continue;
      }
      std::string list, best;
      size_t best_d = 3;
      for (const char* a : allowed) {
        list += list.empty() ? a : std::string(", ") + a;
        const size_t d = edit_distance(key, a);
        if (d < best_d) best_d = d, best = a;
      }
      fail(kv.first, where + ": unknown key '" + shown(key) + "'" +
                         (best.empty() ? "" : " (did you mean '" + best + "'?)") +
                         "; expected one of " + list);
    }
  }

  // classic or modified, with a did-you-mean for near misses ("modifed", "clasic").
  Convention convention_value(const yaml::Node& node) const {
    const std::string c = scalar(node, "convention");
    if (c == "classic") return Convention::Classic;
    if (c == "modified") return Convention::Modified;
    std::string hint;
    for (const char* known : {"classic", "modified"})
      if (edit_distance(c, known) < 3) hint = std::string(" (did you mean '") + known + "'?)";
    fail(node, "convention: expected classic or modified, got '" + shown(c) + "'" + hint);
  }

  std::string scalar(const yaml::Node& node, const std::string& what) const {
    if (!node.is_scalar()) fail(node, what + ": expected a text value, got " + describe(node));
    return node.scalar();
  }

  // A name: UTF-8 text without control characters.
  std::string text_name(const yaml::Node& node, const std::string& what) const {
    const std::string s = scalar(node, what);
    for (size_t i = 0; i < s.size();) {
      const size_t len = utf8_sequence(s, i);
      if (len == 0)
        fail(node, what + ": expected UTF-8 text, got '" + shown(s) + "' (byte " +
                       std::to_string(i + 1) + " is not UTF-8)");
      if (is_control(s, i, len))
        fail(node, what + ": expected a name without control characters, got '" + shown(s) + "'");
      i += len;
    }
    return s;
  }

  // Every number of the file, written as a plain number or an expression, with magnitude at
  // most kMaxModelMagnitude.
  double number(const yaml::Node& node, const std::string& what,
                ExpressionUnits units = ExpressionUnits::Plain) const {
    if (!node.is_scalar())
      fail(node, what + ": expected a number or an expression, got " + describe(node));
    double v = 0;
    try {
      v = evaluate_expression(node.scalar(), units, "angle_unit: deg");
    } catch (const std::invalid_argument& e) {
      fail(node, what + ": " + e.what());
    }
    if (std::abs(v) > kMaxModelMagnitude)
      fail(node, what + ": expected a number of magnitude <= " + kMaxModelMagnitudeText + ", got " +
                     number_text(v));
    return v;
  }

  // An angle in angle_unit, returned in rad. `field` ("alpha", ...) names it in the warning
  // that a radian angle beyond 2 pi was probably meant in degrees.
  double angle(const yaml::Node& node, const std::string& what, const std::string& field) const {
    if (deg_) return number(node, what, ExpressionUnits::Degrees) * (M_PI / 180.0);
    const double v = number(node, what);
    if (std::abs(v) > 2 * M_PI)
      warn(node, field + " = " + number_text(v) +
                     " rad (more than 2π): did you mean degrees? (angle_unit: deg)");
    return v;
  }

  // An angle in angle_unit, returned in rad, with no warning (limits may span several turns).
  double angle(const yaml::Node& node, const std::string& what) const {
    return deg_ ? number(node, what, ExpressionUnits::Degrees) * (M_PI / 180.0)
                : number(node, what);
  }

  std::vector<double> numbers(const yaml::Node& node, size_t count, const std::string& what,
                              bool angles = false, const std::string& field = "") const {
    if (!node.is_sequence() || node.size() != count)
      fail(node,
           what + ": expected a list of " + std::to_string(count) + " numbers, got " +
               (node.is_sequence() ? "a list of " + std::to_string(node.size()) : describe(node)));
    std::vector<double> out;
    for (size_t i = 0; i < count; ++i)
      out.push_back(!angles         ? number(node[i], what)
                    : field.empty() ? angle(node[i], what)
                                    : angle(node[i], what, field));
    return out;
  }

  DHJoint joint(const yaml::Node& node, size_t index) const {
    const std::string where = "joint " + std::to_string(index);
    if (!node.is_map())
      fail(node, where + ": expected a mapping of DH parameters, got " + describe(node));
    check_keys(node, {"type", "a", "alpha", "d", "theta", "limits", "com", "name"}, where);
    DHJoint j;
    const yaml::Node type = node["type"];
    if (!type) fail(node, where + ": expected a 'type' (revolute or prismatic), got none");
    std::string t = scalar(type, where + ": type");
    std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
    if (t == "revolute" || t == "r")
      j.type = JointType::Revolute;
    else if (t == "prismatic" || t == "p")
      j.type = JointType::Prismatic;
    else
      fail(type, where + ": type: expected revolute or prismatic (r or p), got '" +
                     shown(type.scalar()) + "'");
    if (const yaml::Node v = node["a"]) j.a = number(v, where + ": a");
    if (const yaml::Node v = node["alpha"]) j.alpha = angle(v, where + ": alpha", "alpha");
    if (const yaml::Node v = node["d"]) j.d = number(v, where + ": d");
    if (const yaml::Node v = node["theta"]) j.theta = angle(v, where + ": theta", "theta");
    if (const yaml::Node v = node["limits"]) {
      const auto lim = numbers(v, 2, where + ": limits", j.type == JointType::Revolute);
      if (lim[0] > lim[1])
        fail(v, where + ": limits: expected [min, max] with min <= max, got [" +
                    shown(v[0].scalar()) + ", " + shown(v[1].scalar()) + "]");
      j.limits = Limits{lim[0], lim[1]};
    }
    if (const yaml::Node v = node["com"]) {
      const auto c = numbers(v, 3, where + ": com");
      j.com = Eigen::Vector3d(c[0], c[1], c[2]);
    }
    if (const yaml::Node v = node["name"]) j.name = text_name(v, where + ": name");
    return j;
  }

  Eigen::Isometry3d transform(const yaml::Node& node, const std::string& what) const {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    if (node.is_map()) {
      check_keys(node, {"xyz", "rpy"}, what);
      if (const yaml::Node v = node["xyz"]) {
        const auto p = numbers(v, 3, what + ": xyz");
        T.topRightCorner<3, 1>() << p[0], p[1], p[2];
      }
      if (const yaml::Node v = node["rpy"]) {
        const auto a = numbers(v, 3, what + ": rpy", true, what + " rpy");
        T.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()))
                                      .toRotationMatrix();
      }
    } else {
      if (!node.is_sequence() || node.size() != 4)
        fail(
            node,
            what + ": expected a 4x4 matrix (a list of 4 rows) or {xyz: [...], rpy: [...]}, got " +
                (node.is_sequence() ? "a list of " + std::to_string(node.size()) : describe(node)));
      for (size_t r = 0; r < 4; ++r) {
        const auto row = numbers(node[r], 4, what + ": row " + std::to_string(r + 1));
        for (size_t c = 0; c < 4; ++c)
          T(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = row[c];
      }
    }
    try {
      check_rigid(T, what);
    } catch (const std::invalid_argument& e) {
      fail(node, e.what());
    }
    Eigen::Isometry3d iso;
    iso.matrix() = T;
    return iso;
  }

  std::string source_;
  std::vector<std::string>* warnings_;
  bool deg_ = false;
};

// Parser events of one document: where its first node starts and whether it is only a null.
class DocumentScan : public YAML::EventHandler {
 public:
  YAML::Mark first = YAML::Mark::null_mark();
  bool has_node = false, null_only = true;

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { note(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { note(m, false); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    note(m, false);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    note(m, false);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    note(m, false);
  }
  void OnMapEnd() override {}

 private:
  void note(const YAML::Mark& m, bool is_null = true) {
    if (!has_node) first = m, has_node = true;
    null_only = null_only && is_null;
  }
};

// The first document of `text` as a tree, after checking that the text holds exactly one
// non-empty document; one parser pass reads the tree and then scans what follows.
// yaml-cpp 0.7's LoadAll never ends on a stray ',' at document level (jbeder/yaml-cpp#1040, fixed
// upstream by #1319): each call yields a null document without consuming the token, so we scan
// the event stream ourselves and stop where a null document repeats at the same place.
yaml::Document single_document(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  yaml::Document tree;
  struct Seen {
    YAML::Mark first;
    bool null_only;
  };
  std::vector<Seen> docs;
  if (yaml::read_next_document(parser, tree)) {
    const yaml::Node root = tree.root();
    docs.push_back({root.mark(), !root || root.is_null()});  // as DocumentScan: no node, null
  }
  // A second document is an error either way; a third call only tells a stuck parser apart.
  while (!docs.empty() && docs.size() < 3 && (docs.size() == 1 || docs.back().null_only)) {
    DocumentScan scan;
    if (!parser.HandleNextDocument(scan)) break;
    if (scan.null_only && docs.back().null_only && scan.first.pos == docs.back().first.pos)
      throw RobotFileError(place(source, scan.first) +
                           ": invalid YAML: unexpected text outside any node");
    docs.push_back({scan.first, scan.null_only});
  }
  if (docs.empty() || (docs.size() == 1 && docs.front().null_only))
    throw RobotFileError(source + ": expected a robot description, got an empty file");
  if (docs.size() > 1)
    throw RobotFileError(place(source, docs[1].first) +
                         ": expected one YAML document, got more (a second one starts here)");
  return tree;
}

// What errno says, as the tail of a message: "too many levels of symbolic links".
std::string error_text(int err) {
  if (err == ENOENT) return "no such file";  // as docs/cli.md shows it
  std::string text = std::error_code(err, std::generic_category()).message();
  if (!text.empty()) text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  return text;
}

// The bytes of any readable file (regular, FIFO, character device, "-" for stdin), at most
// kMaxFileSize of them, read in chunks so that an endless stream stops at the cap.
std::string read_robot_text(const std::string& path, const std::string& source) {
  int fd = STDIN_FILENO;
  if (path != "-") {
    do fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
    while (fd < 0 && errno == EINTR);
    if (fd < 0) throw RobotFileError(source + ": cannot read the robot file: " + error_text(errno));
  }
  struct Closer {
    int fd;
    ~Closer() {
      if (fd != STDIN_FILENO) ::close(fd);
    }
  } closer{fd};
  const std::string directory = source + ": expected a robot file, got a directory";
  struct stat st {};
  if (::fstat(fd, &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw RobotFileError(directory);
    if (S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) > kMaxFileSize)
      throw RobotFileError(source + ": expected a robot file of at most 16 MiB, got " +
                           std::to_string(st.st_size) + " bytes");
  }
  std::string text;
  std::vector<char> buf(64 * 1024);
  size_t lines = 1;  // line number at the end of `text`
  for (;;) {
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EISDIR) throw RobotFileError(directory);
      throw RobotFileError(source + ": cannot read the robot file: " + error_text(errno));
    }
    if (n == 0) break;
    const auto end = buf.begin() + n;
    const auto nul = std::find(buf.begin(), end, '\0');
    if (nul != end)
      throw RobotFileError(
          source + ":" +
          std::to_string(lines + static_cast<size_t>(std::count(buf.begin(), nul, '\n'))) +
          ": expected a YAML text file, got binary data (a NUL byte)");
    if (text.size() + static_cast<size_t>(n) > kMaxFileSize)
      throw RobotFileError(source + ": expected a robot file of at most 16 MiB, got more");
    lines += static_cast<size_t>(std::count(buf.begin(), end, '\n'));
    text.append(buf.data(), static_cast<size_t>(n));
  }
  return text;
}

}  // namespace

std::string read_robot_file(const std::string& path, const std::string& source) {
  return read_robot_text(path, source);
}

Robot parse_robot(const std::string& text, const std::string& source) {
  return parse_robot(text, source, nullptr);
}

Robot parse_robot(const std::string& text, const std::string& source,
                  std::vector<std::string>* warnings) {
  return detail::load_robot_document(detail::parse_robot_document(text, source), source, warnings);
}

namespace detail {

yaml::Document parse_robot_document(const std::string& text, const std::string& source) {
  if (is_urdf_text(text))
    throw RobotFileError(source +
                         ": expected a YAML robot file, got a URDF (<robot>): read it with "
                         "moro-cli, or build a moro::Chain and call moro::robot_from_chain");
  if (const std::string root = xml_root_name(text); !root.empty())
    throw RobotFileError(source +
                         ": expected a YAML robot file or a URDF (root element <robot>), "
                         "got XML with root element <" +
                         root + ">");
  try {
    return single_document(text, source);
  } catch (const YAML::DeepRecursion& e) {
    throw RobotFileError(source + ": invalid YAML: nested more than " + std::to_string(e.depth()) +
                         " levels deep");
  } catch (const YAML::Exception& e) {
    throw RobotFileError(place(source, e.mark) + ": invalid YAML: " + one_line(e.msg));
  }
}

Robot load_robot_document(const yaml::Document& doc, const std::string& source,
                          std::vector<std::string>* warnings) {
  try {
    return Loader(source, warnings).load(doc.root());
  } catch (const YAML::Exception& e) {
    // Defensive: a yaml::Node lookup on a scalar throws YAML::BadSubscript, as yaml-cpp does.
    throw RobotFileError(place(source, e.mark) + ": " + one_line(e.msg));
  }
}

}  // namespace detail

Robot load_robot(const std::string& path) {
  return load_robot(path, nullptr);
}

Robot load_robot(const std::string& path, std::vector<std::string>* warnings) {
  const std::string source = path == "-" ? "<stdin>" : path;
  return parse_robot(read_robot_text(path, source), source, warnings);
}

}  // namespace moro
