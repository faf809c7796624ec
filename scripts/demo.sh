#!/usr/bin/env bash
# Quick start 1: install what is missing, configure build/, build and run the
# demo (only its target is built; scripts/test.sh builds the rest in the same
# tree, before or after this script).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
horopter_install_deps
horopter_configure "$HOROPTER_ROOT/build" -DHOROPTER_BUILD_TESTS=ON -DHOROPTER_BUILD_EXAMPLES=ON
horopter_build "$HOROPTER_ROOT/build" cga_demo
out="$HOROPTER_ROOT/build/demo-output"
mkdir -p "$out"
"$HOROPTER_ROOT/build/examples/cga/cga_demo" --out "$out"
echo
echo "horopter demo: outputs are in $out"
