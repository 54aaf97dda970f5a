#!/usr/bin/env bash
# Installs what is missing, builds, and runs the test suite: the end-to-end tests on an optimised
# build (the binaries as shipped), then the whole suite, unit and end-to-end, under
# AddressSanitizer and UBSan. Usage: scripts/test.sh [--no-sanitize]   (whole suite, optimised only)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)
unset MORO_TEST_CLI  # the end-to-end tests run the binary it names; set below, only for one run

# The optimised build builds and runs the end-to-end tests (the product binaries as installed);
# the sanitizer build below builds and runs the unit tests, and runs the same end-to-end test
# program against its own moro-cli. Each test program is built once: building it twice would cost
# CI minutes for no further check.
unit=OFF
[[ "${1:-}" == "--no-sanitize" ]] && unit=ON

# Ninja, where a build directory is new: it starts compiling a target's files while the
# libraries it links are still being built (the Makefile generator waits for them), which keeps
# both cores busy. An existing build directory keeps the generator it was configured with.
generator() { [[ ! -f $1/CMakeCache.txt ]] && command -v ninja >/dev/null && echo "-GNinja"; true; }
# The sanitizer build uses clang, where the build directory is new: with ASan and UBSan at -O1
# it compiles this code 1.5-1.9 times faster than GCC (per file, side by side), and it is a
# second compiler reading the code. An existing directory keeps its compiler.
sanitizer_compiler() {
  if [[ ! -f $1/CMakeCache.txt ]]; then
    command -v clang++ >/dev/null ||
      { echo "test.sh: clang++ is missing (scripts/install-deps.sh installs clang)" >&2; exit 1; }
    echo "-DCMAKE_CXX_COMPILER=clang++"
  elif ! grep -q '^CMAKE_CXX_COMPILER:.*clang' "$1/CMakeCache.txt"; then
    echo "test.sh: note: $1 was configured with another compiler than clang; it keeps it" \
         "(remove $1 for the clang build)" >&2
  fi
}

cmake -S . -B build $(generator build) -DCMAKE_BUILD_TYPE=Release -DMORO_BUILD_UNIT_TESTS=$unit \
  -DMORO_BUILD_E2E_TESTS=ON >/dev/null
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure --no-tests=error -j "$jobs"
scripts/test_install.sh build

if [[ "${1:-}" != "--no-sanitize" ]]; then
  # The test files themselves get AddressSanitizer but not UBSan (tests/CMakeLists.txt says why).
  # -O1: Eigen at -O0 makes the sanitized suite several times slower for no extra checking.
  # No -g: sanitizer reports still name the functions (from the symbol table), and the 130 MB
  # test binaries that line tables make cost CI minutes to write and link. For file:line in a
  # report, rebuild with CMAKE_CXX_FLAGS_DEBUG="-g1 -O1".
  # The end-to-end tests are not built again here: the optimised build's test program runs them
  # against this build's moro-cli ($MORO_TEST_CLI), helpers included (found beside it).
  compiler=$(sanitizer_compiler build-asan)  # an assignment, so that its failure stops here
  cmake -S . -B build-asan $(generator build-asan) $compiler \
    -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1" -DMORO_SANITIZE=ON \
    -DMORO_BUILD_UNIT_TESTS=ON -DMORO_BUILD_E2E_TESTS=OFF >/dev/null
  cmake --build build-asan -j "$jobs"
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  ctest --test-dir build-asan --output-on-failure --no-tests=error -j "$jobs"
  MORO_TEST_CLI="$PWD/build-asan/moro-cli" \
    ctest --test-dir build -L e2e --output-on-failure --no-tests=error -j "$jobs"
fi
