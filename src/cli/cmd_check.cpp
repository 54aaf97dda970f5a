// moro-cli check: lints robot files (moro/robot_lint.hpp) and reports the findings.
#include <cstdio>
#include <exception>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common_options.hpp"
#include "errors.hpp"
#include "json_writer.hpp"
#include "moro/robot_file.hpp"
#include "moro/robot_lint.hpp"
#include "moro/robot_text.hpp"
#include "record_sink.hpp"
#include "robot_source.hpp"

namespace moro::cli {

namespace {
struct CheckOptions {
  std::vector<std::string> robots;
  std::string format = "text";
  bool strict = false;
  CommonOptions links;  // only base_link and tip_link
};

// A ROBOT read: its text and, for a URDF, moro-cli-urdf's JSON; or why it is invalid.
struct CheckInput {
  std::string source;  // as findings and errors name it
  std::string text;
  std::string helper_json;  // empty: a YAML DH table
  std::exception_ptr invalid;
};

// Reads every ROBOT (and runs the helper once per URDF) before anything is written, so that a
// usage error (a link option with a YAML file, an unknown link) leaves stdout empty.
std::vector<CheckInput> read_inputs(const CheckOptions& o) {
  std::vector<CheckInput> inputs;
  for (const std::string& path : o.robots) {
    CheckInput in{path == "-" ? "<stdin>" : path, "", "", nullptr};
    try {
      in.text = read_robot_file(path, in.source);
      if (is_urdf_text(in.text))
        in.helper_json = urdf_helper_json(in.text, in.source, o.links.base_link, o.links.tip_link);
      else
        for (const auto& [name, value] : {std::pair{"--base-link", &o.links.base_link},
                                          std::pair{"--tip-link", &o.links.tip_link}})
          if (!value->empty())
            throw UsageError(std::string(name) + " applies to URDF robot files only, and " +
                             in.source + " is a YAML DH table");
    } catch (const RobotFileError&) {
      in.invalid = std::current_exception();
    }
    inputs.push_back(std::move(in));
  }
  return inputs;
}

// The chain, the joints' lines and the visual meshes, all from the helper's one JSON.
std::vector<Finding> lint_urdf_input(const CheckInput& in) {
  const Chain chain = chain_from_helper_json(in.helper_json);
  std::vector<int> joint_lines;
  std::vector<MeshRef> meshes;
  try {
    const nlohmann::json j = nlohmann::json::parse(in.helper_json);
    for (const nlohmann::json& joint : j.at("joints"))
      joint_lines.push_back(joint.at("line").get<int>());
    for (const nlohmann::json& m : j.at("meshes"))
      meshes.push_back({m.at("link").get<std::string>(), m.at("filename").get<std::string>(),
                        m.at("line").get<int>()});
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("internal error: unexpected output of moro-cli-urdf: ") +
                             e.what());
  }
  return lint_urdf(chain, joint_lines, meshes, in.text, in.source,
                   package_paths_from_environment());
}

const char* severity_name(Severity s) {
  return s == Severity::Warning ? "warning" : "note";
}

std::string counted(int n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

// "FILE:LINE:COL: warning: MESSAGE [code]", leaving out an unknown line or column.
std::string text_line(const Finding& f) {
  std::string place = f.file;
  if (f.line > 0) place += ":" + std::to_string(f.line);
  if (f.line > 0 && f.column > 0) place += ":" + std::to_string(f.column);
  return place + ": " + severity_name(f.severity) + ": " + f.message + " [" + f.code + "]\n";
}

void write_json(const std::string& robot, const std::vector<Finding>& found, int warnings,
                int notes, std::string& out) {
  JsonWriter w(out, 0);
  w.begin_object().key("robot").value(robot).key("valid").value(true).key("findings");
  w.begin_array();
  for (const Finding& f : found)
    w.begin_object()
        .key("file")
        .value(f.file)
        .key("line")
        .value(f.line)
        .key("column")
        .value(f.column)
        .key("severity")
        .value(severity_name(f.severity))
        .key("code")
        .value(f.code)
        .key("message")
        .value(f.message)
        .end_object();
  w.end_array().key("warnings").value(warnings).key("notes").value(notes).end_object();
  w.end_line();
}

void run_check(const CheckOptions& o) {
  const bool json = o.format == "json";
  int warnings = 0, notes = 0, invalid = 0;
  Output sink;
  for (const CheckInput& in : read_inputs(o)) {
    const std::string& robot = in.source;
    std::vector<Finding> found;
    try {
      if (in.invalid) std::rethrow_exception(in.invalid);
      found = in.helper_json.empty() ? lint_robot_text(in.text, in.source) : lint_urdf_input(in);
    } catch (const RobotFileError& e) {
      if (o.robots.size() == 1) throw;  // the usual one-line error, exit 3
      ++invalid;
      sink.flush();
      std::fprintf(stderr, "moro-cli: error: %s\n", e.what());
      continue;
    }
    int w = 0, n = 0;
    for (const Finding& f : found) (f.severity == Severity::Warning ? w : n) += 1;
    warnings += w;
    notes += n;
    std::string& out = sink.buffer();
    if (json)
      write_json(robot, found, w, n, out);
    else
      for (const Finding& f : found) out += text_line(f);
    sink.commit();
  }
  if (!json) {
    std::string summary =
        (o.robots.size() == 1 ? (o.robots[0] == "-" ? "<stdin>" : o.robots[0])
                              : counted(static_cast<int>(o.robots.size()), "robot file")) +
        ": " + counted(warnings, "warning") + ", " + counted(notes, "note");
    if (invalid) summary += ", " + std::to_string(invalid) + " invalid";
    sink.buffer() += summary + "\n";
    sink.commit();
  }
  sink.flush();  // throws (exit 5) when stdout cannot be written
  if (invalid)
    throw RobotFileError(std::to_string(invalid) + " of " + counted(o.robots.size(), "robot file") +
                         " invalid");
  if (o.strict && warnings > 0) throw CheckFailed(counted(warnings, "warning") + " (--strict)");
}
}  // namespace

void add_check(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* sub = app.add_subcommand(
      "check", "lint robot files: report values that are legal but likely wrong");
  sub->add_option("ROBOT", o->robots,
                  "robot files (YAML DH tables or URDF, see docs/robot-file.md)")
      ->required();
  sub->add_option("-f,--format", o->format,
                  "output format: text (one finding per line) or json (one object per file)")
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            return s == "json" || s == "text"
                       ? ""
                       : "expected json or text, got '" + s.substr(0, 40) + "'";
          },
          "json|text"))
      ->capture_default_str();
  sub->add_flag("--strict", o->strict, "exit 1 if there is any warning (notes do not count)");
  add_link_options(sub, o->links);
  sub->footer(
      "Findings: FILE:LINE:COL: warning|note: MESSAGE [code]; a comment '# check: allow CODE'\n"
      "(URDF: '<!-- check: allow CODE -->') on the line a finding points at silences it.\n"
      "Exit 0 valid (findings or not), 1 with --strict and a warning, 3 an invalid file (the\n"
      "worst over all files).\n"
      "Examples:\n"
      "  moro-cli check robots/puma560.yaml\n"
      "  moro-cli check --strict robots/*.yaml\n"
      "  moro-cli check robots/ur5.yaml --format=json\n"
      "  moro-cli check robots/ur5.urdf --tip-link=wrist_3_link");
  registry.push_back({sub, [o]() { run_check(*o); }});
}

}  // namespace moro::cli
