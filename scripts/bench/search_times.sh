#!/usr/bin/env bash
# Time of `singularities --search` at the default settings on every robot of robots/ and the
# synthetic 8- and 9-joint arms here, for one or more moro-cli binaries side by side (run
# alternately per robot), and whether their outputs agree (all but the `time:` line).
# Usage: scripts/bench/search_times.sh MORO_CLI [OTHER_MORO_CLI...]
set -euo pipefail
cd "$(dirname "$0")/../.."
[[ $# -ge 1 ]] || { echo "usage: $0 MORO_CLI [OTHER_MORO_CLI...]" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "needs GNU time: apt-get install -y time" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-34s' robot
for ((b = 1; b <= $#; ++b)); do printf ' %9s %9s' "wall_$b" "user_$b"; done
printf ' %s\n' same
for robot in robots/*.yaml scripts/bench/arm8.yaml scripts/bench/arm9.yaml; do
  printf '%-34s' "$(basename "$robot")"
  b=0
  for cli in "$@"; do
    b=$((b + 1))
    /usr/bin/time -f '%e %U' -o "$work/time" "$cli" singularities --search "$robot" \
      >"$work/out-$b" 2>/dev/null
    read -r wall user <"$work/time"
    printf ' %9s %9s' "$wall" "$user"
    grep -v '^time:' "$work/out-$b" >"$work/cmp-$b"
  done
  same=yes
  for ((k = 2; k <= b; ++k)); do cmp -s "$work/cmp-1" "$work/cmp-$k" || same=no; done
  printf ' %s\n' "$same"
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
