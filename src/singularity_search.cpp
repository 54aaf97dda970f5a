// The singularity search: seeded starts projected onto the singular set, each landing point
// classified by the joints its singularity depends on, then grouped into families.
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "moro/parallel.hpp"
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

// Radians are the unit of every step below; a prismatic joint's steps are scaled by its range
// (range width / 2 pi, Evaluator::unit), so that a step means the same fraction of the range for
// both types.
double joint_scale(const Evaluator& ev, int j) {
  return ev.unit(j);
}

// The work the search may do, in Jacobian evaluations weighted by the joint count (the cost of
// one is about proportional to n): deterministic, unlike a time limit. Generous for arms of up
// to ~20 joints (where no search comes near it); for 100 joints it bounds the default search to
// a few seconds.
struct Budget {
  double used = 0;
  double limit = 3e7;
  int n = 1;
  void spend(double jacobians) { used += jacobians * n; }
  bool exhausted() const { return used >= limit; }
};

// Gauss-Newton on the entries of U2^T Jt S V2, as Evaluator::project, in scaled joint units
// (S = diag(joint_scale)): the rank of Jt S is that of Jt, but the singular vectors and the
// trust region of about a radian no longer depend on the unit of the prismatic lengths.
// Returns the iterations taken.
int project_scaled(Evaluator& ev, Eigen::VectorXd& q, int k, const std::vector<bool>& free,
                   Budget& budget, int max_iter = 60) {
  const int mm = ev.m(), nn = ev.n();
  if (k >= std::min(mm, nn)) return 0;
  const double h = 1e-6;
  int nfree = 0;
  for (bool f : free) nfree += f;
  Eigen::VectorXd scale(nn);
  for (int j = 1; j <= nn; ++j) scale(j - 1) = joint_scale(ev, j);
  Eigen::MatrixXd C((mm - k) * (nn - k), nn);
  Eigen::VectorXd c((mm - k) * (nn - k)), qt(nn);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
  auto scaled_J = [&](const Eigen::VectorXd& x) -> Eigen::MatrixXd {
    return ev.task_J(x) * scale.asDiagonal();
  };
  // sigma_{k+1} / S, S the task's scale: unit-free, and unlike sigma_{k+1} / sigma_max it does not
  // stay 1 where k = 0 (a one-row task: sigma_max is the value that must vanish).
  auto relative = [&](const Eigen::VectorXd& x) { return ev.relative_sigma(x, k); };
  double best = relative(q);
  int it = 0;
  for (; it < max_iter && best > 1e-15; ++it) {
    budget.spend(2.0 * nfree + 10);
    const Eigen::MatrixXd Js = scaled_J(q);
    svd.compute(Js, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::MatrixXd U2t = svd.matrixU().rightCols(mm - k).transpose();
    const Eigen::MatrixXd V2 = svd.matrixV().rightCols(nn - k);
    const Eigen::MatrixXd block = U2t * Js * V2;
    c = Eigen::Map<const Eigen::VectorXd>(block.data(), block.size());
    C.setZero();
    for (int j = 0; j < nn; ++j) {
      if (!free[static_cast<size_t>(j)]) continue;
      // d/d(q_j / scale_j), by central differences of step h in scaled units.
      const double hj = h * scale(j);
      qt = q;
      qt(j) += hj;
      const Eigen::MatrixXd Jp = U2t * scaled_J(qt);
      qt(j) -= 2 * hj;
      const Eigen::MatrixXd dblock = (Jp - U2t * scaled_J(qt)) * V2 / (2 * h);
      C.col(j) = Eigen::Map<const Eigen::VectorXd>(dblock.data(), dblock.size());
    }
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(C);
    cod.setThreshold(1e-10);
    Eigen::VectorXd step = -cod.solve(c);
    // A Gauss-Newton step is only trusted within about a radian (the model is trigonometric).
    const double len = step.norm();
    if (!(len > 0) || !std::isfinite(len)) break;
    if (len > 0.5) step *= 0.5 / len;
    step = step.cwiseProduct(scale);
    bool accepted = false;
    for (int ls = 0; ls < 8 && !accepted; ++ls, step *= 0.5) {
      for (int j = 0; j < nn; ++j) qt(j) = ev.normalise(j + 1, q(j) + step(j));
      const double v = relative(qt);
      if (v < best) {
        best = v;
        q = qt;
        accepted = true;
      }
    }
    if (!accepted) break;
  }
  return it;
}

// A generator per purpose and index, so that every decision is reproducible from the seed alone.
std::mt19937_64 stream(std::uint64_t seed, std::uint64_t purpose, std::uint64_t index) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(purpose), static_cast<std::uint32_t>(index),
                    static_cast<std::uint32_t>(index >> 32)};
  return std::mt19937_64(seq);
}

