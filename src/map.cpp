#include "moro/map.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "moro/parallel.hpp"

namespace moro {

MapMeasure parse_map_measure(const std::string& text) {
  if (text == "manipulability") return MapMeasure::Manipulability;
  if (text == "sigma-min") return MapMeasure::SigmaMin;
  if (text == "inverse-condition") return MapMeasure::InverseCondition;
  if (text == "condition") return MapMeasure::Condition;
  if (text == "rank") return MapMeasure::Rank;
  throw std::invalid_argument(
      "expected manipulability, sigma-min, inverse-condition, condition or rank, got '" +
      text.substr(0, 40) + "'");
}

const char* map_measure_name(MapMeasure m) {
  switch (m) {
    case MapMeasure::Manipulability:
      return "manipulability";
    case MapMeasure::SigmaMin:
      return "sigma-min";
    case MapMeasure::InverseCondition:
      return "inverse-condition";
    case MapMeasure::Condition:
      return "condition";
    case MapMeasure::Rank:
      return "rank";
  }
  return "";
}

double map_measure_value(const TaskAnalysis& a, MapMeasure m) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  switch (m) {
    case MapMeasure::Manipulability:
      return a.manipulability();
    case MapMeasure::SigmaMin: {
      const auto s = a.sigma_min();
      return s ? *s : nan;
    }
    case MapMeasure::InverseCondition:
      return a.inverse_condition();
    case MapMeasure::Condition: {
      const auto c = a.condition();
      return c ? *c : nan;
    }
    case MapMeasure::Rank:
      return a.rank();
  }
  return nan;
}

bool map_measure_identically_zero(const TaskAnalysis& a, MapMeasure m) {
  const int r = a.rank_max(), rows = a.m(), n = a.n();
  switch (m) {
    case MapMeasure::Manipulability:
      return rows > n || r < rows;
    case MapMeasure::InverseCondition:
    case MapMeasure::Condition:
      return r < std::min(rows, n);
    default:
      return false;
  }
}

double MapAxis::given(int k) const {
  if (k <= 0) return lo;
  if (k >= points - 1) return hi;
  const double t = static_cast<double>(k) / static_cast<double>(points - 1);
  return lo * (1 - t) + hi * t;
}

namespace {

// The signed indicator: det of rows R, columns C of the decision matrix (an r x r minor, r =
// rank_max). Every r x r minor vanishes where the rank drops below r, so its zero level contains
// the singular set; its other zeros are filtered out by the singularity check of each crossing.
struct Minor {
  std::vector<int> rows, cols;
};

// det by LU with partial pivoting (the sign matters: an SVD would lose it).
double minor_det(const Eigen::MatrixXd& D, const Minor& mi) {
  const int r = static_cast<int>(mi.rows.size());
  double a[64];
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < r; ++j) a[i * r + j] = D(mi.rows[i], mi.cols[j]);
  double det = 1;
  for (int k = 0; k < r; ++k) {
    int p = k;
    for (int i = k + 1; i < r; ++i)
      if (std::abs(a[i * r + k]) > std::abs(a[p * r + k])) p = i;
    if (a[p * r + k] == 0) return 0;
    if (p != k) {
      for (int j = 0; j < r; ++j) std::swap(a[k * r + j], a[p * r + j]);
      det = -det;
    }
    det *= a[k * r + k];
    for (int i = k + 1; i < r; ++i) {
      const double f = a[i * r + k] / a[k * r + k];
      for (int j = k + 1; j < r; ++j) a[i * r + j] -= f * a[k * r + j];
    }
  }
  return det;
}

void combinations(int n, int r, std::vector<std::vector<int>>& out) {
  std::vector<int> c(static_cast<size_t>(r));
  for (int i = 0; i < r; ++i) c[static_cast<size_t>(i)] = i;
  while (true) {
    out.push_back(c);
    int i = r - 1;
    while (i >= 0 && c[static_cast<size_t>(i)] == n - r + i) --i;
    if (i < 0) return;
    ++c[static_cast<size_t>(i)];
    for (int j = i + 1; j < r; ++j) c[static_cast<size_t>(j)] = c[static_cast<size_t>(j - 1)] + 1;
  }
}

