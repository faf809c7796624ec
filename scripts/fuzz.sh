#!/usr/bin/env bash
# Builds the parsers' libFuzzer targets with clang (ASan + UBSan, everything
# instrumented: HOROPTER_FUZZ=ON in build-fuzz/) and fuzzes each for N
# seconds, one after the other (docs/fuzzing.md).
#   scripts/fuzz.sh                 every target, 120 s each
#   scripts/fuzz.sh 600 mesh pfm    those targets, 600 s each
#   scripts/fuzz.sh --ci            CI's run (.ci/run): installs clang-14 if
#                                   missing, then every target for a fixed
#                                   number of mutations with seed 1 (ctest
#                                   label libfuzzer; HOROPTER_FUZZ_RUNS, 20000)
# Each target starts from its committed corpus (fuzz/corpus/<target>/, read
# only) and keeps what it finds in build-fuzz/fuzz-corpus/<target>/; a crash,
# leak, sanitizer report, uncaught exception, timeout (> 10 s an input) or an
# input that takes more than 2 GB is written to build-fuzz/findings/<target>/
# and makes the script exit 1 after the remaining targets have run. A finding
# that is fixed goes into fuzz/corpus/<target>/ as a regression input.
# Environment: CXX (default clang++-14), JOBS (build jobs, default 2).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ci=0
if [ "${1:-}" = "--ci" ]; then
  ci=1
  shift
  # The fuzzing compiler is not in the build's package list (deps.sh): the
  # library builds with g++; clang-14 brings libFuzzer (libclang-rt-14-dev).
  source "$root/scripts/deps.sh"
  HOROPTER_DEB_PACKAGES=(clang-14 libclang-rt-14-dev)
  horopter_install_deps
fi
seconds="${1:-120}"
shift || true
all=(scene_json options_json stereo_calibration slam_map sequence_files mesh cascade_xml jet_model pfm image_header)
targets=("$@")
((${#targets[@]})) || targets=("${all[@]}")
cxx="${CXX:-clang++-14}"
command -v "$cxx" >/dev/null || { echo "fuzz.sh: $cxx not found (apt-get install clang-14 libclang-rt-14-dev)" >&2; exit 1; }
dir="$root/build-fuzz"
cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DCMAKE_CXX_COMPILER="$cxx" \
  -DHOROPTER_FUZZ=ON -DHOROPTER_BUILD_TESTS=OFF -DHOROPTER_BUILD_EXAMPLES=OFF -DHOROPTER_BUILD_BENCH=OFF \
  -DHOROPTER_BUILD_PYTHON=OFF -DHOROPTER_ENABLE_MODULES="cga;camera;stereo;sim;slam;recognition" >/dev/null
cmake --build "$dir" -j "${JOBS:-2}" --target "${targets[@]/#/fuzz_}"
if ((ci)); then
  [ -z "${HOROPTER_FUZZ_RUNS:-}" ] || cmake -S "$root" -B "$dir" -DHOROPTER_FUZZ_RUNS="$HOROPTER_FUZZ_RUNS" >/dev/null
  exec ctest --test-dir "$dir" -L libfuzzer --output-on-failure --no-tests=error -j 2
fi
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
for t in "${targets[@]}"; do
  work="$dir/fuzz-corpus/$t" findings="$dir/findings/$t"
  mkdir -p "$work" "$findings"
  echo "== fuzz_$t: $seconds s"
  if ! "$dir/fuzz/fuzz_$t" -max_total_time="$seconds" -rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=10 \
      -print_final_stats=1 -artifact_prefix="$findings/" "$work" "$root/fuzz/corpus/$t" 2>"$findings/log.txt"; then
    echo "fuzz_$t: FINDING (build-fuzz/findings/$t/, log.txt)"
    tail -n 30 "$findings/log.txt"
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|cov:" "$findings/log.txt" | tail -n 3 || true
done
exit "$status"
