#!/usr/bin/env bash
# Installs the Debian packages the project builds with, only those that are missing.
# Runs as root (or through sudo when it is there); safe to run again.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache
  libcgal-dev libeigen3-dev libboost-dev libgmp-dev libmpfr-dev libtbb-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libtinygltf-dev
  doxygen
)
# `--report` adds what the benchmark's report generator plots with (Debian's Python); the
# tests, which run the generator, ask for it too. `--fuzzer` adds clang and its libFuzzer
# runtime (scripts/fuzz.sh). `--viewer` adds Node.js with npm (scripts/install_viewer.sh
# installs the viewer's npm packages) and Chromium for the viewer's browser test.
# `--python` adds what the Python module builds and is tested with: pybind11, numpy, pytest,
# and Dask distributed for its data-set runner (tools/python).
for argument in "$@"; do
  case "$argument" in
    --report) packages+=(python3 python3-matplotlib) ;;
    --fuzzer) packages+=(clang libclang-rt-14-dev) ;;
    --python) packages+=(python3 python3-dev python3-numpy pybind11-dev python3-pytest python3-distributed python3-dask) ;;
    --viewer)
      packages+=(chromium)
      # Debian's nodejs and npm, unless a Node.js with its npm is there already (this kind of
      # machine ships one whose nodejs package conflicts with Debian's npm)
      if ! command -v node > /dev/null || ! command -v npm > /dev/null; then packages+=(nodejs npm); fi ;;
    *) echo "usage: scripts/install_dependencies.sh [--report] [--fuzzer] [--viewer] [--python]" >&2; exit 2 ;;
  esac
done

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install_dependencies: every package is already installed"
  exit 0
fi

run_as_root=()
if [ "$(id -u)" -ne 0 ]; then run_as_root=(sudo); fi

echo "install_dependencies: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${run_as_root[@]}" apt-get update -qq
"${run_as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
