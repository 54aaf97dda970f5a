// Sweeps of the joint space (docs/cli.md, "sweep"): the rank measures of a task Jacobian over
// many configurations, summarised in constant memory and mergeable exactly, so that a sweep cut
// into shards (processes, machines) and threads gives the summary one process would.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "moro/parallel.hpp"
#include "moro/robot.hpp"
#include "moro/task_analysis.hpp"

namespace moro {

// The largest exact_limit: exact mode keeps every value (5 doubles per configuration, in memory and
// in a shard's "sketch"), so it is for small sweeps only.
constexpr long long kMaxExactLimit = 1000000;

struct SweepSpec {
  std::uint64_t seed = 1;
  long long samples = 0;  // uniform random samples within the limits (when grid == 0)
  int grid = 0;           // else grid^n configurations: grid >= 2 points per joint, ends included
  std::vector<double> thresholds{17, 30};  // condition thresholds ("condition_above")
  bool workspace = false;  // also the tool positions' bounding box and occupied voxels
  double voxel = 0;        // voxel edge, length units; 0: the default (see sweep.cpp)
  // Quantiles are exact (every value kept) while sweep_count <= exact_limit, else from the
  // log-histogram sketch; decided from the spec alone so every shard agrees.
  long long exact_limit = 100000;
};

// The number of configurations the spec sweeps (samples, or grid^n; throws std::invalid_argument
// beyond 2^62).
long long sweep_count(const Robot& robot, const SweepSpec& spec);

// Configuration `index` (0 <= index < sweep_count) of the sweep, rad / length units: a function
// of (seed, index) alone, so shards and threads draw the same samples whatever their number.
// Joints without limits are swept over [-pi, pi].
Eigen::VectorXd sweep_configuration(const Robot& robot, const SweepSpec& spec, long long index);

// The same without allocating: the joint ranges resolved once (n values, rad / length).
class SweepSampler {
 public:
  // Throws std::invalid_argument for a prismatic joint without limits.
  SweepSampler(const Robot& robot, const SweepSpec& spec);
  void configuration(long long index, Eigen::Ref<Eigen::VectorXd> q) const;
  const Eigen::VectorXd& lo() const { return lo_; }
  const Eigen::VectorXd& hi() const { return hi_; }

 private:
  SweepSpec spec_;
  Eigen::VectorXd lo_, hi_;
};

// SplitMix64's output number `position` + 1 from state `seed` (Vigna's constants): the uniform
// bits behind sample i, joint j (position i n + j).
std::uint64_t splitmix64_at(std::uint64_t seed, std::uint64_t position);

// The measures of a sweep, in output order.
enum class SweepMeasure { Rank, SigmaMin, InverseCondition, Condition, Manipulability };
constexpr int kSweepMeasures = 5;
const char* sweep_measure_name(int measure);  // "rank", "sigma_min", ...

// A mergeable histogram of non-negative values: bins [b^k, b^(k+1)) with b = 1 + 1e-3 over
// [1e-300, 1e300] (values beyond are clamped into the end bins), a zero bin and an infinity bin;
// integer-valued measures (rank) are binned by value, exactly. Integer counts only, so merges
// are exact and order-free.
class LogHistogram {
 public:
  static constexpr double kRelativeWidth = 1e-3;
  static constexpr int kZero = INT32_MIN, kInfinity = INT32_MAX;
  explicit LogHistogram(bool integer = false) : integer_(integer) {}
  void add(double v) { ++bins_[key(v)]; }
  void merge(const LogHistogram& other);
  int key(double v) const;
  // The value bin `key` stands for: 0, infinity, the integer, or the bin's geometric centre
  // b^(k+1/2) (within a relative 5e-4 of every value in the bin).
  double representative(int key) const;
  // numpy's default ('linear') quantile p of the binned values, each value replaced by its bin's
  // representative; NaN when empty.
  double quantile(double p) const;
  std::map<int, std::uint64_t> sorted() const { return {bins_.begin(), bins_.end()}; }
  void set(int key, std::uint64_t count) { bins_[key] = count; }
  bool integer() const { return integer_; }

 private:
  bool integer_;
  std::unordered_map<int, std::uint64_t> bins_;
};

// The smallest or largest value of a measure and the sample index it was first met at (ties go
// to the smaller index, so the extreme does not depend on the order samples are seen in).
struct SweepExtreme {
  double value = 0;
  long long index = -1;  // -1: none yet
  bool better_min(double v, long long i) const {
    return index < 0 || v < value || (v == value && i < index);
  }
  bool better_max(double v, long long i) const {
    return index < 0 || v > value || (v == value && i < index);
  }
};

// Everything one measure contributes to the summary.
struct MeasureSummary {
  std::uint64_t count = 0;    // values seen (sigma_min is undefined where rank_max = 0)
  std::vector<double> exact;  // every value, in exact mode (sorted by finish())
  LogHistogram sketch;        // in sketch mode
  SweepExtreme min, max;
  // NaN when count = 0; sketch quantiles are clamped to the exact [min, max].
  double quantile(double p, bool exact_mode) const;
};

// A sweep's summary: order-free parts only, so merging the summaries of disjoint index sets in
// any order gives the same result.
struct SweepSummary {
  bool exact_mode = true;
  std::uint64_t count = 0;
  std::uint64_t singular = 0;        // rank < rank_max
  std::vector<std::uint64_t> above;  // per threshold: condition > t or infinite
  std::array<MeasureSummary, kSweepMeasures> measures;
  // --workspace: target positions (world frame) and the voxels they fall in.
  bool workspace = false;
  double voxel = 0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // a voxel centre: the base origin
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY),
                  hi = Eigen::Vector3d::Constant(-INFINITY);
  // Packed (ix, iy, iz), 21 bits each, offset 2^20 -> the first sample index that hit it (a
  // minimum, so order-free: how many voxels were new late in the sweep tells its convergence).
  std::unordered_map<std::uint64_t, long long> voxels;

  void merge(const SweepSummary& other);
  void finish();                                     // sorts the exact values
  std::vector<std::uint64_t> sorted_voxels() const;  // the keys, ascending
  // Voxels first hit by a sample of index >= `from`.
  std::uint64_t voxels_first_hit_from(long long from) const;
};

// The default voxel edge: reach / 100, reach = sum over joints of |a| + |d| (plus the largest
// |limit| of a prismatic joint), plus the tool offset's length (or the point's distance from its
// link's origin for a point target). Length units.
double default_voxel(const Robot& robot, const Target& target);

// Sweeps the configurations of `shard` (shard_range of sweep_count) on `threads` threads,
// copying `prototype` per worker (one compute(q, Needs::Values) per configuration). The result
// is the same for any thread count. progress(fraction), if set, is called from the calling
// thread only. Throws std::invalid_argument on a bad spec.
SweepSummary run_sweep(const TaskAnalysis& prototype, const SweepSpec& spec, const Shard& shard,
                       int threads, const std::function<void(double)>& progress = {});

}  // namespace moro
