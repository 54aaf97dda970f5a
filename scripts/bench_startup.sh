#!/usr/bin/env bash
# Start-up cost of one moro-cli call: `jacobian --q=...` on a 6-joint file, timed with hyperfine
# next to /bin/true (the cost of starting any process here) and `--version` (no robot file).
# Usage: scripts/bench_startup.sh [MORO_CLI [ROBOT]]   (apt-get install -y hyperfine)
set -euo pipefail
cd "$(dirname "$0")/.."
cli=${1:-build-bench/moro-cli}
robot=${2:-scripts/bench/puma560.yaml}
command -v hyperfine >/dev/null || { echo "needs hyperfine: apt-get install -y hyperfine" >&2; exit 2; }
[[ -x $cli ]] || { echo "no executable $cli (build with cmake --build build-bench)" >&2; exit 2; }
q=0.1,0.5,-0.3,0.2,0.4,0.6
hyperfine -N --warmup 50 --runs "${RUNS:-500}" --style basic \
  "/bin/true" \
  "$cli --version" \
  "$cli jacobian $robot --q=$q" \
  "$cli jacobian $robot --q=$q --format=json"
