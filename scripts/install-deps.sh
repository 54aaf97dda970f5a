#!/usr/bin/env bash
# Installs the Debian 12 packages moro-cli builds and tests with; installs only what is missing.
# Usage: scripts/install-deps.sh [--bench]   (--bench adds Google Benchmark, hyperfine, time)
# Orocos KDL is always installed: the test suite uses it as an independent oracle, as it uses
# muparser (the expression evaluator moro-cli had before its own) for expressions. urdfdom
# (liburdfdom-dev, with TinyXML and console_bridge) builds moro-cli-urdf, the URDF-input helper.
# cairo (libcairo2-dev, with DejaVu fonts for the text) builds moro-cli-map, the map-picture helper.
# python3 reads back --format=csv with its csv module (tests/e2e/test_csv.cpp), and with numpy and
# PyYAML is the oracle of the map and sweep tests; pandoc writes the
# man page from docs/cli.md; man-db, zsh and fish let scripts/test_install.sh render it and load
# each completion script in its own shell. ninja-build is the generator scripts/test.sh uses (it
# keeps both cores of a CI machine busier than make does), and clang compiles its sanitizer build
# (and the fuzzers).
set -euo pipefail
pkgs=(build-essential cmake libeigen3-dev libcli11-dev libyaml-cpp-dev nlohmann-json3-dev
      libmuparser-dev libgtest-dev libdragonbox-dev liborocos-kdl-dev
      liburdfdom-dev pkg-config libcairo2-dev fonts-dejavu-core python3 python3-numpy python3-yaml pandoc
      man-db zsh fish ninja-build clang)
if [[ "${1:-}" == "--bench" ]]; then pkgs+=(libbenchmark-dev hyperfine time); fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}" >&2
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}" >/dev/null
fi
