// The singularity search: seeded starts projected onto the singular set, each landing point
// classified by the joints its singularity depends on, then grouped into families.
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "moro/singularities.hpp"
#include "singularity_detail.hpp"

namespace moro {
namespace {

using detail::Evaluator;
using detail::uniform01;

// (rank, depends_on): the identity of a family.
using Key = std::pair<int, std::vector<int>>;

struct Landing {
  Eigen::VectorXd q;
  int rank = 0;
  std::vector<int> depends_on, independent_of;
};

// A generator per purpose and index, so that every decision is reproducible from the seed alone.
std::mt19937_64 stream(std::uint64_t seed, std::uint64_t purpose, std::uint64_t index) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(purpose), static_cast<std::uint32_t>(index),
                    static_cast<std::uint32_t>(index >> 32)};
  return std::mt19937_64(seq);
}

// Joint j is independent at q if moving it alone to any of several seeded values within its
// range keeps the rank at or below rank(q): the singular set is a cylinder along q_j there.
void classify(Evaluator& ev, Landing& p, std::mt19937_64 rng) {
  p.rank = ev.rank_at(p.q);
  p.depends_on.clear();
  p.independent_of.clear();
  for (int j = 1; j <= ev.n(); ++j) {
    const Limits r = ev.range(j);
    bool independent = true;
    Eigen::VectorXd qt = p.q;
    for (int t = 0; t < 4 && independent; ++t) {
      qt(j - 1) = r.lo + uniform01(rng) * (r.hi - r.lo);
      independent = ev.level(qt, p.rank) <= 1;
    }
    (independent ? p.independent_of : p.depends_on).push_back(j);
  }
}

// A small change of each dependent joint alone restores the rank (both ways): what makes an
// example a clean witness of its family's dependence.
bool dependence_is_local(Evaluator& ev, const Landing& p) {
  for (int j : p.depends_on)
    for (double delta : {1e-4, -1e-4}) {
      Eigen::VectorXd qt = p.q;
      qt(j - 1) = ev.normalise(j, qt(j - 1) + delta);
      if (qt(j - 1) == p.q(j - 1) || ev.level(qt, p.rank) <= 1) return false;
    }
  return true;
}

bool on_singular_set(Evaluator& ev, const Eigen::VectorXd& q, int k) {
  // A margin of 100 below the tolerance: moving along the family keeps the example singular.
  return ev.level(q, k) <= 1e-2;
}

double wrapped_distance(const Evaluator& ev, int j, double a, double b) {
  double d = std::abs(a - b);
  if (ev.wraps(j)) d = std::min(d, 2 * M_PI - d);
  return d;
}

void sort_unique_points(std::vector<Eigen::Vector2d>& pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a(0) != b(0) ? a(0) < b(0) : a(1) < b(1);
  });
  pts.erase(std::unique(pts.begin(), pts.end(),
                        [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
                          return (a - b).cwiseAbs().maxCoeff() < 1e-7;
                        }),
            pts.end());
}

// Whether the singularity at q is lost when joint a alone moves elsewhere in its range (else q
// belongs to a family that does not involve q_a, e.g. a one-joint family crossing the curve).
bool depends_on_joint(Evaluator& ev, Eigen::VectorXd q, int a, int k) {
  const Limits r = ev.range(a);
  for (double u : {0.31830988618379, 0.70710678118655}) {
    q(a - 1) = r.lo + u * (r.hi - r.lo);
    if (ev.level(q, k) > 1) return true;
  }
  return false;
}

// Whether q is a point of the family (rank <= k, depending on exactly the joints D): singular,
// still singular when any other joint moves alone, no longer when a joint of D moves alone.
bool belongs(Evaluator& ev, const Eigen::VectorXd& q, const std::vector<int>& D, int k) {
  if (ev.level(q, k) > 1) return false;
  for (int i = 1; i <= ev.n(); ++i) {
    const bool in_D = std::find(D.begin(), D.end(), i) != D.end();
    if (depends_on_joint(ev, q, i, k) != in_D) return false;
  }
  return true;
}

