#!/usr/bin/env bash
# Each example program once on a small real input: exit status 0 and the
# outputs it promises. The same cases run in the normal suite, under
# ASan + UBSan (the programs of the sanitizer build, label examples) and
# under valgrind's memcheck (label valgrind, with HOROPTER_RUN_WRAPPER set
# to the valgrind command line by CTest).
#   program_runs.sh <case> <build dir> <source dir> <data cache>
set -uo pipefail
case_="$1" build="$2" src="$3" cache="$4"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "program_runs $case_: $*" >&2; exit 1; }
# shellcheck disable=SC2206
wrap=(${HOROPTER_RUN_WRAPPER:-})

# run <program + args>: the program under the wrapper, its output in $work/log.
run() {
  echo "program_runs $case_: ${wrap[*]} $*"
  "${wrap[@]}" "$@" >"$work/log" 2>&1
  local rc=$?
  [ "$rc" -eq 0 ] || { tail -n 40 "$work/log"; fail "exit status $rc"; }
}
have() { [ -s "$1" ] || { tail -n 20 "$work/log"; fail "no $(basename "$1")"; }; }

# grey <file> <w> <h>: a textured 8-bit PGM (a diagonal ramp, so ZNCC has something to match).
grey() {
  /usr/bin/python3 -c 'import sys; w, h = int(sys.argv[2]), int(sys.argv[3]); open(sys.argv[1], "wb").write(b"P5\n%d %d\n255\n" % (w, h) + bytes((x * 7 + y * 3 + (x * y) % 13) % 256 for y in range(h) for x in range(w)))' "$@"
}
calib() {
  mat() { printf '%s: !!opencv-matrix\n   rows: %d\n   cols: %d\n   dt: d\n   data: [ %s ]\n' "$1" "$2" "$3" "$4"; }
  {
    printf '%%YAML:1.0\n---\nimage_width: 64\nimage_height: 48\n'
    mat M1 3 3 "50, 0, 32, 0, 50, 24, 0, 0, 1"; mat D1 1 5 "0, 0, 0, 0, 0"
    mat M2 3 3 "50, 0, 32, 0, 50, 24, 0, 0, 1"; mat D2 1 5 "0, 0, 0, 0, 0"
    mat R 3 3 "1, 0, 0, 0, 1, 0, 0, 0, 1"; mat T 3 1 "-0.1, 0, 0"
    mat E 3 3 "0, 0, 0, 0, 0, 0, 0, 0, 0"; mat F 3 3 "0, 0, 0, 0, 0, 0, 0, 0, 0"
  } >"$1"
}
# A small textured scene: a box in front of a stereo head, 160 x 120, 1 s at 10 fps.
scene() {
  cat >"$1" <<JSON
{
  "cameras": [
    {"name": "left", "eye": "left", "width": 160, "height": 120, "fx": 130},
    {"name": "right", "eye": "right", "width": 160, "height": 120, "fx": 130}
  ],
  "objects": [{"type": "box", "center": [3, 0.3, 1.5], "size": [0.8, 0.8, 0.8]}],
  "trajectory": {"fps": 10, "keyframes": [{"t": 0, "position": [0, 0, 1.5]}, {"t": 1, "position": [0.3, 0, 1.5]}]}
}
JSON
}

ex="$build/examples"
case "$case_" in
  cga_demo)
    run "$ex/cga/cga_demo" --out "$work"
    have "$work/demo_summary.txt"; have "$work/motor_path.csv"
    grep -q "all results agree" "$work/demo_summary.txt" || fail "the demo's checks disagree" ;;
  sim_render)
    scene "$work/s.json"
    run "$ex/sim/sim_render" --scene "$work/s.json" --out "$work/seq" --frames 2 --quiet
    have "$work/seq/groundtruth.txt"; have "$work/seq/left/000000.png"; have "$work/seq/info.json" ;;
  slam_run)
    scene "$work/s.json"
    "$ex/sim/sim_render" --scene "$work/s.json" --out "$work/seq" --frames 5 --depth none --quiet || fail "render failed"
    run "$ex/slam/slam_run" --sequence "$work/seq" --out "$work/slam" --frames 5
    have "$work/slam/trajectory.tum"; have "$work/slam/map.bin" ;;
  stereo_landmarks)
    grey "$work/l.pgm" 64 48; grey "$work/r.pgm" 64 48; calib "$work/c.yml"; mkdir -p "$work/out"
    run "$ex/stereo/stereo_landmarks" match --calib "$work/c.yml" --left "$work/l.pgm" --right "$work/r.pgm" --out "$work/out"
    have "$work/out/l_matches.csv"; have "$work/out/l_cloud.ply"; have "$work/out/l_disparity.png" ;;
  binocular_view)
    grey "$work/l.pgm" 64 48; grey "$work/r.pgm" 64 48
    run "$ex/binocular/binocular_view" --left "$work/l.pgm" --right "$work/r.pgm" --focal 50 --baseline 0.1 --out "$work/v"
    [ -n "$(ls -A "$work/v" 2>/dev/null)" ] || fail "nothing written" ;;
  foveation_loop)
    run "$ex/foveation/foveation_loop" --laws pd --frames 4 --window-every 0 --out "$work/f"
    have "$work/f/errors.csv"; have "$work/f/commands.csv" ;;
  sim_pursuit)
    run "$ex/sim/sim_pursuit" --scene "$src/examples/sim/scenes/foveation_moving_object.json" --frames 3 --out "$work/p"
    have "$work/p/groundtruth.txt"
    [ "$(grep -c ' offset ' "$work/log")" -eq 3 ] || fail "not 3 frames" ;;
  cascade_tool)
    [ -f "$cache/recognition/backgrounds/brick.png" ] || { echo "skipped: no $cache/recognition (scripts/fetch-data.sh)"; exit 77; }
    run "$ex/recognition/cascade_tool" detect --cascade "$src/data/cascades/poster_long_tour.xml" \
      --image "$cache/recognition/backgrounds/brick.png" --out "$work/det.png"
    have "$work/det.png" ;;
  detect_landmarks)
    scene "$work/s.json"
    "$ex/sim/sim_render" --scene "$work/s.json" --out "$work/seq" --frames 2 --depth none --quiet || fail "render failed"
    run "$ex/recognition/detect_landmarks" --calib "$work/seq/calib.yml" --left-dir "$work/seq/left" \
      --right-dir "$work/seq/right" --cascade "$src/data/cascades/poster_long_tour.xml" --label poster --out "$work/lm.csv"
    have "$work/lm.csv" ;;
  poster_textures)
    mkdir -p "$work/t"
    run "$ex/recognition/poster_textures" --scene "$src/examples/sim/scenes/long_tour.json" --out "$work/t" --data-cache "$cache"
    [ "$(ls "$work/t" | wc -l)" -ge 5 ] || fail "fewer than 5 textures" ;;
  *) fail "unknown case" ;;
esac
echo "program_runs $case_: passed"
