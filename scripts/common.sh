#!/usr/bin/env bash
# Shared by demo.sh and test.sh: configure and build one build tree.
set -euo pipefail
HOROPTER_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$HOROPTER_ROOT/scripts/deps.sh"

# horopter_build <build dir> [extra cmake args...]
horopter_build() {
  local dir="$1"; shift
  local werror=OFF
  [ "${CI:-}" = "true" ] && werror=ON
  cmake -S "$HOROPTER_ROOT" -B "$dir" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release -DHOROPTER_NATIVE_ARCH=ON \
    -DHOROPTER_WERROR="$werror" "$@"
  cmake --build "$dir"
}
