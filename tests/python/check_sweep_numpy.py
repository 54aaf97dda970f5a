"""Independent oracle of `moro-cli sweep` (tests/e2e/test_sweep_cli.cpp runs it).

Regenerates the samples (or the --grid) from the formulas in docs/cli.md (SplitMix64), computes
the geometric Jacobian of the robot's classic DH table in world axes at the tool origin (joint i
about z_{i-1}) with numpy, keeps the task's rows, takes its singular values with np.linalg.svd,
and compares them with the summaries moro-cli printed: exact quantiles (numpy's 'linear'
method), the sketch's quantiles (within half a percent in rank), singular fraction,
condition_above, rank_max and the extremes. Infinite values (printed as null) are compared as
infinities. The rank threshold is the --tol the test gave moro-cli, not one read from its output.

usage: check_sweep_numpy.py ROBOT.yaml EXACT.json SKETCH.json TOL
Prints one line per problem and exits 1 if there is any.
"""
import json
import sys

import numpy as np
import yaml

GAMMA = np.uint64(0x9E3779B97F4A7C15)


def splitmix64_at(seed, positions):
    with np.errstate(over="ignore"):
        z = np.uint64(seed) + (positions + np.uint64(1)) * GAMMA
        z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
        z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
        return z ^ (z >> np.uint64(31))


def angle(v, unit):
    """A DH angle: a number in the file's unit, or an expression such as pi/2 (rad)."""
    if isinstance(v, str):
        return float(eval(v, {"__builtins__": {}}, {"pi": np.pi}))
    return v * unit


ROWS = {"vx": 0, "vy": 1, "vz": 2, "wx": 3, "wy": 4, "wz": 5}
TASKS = {"full": ["vx", "vy", "vz", "wx", "wy", "wz"], "position": ["vx", "vy", "vz"],
         "orientation": ["wx", "wy", "wz"]}


def read_robot(path):
    doc = yaml.safe_load(open(path))
    assert "base" not in doc and "tool" not in doc, "this oracle handles robots without base/tool"
    unit = np.pi / 180 if str(doc.get("angle_unit", "rad")).startswith("deg") else 1.0
    rows = []
    for j in doc["joints"]:
        assert j.get("type", "revolute") in ("revolute", "r"), "revolute joints only"
        lim = j.get("limits")
        lo, hi = (angle(lim[0], unit), angle(lim[1], unit)) if lim else (-np.pi, np.pi)
        rows.append((j.get("a", 0.0), angle(j.get("alpha", 0.0), unit), j.get("d", 0.0),
                     angle(j.get("theta", 0.0), unit), lo, hi))
    return np.array(rows, dtype=float)


def samples(dh, seed, count):
    n = len(dh)
    pos = np.arange(count * n, dtype=np.uint64)
    u = (splitmix64_at(seed, pos) >> np.uint64(11)).astype(np.float64) * 2.0**-53
    u = u.reshape(count, n)
    return dh[:, 4] + (dh[:, 5] - dh[:, 4]) * u


