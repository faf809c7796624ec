#!/usr/bin/env bash
# Shared by demo.sh and test.sh: configure and build one build tree.
set -euo pipefail
HOROPTER_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$HOROPTER_ROOT/scripts/deps.sh"
# The Python package is built for Debian's python3, the one pybind11-dev,
# python3-numpy and python3-pytest are built for, whatever python3 comes first
# on PATH (a pyenv or venv one would lack them or have another ABI).
HOROPTER_PYTHON=/usr/bin/python3

# horopter_configure <build dir> [extra cmake args...]
# Release, -march=native, warnings as errors when CI=true. Tests, examples and
# benchmarks are configured in every tree the scripts make (the project's
# default when it is the top-level project), so that demo.sh and test.sh can
# share build/ in either order: the demo builds only its own target, the test
# script builds `all` (everything but the benchmarks and test_slam_long) and
# runs every test of the default suite.
horopter_configure() {
  local dir="$1"; shift
  local werror=OFF
  [ "${CI:-}" = "true" ] && werror=ON
  cmake -S "$HOROPTER_ROOT" -B "$dir" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release -DHOROPTER_NATIVE_ARCH=ON \
    -DHOROPTER_WERROR="$werror" -DPython_EXECUTABLE="$HOROPTER_PYTHON" "$@"
}

# horopter_build <build dir> [targets...]: builds the given targets (default: all).
horopter_build() {
  local dir="$1"; shift
  if (($#)); then
    cmake --build "$dir" --target "$@"
  else
    cmake --build "$dir"
  fi
}