// The (q_j, q_l) curve of a two-joint family, by a grid over each joint solving for the other;
// or, when no grid value has a solution, the isolated points the projections reach.
void two_joint_set(Evaluator& ev, SingularFamily& f, const std::vector<Landing>& members) {
  const int j = f.depends_on[0], l = f.depends_on[1], k = f.rank;
  const Eigen::VectorXd& q0 = f.examples.front();
  const int G = 24;
  std::vector<Eigen::Vector2d> curve;
  int grid_hits = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const int a = pass == 0 ? j : l, b = pass == 0 ? l : j;
    const Limits r = ev.range(a);
    for (int i = 0; i < G; ++i) {
      Eigen::VectorXd q = q0;
      q(a - 1) = r.lo + (i + 0.5) * (r.hi - r.lo) / G;
      bool hit = false;
      for (double x : detail::solve_joint(ev, q, b, k, 128)) {
        q(b - 1) = x;
        if (belongs(ev, q, f.depends_on, k)) {
          hit = true;
          curve.push_back(pass == 0 ? Eigen::Vector2d(q(a - 1), x) : Eigen::Vector2d(x, q(a - 1)));
        }
      }
      grid_hits += hit;
    }
  }
  if (grid_hits >= 2) {
    sort_unique_points(curve);
    f.curve = std::move(curve);
    return;
  }
  // Isolated points: the landings, plus projections from a grid over the two joints alone.
  std::vector<Eigen::VectorXd> candidates;
  for (const Landing& p : members) candidates.push_back(p.q);
  std::vector<bool> free(static_cast<size_t>(ev.n()), false);
  free[static_cast<size_t>(j - 1)] = free[static_cast<size_t>(l - 1)] = true;
  const int S = 6;
  for (int a = 0; a < S; ++a)
    for (int b = 0; b < S; ++b) {
      Eigen::VectorXd q = q0;
      q(j - 1) = ev.range(j).lo + (a + 0.5) * (ev.range(j).hi - ev.range(j).lo) / S;
      q(l - 1) = ev.range(l).lo + (b + 0.5) * (ev.range(l).hi - ev.range(l).lo) / S;
      ev.project(q, k, free);
      if (on_singular_set(ev, q, k)) candidates.push_back(q);
    }
  std::vector<Eigen::Vector2d> pts;
  for (const Eigen::VectorXd& q : candidates) {
    const Eigen::Vector2d p(detail::snap_value(ev, j, q(j - 1)),
                            detail::snap_value(ev, l, q(l - 1)));
    bool seen = false;
    for (const Eigen::Vector2d& s : pts)
      seen = seen || (wrapped_distance(ev, j, s(0), p(0)) < 1e-6 &&
                      wrapped_distance(ev, l, s(1), p(1)) < 1e-6);
    Eigen::VectorXd qt = q0;
    qt(j - 1) = p(0);
    qt(l - 1) = p(1);
    if (!seen && belongs(ev, qt, f.depends_on, k)) pts.push_back(p);
  }
  sort_unique_points(pts);
  f.points = std::move(pts);
}

SingularFamily build_family(Evaluator& ev, const Key& key, const std::vector<Landing>& members,
                            std::uint64_t seed) {
  SingularFamily f;
  f.rank = key.first;
  f.depends_on = key.second;
  f.independent_of = members.front().independent_of;
  f.hits = static_cast<int>(members.size());
  for (const Landing& p : members)
    if (f.examples.size() < 5 && dependence_is_local(ev, p)) f.examples.push_back(p.q);
  if (f.examples.empty()) f.examples.push_back(members.front().q);
  if (f.depends_on.size() == 1) {
    // Roots of other families at this example's values of the other joints are not ours.
    Eigen::VectorXd q = f.examples.front();
    const int j = f.depends_on[0];
    for (double x : detail::solve_joint(ev, q, j, f.rank)) {
      q(j - 1) = x;
      if (belongs(ev, q, f.depends_on, f.rank)) f.values.push_back(x);
    }
  } else if (f.depends_on.size() == 2) {
    two_joint_set(ev, f, members);
  }
  f.lost_directions = detail::lost_directions_at(ev, f.examples.front(), seed);
  f.geometry = detail::geometric_facts(ev, f.examples.front(), seed);
  return f;
}

bool key_order(const Key& a, const Key& b) {
  if (a.first != b.first) return a.first > b.first;
  if (a.second.size() != b.second.size()) return a.second.size() < b.second.size();
  return a.second < b.second;
}

using Groups = std::map<Key, std::vector<Landing>, decltype(&key_order)>;

