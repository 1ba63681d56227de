#!/usr/bin/env bash
# Checks that the decomposition gives the same labels with 1, 2 and 8 threads and in two
# separate processes, on MODELS models of the Princeton Segmentation Benchmark (default
# 20, evenly spaced over the ids), with the package's defaults.
#
#   scripts/check_determinism.sh [MODELS] [PSB_ROOT]
#
# Builds benchmark/determinism_check in build/release; writes the labels under
# build/determinism; fails, listing the models, if any two runs differ.
set -euo pipefail
cd "$(dirname "$0")/.."
models="${1:-20}"
psb="${2:-../shared/data/psb}"

bash scripts/install_dependencies.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DGCD_SANITIZE=OFF -DGCD_BUILD_BENCHMARKS=ON > /dev/null
cmake --build build/release --target determinism_check -j"$(nproc)"

mapfile -t all < <(for f in "$psb"/off/*.off; do basename "$f"; done | sort -n | sed "s|^|$psb/off/|")
[ "${#all[@]}" -gt 0 ] || { echo "check_determinism: no model in $psb/off" >&2; exit 1; }
chosen=()
for ((k = 0; k < models; ++k)); do chosen+=("${all[$((k * ${#all[@]} / models))]}"); done

out=build/determinism
rm -rf "$out"
runs=(threads_1 threads_2 threads_8 threads_2_again)
threads=(1 2 8 2)
for r in "${!runs[@]}"; do
  start=$(date +%s)
  build/release/benchmark/determinism_check "${threads[$r]}" "$out/${runs[$r]}" "${chosen[@]}"
  echo "check_determinism: ${runs[$r]}: ${#chosen[@]} models in $(( $(date +%s) - start )) s"
done

different=()
for mesh in "${chosen[@]}"; do
  name="$(basename "$mesh" .off)"
  for r in "${runs[@]:1}"; do
    cmp -s "$out/threads_1/$name.seg" "$out/$r/$name.seg" || different+=("$name ($r)")
  done
done
if [ "${#different[@]}" -gt 0 ]; then
  echo "check_determinism: labels differ from threads_1 on: ${different[*]}" >&2
  exit 1
fi
echo "check_determinism: ${#chosen[@]} models ($(for m in "${chosen[@]}"; do basename "$m" .off; done | tr '\n' ' '| sed 's/ $//')):" \
     "the same labels with 1, 2 and 8 threads and in a second process"
