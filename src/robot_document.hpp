// The YAML document of a robot file, parsed once and read by both the loader and the rules of
// `moro-cli check`.
#pragma once

#include <string>
#include <vector>

#include "moro/robot_file.hpp"
#include "yaml_tree.hpp"

namespace moro::detail {

// The one YAML document of a robot file's text; throws RobotFileError naming `source` (with
// line:column) for a URDF or other XML, invalid YAML, an empty file or more than one document.
yaml::Document parse_robot_document(const std::string& text, const std::string& source);

// The robot `doc` (from parse_robot_document) describes; throws RobotFileError naming `source`
// and the faulty value's line:column. The loader's warnings are appended to `warnings` if given.
Robot load_robot_document(const yaml::Document& doc, const std::string& source,
                          std::vector<std::string>* warnings);

}  // namespace moro::detail
