"""Independent oracle of the singular values and rank decisions of `moro-cli rank` (registered
in tests/CMakeLists.txt).

For a few robots (6 x 6 Puma and UR5, a 7-joint iiwa: the wide QR path, position and orientation
tasks: 3 x n) it draws seeded random configurations and near-singular ones (a wrist, elbow or
shoulder singularity approached to 1e-13 .. 1e-4 rad), runs `moro-cli rank --format=json`
with an absolute --tol on them, and compares each record with LAPACK (np.linalg.svd) on the
Jacobian numpy computes from the classic DH table: every singular value within 1e-12 of
sigma_max, and the rank equal to the count of numpy's values above the tolerance (configurations
whose numpy values lie within 1e-12 sigma_max of the tolerance are not decidable and are not
drawn: the near-singular offsets keep far from it).

usage: check_rank_numpy.py MORO_CLI ROBOTS_DIR
Prints one line per problem and exits 1 if there is any.
"""
import json
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_sweep_numpy import jacobians, read_robot  # noqa: E402

TOL = 1e-9
ROWS = {"full": [0, 1, 2, 3, 4, 5], "position": [0, 1, 2], "orientation": [3, 4, 5]}
# robot, task, the joints (0-based) whose value is set near a singular one, and that value.
CASES = [
    ("puma560.yaml", "full", [(4, 0.0)]),             # wrist: q5 = 0
    ("puma560.yaml", "position", [(2, -1.52382)]),   # near the elbow (values only, not exact)
    ("ur5.yaml", "full", [(4, 0.0), (2, 0.0)]),       # wrist q5 = 0, elbow q3 = 0
    ("kuka_iiwa.yaml", "full", [(3, 0.0), (5, 0.0)]),  # stretched elbow q4 = 0, wrist q6 = 0
    ("kuka_iiwa.yaml", "orientation", [(5, 0.0)]),
]


def configurations(dh, singular, rng, count=60):
    lo, hi = dh[:, 4], dh[:, 5]
    q = lo + (hi - lo) * rng.random((count, len(dh)))
    offsets = [0.0, 1e-13, -1e-13, 1e-10, 1e-7, -1e-4]
    for i in range(count // 2):
        j, x = singular[i % len(singular)]
        q[i, j] = x + offsets[i % len(offsets)]
    return q


def main():
    cli, robots = sys.argv[1], sys.argv[2]
    rng = np.random.default_rng(20261221)
    problems = []
    checked = 0
    for name, task, singular in CASES:
        dh = read_robot(os.path.join(robots, name))
        q = configurations(dh, singular, rng)
        text = "".join(" ".join("%.17g" % x for x in row) + "\n" for row in q)
        run = subprocess.run([cli, "rank", os.path.join(robots, name), "--format=json",
                              "--task=" + task, "--tol=%g" % TOL], input=text,
                             capture_output=True, text=True)
        if run.returncode != 0:
            problems.append("%s %s: exit %d: %s" % (name, task, run.returncode, run.stderr))
            continue
        records = [json.loads(line) for line in run.stdout.splitlines()]
        if len(records) != len(q):
            problems.append("%s %s: %d records for %d lines" % (name, task, len(records), len(q)))
            continue
        J = jacobians(dh, q)[:, ROWS[task], :]
        for i, (rec, Ji) in enumerate(zip(records, J)):
            s = np.linalg.svd(Ji, compute_uv=False)
            ours = np.array(rec["singular_values"], dtype=float)
            if ours.shape != s.shape:
                problems.append("%s %s line %d: %d values, numpy %d" % (name, task, i + 1,
                                                                        ours.size, s.size))
                continue
            err = np.max(np.abs(ours - s)) / max(s[0], 1e-300)
            if err > 1e-12:
                problems.append("%s %s line %d: singular values off by %.3g sigma_max: %s vs %s"
                                % (name, task, i + 1, err, ours.tolist(), s.tolist()))
            if np.any(np.abs(s - TOL) <= 1e-12 * s[0]):
                problems.append("%s %s line %d: a value at the tolerance (test data)" %
                                (name, task, i + 1))
            rank = int((s > TOL).sum())
            if rec["rank"] != rank:
                problems.append("%s %s line %d: rank %d, numpy %d (%s)" %
                                (name, task, i + 1, rec["rank"], rank, s.tolist()))
            checked += 1
    for p in problems:
        print(p)
    print("%d records checked, %d problems" % (checked, len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
