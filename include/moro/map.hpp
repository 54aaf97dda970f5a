// Maps of a measure of the task Jacobian over two joints, the others fixed (docs/cli.md, "moro-cli
// map"): the grid of values, and the singular set in it as segments, found by contouring a signed
// indicator of singularity on the grid and refined onto the set along the cell edges.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "moro/task_analysis.hpp"

namespace moro {

// What a map shows at each cell, from the one SVD of the task Jacobian there (TaskAnalysis):
// manipulability (product of the m singular values, 0 where m > n or rank < m), sigma-min
// (sigma_{rank_max}), inverse-condition (sigma_min(m,n) / sigma_max, 0 at rank < min(m, n)),
// condition (its inverse; NaN, i.e. undefined, where infinite), rank (the numerical rank).
enum class MapMeasure { Manipulability, SigmaMin, InverseCondition, Condition, Rank };

// "manipulability", "sigma-min", "inverse-condition", "condition" or "rank". Throws
// std::invalid_argument "expected manipulability, sigma-min, inverse-condition, condition or
// rank, got '...'".
MapMeasure parse_map_measure(const std::string& text);
const char* map_measure_name(MapMeasure m);
// The measure at the analysis' last compute() (NaN where undefined).
double map_measure_value(const TaskAnalysis& a, MapMeasure m);
// Whether measure m of the analysis' task is 0 (or undefined) at every configuration, because of
// the task's shape: manipulability where m > n or rank_max < m; inverse-condition (0) and
// condition (undefined) where rank_max < min(m, n).
bool map_measure_identically_zero(const TaskAnalysis& a, MapMeasure m);

// One axis of a map: joint `joint` (0-based) at `points` >= 2 values from lo to hi, end points
// included, computed in the user's unit (deg with --deg) as lo (1 - t) + hi t, t = k / (points
// - 1): exact ends, an exact 0 in the middle of a symmetric range, exact integers of degrees;
// then times `unit` (rad or length per given unit) for the kinematics.
struct MapAxis {
  int joint = 0;
  double lo = 0, hi = 0;  // given units: rad (or deg, see unit) for revolute, length for prismatic
  int points = 200;
  double unit = 1;  // rad (or length) per given unit: pi / 180 for a revolute joint with --deg
  // The grid value k in given units, and in rad / length units.
  double given(int k) const;
  double value(int k) const { return given(k) * unit; }
  // The point at fraction t in [0, 1] of the range, rad / length units.
  double at(double t) const { return (lo * (1 - t) + hi * t) * unit; }
};

struct MapSpec {
  MapAxis x, y;       // x: the columns j, y: the rows i (two different joints)
  Eigen::VectorXd q;  // n values: where the other joints are fixed (rad / length units)
  MapMeasure measure = MapMeasure::Manipulability;
};

// A straight piece of the singular set inside one grid cell, in axis units (rad / length).
struct MapSegment {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Rows [row_begin, row_end) of a map. values[(i - row_begin) * x.points + j] is the measure at
// (x.value(j), y.value(i)), NaN where undefined. `singular` is the singular set in the cells
// whose lower row i is in [row_begin, row_end) and i + 1 < y.points, cell by cell in row-major
// order: so the rows of a map cut into parts give, concatenated in row order, exactly the values
// and segments of the whole map.
struct MapRows {
  int row_begin = 0, row_end = 0;
  std::vector<double> values;
  std::vector<MapSegment> singular;
  // Grid points of rows [row_begin, row_end) where rank < rank_max.
  long long singular_points = 0;
  // Every one of the 7 x 7 configurations of the whole map the indicator is chosen from is
  // singular (e.g. a wrist singular at the fixed q): the singular set fills the map and nothing
  // is contoured (`singular` is empty). The same for every part of one map.
  bool singular_everywhere = false;
};

// A crossing of the indicator's zero level on a cell edge counts as singular (and the segments
// through it are kept) where sigma_{rank_max} of the decision matrix there is at or below the
// tolerance, or below kMapSingularRelative * sigma_1: the indicator's other zeros (a minor that
// vanishes while the rank does not drop) are not drawn.
constexpr double kMapSingularRelative = 1e-6;

// Computes rows [row_begin, row_end) of `spec` with copies of `prototype` (its robot, task,
// target, frame and tolerance) on `threads` threads; the result does not depend on `threads`.
// Throws std::invalid_argument on a bad spec (same joint twice, joint out of range, points < 2,
// q of the wrong size, rows out of range). `progress` (if set) is called from the calling
// thread with the fraction of rows done.
MapRows compute_map(const TaskAnalysis& prototype, const MapSpec& spec, int row_begin, int row_end,
                    int threads = 1, const std::function<void(double)>& progress = {});

}  // namespace moro
