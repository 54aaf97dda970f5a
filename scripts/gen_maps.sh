#!/usr/bin/env bash
# Draws the pictures of docs/maps.md into docs/maps/ and records in docs/maps/MANIFEST, for each,
# the map command and the SHA-256 of the grid it computes (`--output=-`). The test
# tests/e2e/test_docs_maps.cpp recomputes every grid and fails when one differs: run this script
# again after a change to the kinematics or the map command, and commit what it writes.
# Usage: scripts/gen_maps.sh [BUILD_DIR]   (default build; needs moro-cli and moro-cli-map built)
set -euo pipefail
cd "$(dirname "$0")/.."
cli=${1:-build}/moro-cli
[[ -x $cli ]] || { echo "gen_maps: $cli not found: build first" >&2; exit 1; }
out=docs/maps
measures=(manipulability sigma-min inverse-condition condition rank)
# name | map options (the grid; everything but --measure and --output)
views=(
  "puma560|robots/puma560.yaml --over=q2,q3 --deg --q=0,0,0,0,30,0 --grid=150"
  "ur5|robots/ur5.yaml --over=q2,q3 --deg --range=-180:180,-190:190 --q=0,0,0,-60,60,0 --grid=150"
)
manifest=$out/MANIFEST.new
{
  echo "# picture | sha256 of the grid JSON | map options (scripts/gen_maps.sh writes this file)"
  for view in "${views[@]}"; do
    name=${view%%|*} options=${view#*|}
    for m in "${measures[@]}"; do
      picture=$name-$m.png
      # The condition number spans decades next to a singularity: drawn on a log scale (a
      # picture option only; the grid is the same).
      look=()
      [[ $m == condition ]] && look=(--log)
      # shellcheck disable=SC2086  # options are words on purpose
      "$cli" map $options --measure="$m" "${look[@]}" --output="$out/$picture"
      # shellcheck disable=SC2086
      hash=$("$cli" map $options --measure="$m" --precision=10 --output=- | sha256sum | cut -c1-64)
      echo "$picture|$hash|$options --measure=$m"
    done
  done
} >"$manifest"
mv "$manifest" "$out/MANIFEST"
echo "gen_maps: wrote $((${#views[@]} * ${#measures[@]})) pictures and $out/MANIFEST" >&2
