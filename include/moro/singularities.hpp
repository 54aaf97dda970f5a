// Singular configurations of a task Jacobian: check one configuration, or search the joint space
// within the limits for the singular set and group it into families (docs/singularities.md).
// A configuration is singular for a task when rank J_task(q) < rank_max, i.e. when sigma_r, the
// r-th singular value (r = rank_max), is at or below the tolerance.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "moro/analysis.hpp"
#include "moro/frames.hpp"
#include "moro/jacobian.hpp"
#include "moro/robot.hpp"
#include "moro/task_analysis.hpp"

namespace moro {

// What is analysed, and when a singular value counts as zero.
struct SingularityOptions {
  Task task = Task::full();
  Target target = Target::tool();
  // The frame of the Jacobian the task rows are taken from (docs/conventions.md). world and local
  // have the same singular values; spatial's linear rows differ for tasks that do not take all
  // six rows (the velocity of the point at the world origin).
  JacobianFrame frame = JacobianFrame::World;
  // Absolute tolerance on the singular values; none: the TaskAnalysis default, relative_tolerance
  // times the task's scale S over the arm (unit-free, the same as `rank`).
  std::optional<double> tol;
  // 1e-10: far above the round-off of a converged search point (~1e-15 S) and far below the
  // sigma_r of a configuration 1e-9 rad away from a singularity.
  double relative_tolerance = 1e-10;
};

// The check of one configuration (`moro-cli singularities ROBOT --q=Q`).
struct SingularityCheck {
  int rank = 0;
  int rank_max = 0;
  bool singular = false;
  double tolerance = 0;             // absolute, as used at this q
  std::optional<double> sigma_min;  // sigma_r of Jt, r = rank_max (none if r = 0)
  // sigma_r of the matrix the rank is decided on (compared with tolerance; == sigma_min unless
  // the task or arm mixes units, see TaskAnalysis).
  std::optional<double> decision_sigma_min;
  Eigen::VectorXd singular_values;  // descending, min(m, n)
  // m x (rank_max - rank): unit task-space directions the arm cannot move in (rows = task rows),
  // the left singular vectors beyond the rank minus those the task can never reach.
  Eigen::MatrixXd lost_directions;
  // n x (n - rank): orthonormal joint rates that move nothing (the task Jacobian's null space).
  Eigen::MatrixXd null_motions;
};

// The check on the analysis of a run (one SVD per configuration, plus one nearby when the task
// has directions no configuration reaches).
SingularityCheck check_singularity(TaskAnalysis& analysis, const Eigen::VectorXd& q);
// As above with an analysis built for this call; rank_max: as estimate_rank_max gives it.
SingularityCheck check_singularity(const Robot& robot, const Eigen::VectorXd& q,
                                   const SingularityOptions& opts, int rank_max);

// A geometric fact that holds at a family's example but not at nearby regular configurations,
// e.g. "axes 4 and 6 collinear" (axis i: the line of joint i, z_{i-1} through o_{i-1}).
struct GeometricFact {
  enum class Kind {
    TargetOnAxis,   // joints {i}: the target point on axis i
    AxesCollinear,  // joints {i, j}
    AxesParallel,   // joints {i, j} (not collinear)
    AxesIntersect,  // joints {i, j}
    TargetInPlane,  // joints {i, j}: the target point in the plane of axes i and j
    AxesCoplanar,   // joints {i, j, l}
    PointOnAxis,    // joints {i, a, a + 1}: where axes a, a + 1 cross (a wrist point), on axis i
    PointInPlane,   // joints {i, j, a, a + 1}: that point in the plane of axes i and j
    DirectionsParallel,  // joints {i, j}: the directions of two joints, one prismatic
  };
  Kind kind = Kind::AxesParallel;
  std::vector<int> joints;  // 1-based joints whose axes (or directions) the fact is about
  double measure = 0;       // how far from exact at the example (dimensionless, <= 1e-8)
  // The joints whose motion changes whether the fact holds (the ones between the axes, or after
  // the axis for the target point): what the ranking compares with a family's depends_on.
  std::vector<int> moved_by;
  bool tool = true;  // the target point is the tool origin
};

// "axes 4 and 6 collinear", "the tool origin on axis 1" ("the target point" for a --link/--com
// target).
std::string describe(const GeometricFact& fact);

// A connected kind of singularity: the set where the rank is `rank` and the condition involves
// exactly the joints `depends_on`.
struct SingularFamily {
  int rank = 0;
  std::vector<int> depends_on;      // 1-based joints whose values decide the singularity
  std::vector<int> independent_of;  // 1-based joints free within their limits
  // depends_on.size() == 1: every value of that joint within its range (sorted, to 1e-9).
  std::vector<double> values;
  // depends_on.size() == 2: sampled curve or isolated points of (q_j, q_k), j < k, sorted.
  std::vector<Eigen::Vector2d> curve;
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::VectorXd> examples;  // up to five, each singular in check_singularity
  Eigen::MatrixXd lost_directions;        // at examples[0], as in SingularityCheck
  // At examples[0], most characteristic first: facts whose moved_by is the family's depends_on,
  // then fewer joints, then the stronger coincidence; facts implied by another are left out.
  std::vector<GeometricFact> geometry;
  int hits = 0;  // search starts that converged onto this family
  // For intersections (rank below the families'): 0-based indices into SearchResult::families
  // of the families that meet there, each valid.
  std::vector<int> meets;
};

struct SearchOptions {
  SingularityOptions singularity;
  int samples = 200;  // seeded starts
  std::uint64_t seed = 1;
  // Threads for the starts and for building the families (0: default_threads(), all cores; 1:
  // the calling thread only). The result does not depend on it.
  int threads = 0;
  // Called with the fraction done (0..1), from the calling thread.
  std::function<void(double)> progress;
};

struct SearchResult {
  int rank_max = 0;
  double tolerance = 0;        // absolute: --tol, or 1e-10 * S (the task analysis' default)
  std::vector<Limits> ranges;  // the range searched per joint (limits, or the assumed range)
  std::vector<bool> assumed;   // range[i] not from the file's limits
  int started = 0;             // starts made: samples, unless the work budget ran out first
  // The work budget (about 3e7 / n Jacobian evaluations per 200 samples) ran out.
  bool budget_exhausted = false;
  int converged = 0;                     // starts that reached the singular set
  std::vector<SingularFamily> families;  // stable order: rank desc, then depends_on
  // Where families meet and the rank drops further (each with its own rank), and lower-rank
  // strata found from those; stable order: rank desc, then depends_on.
  std::vector<SingularFamily> intersections;
};

// Explores the joint space within the ranges from `samples` seeded starts, converges each onto
// the singular set (Gauss-Newton on the vanishing singular values), and groups what it finds.
// Deterministic for a given seed.
SearchResult search_singularities(const Robot& robot, const SearchOptions& opts);

// "q5 = 0", "q2 ∈ {0, π}", "(q2, q3) ∈ {(0, 0), (π, π)}", "condition on q2, q3" (radians, or
// degrees for revolute joints when `degrees`). Families of three or more joints whose first
// geometric fact is moved by exactly their joints are described by it: "the tool origin on
// axis 1 (q2, q3, q4)"; else "condition on q2, q3, q4".
std::string describe(const Robot& robot, const SingularFamily& family, bool degrees);

}  // namespace moro
