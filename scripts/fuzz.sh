#!/usr/bin/env bash
# Fuzzes the reader, the repairs and the decomposition for SECONDS (default 60) with
# libFuzzer, built by Debian's clang with ASan and UBSan in build/fuzz.
#
#   scripts/fuzz.sh [SECONDS]
#
# Starts from the seed corpus test/fuzz/corpus and grows build/fuzz/corpus; a finding is
# written to build/fuzz/findings and the script fails. Prints the corpus size and the edge
# coverage at the end. Every finding becomes a regression test (test_unusual_input), and
# its input is kept in test/fuzz/regressions, a seed of the next runs.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"

bash scripts/install_dependencies.sh --fuzzer
cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DGCD_BUILD_FUZZER=ON -DGCD_BUILD_TESTS=OFF -DGCD_BUILD_EXAMPLES=OFF -DGCD_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build build/fuzz --target fuzz_read_and_decompose -j"$(nproc)"

mkdir -p build/fuzz/corpus build/fuzz/findings
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# -rss_limit_mb and -malloc_limit_mb: a file must not make the reader take more than 2 GiB
build/fuzz/test/fuzz/fuzz_read_and_decompose build/fuzz/corpus test/fuzz/corpus test/fuzz/regressions \
  -max_total_time="$seconds" -max_len=16384 -timeout=20 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
  -artifact_prefix=build/fuzz/findings/ -print_final_stats=1 2>&1 | tee build/fuzz/last_run.log | \
  grep -E "^#[0-9]+ +(INITED|DONE|REDUCE|NEW|pulse)|ERROR|SUMMARY|stat::" | tail -n 40
status="${PIPESTATUS[0]}"
echo "fuzz: corpus $(ls build/fuzz/corpus | wc -l) files; findings $(ls build/fuzz/findings | wc -l)"
exit "$status"
