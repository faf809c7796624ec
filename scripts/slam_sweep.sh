#!/usr/bin/env bash
# The slam scene sweep of docs/results.md: examples/sim/scenes/room_loop.json,
# fast_corridor.json and figure8_hall.json, each with sensor seeds 1-3, every
# variant (error_state, quaternion, motor), rendered and run in memory with the
# default options. About 10 minutes in Release on one core; not part of the
# default test run (the integration label runs seed 1 of each scene).
#   scripts/slam_sweep.sh [BUILD_DIR]     (default build/, configured and built
#                                          with tests, e.g. by scripts/test.sh)
# Prints one "[slam] <scene> seed <s> <variant> ..." line per run and fails
# when a run misses its target (error_state ATE <= 1 % of the path, motor ATE
# <= 1.10 x quaternion ATE).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
dir="${1:-$HOROPTER_ROOT/build}"
cmake --build "$dir" --target test_slam_integration
"$dir/tests/slam/test_slam_integration" --gtest_also_run_disabled_tests --gtest_filter='SlamIntegration.DISABLED_SceneSweep'
