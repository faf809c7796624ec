#!/usr/bin/env bash
# Quick start 2: install what is missing, fetch the test data from Debian
# packages, build into build/ and run the whole test suite.
#   scripts/test.sh              every test in build/ (Release, -march=native) but the
#                                long protocol runs (labels recognition_tables, slam_long);
#                                builds `all` (not the benchmarks: --target benchmarks)
#   scripts/test.sh --long       those long protocol runs alone, in build/ (tens of minutes)
#   scripts/test.sh --sanitize   the unit tests and the programs again under ASan + UBSan in build-asan/
#   scripts/test.sh --valgrind   each program once under valgrind memcheck in build-valgrind/
#                                (default -march: valgrind 3.19 has no AVX-512)
# ctest runs with --no-tests=error: a tree configured without tests fails
# instead of passing with "No tests were found".
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
horopter_install_deps
bash "$HOROPTER_ROOT/scripts/fetch-data.sh"

if [ "${1:-}" = "--sanitize" ]; then
  dir="$HOROPTER_ROOT/build-asan"
  # Sanitized builds use the default -march: g++ 12 reports false -Wmaybe-uninitialized
  # inside the AVX-512 intrinsics headers (GCC PR 105593) at -O1, and -Werror is on in CI.
  horopter_configure "$dir" -DHOROPTER_SANITIZE=ON -DHOROPTER_NATIVE_ARCH=OFF -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DHOROPTER_BUILD_TESTS=ON -DHOROPTER_BUILD_BENCH=OFF \
    -DHOROPTER_BUILD_EXAMPLES=ON
  horopter_build "$dir"
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  # Leaks inside uninstrumented system libraries (Mesa, OpenCV), each with its reason.
  export LSAN_OPTIONS="suppressions=$HOROPTER_ROOT/tests/sanitizers/lsan.supp:print_suppressions=0"
  ctest --test-dir "$dir" --output-on-failure --no-tests=error -LE "package|integration|foveation_long|recognition_long|recognition_tables|slam_long" -j 2
elif [ "${1:-}" = "--valgrind" ]; then
  HOROPTER_DEB_PACKAGES=(valgrind)
  horopter_install_deps
  dir="$HOROPTER_ROOT/build-valgrind"
  horopter_configure "$dir" -DHOROPTER_VALGRIND=ON -DHOROPTER_NATIVE_ARCH=OFF -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DHOROPTER_BUILD_TESTS=ON -DHOROPTER_BUILD_BENCH=OFF -DHOROPTER_BUILD_EXAMPLES=ON -DHOROPTER_BUILD_PYTHON=OFF
  horopter_build "$dir" cga_demo horopter foveation_loop sim_pursuit poster_textures
  ctest --test-dir "$dir" --output-on-failure --no-tests=error -L valgrind -j 2
else
  dir="$HOROPTER_ROOT/build"
  horopter_configure "$dir" -DHOROPTER_BUILD_TESTS=ON -DHOROPTER_BUILD_EXAMPLES=ON -DHOROPTER_BUILD_BENCH=ON
  # `all`: everything the default suite runs. The benchmark programs (no test
  # runs them) and test_slam_long (label slam_long, --long only) are left out
  # of it; --long builds the latter, and CI builds both so that they keep
  # compiling with warnings as errors.
  extra=()
  [ "${1:-}" = "--long" ] && extra=(test_slam_long)
  [ "${CI:-}" = "true" ] && extra=(benchmarks test_slam_long)
  if ((${#extra[@]})); then
    horopter_build "$dir" all "${extra[@]}"
  else
    horopter_build "$dir"
  fi
  # The long protocol runs (the paper's tables, the long tour with and
  # without landmarks) are left to --long: each takes minutes to tens of them.
  if [ "${1:-}" = "--long" ]; then
    ctest --test-dir "$dir" --output-on-failure --no-tests=error -L "recognition_tables|slam_long"
  else
    ctest --test-dir "$dir" --output-on-failure --no-tests=error -LE "recognition_tables|slam_long" -j 2
  fi
fi
