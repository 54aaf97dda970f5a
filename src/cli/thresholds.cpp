#include "thresholds.hpp"

#include <cmath>
#include <stdexcept>

#include "errors.hpp"
#include "moro/robot_file.hpp"

namespace moro::cli {

namespace {
constexpr Violations kMaxCondition = 1, kMinSigma = 2, kMinManipulability = 4;
constexpr const char* kNames[] = {"max-condition", "min-sigma", "min-manipulability"};

std::optional<double> positive(const std::string& text, const char* option) {
  if (text.empty()) return std::nullopt;
  double v;
  try {
    v = evaluate_expression(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string(option) + ": " + e.what());
  }
  if (!std::isfinite(v) || v <= 0)
    throw UsageError(std::string(option) + ": expected a positive finite number, got '" +
                     text.substr(0, 40) + "'");
  return v;
}

std::string number(double v, int p) {
  std::string s;
  append_number(s, v, p);
  return s;
}
}  // namespace

void add_threshold_options(CLI::App* sub, ThresholdOptions& o) {
  sub->add_option("--max-condition", o.max_condition,
                  "flag configurations whose condition number exceeds C (infinite where rank < "
                  "min(m,n)): \"violations\"")
      ->type_name("C");
  sub->add_option("--min-sigma", o.min_sigma,
                  "flag configurations whose sigma_min (sigma_rank_max of J) is below S")
      ->type_name("S");
  sub->add_option("--min-manipulability", o.min_manipulability,
                  "flag configurations whose manipulability is below W")
      ->type_name("W");
  sub->add_flag("--fail-on-violation", o.fail_on_violation,
                "after all records, exit 1 if a configuration violated a threshold, naming the "
                "first on stderr");
}

Thresholds::Thresholds(const ThresholdOptions& o)
    : max_condition_(positive(o.max_condition, "--max-condition")),
      min_sigma_(positive(o.min_sigma, "--min-sigma")),
      min_manipulability_(positive(o.min_manipulability, "--min-manipulability")),
      text_(o) {
  if (o.fail_on_violation && !any())
    throw UsageError(
        "--fail-on-violation: expected --max-condition, --min-sigma or --min-manipulability "
        "with it, got none");
}

Violations Thresholds::check(const TaskAnalysis& a) const {
  Violations v = 0;
  if (max_condition_) {
    const std::optional<double> c = a.condition();
    if (!c || *c > *max_condition_) v |= kMaxCondition;
  }
  if (min_sigma_) {
    const std::optional<double> s = a.sigma_min();
    if (!s || *s < *min_sigma_) v |= kMinSigma;
  }
  if (min_manipulability_ && a.manipulability() < *min_manipulability_) v |= kMinManipulability;
  return v;
}

void Thresholds::write_json(JsonWriter& w, Violations v) const {
  if (!any()) return;
  w.key("violations").begin_array();
  for (int i = 0; i < 3; ++i)
    if (v & (1u << i)) w.value(kNames[i]);
  w.end_array();
}

Thresholds::Measures Thresholds::measures(const TaskAnalysis& a) {
  return {a.condition(), a.sigma_min(), a.manipulability()};
}

std::string Thresholds::describe(const Measures& a, Violations v, bool with_option, int p) const {
  std::string s;
  auto add = [&](const char* what, const std::string& value, const char* op, int i,
                 const std::string& limit) {
    s += s.empty() ? "" : ", ";
    s += with_option ? "" : std::string(kNames[i]) + " (";
    s += std::string(what) + " " + value + " " + op + " ";
    s += with_option ? "--" + std::string(kNames[i]) + "=" + limit : limit + ")";
  };
  if (v & kMaxCondition) {
    const std::optional<double> c = a.condition;
    add("condition", c ? number(*c, p) : "inf", ">", 0, text_.max_condition);
  }
  if (v & kMinSigma) {
    const std::optional<double> sm = a.sigma_min;
    add("sigma_min", sm ? number(*sm, p) : "none", "<", 1, text_.min_sigma);
  }
  if (v & kMinManipulability)
    add("manipulability", number(a.manipulability, p), "<", 2, text_.min_manipulability);
  return s;
}

std::string Thresholds::table_line(const TaskAnalysis& a, Violations v, int precision) const {
  if (!any()) return "";
  return "violations: " +
         (v ? describe(measures(a), v, false, precision > 0 ? precision : 6) : "none") + "\n";
}

void Thresholds::observe(const Input& in, const Measures& m, Violations v) {
  if (!v) return;
  if (violating_++ == 0) first_ = in.where() + ": " + describe(m, v, true, 6);
}

void Thresholds::finish(const std::string& command) const {
  if (!text_.fail_on_violation || violating_ == 0) return;
  throw CheckFailed(command + ": " + first_ + " (first of " + std::to_string(violating_) +
                    " violating configuration" + (violating_ == 1 ? "" : "s") + ")");
}

}  // namespace moro::cli
