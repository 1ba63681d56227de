#!/usr/bin/env bash
# The README's first command: installs what is missing, builds the examples and runs
# the main job on the bundled mesh.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install_dependencies.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DGCD_BUILD_TESTS=OFF -DGCD_BUILD_BENCHMARKS=OFF
cmake --build build/release --target measure_cylindricity -j "$(nproc)"
./build/release/examples/Generalized_cylinder_decomposition/measure_cylindricity \
  data/elbow.off data/elbow_axis.polylines.txt build/release/elbow_control_profiles.polylines.txt