double binomial(int n, int k) {
  double b = 1;
  for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
  return b;
}

struct Evaluator {
  TaskAnalysis a;
  const MapSpec& spec;
  const Minor& minor;
  Eigen::VectorXd q;

  void at(double x, double y) {
    q(spec.x.joint) = x;
    q(spec.y.joint) = y;
    a.compute(q, TaskAnalysis::Needs::Values);
  }
  double indicator(double x, double y) {
    at(x, y);
    return minor_det(a.decision_matrix(), minor);
  }
  // The crossing check (kMapSingularRelative).
  bool singular_at(double x, double y) {
    at(x, y);
    const Eigen::VectorXd& dv = a.decision_values();
    const int r = a.rank_max();
    if (r <= 0 || dv.size() < r) return false;
    const double s = dv(r - 1);
    return s <= a.tolerance() || s <= kMapSingularRelative * dv(0);
  }
};

// The point of the edge p0 -> p1 where the indicator changes sign (values f0 at p0 and f1 at p1
// of different sign, 0 counting as positive), to 1e-12 of the edge: Illinois steps with a
// bisection every fourth step, so the bracket shrinks on both sides.
Eigen::Vector2d crossing(Evaluator& e, const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                         double f0, double f1) {
  if (f0 == 0) return p0;
  if (f1 == 0) return p1;
  double a = 0, b = 1, fa = f0, fb = f1;
  int side = 0;
  for (int it = 0; it < 200 && b - a > 1e-12; ++it) {
    double c = (it % 4 == 3) ? 0.5 * (a + b) : (a * fb - b * fa) / (fb - fa);
    if (!(c > a && c < b)) c = 0.5 * (a + b);
    const Eigen::Vector2d p = p0 + c * (p1 - p0);
    const double fc = e.indicator(p.x(), p.y());
    if (fc == 0) return p;
    if ((fc >= 0) == (fb >= 0)) {
      b = c;
      fb = fc;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = c;
      fa = fc;
      if (side == 1) fb *= 0.5;
      side = 1;
    }
  }
  return p0 + 0.5 * (a + b) * (p1 - p0);
}

struct Crossing {
  bool present = false;
  bool singular = false;
  Eigen::Vector2d p;
};

// The minor with the largest median |det| over 7 x 7 configurations inside the whole map (the
// same for every shard), and whether all of them are singular.
Minor choose_minor(const TaskAnalysis& prototype, const MapSpec& spec, bool& everywhere) {
  TaskAnalysis a = prototype;
  Eigen::VectorXd q = spec.q;
  const int r = a.rank_max(), m = a.m(), n = a.n();
  std::vector<Eigen::MatrixXd> D;
  everywhere = true;
  constexpr int k = 7;
  double best_volume = -1;
  Eigen::MatrixXd widest;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      q(spec.x.joint) = spec.x.at((j + 0.5) / k);
      q(spec.y.joint) = spec.y.at((i + 0.5) / k);
      a.compute(q, TaskAnalysis::Needs::Values);
      if (!a.singular()) everywhere = false;
      D.push_back(a.decision_matrix());
      const Eigen::VectorXd& dv = a.decision_values();
      const double volume = r > 0 ? dv.head(r).prod() : 0;
      if (volume > best_volume) best_volume = volume, widest = D.back();
    }
  Minor best;
  if (r <= 0) return best;
  if (binomial(m, r) * binomial(n, r) > 4000) {
    // Too many minors to try: the pivots of a full-pivot LU where the arm is least singular.
    Eigen::FullPivLU<Eigen::MatrixXd> lu(widest);
    for (int i = 0; i < r; ++i) {
      best.rows.push_back(lu.permutationP().indices()(i));
      best.cols.push_back(lu.permutationQ().indices()(i));
    }
    std::sort(best.rows.begin(), best.rows.end());
    std::sort(best.cols.begin(), best.cols.end());
    return best;
  }
  std::vector<std::vector<int>> rows, cols;
  combinations(m, r, rows);
  combinations(n, r, cols);
  double best_median = -1;
  std::vector<double> dets(D.size());
  for (const auto& R : rows)
    for (const auto& C : cols) {
      const Minor mi{R, C};
      for (size_t s = 0; s < D.size(); ++s) dets[s] = std::abs(minor_det(D[s], mi));
      std::nth_element(dets.begin(), dets.begin() + dets.size() / 2, dets.end());
      const double median = dets[dets.size() / 2];
      if (median > best_median) best_median = median, best = mi;
    }
  return best;
}

}  // namespace