// Where two families cross, sigma_r vanishes like a product of the distances to them: a landing
// within ~1e-7 of both is singular to round-off and seems to depend on the joints of both. Such a
// landing moves into a family of fewer joints when a projection moving only that family's joints
// lands on it nearby.
void absorb_near_crossings(Evaluator& ev, Groups& groups) {
  std::vector<Key> keys;
  for (const auto& g : groups) keys.push_back(g.first);
  for (const Key& G : keys) {
    if (G.second.size() < 2) continue;
    std::vector<Landing> keep;
    for (Landing& p : groups[G]) {
      bool absorbed = false;
      for (const Key& F : keys) {
        if (absorbed || F.first != G.first || F.second.size() >= G.second.size() ||
            !std::includes(G.second.begin(), G.second.end(), F.second.begin(), F.second.end()) ||
            groups[F].empty())
          continue;
        std::vector<bool> free(static_cast<size_t>(ev.n()), false);
        for (int j : F.second) free[static_cast<size_t>(j - 1)] = true;
        // Step away from the crossing along the joints F does not involve, then let F's joints
        // settle: a landing near F lands on F close to where it was.
        Landing near = p;
        for (int j : G.second)
          if (!free[static_cast<size_t>(j - 1)])
            near.q(j - 1) = ev.normalise(j, near.q(j - 1) + (near.q(j - 1) < 0 ? 0.1 : -0.1));
        const Eigen::VectorXd start = near.q;
        ev.project(near.q, F.first, free);
        if ((near.q - start).cwiseAbs().maxCoeff() > 1e-3 ||
            !belongs(ev, near.q, F.second, F.first))
          continue;
        near.rank = F.first;
        near.depends_on = F.second;
        near.independent_of = groups[F].front().independent_of;
        groups[F].push_back(std::move(near));
        absorbed = true;
      }
      if (!absorbed) keep.push_back(std::move(p));
    }
    groups[G] = std::move(keep);
  }
  for (auto it = groups.begin(); it != groups.end();)
    it = it->second.empty() ? groups.erase(it) : std::next(it);
}

}  // namespace

SearchResult search_singularities(const Robot& robot, const SearchOptions& opts) {
  const SingularityOptions& so = opts.singularity;
  SearchResult out;
  out.rank_max = estimate_rank_max(robot, so.task, so.target).rank_max;
  Evaluator ev(robot, so, out.rank_max);
  for (int j = 1; j <= robot.dof(); ++j) {
    out.ranges.push_back(ev.range(j));
    out.assumed.push_back(!robot.joint(j).limits);
  }
  const int k = out.rank_max - 1;  // the rank on the singular set
  if (k < 0) return out;
  const std::vector<bool> all(static_cast<size_t>(robot.dof()), true);

  Groups groups(&key_order);
  Groups lower(&key_order);
  std::map<Key, std::vector<Key>, decltype(&key_order)> lower_meets(&key_order);
  std::mt19937_64 starts(opts.seed);
  for (int s = 0; s < opts.samples; ++s) {
    if (opts.progress && s % 8 == 0) opts.progress(static_cast<double>(s) / opts.samples);
    Landing p;
    p.q = random_configuration(robot, starts);
    ev.project(p.q, k, all);
    if (!on_singular_set(ev, p.q, k)) continue;
    ++out.converged;
    classify(ev, p, stream(opts.seed, 1, static_cast<std::uint64_t>(s)));
    if (p.rank == k) {
      groups[{p.rank, p.depends_on}].push_back(std::move(p));
      continue;
    }
    // The rank drops further here: where families meet, unless no family of rank k is near.
    std::vector<Key> meets;
    std::mt19937_64 rng = stream(opts.seed, 2, static_cast<std::uint64_t>(s));
    for (int t = 0; t < 4; ++t) {
      Landing near;
      near.q = p.q;
      for (int j = 1; j <= robot.dof(); ++j)
        near.q(j - 1) = ev.normalise(j, near.q(j - 1) + 0.05 * (2 * uniform01(rng) - 1));
      ev.project(near.q, k, all);
      if (!on_singular_set(ev, near.q, k) || ev.rank_at(near.q) != k) continue;
      classify(ev, near, stream(opts.seed, 3, static_cast<std::uint64_t>(s * 4 + t)));
      const Key nk{near.rank, near.depends_on};
      if (std::find(meets.begin(), meets.end(), nk) == meets.end()) meets.push_back(nk);
      groups[nk].push_back(std::move(near));
    }
    const Key key{p.rank, p.depends_on};
    if (meets.empty()) {
      groups[key].push_back(std::move(p));
    } else {
      lower[key].push_back(std::move(p));
      auto& m = lower_meets[key];
      for (const Key& nk : meets)
        if (std::find(m.begin(), m.end(), nk) == m.end()) m.push_back(nk);
    }
  }
  absorb_near_crossings(ev, groups);
  std::vector<Key> order;
  for (auto& [key, members] : groups) {
    out.families.push_back(build_family(ev, key, members, opts.seed));
    order.push_back(key);
  }
  for (auto& [key, members] : lower) {
    SingularFamily f = build_family(ev, key, members, opts.seed);
    for (const Key& nk : lower_meets[key])
      f.meets.push_back(
          static_cast<int>(std::find(order.begin(), order.end(), nk) - order.begin()));
    std::sort(f.meets.begin(), f.meets.end());
    out.intersections.push_back(std::move(f));
  }
  if (opts.progress) opts.progress(1.0);
  return out;
}

}  // namespace moro
