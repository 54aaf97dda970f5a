// The map document moro-cli-map draws (one JSON object, as `moro-cli map --output=-` prints it;
// docs/cli.md, "Pictures"), read and checked for shape before anything is drawn.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace moro::picture {

struct MapDocument {
  std::string robot;
  int dof = 0;
  std::array<std::string, 2> over;   // "q2", "q3": x axis (columns), y axis (rows)
  std::array<int, 2> joints{};       // their 1-based indices
  std::array<std::string, 2> names;  // from the robot file, "" where none
  std::array<std::string, 2> units;  // "rad", "deg" or "length"
  std::vector<double> x, y;          // grid values in those units, monotonic
  std::string measure;               // manipulability, sigma-min, inverse-condition, ...
  std::vector<std::string> task;     // e.g. vx vy vz
  std::string target;                // "tool", "point", ...
  std::string link;                  // "" unless given
  std::vector<double> point;         // empty unless given
  std::string frame;
  std::vector<double> q;  // all dof joints, the fixed values (given units)
  // The unit of each of q: "rad", "deg" or "length" ("q_units"; documents without it: the axes'
  // angle unit for every joint).
  std::vector<std::string> q_units;
  // values[i * x.size() + j] at (x[j], y[i]); NaN where the document has null.
  std::vector<double> values;
  std::vector<std::array<double, 4>> segments;  // x0, y0, x1, y1 in axis units
};

// Parses and checks `text`. Throws std::runtime_error "map document: ..." naming the key and
// what was expected (missing keys, wrong types, values not len(y) rows of len(x), non-finite or
// non-monotonic x/y, a shard's document).
MapDocument parse_map_document(const std::string& text);

// The title's line of the joints held fixed, each with its unit, e.g. "q1 = 0 rad, q3 = 0.5
// (length), q4 = 0.5 rad"; "" if the map is over all the joints.
std::string fixed_joints_line(const MapDocument& d);

}  // namespace moro::picture
