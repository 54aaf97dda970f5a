#include "moro/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "moro/frames.hpp"

namespace moro {

namespace {
constexpr long long kMaxCount = 1LL << 62;
// Voxel indices are packed 21 bits each; refuse voxels so small that they would not fit.
constexpr long long kVoxelOffset = 1LL << 20;
}  // namespace

long long sweep_count(const Robot& robot, const SweepSpec& spec) {
  if (spec.grid == 0) {
    if (spec.samples < 1 || spec.samples > kMaxCount)
      throw std::invalid_argument("expected a sample count in 1..2^62, got " +
                                  std::to_string(spec.samples));
    return spec.samples;
  }
  if (spec.grid < 2) throw std::invalid_argument("expected a grid of at least 2 points per joint");
  long long c = 1;
  for (int j = 0; j < robot.dof(); ++j) {
    if (c > kMaxCount / spec.grid)
      throw std::invalid_argument("a grid of " + std::to_string(spec.grid) + "^" +
                                  std::to_string(robot.dof()) + " configurations exceeds 2^62");
    c *= spec.grid;
  }
  return c;
}

std::uint64_t splitmix64_at(std::uint64_t seed, std::uint64_t position) {
  std::uint64_t z = seed + (position + 1) * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

SweepSampler::SweepSampler(const Robot& robot, const SweepSpec& spec)
    : spec_(spec), lo_(robot.dof()), hi_(robot.dof()) {
  for (int j = 1; j <= robot.dof(); ++j) {
    const DHJoint& joint = robot.joint(j);
    if (joint.limits) {
      lo_(j - 1) = joint.limits->lo;
      hi_(j - 1) = joint.limits->hi;
    } else if (joint.type == JointType::Revolute) {
      lo_(j - 1) = -M_PI;
      hi_(j - 1) = M_PI;
    } else {
      throw std::invalid_argument("prismatic joint " + std::to_string(j) +
                                  " has no limits to sweep within");
    }
  }
}

void SweepSampler::configuration(long long index, Eigen::Ref<Eigen::VectorXd> q) const {
  const Eigen::Index n = lo_.size();
  if (spec_.grid == 0) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const std::uint64_t x = splitmix64_at(spec_.seed, static_cast<std::uint64_t>(index) * n + j);
      const double u = static_cast<double>(x >> 11) * 0x1.0p-53;
      q(j) = lo_(j) + (hi_(j) - lo_(j)) * u;
    }
    return;
  }
  // Mixed radix, joint 1 fastest; the last point is hi itself (no rounding past the limit).
  long long rest = index;
  const int k = spec_.grid;
  for (Eigen::Index j = 0; j < n; ++j) {
    const long long d = rest % k;
    rest /= k;
    q(j) = d == k - 1 ? hi_(j) : lo_(j) + (hi_(j) - lo_(j)) * static_cast<double>(d) / (k - 1);
  }
}

Eigen::VectorXd sweep_configuration(const Robot& robot, const SweepSpec& spec, long long index) {
  Eigen::VectorXd q(robot.dof());
  SweepSampler(robot, spec).configuration(index, q);
  return q;
}

const char* sweep_measure_name(int measure) {
  static const char* names[] = {"rank", "sigma_min", "inverse_condition", "condition",
                                "manipulability"};
  return names[measure];
}

namespace {
const double kLogBase = std::log1p(LogHistogram::kRelativeWidth);
const int kMinKey = static_cast<int>(std::floor(std::log(1e-300) / kLogBase));
const int kMaxKey = static_cast<int>(std::floor(std::log(1e300) / kLogBase));

// numpy's 'linear' quantile of order statistics given by `at(j)`, j in 0..count-1.
template <class At>
double linear_quantile(std::uint64_t count, double p, const At& at) {
  if (count == 0) return std::numeric_limits<double>::quiet_NaN();
  const double h = static_cast<double>(count - 1) * p;
  const std::uint64_t j = static_cast<std::uint64_t>(std::floor(h));
  const double a = at(j);
  if (j + 1 >= count) return a;
  const double t = h - static_cast<double>(j);
  const double b = at(j + 1);
  if (std::isinf(a) || std::isinf(b)) return t > 0 || std::isinf(a) ? INFINITY : a;
  return a + (b - a) * t;
}
}  // namespace

