#!/usr/bin/env bash
# The whole benchmark suite on a data root laid out as the Princeton Segmentation
# Benchmark's (off/<id>.off, seg/<id>/<id>_<k>.seg):
#   1. installs what is missing (with the report's plotting packages) and builds the
#      runner and the micro-benchmarks, optimized;
#   2. runs psb_benchmark (gcd, sdf, mcf on every model) into RUN_DIR;
#   3. runs the stage micro-benchmarks (Google Benchmark, JSON into RUN_DIR);
#   4. writes the report (Markdown, PNG plots and gallery, the CSVs) into RESULTS_DIR.
#
#   scripts/benchmark_suite.sh [DATA_ROOT] [RESULTS_DIR] [RUN_DIR]
#
# Defaults: ../shared/data/psb, benchmark/results/psb, build/psb_run. Set GCD_PSB_IDS
# (comma-separated) to run on some models only; `--report-only` as the first argument
# skips steps 1 to 3 and rebuilds the report from an existing RUN_DIR.
set -euo pipefail
cd "$(dirname "$0")/.."

report_only=0
if [ "${1:-}" = "--report-only" ]; then report_only=1; shift; fi
data_root="${1:-../shared/data/psb}"
results_dir="${2:-benchmark/results/psb}"
run_dir="${3:-build/psb_run}"
preamble="$run_dir/preamble.md"

if [ "$report_only" -eq 0 ]; then
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
  bash scripts/install_dependencies.sh --report
  cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DGCD_BUILD_BENCHMARKS=ON
  cmake --build build/release -j "$(nproc)" --target psb_benchmark benchmark_decomposition_stages

  ids=()
  if [ -n "${GCD_PSB_IDS:-}" ]; then ids=(--ids "$GCD_PSB_IDS"); fi
  mkdir -p "$run_dir"
  start=$(date +%s)
  ./build/release/benchmark/psb_benchmark --data "$data_root" --out "$run_dir" "${ids[@]}" | tail -n 3
  runner_seconds=$(( $(date +%s) - start ))
  start=$(date +%s)
  GCD_PSB_ROOT="$data_root" ./build/release/benchmark/benchmark_decomposition_stages \
    --benchmark_out="$run_dir/stages.json" --benchmark_out_format=json
  micro_seconds=$(( $(date +%s) - start ))

  {
    echo "Made by \`scripts/benchmark_suite.sh $data_root $results_dir $run_dir\` at commit"
    echo "$(git describe --always --dirty) on $(date -u +%Y-%m-%d), on $(nproc) cores"
    echo "($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem:/{print $2}') GiB)."
    echo "Every method ran at its defaults. The decomposition used every core (Parallel_if_available_tag,"
    echo "TBB); the peers are sequential as CGAL $(dpkg-query -W -f='${Version}' libcgal-dev) ships them (the micro-benchmarks"
    echo "below time the decomposition on one thread too)."
    echo "The data-set runner took $runner_seconds s, the stage micro-benchmarks $micro_seconds s."
  } > "$preamble"
fi

micro=()
if [ -f "$run_dir/stages.json" ]; then micro=(--micro "$run_dir/stages.json"); fi
preamble_argument=()
if [ -f "$preamble" ]; then preamble_argument=(--preamble "$preamble"); fi
/usr/bin/python3 benchmark/report/make_report.py --run "$run_dir" --data "$data_root" --out "$results_dir" \
  "${micro[@]}" "${preamble_argument[@]}"
