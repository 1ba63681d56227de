#!/usr/bin/env bash
# The paper's applications on the Princeton Segmentation Benchmark, beside their peers:
#   1. the curve skeleton of every model's decomposition beside CGAL's mean curvature flow
#      skeleton (each model in a fresh process): OUT/skeleton.csv;
#   2. our Table 2: the skeleton+profile approximation of one model of each of the
#      paper's kinds, at the paper's two budgets, beside CGAL's variational shape
#      approximation at the same cost and beside the paper's Figure 24 peer (the same
#      approximation and budget along the branches of CGAL's mean curvature flow
#      skeleton): OUT/approximation.csv;
# then OUT/README.md, the summary (benchmark/report/applications_report.py).
#
#   scripts/applications_suite.sh [PSB_ROOT] [OUT] [skeleton|approximation|both]
set -euo pipefail
cd "$(dirname "$0")/.."
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DGCD_BUILD_BENCHMARKS=ON > /dev/null
cmake --build build/release -j "$(nproc)" --target applications_suite
root="${1:-../shared/data/psb}"
out="${2:-benchmark/results/applications}"
what="${3:-both}"
suite=build/release/benchmark/applications_suite
mkdir -p "$out"

if [ "$what" != approximation ]; then
  echo "model,faces,mesh_components,parts,decomposition_seconds,skeleton_seconds,skeleton_vertices,skeleton_components,skeleton_branches,skeleton_centredness,mcf_seconds,mcf_vertices,mcf_components,mcf_branches,mcf_centredness,mcf_status" \
    > "$out/skeleton.csv"
  for off in $(ls "$root/off" | sort -n); do
    if ! "$suite" skeleton "$root/off/$off" >> "$out/skeleton.csv" 2> "$out/last_error.txt"; then
      echo "$off,failed,$(tr ',\n' '  ' < "$out/last_error.txt")" >> "$out/skeleton.csv"
    fi
  done
  rm -f "$out/last_error.txt"
fi

if [ "$what" != skeleton ]; then
  # one model of each kind of the paper's Table 2 and Figure 24, with the number of profile
  # curves of the paper's nearest model: human (Dancer 54), four-legged animal (Wolf 55),
  # chair (Chair 35), table (Figure 24's table, 40), fish (Fish 12), vase (Vase 120),
  # bird (Flamingo 40)
  echo "model,approximation,cylinders,profiles,control_points,parts_left_out,seconds,H,M12,M21,vsa_proxies,vsa_anchors,vsa_triangles,vsa_seconds,vsa_H,vsa_M12,vsa_M21,mcf_axes_skeleton_seconds,mcf_axes_cylinders,mcf_axes_profiles,mcf_axes_control_points,mcf_axes_parts_left_out,mcf_axes_seconds,mcf_axes_H,mcf_axes_M12,mcf_axes_M21" \
    > "$out/approximation.csv"
  for model_and_profiles in 1:54 381:55 101:35 141:40 221:12 361:120 241:40; do
    "$suite" approximation "$root/off/${model_and_profiles%%:*}.off" "${model_and_profiles##*:}" >> "$out/approximation.csv"
  done
fi
/usr/bin/python3 benchmark/report/applications_report.py "$out"
