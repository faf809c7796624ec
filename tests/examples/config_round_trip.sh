#!/usr/bin/env bash
# The config round trip of a program: its options printed with
# --print-config and read back with --config FILE give the same run, with
# byte-identical outputs.
#   config_round_trip.sh <program> <build dir> <source dir> <data cache>
# <program>: horopter_sim | horopter_slam | horopter_stereo | horopter_visual_space
# (the horopter program's subcommands).
# Exit 77 (skipped) when the real data a program needs is absent, unless
# CI=true (then it fails).
set -euo pipefail
prog="$1" build="$2" src="$3" cache="$4"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

fail() { echo "config_round_trip $prog: $*" >&2; exit 1; }
need() {  # need <file>: the test's data
  if [ ! -e "$1" ]; then
    [ "${CI:-}" = "true" ] && fail "missing data $1 (scripts/fetch-data.sh)"
    echo "config_round_trip $prog: skipped, missing $1 (scripts/fetch-data.sh)"
    exit 77
  fi
}
# same <dir a> <dir b> [file to leave out]: every file byte-identical.
same() {
  local a="$1" b="$2" skip="${3:-}"
  local na nb
  na=$(cd "$a" && find . -type f | sort) nb=$(cd "$b" && find . -type f | sort)
  [ "$na" = "$nb" ] || fail "the two runs wrote different files"
  local n=0
  while read -r f; do
    [ -n "$skip" ] && [ "$(basename "$f")" = "$skip" ] && continue
    cmp -s "$a/$f" "$b/$f" || fail "$f differs between the run with options and the run with --config"
    n=$((n + 1))
  done <<<"$na"
  [ "$n" -gt 0 ] || fail "no output files"
  echo "config_round_trip $prog: $n files byte-identical"
}
# idempotent <json> <program + args>: --print-config of --config json is json.
idempotent() {
  local json="$1"; shift
  "$@" --config "$json" --print-config >"$work/again.json"
  cmp -s "$json" "$work/again.json" || fail "--print-config --config does not print the file back"
}

scene="$src/examples/sim/scenes/corridor_loop.json"
hor="$build/apps/horopter/horopter"
# The subcommands as commands (one word, for the "$bin" calls below).
h_sim() { "$hor" sim "$@"; }
h_slam() { "$hor" slam "$@"; }
h_stereo() { "$hor" stereo "$@"; }
h_visual_space() { "$hor" visual-space "$@"; }
case "$prog" in
  horopter_sim)
    bin=h_sim
    args=(--frames 6 --step 5 --first 3 --depth pfm --seed 2)
    "$bin" --print-config "${args[@]}" >"$work/c.json"
    idempotent "$work/c.json" "$bin"
    "$bin" --scene "$scene" --out "$work/a" "${args[@]}" --quiet
    "$bin" --scene "$scene" --out "$work/b" --config "$work/c.json" --quiet
    same "$work/a" "$work/b"
    ;;
  horopter_slam)
    h_sim --scene "$scene" --out "$work/seq" --frames 30 --depth none --quiet
    bin=h_slam
    # The defaults, and options changed on the command line.
    for args in "" "--variant motor --max-features 120 --sigma-accel 1.5"; do
      # shellcheck disable=SC2086
      "$bin" --print-config $args >"$work/c.json"
      idempotent "$work/c.json" "$bin"
      rm -rf "$work/a" "$work/b"
      # shellcheck disable=SC2086
      "$bin" --sequence "$work/seq" --out "$work/a" $args --quiet >/dev/null
      "$bin" --sequence "$work/seq" --out "$work/b" --config "$work/c.json" --quiet >/dev/null
      same "$work/a" "$work/b" timings.csv  # wall-clock times: the one output that differs between runs
    done
    ;;
  horopter_stereo)
    d="$cache/stereo/chessboard"
    need "$d/left12.jpg"
    bin=h_stereo
    mkdir -p "$work/pairs" "$work/a" "$work/b"
    for i in 01 02 03 04 05 06; do cp "$d/left$i.jpg" "$d/right$i.jpg" "$work/pairs/"; done
    "$bin" calibrate --pairs "$work/pairs" --out "$work/calib.yml" >/dev/null
    args=(--preset middlebury --dmin 84 --dmax 197 --window 11 --roi 200,100,300,250)
    "$bin" match "${args[@]}" --print-config >"$work/c.json"
    idempotent "$work/c.json" "$bin"
    "$bin" match --calib "$work/calib.yml" --left "$d/left12.jpg" --right "$d/right12.jpg" --out "$work/a" "${args[@]}" >/dev/null
    "$bin" --config "$work/c.json" match --calib "$work/calib.yml" --left "$d/left12.jpg" --right "$d/right12.jpg" --out "$work/b" >/dev/null
    same "$work/a" "$work/b"
    ;;
  horopter_visual_space)
    d="$cache/binocular/aloe"
    need "$d/aloeGT.png"
    bin=h_visual_space
    args=(--focal 3740 --baseline 0.16 --fixation-depth 8 --grid-bins 20)
    "$bin" --print-config "${args[@]}" >"$work/c.json"
    idempotent "$work/c.json" "$bin"
    "$bin" --left "$d/aloeL.jpg" --disparity "$d/aloeGT.png" --out "$work/a" "${args[@]}" >/dev/null
    "$bin" --left "$d/aloeL.jpg" --disparity "$d/aloeGT.png" --out "$work/b" --config "$work/c.json" >/dev/null
    same "$work/a" "$work/b"
    ;;
  *) fail "unknown program" ;;
esac
