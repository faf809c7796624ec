#!/usr/bin/env bash
# Quick start 1: install what is missing, build into build/, run the demo.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
horopter_install_deps
horopter_build "$HOROPTER_ROOT/build" -DHOROPTER_BUILD_TESTS=OFF -DHOROPTER_BUILD_BENCH=OFF
out="$HOROPTER_ROOT/build/demo-output"
mkdir -p "$out"
"$HOROPTER_ROOT/build/examples/cga/cga_demo" --out "$out"
echo
echo "horopter demo: outputs are in $out"