def grid(dh, k):
    """The K^n grid points, joint 1 fastest, the last point hi itself."""
    n = len(dh)
    i = np.arange(k**n)
    q = np.zeros((k**n, n))
    for j in range(n):
        d = (i // k**j) % k
        lo, hi = dh[j, 4], dh[j, 5]
        q[:, j] = np.where(d == k - 1, hi, lo + (hi - lo) * d / (k - 1))
    return q


def linear_quantile(v, p):
    """numpy's 'linear' quantile of sorted v, with infinities: inf if either neighbour is."""
    h = (len(v) - 1) * p
    j = int(np.floor(h))
    t = h - j
    if j + 1 >= len(v) or t == 0:
        return float(v[j])
    if np.isinf(v[j]) or np.isinf(v[j + 1]):
        return np.inf
    return float(np.quantile(v, p))


def value(x):
    return np.inf if x is None else x


def jacobians(dh, q):
    """6 x n geometric Jacobians (world axes, tool origin) of configurations q (N x n)."""
    N, n = q.shape
    T = np.broadcast_to(np.eye(4), (N, 4, 4)).copy()
    z = np.zeros((N, n, 3))
    p = np.zeros((N, n, 3))
    for i in range(n):
        a, alpha, d, theta = dh[i, :4]
        z[:, i] = T[:, :3, 2]
        p[:, i] = T[:, :3, 3]
        th = q[:, i] + theta
        ct, st, ca, sa = np.cos(th), np.sin(th), np.cos(alpha), np.sin(alpha)
        A = np.zeros((N, 4, 4))
        A[:, 0, 0], A[:, 0, 1], A[:, 0, 2], A[:, 0, 3] = ct, -st * ca, st * sa, a * ct
        A[:, 1, 0], A[:, 1, 1], A[:, 1, 2], A[:, 1, 3] = st, ct * ca, -ct * sa, a * st
        A[:, 2, 1], A[:, 2, 2], A[:, 2, 3] = sa, ca, d
        A[:, 3, 3] = 1
        T = T @ A
    pe = T[:, :3, 3]
    J = np.zeros((N, 6, n))
    J[:, :3, :] = np.cross(z, pe[:, None, :] - p).transpose(0, 2, 1)
    J[:, 3:, :] = z.transpose(0, 2, 1)
    return J


def measures(s, tol, rank_max):
    """rank, sigma_min, inverse_condition, condition, manipulability from singular values."""
    s = np.atleast_2d(s)
    k = s.shape[1]
    rank = (s > tol).sum(axis=1).astype(float)
    full = rank == k
    with np.errstate(divide="ignore"):
        cond = np.where(full, s[:, 0] / s[:, -1], np.inf)
    inv = np.where(full, s[:, -1] / s[:, 0], 0.0)
    manip = np.where(full, np.prod(s, axis=1), 0.0)
    return {"rank": rank, "sigma_min": s[:, rank_max - 1], "inverse_condition": inv,
            "condition": cond, "manipulability": manip}


def main():
    robot, exact_path, sketch_path, tol = sys.argv[1:5]
    tol = float(tol)
    dh = read_robot(robot)
    problems = []
    ex = json.load(open(exact_path))
    sk = json.load(open(sketch_path))
    assert ex["target"] == "tool" and ex["frame"] == "world"
    rows = [ROWS[t] for r in ex["task"] for t in TASKS.get(r, [r])]
    count, seed = ex["count"], ex["seed"]
    q = grid(dh, ex["grid"]) if "grid" in ex else samples(dh, seed, count)
    s = np.linalg.svd(jacobians(dh, q)[:, rows, :], compute_uv=False)
    rank_max = int((s > tol).sum(axis=1).max())
    m = measures(s, tol, rank_max)
    singular = float(np.mean(m["rank"] < rank_max))
    for doc, name in ((ex, "exact"), (sk, "sketch")):
        if doc["count"] != len(q):
            problems.append(f"{name}: count {doc['count']}, expected {len(q)}")
        if doc["rank_max"] != rank_max or doc["tolerance"] != tol:
            problems.append(f"{name}: rank_max {doc['rank_max']} tolerance {doc['tolerance']} "
                            f"vs {rank_max} {tol}")
        if doc["singular_fraction"] != singular:
            problems.append(f"{name}: singular_fraction {doc['singular_fraction']} vs {singular}")
        for t, f in doc["condition_above"].items():
            want = float(np.mean(m["condition"] > float(t)))
            if f != want:
                problems.append(f"{name}: condition_above {t}: {f} vs numpy {want}")
        for meas, levels in doc["quantiles"].items():
            v = np.sort(m[meas])
            for level, got in levels.items():
                p, got = float(level), value(got)
                want = linear_quantile(v, p)
                if name == "exact":
                    if not np.isclose(got, want, rtol=1e-9, atol=1e-12):
                        problems.append(f"exact {meas} q{level}: {got} vs numpy {want}")
                else:
                    # Values at or below the threshold are round-off (at singular points): equal.
                    band = (0, tol) if got <= tol else (got * (1 - 1e-3), got * (1 + 1e-3))
                    lo = np.searchsorted(v, band[0], side="left") / len(v)
                    hi = np.searchsorted(v, band[1], side="right") / len(v)
                    if lo > p + 0.005 or hi < p - 0.005:
                        problems.append(f"sketch {meas} q{level}: {got} has rank {lo}..{hi}")
                    if not v[0] <= got <= v[-1]:
                        problems.append(f"sketch {meas} q{level}: {got} outside [{v[0]}, {v[-1]}]")
        for which, fn in (("min", np.min), ("max", np.max)):
            for meas, e in doc[which].items():
                want, got = float(fn(m[meas])), value(e["value"])
                if not np.isclose(got, want, rtol=1e-9, atol=1e-12):
                    problems.append(f"{name} {which} {meas}: {got} vs numpy {want}")
                qe = np.array([e["q"]])  # the value at the q it reports
                se = np.linalg.svd(jacobians(dh, qe)[:, rows, :], compute_uv=False)
                at = float(measures(se, tol, rank_max)[meas][0])
                if not np.isclose(at, got, rtol=1e-9, atol=1e-12):
                    problems.append(f"{name} {which} {meas}: {got} but {at} at its q")
    if sk["quantile_method"] == "exact" or ex["quantile_method"] != "exact":
        problems.append("expected one exact and one sketch summary")
    for line in problems:
        print(line)
    print(f"checked {len(q)} configurations: {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
