#!/usr/bin/env bash
# Fingerprints of moro-cli's output: one md5 per (subcommand, options, input), over every robot in
# robots/ (300 seeded random configurations each, JSON) and a 2000-line Puma 560 stream (JSON,
# table and CSV). Two builds print the same bytes if and only if their lists are equal:
#   scripts/output_md5.sh OLD/moro-cli > old.txt; scripts/output_md5.sh NEW/moro-cli > new.txt
#   diff old.txt new.txt
# EXTRA is added to every streaming command (e.g. EXTRA=--threads=2; the lists must not change).
# Usage: scripts/output_md5.sh [MORO_CLI]   (needs python3)
set -euo pipefail
cd "$(dirname "$0")/.."
cli=${1:-build/moro-cli}
extra=${EXTRA:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
[[ -x $cli ]] || { echo "no executable $cli" >&2; exit 2; }

# N lines of n joint values (then n rates with RATES=1), uniform in [-pi, pi), %.17g, seeded.
lines() {  # lines N n SEED [RATES]
  python3 - "$@" <<'EOF'
import random, sys
count, n, seed = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
rates = len(sys.argv) > 4
rng = random.Random(seed)
for _ in range(count):
    v = [rng.uniform(-3.141592653589793, 3.141592653589793) for _ in range(n * (2 if rates else 1))]
    print(" ".join("%.17g" % x for x in v))
EOF
}

# One md5 line: NAME, then the md5 of stdout and the exit status of `moro-cli ARGS < INPUT`.
fingerprint() {  # fingerprint NAME INPUT ARGS...
  local name=$1 input=$2
  shift 2
  local rc=0
  "$cli" "$@" $extra <"$input" >"$tmp/out" 2>"$tmp/err" || rc=$?
  echo "$(md5sum <"$tmp/out" | cut -c1-32) rc=$rc $name"
}

dof() { "$cli" jacobian "$1" --format=json --q=0 2>&1 | sed -n "s/.*expected \([0-9]*\) joint values.*/\1/p" || true; }

for robot in robots/*.yaml robots/*.urdf; do
  [[ $robot == *.urdf && ! -x $(dirname "$cli")/moro-cli-urdf ]] && continue
  n=$(dof "$robot")
  [[ -n $n ]] || { echo "cannot tell the joints of $robot" >&2; exit 2; }
  lines 300 "$n" 7 >"$tmp/q"
  lines 300 "$n" 8 rates >"$tmp/qqd"
  b=$(basename "$robot")
  fingerprint "fk $b" "$tmp/q" fk "$robot" --format=json
  fingerprint "jacobian $b" "$tmp/q" jacobian "$robot" --format=json
  fingerprint "jacobian --frame=local $b" "$tmp/q" jacobian "$robot" --format=json --frame=local
  fingerprint "jacobian --orientation=rpy $b" "$tmp/q" jacobian "$robot" --format=json --orientation=rpy
  fingerprint "point-jacobian --link=$n $b" "$tmp/q" point-jacobian "$robot" --format=json --link="$n" --point=0.1,0,0.05
  fingerprint "rank $b" "$tmp/q" rank "$robot" --format=json
  fingerprint "nullspace $b" "$tmp/q" nullspace "$robot" --format=json
  fingerprint "singularities $b" "$tmp/q" singularities "$robot" --format=json
  fingerprint "jacobian-dot $b" "$tmp/qqd" jacobian-dot "$robot" --format=json
  fingerprint "velocity $b" "$tmp/q" velocity "$robot" --format=json --qd="$(printf '0.1%.0s,' $(seq "$n") | sed 's/,$//')"
  fingerprint "velocity-ik $b" "$tmp/q" velocity-ik "$robot" --format=json --v=0.1,0,0,0,0,0.2
done

p=robots/puma560.yaml
lines 2000 6 11 >"$tmp/q"
lines 2000 6 12 rates >"$tmp/qqd"
for fmt in json table csv; do
  fingerprint "fk puma $fmt" "$tmp/q" fk $p --format=$fmt
  fingerprint "jacobian puma $fmt" "$tmp/q" jacobian $p --format=$fmt
  fingerprint "jacobian --frame=spatial puma $fmt" "$tmp/q" jacobian $p --format=$fmt --frame=spatial
  fingerprint "point-jacobian puma $fmt" "$tmp/q" point-jacobian $p --format=$fmt --link=3 --point=0.1,0,0.05
  fingerprint "rank puma $fmt" "$tmp/q" rank $p --format=$fmt
  fingerprint "rank --ellipsoid --task=position puma $fmt" "$tmp/q" rank $p --format=$fmt --ellipsoid --task=position
  fingerprint "nullspace --task=position puma $fmt" "$tmp/q" nullspace $p --format=$fmt --task=position
  fingerprint "singularities puma $fmt" "$tmp/q" singularities $p --format=$fmt
  fingerprint "jacobian-dot puma $fmt" "$tmp/qqd" jacobian-dot $p --format=$fmt
  fingerprint "velocity puma $fmt" "$tmp/q" velocity $p --format=$fmt --qd=0.1,0.2,0.3,0.4,0.5,0.6
  fingerprint "velocity-ik puma $fmt" "$tmp/q" velocity-ik $p --format=$fmt --v=0.1,0,0,0,0,0.2
done
# Records before a bad line, then the error (exit 4): the same bytes and status.
{ head -1000 "$tmp/q"; echo "1 2 nan 4 5 6"; tail -999 "$tmp/q"; } >"$tmp/bad"
fingerprint "jacobian puma bad line 1001" "$tmp/bad" jacobian $p --format=json
fingerprint "rank puma bad line 1001" "$tmp/bad" rank $p --format=json
fingerprint "rank --summary puma" "$tmp/q" rank $p --format=json --summary
fingerprint "rank --deg puma" "$tmp/q" rank $p --format=json --deg
