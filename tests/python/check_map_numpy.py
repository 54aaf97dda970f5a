#!/usr/bin/env python3
"""Independent oracle of `moro-cli map`: rebuilds every cell's task Jacobian from the robot's
classic DH table with numpy (docs/conventions.md: geometric Jacobian in {0}, joint i about
z_{i-1}; the robot must have no base or tool transform) and compares each measure with the map
document. Usage: check_map_numpy.py ROBOT.yaml TASK_ROWS MAP.json... (TASK_ROWS e.g. 0,1,2).
rank_max is computed here (the largest rank over random configurations), not read from the
document; every end point of `singular_segments` must be singular in numpy: sigma_r / sigma_1 <
1e-9, r = rank_max. Exit 0 when every cell agrees (1e-9 relative + 1e-12 absolute; rank exactly,
away from the tolerance) and every end point is singular, else 1 with the first differences."""
import json
import math
import sys

import numpy as np
import yaml


def number(v, unit):
    if isinstance(v, (int, float)):
        return float(v) * unit
    return float(eval(str(v), {"__builtins__": {}}, {"pi": math.pi})) * unit


def load(path):
    with open(path) as f:
        doc = yaml.safe_load(f)
    assert "base" not in doc and "tool" not in doc, "robot with base/tool not supported here"
    unit = math.pi / 180 if doc.get("angle_unit", "rad") == "deg" else 1.0
    rows = []
    for j in doc["joints"]:
        assert j.get("type", "revolute") == "revolute"
        rows.append((number(j.get("a", 0), 1.0), number(j.get("alpha", 0), unit),
                     number(j.get("d", 0), 1.0), number(j.get("theta", 0), unit)))
    return rows


def jacobian(dh, q):
    T = np.eye(4)
    z, p = [], []
    for (a, alpha, d, theta), qi in zip(dh, q):
        z.append(T[:3, 2].copy())
        p.append(T[:3, 3].copy())
        th = qi + theta
        ct, st, ca, sa = math.cos(th), math.sin(th), math.cos(alpha), math.sin(alpha)
        T = T @ np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st],
                          [0, sa, ca, d], [0, 0, 0, 1]])
    pe = T[:3, 3]
    J = np.zeros((6, len(dh)))
    for i in range(len(dh)):
        J[:3, i] = np.cross(z[i], pe - p[i])
        J[3:, i] = z[i]
    return J


def measure(J, name, rank_max, tol):
    s = np.linalg.svd(J, compute_uv=False)
    m, n = J.shape
    rank = int(np.sum(s > tol))
    k = min(m, n)
    if name == "rank":
        return float(rank), s[rank_max - 1] if rank_max > 0 else None
    if name == "manipulability":
        return (float(np.prod(s)) if m <= n and rank >= m else 0.0), None
    if name == "sigma-min":
        return float(s[rank_max - 1]), None
    if name == "inverse-condition":
        return (float(s[k - 1] / s[0]) if rank >= k else 0.0), None
    if name == "condition":
        return (float(s[0] / s[k - 1]) if rank >= k else None), None
    raise ValueError(name)


def numpy_rank_max(dh, task):
    """The generic rank of the task Jacobian: its largest rank over random configurations."""
    rng = np.random.default_rng(11)
    best = 0
    for _ in range(200):
        s = np.linalg.svd(jacobian(dh, rng.uniform(-math.pi, math.pi, len(dh)))[task, :],
                          compute_uv=False)
        best = max(best, int(np.sum(s > 1e-9 * s[0])))
    return best


def main():
    dh = load(sys.argv[1])
    task = [int(r) for r in sys.argv[2].split(",")]
    rank_max = numpy_rank_max(dh, task)
    bad = []
    cells = 0
    ends = 0
    for path in sys.argv[3:]:
        with open(path) as f:
            doc = json.load(f)
        jx, jy = doc["joints"][0] - 1, doc["joints"][1] - 1
        q = list(doc["q"])
        if doc["rank_max"] != rank_max:
            bad.append(f"{path}: rank_max {doc['rank_max']}, numpy {rank_max}")
        for seg in doc["singular_segments"]:
            for x, y in ((seg[0], seg[1]), (seg[2], seg[3])):
                q[jx], q[jy] = x, y
                s = np.linalg.svd(jacobian(dh, q)[task, :], compute_uv=False)
                ends += 1
                if not s[rank_max - 1] / s[0] < 1e-9:
                    bad.append(f"{path} segment end ({x}, {y}): sigma_{rank_max} / sigma_1 = "
                               f"{s[rank_max - 1] / s[0]}, not singular")
        for i, y in enumerate(doc["y"]):
            for j, x in enumerate(doc["x"]):
                q[jx], q[jy] = x, y
                J = jacobian(dh, q)[task, :]
                want, sigma_r = measure(J, doc["measure"], rank_max, doc["tolerance"])
                got = doc["values"][i][j]
                cells += 1
                if want is None or got is None:
                    ok = want is None and got is None
                elif doc["measure"] == "rank":
                    # Exactly, unless sigma_r is within 1e-6 of the tolerance (then either).
                    ok = got == want or abs(sigma_r - doc["tolerance"]) < 1e-6 * doc["tolerance"]
                else:
                    ok = abs(got - want) <= 1e-9 * abs(want) + 1e-12
                if not ok:
                    bad.append(f"{path} {doc['measure']} cell ({i},{j}) at ({x}, {y}): "
                               f"got {got}, numpy {want}")
    if bad or cells == 0:
        print("\n".join(bad[:10]) or "no cells", file=sys.stderr)
        return 1
    print(f"{cells} cells agree, {ends} segment end points singular")
    return 0


if __name__ == "__main__":
    sys.exit(main())
