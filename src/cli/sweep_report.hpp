// What sweep prints and merge reads back: the summary as one JSON line (with the shard's
// "sketch" for merging), or a table for people, rendered from the summary and the run's
// description alone, so that merge prints exactly what one process would have.
#pragma once

#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "moro/parallel.hpp"
#include "moro/sweep.hpp"

namespace moro::cli {

// A sweep's summary and what it was of. `spec` describes the run (robot, task, target, frame,
// rank_max, tolerance, seed, samples or grid, thresholds, exact_limit, workspace/voxel, joint
// types, deg): shards of one sweep have equal specs. `q_of` holds the configurations (rad /
// length) of the extremes, by sample index.
struct SweepReport {
  nlohmann::json spec;
  SweepSummary summary;
  std::map<long long, Eigen::VectorXd> q_of;
  std::optional<Shard> shard;  // the plain, unsharded (or merged) summary when none
};

// One JSON line (with newline); with a shard, plus "sketch", everything merge needs.
std::string sweep_json(const SweepReport& r, int precision);
// The table for people.
std::string sweep_table(const SweepReport& r, int precision);

// The report of a shard document (sweep --shard --format=json). Throws std::runtime_error with
// the reason (the caller adds FILE:LINE).
SweepReport report_from_document(const nlohmann::json& doc);
// True if `doc` looks like sweep output (has "count" and "quantiles").
bool is_sweep_document(const nlohmann::json& doc);

}  // namespace moro::cli
