// Merging map shards (map --shard=K/N outputs) into the map one process would have printed.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace moro::cli {

// True if `doc` is a map document (it has "over" and "values").
bool is_map_document(const nlohmann::json& doc);

// The whole map from shard documents (any order; `sources` name them for messages, e.g.
// "a.json:1"): rows concatenated in row order, checked to be shards of one map (same robot,
// axes ("grid", "range"), measure, q, task; every row exactly once, the rows' y those of the
// whole grid). Throws ConfigError for a damaged document (a key missing or of the wrong type),
// UsageError naming the source and what differs or is missing for parts that do not belong
// together. Returns the map document's JSON text (one line, no newline).
std::string merge_maps(const std::vector<nlohmann::json>& docs,
                       const std::vector<std::string>& sources, int precision);

}  // namespace moro::cli
