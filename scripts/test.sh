#!/usr/bin/env bash
# The README's second command, and what CI runs: installs what is missing, then
#   1. builds the library, examples, the gcd tool with its viewer, the Python module and
#      tests optimized, runs ctest (the viewer's test in headless Chromium and the Python
#      module's pytest suites among them) and builds the manual, which fails on any
#      Doxygen warning;
#   2. builds the tests with AddressSanitizer and UndefinedBehaviorSanitizer and runs
#      ctest again.
# `--no-sanitizers` stops after the first stage.
set -euo pipefail
cd "$(dirname "$0")/.."

run_sanitizers=1
for argument in "$@"; do
  case "$argument" in
    --no-sanitizers) run_sanitizers=0 ;;
    *) echo "usage: scripts/test.sh [--no-sanitizers]" >&2; exit 2 ;;
  esac
done

jobs="$(nproc)"
# Let ccache share its cache between clones in other folders (CI builds a fresh clone).
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
bash scripts/install_dependencies.sh --report --viewer --python
bash scripts/install_viewer.sh

# Ninja for a new build folder: it compiles a program's sources while the libraries it
# links are still compiling, where Make waits, and it starts them in the order the
# CMakeLists declare them (the longest first). A folder configured before keeps its own.
generator_for() { if [ -f "$1/CMakeCache.txt" ]; then :; else echo "-GNinja"; fi; }

echo "== stage 1: optimized build and tests"
# Every option is set explicitly: the quick start configures the same build folder with
# the tests off, and a cached OFF would leave ctest nothing to run. The benchmark programs
# are not built: no test runs them, and they were a third of this build's compile time
# (626 of 1730 CPU seconds); the scripts that run them build them.
cmake -S . -B build/release $(generator_for build/release) -DCMAKE_BUILD_TYPE=Release -DGCD_SANITIZE=OFF \
      -DGCD_BUILD_EXAMPLES=ON -DGCD_BUILD_TOOLS=ON -DGCD_BUILD_PYTHON=ON -DGCD_BUILD_TESTS=ON -DGCD_BUILD_BENCHMARKS=OFF
cmake --build build/release -j "$jobs"
ctest --test-dir build/release --output-on-failure --no-tests=error -j "$jobs"
echo "== the manual (Doxygen; a warning fails the build)"
cmake --build build/release --target doc

if [ "$run_sanitizers" -eq 1 ]; then
  echo "== stage 2: AddressSanitizer and UndefinedBehaviorSanitizer"
  # The gcd tool is left out of this stage for CI's time: it would add minutes of CPU to
  # the build. The README ("From the command line") says how to run its tests sanitized.
  # The Python module too: a sanitized module needs the sanitizers' runtimes preloaded into
  # the interpreter (the README's "From Python" gives the commands).
  cmake -S . -B build/sanitize $(generator_for build/sanitize) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGCD_SANITIZE=ON \
        -DGCD_BUILD_EXAMPLES=OFF -DGCD_BUILD_TOOLS=OFF -DGCD_BUILD_PYTHON=OFF -DGCD_BUILD_TESTS=ON -DGCD_BUILD_BENCHMARKS=OFF
  cmake --build build/sanitize -j "$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build/sanitize --output-on-failure --no-tests=error -j "$jobs"
fi
