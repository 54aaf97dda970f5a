// PLACEHOLDER until the map command lands (replaced in the same change).
#include "map_merge.hpp"

#include "errors.hpp"

namespace moro::cli {

bool is_map_document(const nlohmann::json& doc) {
  return doc.is_object() && doc.contains("over") && doc.contains("values");
}

std::string merge_maps(const std::vector<nlohmann::json>&, const std::vector<std::string>&, int) {
  throw UsageError("merge: map shards are not supported yet");
}

}  // namespace moro::cli
