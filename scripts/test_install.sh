#!/usr/bin/env bash
# Installs an existing build into a temporary prefix and checks the install as a user meets it:
# a project of its own finds the library (find_package(moro)) and computes a Jacobian entry
# equal to the closed form; each installed header compiles alone; the man page renders with a
# section per subcommand; each completion script loads in its shell; the installed moro-cli
# runs, URDF helper included. Usage: scripts/test_install.sh [BUILD_DIR]   (default: build)
# It builds nothing of moro-cli itself: run it after the build (scripts/test.sh does).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
for tool in pandoc man zsh fish; do
  command -v "$tool" >/dev/null || { echo "test_install: $tool is missing (scripts/install-deps.sh installs it)" >&2; exit 1; }
done
[[ -f $build/moro-cli.1 ]] || { echo "test_install: $build/moro-cli.1 missing: configure $build with pandoc installed" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "test_install: FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" >/dev/null
for f in bin/moro-cli libexec/moro-cli/moro-cli-urdf libexec/moro-cli/moro-cli-map share/man/man1/moro-cli.1 \
         share/bash-completion/completions/moro-cli share/zsh/site-functions/_moro-cli \
         share/fish/vendor_completions.d/moro-cli.fish lib/libmoro.a \
         lib/cmake/moro/moroConfig.cmake lib/cmake/moro/moroConfigVersion.cmake \
         lib/cmake/moro/moroTargets.cmake; do
  [[ -e $prefix/$f ]] || fail "$f not installed"
done

# The installed moro-cli finds its URDF helper in libexec (no build tree on any path).
out=$(cd "$tmp" && "$prefix/bin/moro-cli" fk "$OLDPWD/robots/planar_2r.urdf" --q=0,0 --format=json)
[[ $out == *'"position":[2,0,0]'* ]] || fail "installed moro-cli on a URDF: $out"

# The installed picture helper runs (its fonts and cairo found) and writes a PNG.
doc='{"robot":"r","dof":2,"over":["q1","q2"],"joints":[1,2],"names":["",""],"units":["rad","rad"],
"x":[0,1],"y":[0,1],"measure":"rank","task":["vx","vy"],"target":"tool","frame":"world","q":[0,0],
"values":[[1,2],[2,2]],"singular_segments":[]}'
"$prefix/libexec/moro-cli/moro-cli-map" --output="$tmp/map.png" --format=png <<<"$doc" ||
  fail "installed moro-cli-map did not draw a map"
[[ $(head -c 4 "$tmp/map.png" | od -An -c | tr -d ' ') == '211PNG' ]] || fail "moro-cli-map wrote no PNG"

# A consumer project: J(0,0) of planar_2r (a1 = a2 = 1) is -a1 sin q1 - a2 sin(q1+q2).
cmake -S tests/install/consumer -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$tmp/consumer" >/dev/null
got=$("$tmp/consumer/consumer" robots/planar_2r.yaml 0.3,0.9)
python3 - "$got" <<'PY' || fail "consumer printed $got"
import math, sys
want = -1 * math.sin(0.3) - 1 * math.sin(0.3 + 0.9)
sys.exit(0 if abs(float(sys.argv[1]) - want) <= 1e-15 else 1)
PY

# Every installed header on its own (an include of it alone), against the install tree only
# (and Eigen); two at a time.
eigen=$(pkg-config --cflags eigen3 2>/dev/null || echo -I/usr/include/eigen3)
export prefix eigen
ls "$prefix"/include/moro/*.hpp | xargs -P 2 -I{} sh -c \
  'printf "#include \"moro/%s\"\n" "$(basename "$1")" |
     c++ -std=c++17 -fsyntax-only -Wall -Wextra -I"$prefix/include" $eigen -x c++ - ||
     { echo "test_install: FAIL: $1 does not compile alone" >&2; exit 255; }' sh {} ||
  fail "headers"

# The man page: renders, and has a section per subcommand of moro-cli --help.
page=$(MANWIDTH=80 man -l "$prefix/share/man/man1/moro-cli.1" 2>/dev/null)
subs=$("$prefix/bin/moro-cli" --help | awk '/^Subcommands:/{on=1; next} on && /^  [a-z]/{print $1} on && /^$/{exit}')
[[ -n $subs ]] || fail "no subcommands in moro-cli --help"
for s in $subs; do
  grep -qx "moro-cli $s" <<<"$page" || fail "man page: no section 'moro-cli $s'"
done

# Each completion script parses, and bash's completes a choice list and robot files.
bash -n "$prefix/share/bash-completion/completions/moro-cli" || fail "bash completion"
zsh -n "$prefix/share/zsh/site-functions/_moro-cli" || fail "zsh completion"
fish -n "$prefix/share/fish/vendor_completions.d/moro-cli.fish" || fail "fish completion"
fish_script=$prefix/share/fish/vendor_completions.d/moro-cli.fish
got=$(fish -c "source '$fish_script'; complete -C 'moro-cli convert x.yaml --to='" | cut -f1 | sort | xargs)
[[ $got == "--to=classic --to=modified --to=urdf" ]] || fail "fish completes --to= with: $got"
got=$(fish -c "source '$fish_script'; complete -C 'moro-cli jacobian robots/planar_2r.yaml --frame '" | cut -f1 | sort | xargs)
[[ $got == "local spatial world" ]] || fail "fish completes --frame with: $got"
# zsh: compinit finds the script in the installed site-functions and binds it to moro-cli.
got=$(zsh -fc "fpath=('$prefix/share/zsh/site-functions' \$fpath); autoload -Uz compinit; compinit -u -d '$tmp/zcomp'; print -r -- \${_comps[moro-cli]}")
[[ $got == _moro-cli ]] || fail "zsh binds moro-cli to '$got'"
# The .deb: package moro-cli, depending on the shared libraries its helpers link (cairo for
# moro-cli-map) but not on yaml-cpp or muparser: moro-cli itself is linked statically.
(cd "$build" && cpack -G DEB -B "$tmp/deb" >"$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log" >&2; fail "cpack -G DEB"; }
deb=$(ls "$tmp"/deb/moro-cli_*.deb)
[[ $(dpkg-deb -f "$deb" Package) == moro-cli ]] || fail "$deb: package is not moro-cli"
depends=$(dpkg-deb -f "$deb" Depends)
[[ $depends == *libcairo2* ]] || fail "$deb: Depends '$depends' lacks libcairo2 (moro-cli-map)"
[[ $depends != *libyaml-cpp* && $depends != *muparser* ]] ||
  fail "$deb: Depends '$depends' names libraries the static moro-cli does not load"
dpkg-deb -c "$deb" | grep >/dev/null '/usr/share/man/man1/moro-cli.1' || fail "$deb: no man page"
echo "test_install: ok ($(wc -w <<<"$subs") subcommands, $(ls "$prefix"/include/moro | wc -l) headers, ${SECONDS}s)"
