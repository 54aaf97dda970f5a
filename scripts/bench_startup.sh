#!/usr/bin/env bash
# Start-up cost of one moro-cli call: `jacobian --q=...` on the Puma 560 (table and JSON), timed
# with hyperfine next to /bin/true (the cost of starting any process here), `--version` (no
# robot file) and an error path; then each command's median minus /bin/true's, the figure the
# start-up target is about. Extra binaries (OTHER="old/moro-cli ...") are timed in the same run,
# one after the other, so that two builds compare on nearly the same machine state.
# Usage: scripts/bench_startup.sh [MORO_CLI [ROBOT]]   (RUNS=500 by default; needs hyperfine)
set -euo pipefail
cd "$(dirname "$0")/.."
cli=${1:-build/moro-cli}
robot=${2:-robots/puma560.yaml}
command -v hyperfine >/dev/null || { echo "needs hyperfine: scripts/install-deps.sh --bench" >&2; exit 2; }
[[ -x $cli ]] || { echo "no executable $cli (cmake --build build --target moro-cli)" >&2; exit 2; }
q=0.1,0.5,-0.3,0.2,0.4,0.6
cmds=("/bin/true")
for b in $cli ${OTHER:-}; do
  cmds+=("$b --version"
         "$b jacobian $robot --q=$q"
         "$b jacobian $robot --q=$q --format=json"
         "$b jacobian $robot --q=1")   # exit 4: the error path
done
out=$(mktemp)
trap 'rm -f "$out"' EXIT
hyperfine -N -i --warmup 50 --runs "${RUNS:-500}" --style basic --export-json "$out" "${cmds[@]}" >&2
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$out" <<'EOF'
import json, statistics, sys
results = json.load(open(sys.argv[1]))["results"]
base = statistics.median(results[0]["times"]) * 1e3
print(f"{'command':<80} {'median ms':>9} {'min ms':>7} {'over /bin/true':>14}")
for r in results:
    med, low = statistics.median(r["times"]) * 1e3, min(r["times"]) * 1e3
    print(f"{r['command'][:80]:<80} {med:9.2f} {low:7.2f} {med - base:14.2f}")
EOF
