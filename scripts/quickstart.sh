#!/usr/bin/env bash
# The README's first command: installs what is missing, builds the examples and runs
# the main job on the bundled mesh.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install_dependencies.sh
# Ninja for a new build folder (as scripts/test.sh); a folder configured before keeps its own.
generator=()
[ -f build/release/CMakeCache.txt ] || generator=(-G Ninja)
cmake -S . -B build/release "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DGCD_SANITIZE=OFF \
      -DGCD_BUILD_EXAMPLES=ON -DGCD_BUILD_TESTS=OFF -DGCD_BUILD_BENCHMARKS=OFF
cmake --build build/release --target decompose_mesh -j "$(nproc)"
./build/release/examples/Generalized_cylinder_decomposition/decompose_mesh data/t_junction.off build/release/t_junction_parts
