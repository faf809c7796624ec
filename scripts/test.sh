#!/usr/bin/env bash
# Quick start 2: install what is missing, fetch the test data from Debian
# packages, build into build/ and run the whole test suite.
#   scripts/test.sh              every test in build/ (Release, -march=native)
#   scripts/test.sh --sanitize   the unit tests again under ASan + UBSan in build-asan/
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
    -DHOROPTER_BUILD_EXAMPLES=OFF
  horopter_build "$dir"
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  ctest --test-dir "$dir" --output-on-failure --no-tests=error -LE "package|integration|examples|foveation_long|recognition_long|slam_long" -j 2
else
  dir="$HOROPTER_ROOT/build"
  horopter_configure "$dir" -DHOROPTER_BUILD_TESTS=ON -DHOROPTER_BUILD_EXAMPLES=ON -DHOROPTER_BUILD_BENCH=ON
  horopter_build "$dir"
  ctest --test-dir "$dir" --output-on-failure --no-tests=error -j 2
fi
