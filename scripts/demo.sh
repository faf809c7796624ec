#!/usr/bin/env bash
# Quick start 1: install what is missing, configure build/, build the
# horopter program and run `horopter demo`: the whole perception system on
# its embedded scene (docs/demo.md), into build/demo-output (index.html,
# summary.json, plots, trajectories, map). Only the program's target is
# built; scripts/test.sh builds the rest in the same tree, before or after
# this script. Exit status: the demo's (0: every figure inside its bound).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
horopter_install_deps
horopter_configure "$HOROPTER_ROOT/build" -DHOROPTER_BUILD_TESTS=ON -DHOROPTER_BUILD_EXAMPLES=ON
horopter_build "$HOROPTER_ROOT/build" horopter
out="$HOROPTER_ROOT/build/demo-output"
"$HOROPTER_ROOT/build/apps/horopter/horopter" demo --out "$out" --overwrite
echo
echo "horopter demo: open $out/index.html (summary.json has every figure beside its bound)"
