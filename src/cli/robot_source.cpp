#include "robot_source.hpp"

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "common_options.hpp"
#include "errors.hpp"
#include "helper_process.hpp"
#include "moro/robot_file.hpp"
#include "moro/robot_text.hpp"

namespace moro::cli {

namespace {

constexpr const char* kHelper = "moro-cli-urdf";

std::string find_urdf_helper() {
  std::string searched;
  const std::string exe = find_helper(kHelper, &searched);
  if (exe.empty())
    throw RobotFileError(std::string("URDF input needs the helper ") + kHelper + " (not found in " +
                         searched + "): build it with urdfdom (liburdfdom-dev)");
  return exe;
}

Eigen::Isometry3d pose_3x4(const nlohmann::json& rows) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) T.matrix()(r, c) = rows.at(r).at(c).get<double>();
  return T;
}

Eigen::Vector3d vector3(const nlohmann::json& v) {
  return {v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()};
}

}  // namespace

std::string urdf_helper_json(const std::string& text, const std::string& source,
                             const std::string& base_link, const std::string& tip_link) {
  std::vector<std::string> args{"--source", source};
  if (!base_link.empty()) args.insert(args.end(), {"--base-link", base_link});
  if (!tip_link.empty()) args.insert(args.end(), {"--tip-link", tip_link});
  const std::string helper = find_urdf_helper();
  const HelperRun run = run_helper(helper, args, text);
  std::string message = run.err.substr(0, run.err.find('\n'));
  if (message.empty())
    message = source + ": " + kHelper + " failed (exit status " + std::to_string(run.exit_code) +
              ") without a message";
  // xacro macros reach urdfdom unexpanded and fail obscurely ("Unable to parse component [${l}]").
  if (run.exit_code == 3 &&
      (text.find("xmlns:xacro") != std::string::npos || text.find("<xacro:") != std::string::npos))
    message += "; this is a xacro file: expand it first (xacro FILE.urdf.xacro > FILE.urdf)";
  if (run.exit_code == 3) throw RobotFileError(message);
  if (run.exit_code == 2) throw UsageError(message);
  if (run.exit_code != 0)
    throw std::runtime_error("internal error: " + helper + " exited with status " +
                             std::to_string(run.exit_code) + (message.empty() ? "" : ": ") +
                             message);
  return run.out;
}

namespace {

// "FILE:LINE" of joint k (1-based) from the helper's JSON, or "FILE" where it is not known.
std::string joint_place(const std::string& json, const std::string& source, int k) {
  const nlohmann::json j = nlohmann::json::parse(json, nullptr, false);
  if (k < 1 || j.is_discarded() || !j.contains("joints") || !j["joints"].is_array() ||
      j["joints"].size() < static_cast<size_t>(k))
    return source;
  const long line = j["joints"][static_cast<size_t>(k - 1)].value("line", 0L);
  return line > 0 ? source + ":" + std::to_string(line) : source;
}

Robot load_urdf(const std::string& text, const std::string& source, const CommonOptions& o) {
  const std::string json = urdf_helper_json(text, source, o.base_link, o.tip_link);
  const Chain chain = chain_from_helper_json(json);
  std::vector<std::string> warnings;
  try {
    Robot robot = robot_from_chain(chain, Convention::Classic, &warnings);
    for (const std::string& w : warnings)
      std::fprintf(stderr, "moro-cli: %s: warning: %s\n", source.c_str(), w.c_str());
    return robot;
  } catch (const ChainError& e) {
    throw RobotFileError(joint_place(json, source, e.joint()) + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw RobotFileError(source + ": " + e.what());
  }
}

}  // namespace

Chain chain_from_helper_json(const std::string& json) {
  try {
    const nlohmann::json j = nlohmann::json::parse(json);
    Chain chain;
    chain.name = j.at("robot").get<std::string>();
    for (const nlohmann::json& joint : j.at("joints")) {
      ChainJoint cj;
      cj.name = joint.at("name").get<std::string>();
      cj.type = joint.at("type").get<std::string>() == "prismatic" ? JointType::Prismatic
                                                                   : JointType::Revolute;
      cj.origin = pose_3x4(joint.at("origin"));
      cj.axis = vector3(joint.at("axis"));
      // URDF needs limits on a prismatic joint; +-1e100 (what convert writes for a joint
      // without limits, beyond any real travel) means none.
      if (const auto& l = joint.at("limits"); !l.is_null()) {
        const Limits lim{l.at(0).get<double>(), l.at(1).get<double>()};
        if (!(lim.lo <= -1e100 && lim.hi >= 1e100)) cj.limits = lim;
      }
      if (const auto& c = joint.at("com"); !c.is_null()) cj.com = vector3(c);
      chain.joints.push_back(std::move(cj));
    }
    chain.tip = pose_3x4(j.at("tip"));
    return chain;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("internal error: unexpected output of ") + kHelper + ": " +
                             e.what());
  }
}

Robot load(const CommonOptions& o) {
  return load(o, nullptr);
}

Robot load(const CommonOptions& o, bool* urdf) {
  const std::string source = o.robot_path == "-" ? "<stdin>" : o.robot_path;
  const std::string text = read_robot_file(o.robot_path, source);
  const bool is_urdf = is_urdf_text(text);
  if (urdf) *urdf = is_urdf;
  if (is_urdf) return load_urdf(text, source, o);
  for (const auto& [name, value] :
       {std::pair{"--base-link", &o.base_link}, std::pair{"--tip-link", &o.tip_link}})
    if (!value->empty())
      throw UsageError(std::string(name) + " applies to URDF robot files only, and " + source +
                       " is a YAML DH table");
  // Warnings (e.g. alpha = 90 in a radian file) go to stderr before any record, one line each.
  std::vector<std::string> warnings;
  Robot robot = parse_robot(text, source, &warnings);
  for (const std::string& w : warnings) std::fprintf(stderr, "moro-cli: %s\n", w.c_str());
  return robot;
}

}  // namespace moro::cli