// Joint j is independent at q if moving it alone to any of several seeded values within its
// range keeps the rank at or below rank(q): the singular set is a cylinder along q_j there.
// Four probes per joint up to 12 joints, two beyond (the cost is n probes per landing).
void classify(Evaluator& ev, Landing& p, std::mt19937_64 rng, Budget& budget) {
  p.rank = ev.rank_at(p.q);
  p.depends_on.clear();
  p.independent_of.clear();
  const int probes = ev.n() <= 12 ? 4 : 2;
  budget.spend(1.0 + probes * ev.n());
  for (int j = 1; j <= ev.n(); ++j) {
    const Limits r = ev.range(j);
    bool independent = true;
    Eigen::VectorXd qt = p.q;
    for (int t = 0; t < probes && independent; ++t) {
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
      qt(j - 1) = ev.normalise(j, qt(j - 1) + delta * joint_scale(ev, j));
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
void two_joint_set(Evaluator& ev, SingularFamily& f, const std::vector<Landing>& members,
                   Budget& budget) {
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
      budget.spend(200);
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
      project_scaled(ev, q, k, free, budget);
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

// Every root of joint j (a one-joint family: the other joints are free) that belongs to the
// family, from several bases: an example may sit where another family crosses, and a root of
// ours closer to that family's root than the scan step (e.g. the Puma's elbow q3 = -1.52382 next
// to a shoulder root at -1.49411 when q2 ~ pi/2) is then not seen from there.
std::vector<double> one_joint_values(Evaluator& ev, const SingularFamily& f, std::uint64_t seed,
                                     Budget& budget) {
  const int j = f.depends_on[0], k = f.rank;
  std::vector<Eigen::VectorXd> bases;
  for (size_t e = 0; e < f.examples.size() && e < 2; ++e) bases.push_back(f.examples[e]);
  std::mt19937_64 rng = stream(seed, 4, static_cast<std::uint64_t>(j));
  for (int b = 0; b < 2; ++b) {
    Eigen::VectorXd q = f.examples.front();
    for (int i : f.independent_of) {
      const Limits r = ev.range(i);
      q(i - 1) = r.lo + uniform01(rng) * (r.hi - r.lo);
    }
    bases.push_back(q);
  }
  std::vector<double> found;
  for (const Eigen::VectorXd& base : bases) {
    if (budget.exhausted() && !found.empty()) break;
    budget.spend(400);
    Eigen::VectorXd q = base;
    for (double x : detail::solve_joint(ev, q, j, k)) {
      q(j - 1) = x;
      budget.spend(2.0 * ev.n());
      if (belongs(ev, q, f.depends_on, k)) found.push_back(x);
    }
  }
  // The examples' own values are roots by construction (they were classified on this family).
  for (const Eigen::VectorXd& q : f.examples) found.push_back(detail::snap_value(ev, j, q(j - 1)));
  std::sort(found.begin(), found.end());
  std::vector<double> out;
  for (double x : found)
    if (out.empty() || wrapped_distance(ev, j, x, out.back()) > 1e-7) out.push_back(x);
  if (ev.wraps(j) && out.size() > 1 && wrapped_distance(ev, j, out.front(), out.back()) < 1e-7)
    out.erase(out.begin());
  return out;
}

SingularFamily build_family(Evaluator& ev, const Key& key, const std::vector<Landing>& members,
                            std::uint64_t seed, Budget& budget) {
  SingularFamily f;
  f.rank = key.first;
  f.depends_on = key.second;
  f.independent_of = members.front().independent_of;
  f.hits = static_cast<int>(members.size());
  for (const Landing& p : members)
    if (f.examples.size() < 5 && dependence_is_local(ev, p)) f.examples.push_back(p.q);
  if (f.examples.empty()) f.examples.push_back(members.front().q);
  if (f.depends_on.size() == 1) {
    f.values = one_joint_values(ev, f, seed, budget);
  } else if (f.depends_on.size() == 2 && !budget.exhausted()) {
    two_joint_set(ev, f, members, budget);
  }
  f.lost_directions = detail::lost_directions_at(ev, f.examples.front(), seed);
  f.geometry = detail::geometric_facts(ev, f.examples.front(), seed);
  detail::rank_facts(f.geometry, f.depends_on);
  return f;
}

bool key_order(const Key& a, const Key& b) {
  if (a.first != b.first) return a.first > b.first;
  if (a.second.size() != b.second.size()) return a.second.size() < b.second.size();
  return a.second < b.second;
}

using Groups = std::map<Key, std::vector<Landing>, decltype(&key_order)>;
using Meets = std::map<Key, std::vector<Key>, decltype(&key_order)>;

// Where two families cross, sigma_r vanishes like a product of the distances to them: a landing
// within ~1e-7 of both is singular to round-off and seems to depend on the joints of both. Such a
// landing moves into a family of fewer joints when a projection moving only that family's joints
// lands on it nearby.
void absorb_near_crossings(Evaluator& ev, Groups& groups, Budget& budget) {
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
            near.q(j - 1) = ev.normalise(
                j, near.q(j - 1) + (near.q(j - 1) < 0 ? 0.1 : -0.1) * joint_scale(ev, j));
        const Eigen::VectorXd start = near.q;
        project_scaled(ev, near.q, F.first, free, budget);
        bool moved = false;
        for (int j = 1; j <= ev.n(); ++j)
          moved = moved || std::abs(near.q(j - 1) - start(j - 1)) > 1e-3 * joint_scale(ev, j);
        budget.spend(2.0 * ev.n());
        if (moved || !belongs(ev, near.q, F.second, F.first)) continue;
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

// The families of rank `rank` next to a point p where the rank is lower: small seeded steps
// away from p, each projected back onto the set of rank <= `rank` and classified. Landings that
// reach that rank join their groups; their keys are returned.
std::vector<Key> families_near(Evaluator& ev, const Landing& p, int rank, Groups& groups,
                               std::uint64_t seed, std::uint64_t index, Budget& budget) {
  std::vector<Key> meets;
  const std::vector<bool> all(static_cast<size_t>(ev.n()), true);
  std::mt19937_64 rng = stream(seed, 2, index);
  Eigen::VectorXd unit(ev.n());
  for (int j = 1; j <= ev.n(); ++j) unit(j - 1) = joint_scale(ev, j);
  for (int t = 0; t < 4 && !(budget.exhausted() && t > 0); ++t) {
    Landing near;
    near.q = p.q;
    for (int j = 1; j <= ev.n(); ++j)
      near.q(j - 1) =
          ev.normalise(j, near.q(j - 1) + 0.01 * joint_scale(ev, j) * (2 * uniform01(rng) - 1));
    const double stepped = (near.q - p.q).cwiseQuotient(unit).norm();
    project_scaled(ev, near.q, rank, all, budget);
    if (!on_singular_set(ev, near.q, rank) || ev.rank_at(near.q) != rank) continue;
    // A family through p is found within about the step of it (the projection moves at most as
    // far as p is); one that only passes nearby (q5 = 0 seen from q5 = 0.06) lands farther.
    if ((near.q - p.q).cwiseQuotient(unit).norm() > 2.5 * stepped) continue;
    classify(ev, near, stream(seed, 3, index * 4 + static_cast<std::uint64_t>(t)), budget);
    const Key nk{near.rank, near.depends_on};
    if (std::find(meets.begin(), meets.end(), nk) == meets.end()) meets.push_back(nk);
    groups[nk].push_back(std::move(near));
  }
  return meets;
}

void add_meets(Meets& m, const Key& key, const std::vector<Key>& meets) {
  auto& list = m[key];
  for (const Key& nk : meets)
    if (std::find(list.begin(), list.end(), nk) == list.end()) list.push_back(nk);
}

}  // namespace

SearchResult search_singularities(const Robot& robot, const SearchOptions& opts) {
  const SingularityOptions& so = opts.singularity;
  SearchResult out;
  // The evaluator's task analysis estimates rank_max (and the tolerance) once, as `rank` does.
  Evaluator ev(robot, so, -1);
  out.rank_max = ev.rank_max();
  out.tolerance = ev.analysis().tolerance();
  for (int j = 1; j <= robot.dof(); ++j) {
    out.ranges.push_back(ev.range(j));
    out.assumed.push_back(!robot.joint(j).limits);
  }
  const int k = out.rank_max - 1;  // the rank on the singular set
  if (k < 0) return out;
  const std::vector<bool> all(static_cast<size_t>(robot.dof()), true);
  Budget budget;
  budget.n = std::max(1, robot.dof());
  // 3e7 for the default 200 starts, in proportion to more: the budget bounds the cost of a start
  // (which grows with n), not the number of starts asked for.
  budget.limit = 3e7 * std::max(1.0, opts.samples / 200.0);

  Groups groups(&key_order);
  Groups lower(&key_order);
  Meets lower_meets(&key_order);
  // The starts are independent: run them in parallel chunks, each on its own evaluator and on a
  // budget of its own, then merge them in start order against the shared budget. A start whose
  // spending crosses the limit may have seen the budget run out part-way (families_near checks
  // it), so from there on starts run again in order on the shared budget, as with one thread.
  std::mt19937_64 starts(opts.seed);
  std::vector<Eigen::VectorXd> start_q;
  start_q.reserve(static_cast<size_t>(std::max(opts.samples, 0)));
  for (int s = 0; s < opts.samples; ++s) start_q.push_back(random_configuration(robot, starts));
  struct StartResult {
    bool converged = false;
    Landing p;
    std::vector<Landing> near;  // landings families_near added to the groups, in order
    std::vector<Key> meets;
    double spent = 0;
  };
  auto run_start = [&](Evaluator& e, int s, Budget& b, StartResult& r) {
    const double before = b.used;
    r.p.q = start_q[static_cast<size_t>(s)];
    project_scaled(e, r.p.q, k, all, b);
    r.converged = on_singular_set(e, r.p.q, k);
    if (r.converged) {
      classify(e, r.p, stream(opts.seed, 1, static_cast<std::uint64_t>(s)), b);
      if (r.p.rank != k) {
        Groups near(&key_order);
        r.meets = families_near(e, r.p, k, near, opts.seed, static_cast<std::uint64_t>(s), b);
        // families_near appends in call order; its landings are replayed in that order below.
        for (const Key& nk : r.meets)
          for (Landing& l : near[nk]) r.near.push_back(std::move(l));
      }
    }
    r.spent = b.used - before;
  };
  auto merge_start = [&](StartResult& r) {
    if (!r.converged) return;
    ++out.converged;
    if (r.p.rank == k) {
      groups[{r.p.rank, r.p.depends_on}].push_back(std::move(r.p));
      return;
    }
    for (Landing& l : r.near) groups[{l.rank, l.depends_on}].push_back(std::move(l));
    // The rank drops further here: where families meet, unless no family of rank k is near.
    const Key key{r.p.rank, r.p.depends_on};
    if (r.meets.empty()) {
      groups[key].push_back(std::move(r.p));
    } else {
      lower[key].push_back(std::move(r.p));
      add_meets(lower_meets, key, r.meets);
    }
  };
  const int threads = opts.threads > 0 ? opts.threads : default_threads();
  std::vector<StartResult> results(static_cast<size_t>(std::max(opts.samples, 0)));
  if (threads > 1 && opts.samples > 1) {
    std::vector<Evaluator> evs(static_cast<size_t>(threads), ev);
    parallel_chunks(opts.samples, 4, threads, [&](int worker, long long b, long long e) {
      for (long long s = b; s < e; ++s) {
        Budget own;
        own.n = budget.n;
        own.limit = budget.limit;
        run_start(evs[static_cast<size_t>(worker)], static_cast<int>(s), own,
                  results[static_cast<size_t>(s)]);
      }
    });
  }
  bool in_order = threads <= 1 || opts.samples <= 1;
  for (int s = 0; s < opts.samples; ++s) {
    if (budget.exhausted()) break;
    ++out.started;
    if (opts.progress && s % 8 == 0) opts.progress(static_cast<double>(s) / opts.samples);
    StartResult& r = results[static_cast<size_t>(s)];
    // Spends are whole numbers of Jacobians, so the sums are exact whatever their grouping.
    if (!in_order && budget.used + r.spent >= budget.limit) in_order = true;
    if (in_order) {
      r = StartResult();
      run_start(ev, s, budget, r);
    } else {
      budget.used += r.spent;
    }
    merge_start(r);
  }
  out.budget_exhausted = budget.exhausted();
  absorb_near_crossings(ev, groups, budget);

  // Strata of lower rank: from the examples of each family (and then of each stratum found),
  // project onto the set where the rank is one lower. Random starts almost never land there
  // (e.g. a 7-joint arm's rank-4 set has a higher codimension than its rank-5 families).
  std::vector<Key> order;
  for (const auto& g : groups) order.push_back(g.first);
  {
    std::vector<std::pair<Key, Eigen::VectorXd>> frontier;
    for (const auto& [key, members] : groups)
      for (size_t i = 0; i < members.size() && i < 3; ++i) frontier.emplace_back(key, members[i].q);
    std::uint64_t index = 1u << 20;
    Groups near_groups(&key_order);
    while (!frontier.empty() && !budget.exhausted()) {
      std::vector<std::pair<Key, Eigen::VectorXd>> next;
      for (const auto& [from, q0] : frontier) {
        if (budget.exhausted()) break;
        const int r = from.first - 1;
        if (r < 0) continue;
        Landing p;
        p.q = q0;
        project_scaled(ev, p.q, r, all, budget);
        if (!on_singular_set(ev, p.q, r) || ev.rank_at(p.q) != r) continue;
        // Near a stratum of lower rank sigma vanishes quadratically, so the projection can stop
        // ~1e-8 rad short of it; exact multiples of pi/2 close by are where strata of real arms
        // sit (q2 = q4 = q6 = 0 of the iiwa): take them where the rank stays r.
        for (int j = 1; j <= ev.n(); ++j) {
          if (!ev.robot().is_revolute(j)) continue;
          const double x = p.q(j - 1), snapped = std::round(x / (M_PI / 2)) * (M_PI / 2);
          if (x == snapped || std::abs(x - snapped) > 1e-5) continue;
          Eigen::VectorXd qs = p.q;
          qs(j - 1) = ev.normalise(j, snapped);
          if (ev.rank_at(qs) == r && ev.level(qs, r) <= ev.level(p.q, r)) p.q = qs;
        }
        classify(ev, p, stream(opts.seed, 5, index), budget);
        const Key key{p.rank, p.depends_on};
        // Meets: families of rank k near p (found again, not added to the families).
        std::vector<Key> meets = families_near(ev, p, k, near_groups, opts.seed, index++, budget);
        if (std::find(meets.begin(), meets.end(), from) == meets.end() && from.first == k)
          meets.push_back(from);
        const bool fresh = lower.find(key) == lower.end();
        if (lower[key].size() < 5) lower[key].push_back(p);
        add_meets(lower_meets, key, meets);
        if (fresh) next.emplace_back(key, p.q);
      }
      frontier = std::move(next);
    }
  }

  // The families are built independently too: in parallel, each on a budget that starts where
  // the shared one stands now. Their checks of the budget are those of the in-order run as long
  // as all of them together stay within it (the common case); else they are built again in order.
  std::vector<std::pair<const Key*, const std::vector<Landing>*>> todo;
  for (const auto& [key, members] : groups) todo.emplace_back(&key, &members);
  for (const auto& [key, members] : lower) todo.emplace_back(&key, &members);
  std::vector<SingularFamily> built(todo.size());
  bool built_in_order = threads <= 1 || todo.size() <= 1;
  if (!built_in_order) {
    std::vector<double> spent(todo.size(), 0.0);
    std::vector<Evaluator> evs(static_cast<size_t>(threads), ev);
    parallel_chunks(static_cast<long long>(todo.size()), 1, threads,
                    [&](int worker, long long b, long long e) {
                      for (long long i = b; i < e; ++i) {
                        Budget own = budget;
                        const size_t t = static_cast<size_t>(i);
                        built[t] = build_family(evs[static_cast<size_t>(worker)], *todo[t].first,
                                                *todo[t].second, opts.seed, own);
                        spent[t] = own.used - budget.used;
                      }
                    });
    double total = budget.used;
    for (double x : spent) total += x;
    if (total < budget.limit)
      budget.used = total;
    else
      built_in_order = true;
  }
  if (built_in_order)
    for (size_t t = 0; t < todo.size(); ++t)
      built[t] = build_family(ev, *todo[t].first, *todo[t].second, opts.seed, budget);
  size_t next_built = 0;
  for (size_t g = 0; g < groups.size(); ++g) out.families.push_back(std::move(built[next_built++]));
  for (auto& [key, members] : lower) {
    SingularFamily f = std::move(built[next_built++]);
    // Against the final family list (after absorb_near_crossings): only families that exist.
    for (const Key& nk : lower_meets[key]) {
      const auto it = std::find(order.begin(), order.end(), nk);
      if (it != order.end()) f.meets.push_back(static_cast<int>(it - order.begin()));
    }
    std::sort(f.meets.begin(), f.meets.end());
    f.meets.erase(std::unique(f.meets.begin(), f.meets.end()), f.meets.end());
    out.intersections.push_back(std::move(f));
  }
  if (opts.progress) opts.progress(1.0);
  return out;
}

}  // namespace moro