int LogHistogram::key(double v) const {
  if (v == 0) return kZero;
  if (std::isinf(v)) return kInfinity;
  if (integer_) return static_cast<int>(v);
  const int k = static_cast<int>(std::floor(std::log(v) / kLogBase));
  return std::clamp(k, kMinKey, kMaxKey);
}

double LogHistogram::representative(int key) const {
  if (key == kZero) return 0;
  if (key == kInfinity) return INFINITY;
  if (integer_) return key;
  return std::exp((key + 0.5) * kLogBase);
}

void LogHistogram::merge(const LogHistogram& other) {
  for (const auto& [k, c] : other.bins_) bins_[k] += c;
}

double LogHistogram::quantile(double p) const {
  const std::map<int, std::uint64_t> bins = sorted();
  std::uint64_t count = 0;
  for (const auto& kc : bins) count += kc.second;
  // Order statistics are asked for in increasing j: walk the bins once per call (two lookups).
  return linear_quantile(count, p, [&](std::uint64_t j) {
    std::uint64_t seen = 0;
    for (const auto& [k, c] : bins) {
      seen += c;
      if (j < seen) return representative(k);
    }
    return representative(bins.rbegin()->first);
  });
}

double MeasureSummary::quantile(double p, bool exact_mode) const {
  // A bin's centre can lie beyond the exact extremes (all values 1: centre 1.0005); every true
  // quantile lies within them, so clamping keeps the error bound.
  if (!exact_mode)
    return count ? std::clamp(sketch.quantile(p), min.value, max.value) : sketch.quantile(p);
  return linear_quantile(exact.size(), p, [&](std::uint64_t j) { return exact[j]; });
}

void SweepSummary::merge(const SweepSummary& o) {
  count += o.count;
  singular += o.singular;
  if (above.size() < o.above.size()) above.resize(o.above.size(), 0);
  for (size_t t = 0; t < o.above.size(); ++t) above[t] += o.above[t];
  for (int m = 0; m < kSweepMeasures; ++m) {
    MeasureSummary& a = measures[m];
    const MeasureSummary& b = o.measures[m];
    a.count += b.count;
    a.exact.insert(a.exact.end(), b.exact.begin(), b.exact.end());
    a.sketch.merge(b.sketch);
    if (b.min.index >= 0 && a.min.better_min(b.min.value, b.min.index)) a.min = b.min;
    if (b.max.index >= 0 && a.max.better_max(b.max.value, b.max.index)) a.max = b.max;
  }
  if (workspace) {
    lo = lo.cwiseMin(o.lo);
    hi = hi.cwiseMax(o.hi);
    for (const auto& [key, first] : o.voxels) {
      const auto [it, inserted] = voxels.emplace(key, first);
      if (!inserted) it->second = std::min(it->second, first);
    }
  }
}

void SweepSummary::finish() {
  for (MeasureSummary& m : measures) std::sort(m.exact.begin(), m.exact.end());
}

std::vector<std::uint64_t> SweepSummary::sorted_voxels() const {
  std::vector<std::uint64_t> v;
  v.reserve(voxels.size());
  for (const auto& kv : voxels) v.push_back(kv.first);
  std::sort(v.begin(), v.end());
  return v;
}

std::uint64_t SweepSummary::voxels_first_hit_from(long long from) const {
  std::uint64_t n = 0;
  for (const auto& kv : voxels) n += kv.second >= from;
  return n;
}

double default_voxel(const Robot& robot, const Target& target) {
  double reach = 0;
  for (const DHJoint& j : robot.joints()) {
    reach += std::abs(j.a) + std::abs(j.d);
    if (j.type == JointType::Prismatic && j.limits)
      reach += std::max(std::abs(j.limits->lo), std::abs(j.limits->hi));
  }
  reach += target.is_tool ? robot.tool().translation().norm() : target.point.norm();
  return reach > 0 ? reach / 100 : 0.01;
}

namespace {
SweepSummary empty_summary(const SweepSpec& spec, long long total, bool rank_integer) {
  SweepSummary s;
  s.exact_mode = total <= spec.exact_limit;
  s.above.assign(spec.thresholds.size(), 0);
  for (int m = 0; m < kSweepMeasures; ++m)
    s.measures[m].sketch = LogHistogram(rank_integer && m == static_cast<int>(SweepMeasure::Rank));
  s.workspace = spec.workspace;
  return s;
}

void add_value(MeasureSummary& m, bool exact_mode, double v, long long index) {
  ++m.count;
  if (exact_mode)
    m.exact.push_back(v);
  else
    m.sketch.add(v);
  if (m.min.better_min(v, index)) m.min = {v, index};
  if (m.max.better_max(v, index)) m.max = {v, index};
}
}  // namespace

