// The robot-file rules of `moro-cli check`. The file is loaded first (so it is known valid and
// every value is in rad and the file's length unit); the YAML tree the loader read then places
// each finding at its key or value. A URDF's findings are placed at its joints' lines instead.
#include "moro/robot_lint.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "moro/number_text.hpp"
#include "moro/robot_file.hpp"
#include "moro/robot_text.hpp"
#include "robot_document.hpp"

namespace moro {

namespace {

constexpr double kTwoPi = 2 * M_PI;
// A revolute limit counts as beyond 2 pi only past round-off (360 deg * pi/180 may be 1 ulp over).
constexpr double kTurnSlack = 1e-12;
// base/tool rotations are accepted to 1e-9; past this they carry more than round-off.
constexpr double kOrthonormalRoundOff = 1e-12;
constexpr double kLengthRatio = 1000;

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string whole_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

struct Place {
  int line = 0, column = 0;
};

Place place_of(const yaml::Node& node) {
  const YAML::Mark m = node.mark();
  if (m.is_null() || m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

class Linter {
 public:
  Linter(const Robot& robot, const yaml::Node& root, std::string source)
      : robot_(robot), root_(root), source_(std::move(source)) {
    if (const yaml::Node u = top_node("angle_unit"); u.is_scalar()) {
      const std::string s = u.scalar();
      deg_ = s == "deg" || s == "degree" || s == "degrees";
    }
  }
  // A URDF's robot: joint i is written at joint_lines[i-1]; its revolute joints without limits
  // are `continuous` ones (urdfdom rejects a `revolute` joint without <limit>).
  Linter(const Robot& robot, std::vector<int> joint_lines, std::string source)
      : robot_(robot),
        source_(std::move(source)),
        joint_lines_(std::move(joint_lines)),
        urdf_(true) {}

  std::vector<Finding> run() {
    missing_limits();
    wide_limits();
    com_out_of_reach();
    // How a YAML file was written: URDF rotations come from rpy (orthonormal by construction),
    // and the DH lengths of a converted chain include round-off values that no ratio can judge.
    if (urdf_) return std::move(findings_);
    rotation("base", robot_.has_base() ? &robot_.base() : nullptr);
    rotation("tool", robot_.has_tool() ? &robot_.tool() : nullptr);
    mixed_length_units();
    return std::move(findings_);
  }

 private:
  void add(const Place& p, const std::string& code, const std::string& message,
           Severity severity = Severity::Warning) {
    findings_.push_back({source_, p.line, p.column, severity, code, message});
  }
  void add(const yaml::Node& node, const std::string& code, const std::string& message) {
    add(place_of(node), code, message);
  }

  // Where joint i (or its `key`) is written: in a URDF, the line of its <joint> element.
  Place joint_place(int i, const char* key = nullptr) const {
    const size_t k = static_cast<size_t>(i - 1);
    if (urdf_) return {k < joint_lines_.size() ? joint_lines_[k] : 0, 0};
    return place_of(joint_node(i, key));
  }

  // The node of joint i (or its `key`) in the file, or a placeless null node if the file does
  // not hold it as the loader read it.
  yaml::Node joint_node(int i, const char* key = nullptr) const {
    const yaml::Node joints = top_node("joints");
    if (!joints.is_sequence() || joints.size() != static_cast<size_t>(robot_.dof()))
      return yaml::Node();
    const yaml::Node joint = joints[static_cast<size_t>(i - 1)];
    if (!key) return joint;
    return joint.is_map() && joint[key] ? joint[key] : yaml::Node();
  }
  yaml::Node top_node(const std::string& key) const {
    return root_.is_map() && root_[key] ? root_[key] : yaml::Node();
  }

  std::string joint_label(int i) const {
    const std::string& name = robot_.joint(i).name;
    return "joint " + std::to_string(i) + (name.empty() ? "" : " (" + name + ")");
  }

  void missing_limits() {
    const int n = robot_.dof();
    int limited = 0;
    for (const DHJoint& j : robot_.joints()) limited += j.limits ? 1 : 0;
    if (limited == 0) return;
    for (int i = 1; i <= n; ++i)
      if (robot_.is_revolute(i) && !robot_.joint(i).limits)
        add(joint_place(i), "missing-limits",
            joint_label(i) +
                (urdf_ ? ": continuous joint (no limits)" : ": revolute joint without limits") +
                ", while " + std::to_string(limited) + " of the " + std::to_string(n) +
                (limited == 1 ? " joints has them" : " joints have them") +
                "; --strict-limits cannot guard it");
  }

  // In a degree file, limits past 360 are written on purpose (multi-turn joints); in a radian
  // file they are most likely degrees.
  void wide_limits() {
    if (deg_) return;
    const double bound = kTwoPi * (1 + kTurnSlack);
    for (int i = 1; i <= robot_.dof(); ++i) {
      const DHJoint& j = robot_.joint(i);
      if (!robot_.is_revolute(i) || !j.limits) continue;
      if (j.limits->lo < -bound || j.limits->hi > bound)
        add(joint_place(i, "limits"), "wide-limits",
            joint_label(i) + ": limits [" + number_text(j.limits->lo) + ", " +
                number_text(j.limits->hi) + "] rad reach beyond ±2π: did you mean degrees? " +
                (urdf_ ? "(URDF limits are in rad)" : "(angle_unit: deg)"));
    }
  }

  void rotation(const std::string& what, const Eigen::Isometry3d* T) {
    if (!T) return;
    const Eigen::Matrix3d R = T->linear();
    const double err = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (err > kOrthonormalRoundOff)
      add(top_node(what), "non-orthonormal-rotation",
          what + ": rotation is orthonormal only to " + short_number(err) +
              " (|R^T R - I|); results carry that error (write entries such as sqrt(2)/2 in "
              "full, or use {xyz, rpy})");
  }

  // The farthest any point of the arm can be from any of its link frames' origins is bounded by
  // the sum of every fixed length and stroke; a com beyond it is a unit or frame mistake.
  void com_out_of_reach() {
    double reach = robot_.tool().translation().norm();
    for (const DHJoint& j : robot_.joints()) {
      reach += std::abs(j.a) + std::abs(j.d);
      if (j.type == JointType::Prismatic) {
        if (!j.limits) return;  // unbounded stroke: no reach to compare with
        reach += j.limits->hi - j.limits->lo;
      }
    }
    for (int i = 1; i <= robot_.dof(); ++i) {
      const auto& com = robot_.joint(i).com;
      if (com && com->norm() > reach)
        add(joint_place(i, "com"), "com-out-of-reach",
            joint_label(i) + ": com is " + short_number(com->norm()) +
                " from the origin of frame {" + std::to_string(i) +
                "}, beyond the arm's total length " + short_number(reach) +
                " (sum of |a|, |d|, prismatic strokes and the tool offset" +
                (urdf_ ? " of its classic DH table, as convert writes it)" : ")"));
    }
  }

  void mixed_length_units() {
    struct Length {
      double value;
      int joint;
      const char* key;
    };
    std::vector<Length> lengths;
    for (int i = 1; i <= robot_.dof(); ++i) {
      const DHJoint& j = robot_.joint(i);
      if (j.a != 0) lengths.push_back({std::abs(j.a), i, "a"});
      if (j.d != 0) lengths.push_back({std::abs(j.d), i, "d"});
    }
    if (lengths.size() < 2) return;
    const auto [lo, hi] =
        std::minmax_element(lengths.begin(), lengths.end(),
                            [](const Length& x, const Length& y) { return x.value < y.value; });
    if (hi->value <= kLengthRatio * lo->value) return;
    add(joint_node(hi->joint, hi->key), "mixed-length-units",
        joint_label(hi->joint) + ": |" + hi->key + "| = " + number_text(hi->value) + " is " +
            whole_number(hi->value / lo->value) + " times joint " + std::to_string(lo->joint) +
            "'s |" + lo->key + "| = " + number_text(lo->value) +
            ", the smallest nonzero length: lengths in mixed units (mm and m)?");
  }

  const Robot& robot_;
  const yaml::Node root_;  // absent for a URDF
  std::string source_;
  std::vector<int> joint_lines_;
  bool urdf_ = false;
  bool deg_ = false;
  std::vector<Finding> findings_;
};

// The loader words its warnings "SOURCE:LINE:COL: warning: MESSAGE".
Finding loader_finding(const std::string& warning, const std::string& source) {
  Finding f{source, 0, 0, Severity::Warning, "robot-file-warning", warning};
  const std::string tag = ": warning: ";
  const size_t at = warning.find(tag, source.size());
  if (warning.compare(0, source.size() + 1, source + ":") == 0 && at != std::string::npos) {
    std::sscanf(warning.c_str() + source.size() + 1, "%d:%d", &f.line, &f.column);
    f.message = warning.substr(at + tag.size());
  }
  if (f.message.find("did you mean degrees?") != std::string::npos)
    f.code = "angle-looks-like-degrees";
  return f;
}

// Whether line `line` (1-based) of `text` carries "# check: allow ..." (YAML) or
// "<!-- check: allow ... -->" (URDF) naming `code`.
bool allowed(const std::string& text, int line, const std::string& code) {
  size_t begin = 0;
  for (int l = 1; l < line && begin != std::string::npos; ++l) {
    begin = text.find('\n', begin);
    if (begin != std::string::npos) ++begin;
  }
  if (line <= 0 || begin == std::string::npos) return false;
  const std::string row = text.substr(begin, text.find('\n', begin) - begin);
  const size_t hash = std::min(row.find('#'), row.find("<!--"));
  if (hash == std::string::npos) return false;
  const std::string directive = "check: allow";
  const size_t at = row.find(directive, hash);
  if (at == std::string::npos) return false;
  std::string list = row.substr(at + directive.size());
  list = list.substr(0, list.find("-->"));
  std::replace(list.begin(), list.end(), ',', ' ');
  std::istringstream words(list);
  for (std::string w; words >> w;)
    if (w == code) return true;
  return false;
}

// The findings not allowed by a comment on their line, in file order.
std::vector<Finding> kept_in_order(std::vector<Finding> all, const std::string& text) {
  std::vector<Finding> kept;
  for (Finding& f : all)
    if (!allowed(text, f.line, f.code)) kept.push_back(std::move(f));
  std::stable_sort(kept.begin(), kept.end(), [](const Finding& x, const Finding& y) {
    return std::tie(x.line, x.column) < std::tie(y.line, y.column);
  });
  return kept;
}

}  // namespace

std::vector<Finding> lint_robot_text(const std::string& text, const std::string& source) {
  std::vector<std::string> warnings;
  const yaml::Document doc = detail::parse_robot_document(text, source);
  const Robot robot = detail::load_robot_document(doc, source, &warnings);
  std::vector<Finding> all;
  for (const std::string& w : warnings) all.push_back(loader_finding(w, source));
  for (Finding& f : Linter(robot, doc.root(), source).run()) all.push_back(std::move(f));
  return kept_in_order(std::move(all), text);
}

std::vector<Finding> lint_robot_file(const std::string& path) {
  const std::string source = path == "-" ? "<stdin>" : path;
  return lint_robot_text(read_robot_file(path, source), source);
}

std::vector<Finding> lint_urdf(const Chain& chain, const std::vector<int>& joint_lines,
                               const std::vector<MeshRef>& meshes, const std::string& text,
                               const std::string& urdf_path, const PackagePaths& paths) {
  auto line_of = [&](int joint) {
    return joint >= 1 && static_cast<size_t>(joint) <= joint_lines.size()
               ? joint_lines[static_cast<size_t>(joint - 1)]
               : 0;
  };
  std::vector<std::string> fit_warnings;
  const Robot robot = [&] {
    try {
      return robot_from_chain(chain, Convention::Classic, &fit_warnings);
    } catch (const ChainError& e) {
      const int line = line_of(e.joint());
      throw RobotFileError(urdf_path + (line > 0 ? ":" + std::to_string(line) : "") + ": " +
                           e.what());
    } catch (const std::invalid_argument& e) {
      throw RobotFileError(urdf_path + ": " + e.what());
    }
  }();
  std::vector<Finding> all = Linter(robot, joint_lines, urdf_path).run();
  for (const std::string& w : fit_warnings)
    all.push_back({urdf_path, 0, 0, Severity::Warning, "inexact-dh-fit", w});
  for (Finding& f : lint_meshes(meshes, urdf_path, paths)) all.push_back(std::move(f));
  return kept_in_order(std::move(all), text);
}

}  // namespace moro
