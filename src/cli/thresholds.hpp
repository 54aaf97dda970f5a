// --max-condition, --min-sigma, --min-manipulability and --fail-on-violation: limits on the
// analysis values of each configuration, shared by rank and singularities (check mode).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "json_writer.hpp"
#include "moro/task_analysis.hpp"
#include "stream.hpp"

namespace moro::cli {

struct ThresholdOptions {
  std::string max_condition, min_sigma, min_manipulability;  // empty: not given
  bool fail_on_violation = false;
};
void add_threshold_options(CLI::App* sub, ThresholdOptions& o);

// The violated limits of one configuration, one bit per option in the documented order.
using Violations = unsigned;

class Thresholds {
 public:
  // Throws UsageError "--max-condition: expected a positive finite number, got '...'".
  explicit Thresholds(const ThresholdOptions& o);
  bool any() const { return max_condition_ || min_sigma_ || min_manipulability_; }
  // Reads condition(), sigma_min() and manipulability() of the computed analysis; an infinite
  // condition (rank < min(m, n)) exceeds any --max-condition, a missing sigma_min (rank_max 0)
  // is below any --min-sigma.
  Violations check(const TaskAnalysis& a) const;
  // "violations": [...] when a limit was given (empty list when none is violated).
  void write_json(JsonWriter& w, Violations v) const;
  // "violations: none" / "violations: max-condition (condition 31.2 > 30), ..." when a limit was
  // given.
  std::string table_line(const TaskAnalysis& a, Violations v, int precision) const;
  // What observe reads of an analysis: condition (none: infinite), sigma_min, manipulability.
  // Small, so that a stream computed ahead on threads keeps one per record, not the analysis.
  struct Measures {
    std::optional<double> condition, sigma_min;
    double manipulability = 0;
  };
  static Measures measures(const TaskAnalysis& a);
  // Counts violating records and remembers the first (call in input order).
  void observe(const Input& in, const TaskAnalysis& a, Violations v) {
    observe(in, measures(a), v);
  }
  void observe(const Input& in, const Measures& m, Violations v);
  // With --fail-on-violation and a violation: throws CheckFailed naming the first violating
  // line, e.g. "rank: stdin:17: condition 31.2 > --max-condition=30 (first of 42 violating
  // configurations)".
  void finish(const std::string& command) const;

 private:
  std::string describe(const Measures& m, Violations v, bool with_option, int p) const;
  std::optional<double> max_condition_, min_sigma_, min_manipulability_;
  ThresholdOptions text_;
  long violating_ = 0;
  std::string first_;  // "stdin:17: condition 31.2 > --max-condition=30"
};

}  // namespace moro::cli
