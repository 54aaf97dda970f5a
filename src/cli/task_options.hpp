// --task and --tol, shared by the analysis commands (rank, nullspace, velocity, velocity-ik,
// singularities), and small output pieces they have in common.
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>

#include "common_options.hpp"
#include "jacobian_at.hpp"
#include "json_writer.hpp"
#include "moro/analysis.hpp"
#include "moro/jacobian.hpp"
#include "moro/kinematics.hpp"
#include "moro/task_analysis.hpp"
#include "target_options.hpp"

namespace moro::cli {

struct TaskOptions {
  std::string task = "full";
  std::string tol;  // empty: the default 1e-10 * S (TaskAnalysis)
};

// What every task-Jacobian command (rank, nullspace, velocity, velocity-ik, singularities) takes:
// the common options, --task, and the point target (--link/--point or --com).
struct AnalysisOptions {
  CommonOptions common;
  TargetOptions target;
  TaskOptions task;
};
// Adds ROBOT, --q and the common options, --task and the target options (not --tol: its meaning
// differs between commands).
void add_analysis_options(CLI::App* sub, AnalysisOptions& o);

// Adds --task (and, with_tol, --tol as the singular-value tolerance) to a subcommand.
void add_task_option(CLI::App* sub, TaskOptions& t);
void add_tol_option(CLI::App* sub, TaskOptions& t);

// The task --task names. Throws UsageError "--task: expected ..., got '...'".
Task resolve_task(const TaskOptions& t);
// The tolerance --tol gives (a finite number >= 0, expressions allowed), none when not given.
// Throws UsageError naming `option`.
std::optional<double> resolve_tolerance(const std::string& text, const std::string& option);

// A comma list of exactly `size` finite numbers (expressions allowed) for `option`, e.g. --qd.
// Throws UsageError "--qd: expected 6 joint rates, got 5"; magnitudes above 1e100 are refused.
Eigen::VectorXd parse_vector_option(const std::string& text, const std::string& option, int size,
                                    const std::string& what);

// The JSON tolerance_source: the token "given" (--tol) or "default" (1e-10 * the task's scale S).
const char* tolerance_source(bool given);

// The JSON rank_max_method: a token; the sentence (RankMax::method()) goes once into tables
// (rank_max_preamble) and docs/cli.md.
constexpr const char* kRankMaxMethod = "sampled";
// "rank_max: <how it was estimated>\n\n", the table preamble of rank and nullspace.
std::string rank_max_preamble(const RankMax& rm);
// Once per run, at the top of a table: how rank_max was estimated and which tolerance decides
// the rank (the default 1e-10 * S with S, or --tol).
std::string analysis_preamble(const TaskAnalysis& a);
// "sigma_min": sigma_r of J (r = rank_max, null if 0) and, where the rank is decided on the
// scaled matrix and decision_sigma_min is given, "decision_sigma_min" (the value compared with
// the tolerance; singularities only, rank keeps its one SVD).
void write_sigma_min(JsonWriter& w, const TaskAnalysis& a, const std::optional<double>& sigma_min,
                     const std::optional<double>& decision_sigma_min);
// The same as a table line.
std::string sigma_min_line(const TaskAnalysis& a, const std::optional<double>& sigma_min,
                           const std::optional<double>& decision_sigma_min, int p);
// "(given by --tol)" or "(default 1e-10 * S, see the first line)" after a table's tolerance.
std::string tolerance_note(const TaskAnalysis& a);

// A number for a table that keeps tiny values (tolerances, residuals) instead of showing 0:
// `precision` significant digits (default 6).
std::string small_number(double v, int precision);

// Fields that are the same in every record of a run, written once as JSON text ("k":v,...,
// without braces) and appended with append_fields after at least one field of the record:
// escaping a long string a million times is a measurable part of a rank stream.
std::string constant_fields(const std::function<void(JsonWriter&)>& write);
inline void append_fields(JsonWriter& record, const std::string& fields) {
  record.fields(fields);
}

// JSON fields naming the target: "target": "tool", or "target": "point", "link", "point".
void write_target(JsonWriter& w, const Target& t);

// The rank part of a table record (singular values, rank, rank_max, condition, ...), shared by
// rank and nullspace; defined in cmd_rank.cpp.
std::string rank_table(const Task& task, const Target& t, const RankInfo& info,
                       const TaskAnalysis& a, int p);

}  // namespace moro::cli
