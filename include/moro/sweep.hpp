// Sweeps of the joint space (docs/cli.md, "sweep"): the rank measures of a task Jacobian over
// many configurations, summarised in constant memory and mergeable exactly, so that a sweep cut
// into shards (processes, machines) and threads gives the summary one process would.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "moro/parallel.hpp"
#include "moro/robot.hpp"
#include "moro/task_analysis.hpp"

namespace moro {

struct SweepSpec {
  std::uint64_t seed = 1;
  long long samples = 0;  // uniform random samples within the limits (when grid == 0)
  int grid = 0;           // else grid^n configurations: grid >= 2 points per joint, ends included
  std::vector<double> thresholds{17, 30};  // condition thresholds ("condition_above")
  bool workspace = false;  // also the tool positions' bounding box and occupied voxels
  double voxel = 0;        // voxel edge, length units; 0: the default (see sweep.cpp)
};

// The number of configurations the spec sweeps (samples, or grid^n; throws std::invalid_argument
// beyond 2^62).
long long sweep_count(const Robot& robot, const SweepSpec& spec);

// Configuration `index` (0 <= index < sweep_count) of the sweep, rad / length units: a function
// of (seed, index) alone, so shards and threads draw the same samples whatever their number.
// Joints without limits are swept over [-pi, pi].
Eigen::VectorXd sweep_configuration(const Robot& robot, const SweepSpec& spec, long long index);

}  // namespace moro
