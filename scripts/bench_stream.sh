#!/usr/bin/env bash
# Throughput and memory of moro-cli on a stream of configurations on stdin.
# For each subcommand and stream length: configurations/s (wall clock and per CPU second) and the
# maximum resident set size (GNU time -v). The input is generated deterministically (seeded).
# Usage: scripts/bench_stream.sh [MORO_CLI [ROBOT]]
#   env: COUNTS="100000 1000000"  COMMANDS="jacobian rank fk"  FORMAT=json  SEED=1
#        VALUES_PER_JOINT=2 (lines of q then qd, for jacobian-dot)
#        EXTRA="--orientation=rpy"  (more options for every command, split at blanks)
#        THREADS="1 2"  (--threads values, run one after the other for each command and count,
#                        REPEAT times in turn, so old and new see the same load; adds a column)
set -euo pipefail
cd "$(dirname "$0")/.."
cli=${1:-build-bench/moro-cli}
robot=${2:-scripts/bench/puma560.yaml}
counts=${COUNTS:-"100000 1000000"}
commands=${COMMANDS:-"jacobian rank fk"}
format=${FORMAT:-json}
seed=${SEED:-1}
per_joint=${VALUES_PER_JOINT:-1}
read -r -a extra <<<"${EXTRA:-}"
threads_list=${THREADS:-}
repeat=${REPEAT:-1}
[[ -x /usr/bin/time ]] || { echo "needs GNU time: apt-get install -y time" >&2; exit 2; }
[[ -x $cli ]] || { echo "no executable $cli (build with cmake --build build-bench)" >&2; exit 2; }
dof=$(grep -c 'type:' "$robot")
work=${TMPDIR:-/tmp}/moro-bench-stream
mkdir -p "$work"

# N lines of dof * VALUES_PER_JOINT values (joint values, then rates) uniform in [-pi, pi), 17
# significant digits (round-trip text).
gen() {
  local n=$1 values=$((dof * per_joint))
  local file="$work/q-$values-$1-$seed.txt"
  if [[ ! -s $file ]]; then
    python3 - "$n" "$values" "$seed" >"$file" <<'PY'
import math, random, sys
n, dof, seed = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
rng = random.Random(seed)
out = sys.stdout
for _ in range(n):
    out.write(" ".join("%.17g" % rng.uniform(-math.pi, math.pi) for _ in range(dof)) + "\n")
PY
  fi
  echo "$file"
}

if [[ -n $threads_list ]]; then
  printf '%-10s %7s %9s %8s %8s %12s %12s %10s\n' command threads configs wall_s cpu_s configs/s \
    configs/cpu-s maxRSS_kB
else
  printf '%-10s %9s %8s %8s %12s %12s %10s\n' command configs wall_s cpu_s configs/s configs/cpu-s \
    maxRSS_kB
fi
for cmd in $commands; do
  if ! "$cli" "$cmd" --help >/dev/null 2>&1; then
    echo "$cmd: not a subcommand of $cli, skipped"
    continue
  fi
  for n in $counts; do
    input=$(gen "$n")
    for ((rep = 0; rep < repeat; ++rep)); do
      for t in ${threads_list:-default}; do
        threads=()
        [[ $t == default ]] || threads=(--threads="$t")
        log="$work/time-$cmd-$n.log"
        # Output goes through a pipe to wc (a 1M-line Jacobian stream is ~0.9 GB of JSON).
        lines=$( (/usr/bin/time -v "$cli" "$cmd" "$robot" --format="$format" \
          ${threads[@]+"${threads[@]}"} ${extra[@]+"${extra[@]}"} <"$input" 2>"$log" ||
          echo "failed" >&2) | wc -l)
        grep -q 'Exit status: 0' "$log" || { echo "$cmd failed:"; tail -5 "$log"; exit 1; }
        [[ $lines -eq $n ]] || { echo "$cmd: expected $n output lines, got $lines" >&2; exit 1; }
        awk -v cmd="$cmd" -v n="$n" -v t="$t" '
          /Elapsed \(wall clock\)/ { w = $NF; k = split(w, a, ":"); wall = 0
                                     for (i = 1; i <= k; ++i) wall = wall * 60 + a[i] }
          /User time/ { user = $NF } /System time/ { sys = $NF }
          /Maximum resident set size/ { rss = $NF }
          END { cpu = user + sys
                if (t == "default") printf "%-10s", cmd; else printf "%-10s %7s", cmd, t
                printf " %9d %8.2f %8.2f %12.0f %12.0f %10d\n", n, wall, cpu, n / wall, n / cpu,
                       rss }' "$log"
      done
    done
  done
done