SweepSummary run_sweep(const TaskAnalysis& prototype, const SweepSpec& spec, const Shard& shard,
                       int threads, const std::function<void(double)>& progress) {
  const Robot& robot = prototype.robot();
  const long long total = sweep_count(robot, spec);
  const SweepSampler sampler(robot, spec);
  // Not a structured binding: C++17 lambdas cannot capture one (GCC allows it, clang does not).
  const std::pair<long long, long long> range = shard_range(total, shard);
  const long long begin = range.first, end = range.second;
  const double voxel = spec.voxel > 0 ? spec.voxel : default_voxel(robot, prototype.target());
  const Eigen::Vector3d origin = robot.base().translation();
  threads = std::max(1, threads);
  std::vector<SweepSummary> partial(static_cast<size_t>(threads), empty_summary(spec, total, true));
  std::vector<TaskAnalysis> analyses(static_cast<size_t>(threads), prototype);
  std::vector<Eigen::VectorXd> qs(static_cast<size_t>(threads), Eigen::VectorXd(robot.dof()));
  std::atomic<long long> done{0};
  const long long count = end - begin;
  const long long chunk = 4096;
  // Exact values are kept only for small sweeps: room for them up front keeps the per-sample
  // path free of reallocations (a worker may take more than its share; then the vector grows).
  if (partial[0].exact_mode)
    for (SweepSummary& s : partial)
      for (MeasureSummary& m : s.measures)
        m.exact.reserve(static_cast<size_t>(std::min(count, count / threads + chunk)));
  parallel_chunks(count, chunk, threads, [&](int worker, long long b, long long e) {
    SweepSummary& s = partial[static_cast<size_t>(worker)];
    TaskAnalysis& a = analyses[static_cast<size_t>(worker)];
    Eigen::VectorXd& q = qs[static_cast<size_t>(worker)];
    for (long long i = begin + b; i < begin + e; ++i) {
      sampler.configuration(i, q);
      a.compute(q, TaskAnalysis::Needs::Values);
      ++s.count;
      if (a.singular()) ++s.singular;
      const std::optional<double> cond = a.condition();
      for (size_t t = 0; t < spec.thresholds.size(); ++t)
        if (!cond || *cond > spec.thresholds[t]) ++s.above[t];
      add_value(s.measures[0], s.exact_mode, a.rank(), i);
      if (const std::optional<double> sm = a.sigma_min())
        add_value(s.measures[1], s.exact_mode, *sm, i);
      add_value(s.measures[2], s.exact_mode, a.inverse_condition(), i);
      add_value(s.measures[3], s.exact_mode, cond ? *cond : INFINITY, i);
      add_value(s.measures[4], s.exact_mode, a.manipulability(), i);
      if (s.workspace) {
        const Eigen::Vector3d p = target_position(a.frames(), a.target());
        s.lo = s.lo.cwiseMin(p);
        s.hi = s.hi.cwiseMax(p);
        std::uint64_t key = 0;
        for (int c = 0; c < 3; ++c) {
          // Voxel centres on origin + voxel * (i, j, k): positions on a lattice of that spacing
          // (a grid sweep of a Cartesian arm) sit at centres, far from the round-off of faces.
          const double f = std::floor((p(c) - origin(c)) / voxel + 0.5);
          const long long v = static_cast<long long>(std::clamp(f, -1e7, 1e7)) + kVoxelOffset;
          if (v < 0 || v >= 2 * kVoxelOffset)
            throw std::invalid_argument("the voxel size is too small for this arm's reach");
          key = (key << 21) | static_cast<std::uint64_t>(v);
        }
        s.voxels.emplace(key, i);  // a worker's indices increase: the first is the smallest
      }
    }
    const long long d = done.fetch_add(e - b) + (e - b);
    if (worker == 0 && progress) progress(static_cast<double>(d) / static_cast<double>(count));
  });
  SweepSummary out = empty_summary(spec, total, true);
  out.voxel = voxel;
  out.origin = origin;
  for (const SweepSummary& s : partial) out.merge(s);
  out.finish();
  return out;
}

}  // namespace moro