MapRows compute_map(const TaskAnalysis& prototype, const MapSpec& spec, int row_begin, int row_end,
                    int threads, const std::function<void(double)>& progress) {
  const int n = prototype.n();
  if (spec.x.joint == spec.y.joint)
    throw std::invalid_argument("compute_map: expected two different joints, got the same twice");
  for (const MapAxis* ax : {&spec.x, &spec.y}) {
    if (ax->joint < 0 || ax->joint >= n)
      throw std::invalid_argument("compute_map: expected joints 0.." + std::to_string(n - 1) +
                                  ", got " + std::to_string(ax->joint));
    if (ax->points < 2)
      throw std::invalid_argument("compute_map: expected >= 2 points per axis, got " +
                                  std::to_string(ax->points));
  }
  if (spec.q.size() != n)
    throw std::invalid_argument("compute_map: expected q of " + std::to_string(n) +
                                " values, got " + std::to_string(spec.q.size()));
  if (row_begin < 0 || row_end > spec.y.points || row_begin > row_end)
    throw std::invalid_argument("compute_map: rows out of range");

  MapRows out;
  out.row_begin = row_begin;
  out.row_end = row_end;
  const int cols = spec.x.points;
  const int r = prototype.rank_max();
  bool everywhere = false;
  const Minor minor = choose_minor(prototype, spec, everywhere);
  out.singular_everywhere = everywhere && r > 0;
  const bool contour = r > 0 && !out.singular_everywhere;

  // Grid points of rows [row_begin, last): the cells of the last output row need the next row.
  const int last = std::min(row_end + (contour ? 1 : 0), spec.y.points);
  const int point_rows = last - row_begin;
  // The values go straight into the result (the extra row is cut off after the contouring);
  // per cell, 8 bytes of value and 8 of indicator.
  std::vector<double>& value = out.values;
  value.assign(static_cast<size_t>(point_rows) * cols, 0.0);
  std::vector<double> ind(contour ? value.size() : 0);
  std::vector<long long> singular_in_row(static_cast<size_t>(point_rows));
  const int cell_rows = contour ? std::max(0, std::min(row_end, spec.y.points - 1) - row_begin) : 0;
  const double total = point_rows + cell_rows;
  std::atomic<long long> done{0};
  auto report = [&](int worker) {
    if (progress && worker == 0 && total > 0) progress(static_cast<double>(done.load()) / total);
  };

  threads = std::max(1, threads);
  std::vector<Evaluator> ev;
  ev.reserve(static_cast<size_t>(threads));
  for (int t = 0; t < threads; ++t) ev.push_back({prototype, spec, minor, spec.q});

  parallel_chunks(point_rows, 1, threads, [&](int w, long long b, long long e) {
    Evaluator& E = ev[static_cast<size_t>(w)];
    for (long long ii = b; ii < e; ++ii) {
      const double y = spec.y.value(row_begin + static_cast<int>(ii));
      for (int j = 0; j < cols; ++j) {
        const size_t c = static_cast<size_t>(ii) * cols + j;
        E.at(spec.x.value(j), y);
        value[c] = map_measure_value(E.a, spec.measure);
        singular_in_row[static_cast<size_t>(ii)] += E.a.singular();
        if (contour) ind[c] = minor_det(E.a.decision_matrix(), minor);
      }
    }
    done += e - b;
    report(w);
  });
  for (int ii = 0; ii < row_end - row_begin; ++ii)
    out.singular_points += singular_in_row[static_cast<size_t>(ii)];

  // Marching squares, cell row by cell row, each into its own slot.
  std::vector<std::vector<MapSegment>> segs(static_cast<size_t>(cell_rows));
  parallel_chunks(cell_rows, 1, threads, [&](int w, long long b, long long e) {
    Evaluator& E = ev[static_cast<size_t>(w)];
    for (long long ii = b; ii < e; ++ii) {
      const int i = row_begin + static_cast<int>(ii);
      auto f = [&](int di, int j) { return ind[static_cast<size_t>(ii + di) * cols + j]; };
      auto point = [&](int di, int j) {
        return Eigen::Vector2d(spec.x.value(j), spec.y.value(i + di));
      };
      auto edge = [&](int di0, int j0, int di1, int j1) {
        Crossing c;
        const double f0 = f(di0, j0), f1 = f(di1, j1);
        if ((f0 >= 0) == (f1 >= 0)) return c;
        c.present = true;
        c.p = crossing(E, point(di0, j0), point(di1, j1), f0, f1);
        c.singular = E.singular_at(c.p.x(), c.p.y());
        return c;
      };
      // bottom[j]: (i, j)-(i, j+1); top[j]: (i+1, j)-(i+1, j+1); side[j]: (i, j)-(i+1, j).
      std::vector<Crossing> bottom(static_cast<size_t>(cols)), top(bottom.size()),
          side(bottom.size());
      for (int j = 0; j < cols; ++j) {
        if (j + 1 < cols) {
          bottom[static_cast<size_t>(j)] = edge(0, j, 0, j + 1);
          top[static_cast<size_t>(j)] = edge(1, j, 1, j + 1);
        }
        side[static_cast<size_t>(j)] = edge(0, j, 1, j);
      }
      std::vector<MapSegment>& out_row = segs[static_cast<size_t>(ii)];
      // A segment of zero length (both crossings at one grid point) draws nothing.
      auto add = [&](const Crossing& a, const Crossing& b) {
        if (a.singular && b.singular && a.p != b.p)
          out_row.push_back({a.p.x(), a.p.y(), b.p.x(), b.p.y()});
      };
      for (int j = 0; j + 1 < cols; ++j) {
        const size_t J = static_cast<size_t>(j);
        // Edges counter-clockwise from the bottom: bottom, right, top, left.
        const Crossing* e4[4] = {&bottom[J], &side[J + 1], &top[J], &side[J]};
        int present = 0;
        for (const Crossing* c : e4) present += c->present;
        if (present == 2) {
          const Crossing* pair[2];
          int k = 0;
          for (const Crossing* c : e4)
            if (c->present) pair[k++] = c;
          add(*pair[0], *pair[1]);
        } else if (present == 4) {
          // A saddle: the sign of the mean of the corners decides which corners connect. If the
          // centre has the sign of corner (i, j), the segments cut off the other two corners.
          const double centre = 0.25 * (f(0, j) + f(0, j + 1) + f(1, j) + f(1, j + 1));
          if ((centre >= 0) == (f(0, j) >= 0)) {
            add(bottom[J], side[J + 1]);  // around corner (i, j+1)
            add(top[J], side[J]);         // around corner (i+1, j)
          } else {
            add(side[J], bottom[J]);   // around corner (i, j)
            add(side[J + 1], top[J]);  // around corner (i+1, j+1)
          }
        }
      }
    }
    done += e - b;
    report(w);
  });
  for (auto& s : segs) out.singular.insert(out.singular.end(), s.begin(), s.end());
  value.resize(static_cast<size_t>(row_end - row_begin) * cols);
  if (progress) progress(1.0);
  return out;
}

}  // namespace moro
