#!/usr/bin/env bash
# Start-up cost of one moro-cli call: `jacobian --q=...` on the Puma 560 (table and JSON), timed
# with hyperfine next to /bin/true (the cost of starting any process here), `--version` (no
# robot file) and an error path; then each command's median minus /bin/true's, the figure the
# start-up target is about. Extra binaries (OTHER="old/moro-cli ...") are timed in the same run,
# in every round, so that two builds compare on the same machine state: ROUNDS rounds of RUNS
# runs of every command, so that load that comes and goes falls on all of them alike.
# Usage: scripts/bench_startup.sh [MORO_CLI [ROBOT]]   (ROUNDS=5, RUNS=100; needs hyperfine)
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
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for ((r = 1; r <= ${ROUNDS:-5}; r++)); do
  hyperfine -N -i --warmup 20 --runs "${RUNS:-100}" --style none --export-json "$dir/$r.json" \
    "${cmds[@]}" >&2
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
cat >"$dir/report.py" <<'EOF'
import json, statistics, sys
times = {}
for path in sys.argv[1:]:
    for r in json.load(open(path))["results"]:
        times.setdefault(r["command"], []).extend(r["times"])
names = list(times)
base = statistics.median(times[names[0]]) * 1e3
print(f"{'command':<80} {'median ms':>9} {'min ms':>7} {'over /bin/true':>14}")
for name in names:
    med, low = statistics.median(times[name]) * 1e3, min(times[name]) * 1e3
    print(f"{name[:80]:<80} {med:9.2f} {low:7.2f} {med - base:14.2f}")
EOF
python3 "$dir/report.py" "$dir"/[0-9]*.json
