#!/usr/bin/env bash
# Bad input to an example program: the run ends with exit status 1 and ONE
# line on stderr that matches the expected message, writes no output file,
# and is not killed by a signal (an uncaught exception aborts: status 134).
#   bad_input.sh <case> <build dir> <source dir> [data cache]
# The cases are the crashes of the programs' robustness review
# (docs/inputs.md states the rules and budgets they check).
set -uo pipefail
case_="$1" build="$2" src="$3" cache="${4:-}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "bad_input $case_: $*" >&2; exit 1; }

# expect <regex> <program + args>: status 1, one stderr line matching regex,
# nothing written to $work/out.
expect() {
  local re="$1"; shift
  mkdir -p "$work/out"
  "$@" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  local lines
  lines=$(wc -l <"$work/stderr")
  echo "bad_input $case_: exit $rc, stderr: $(cat "$work/stderr")"
  [ "$rc" -eq 1 ] || fail "exit status $rc, expected 1"
  [ "$lines" -eq 1 ] || fail "$lines lines on stderr, expected 1"
  grep -Eq -- "$re" "$work/stderr" || fail "stderr does not match: $re"
  [ -z "$(ls -A "$work/out")" ] || fail "files were written: $(ls "$work/out")"
}

# grey <file> <w> <h>: a mid-grey 8-bit PGM (cv::imread reads it).
grey() { { printf 'P5\n%d %d\n255\n' "$2" "$3"; head -c $(($2 * $3)) /dev/zero | tr '\0' '\200'; } >"$1"; }
# calib <file> <M1 data> <R data> <T data>: a stereo calibration without R1 R2 P1 P2 Q.
calib() {
  mat() { printf '%s: !!opencv-matrix\n   rows: %d\n   cols: %d\n   dt: d\n   data: [ %s ]\n' "$1" "$2" "$3" "$4"; }
  {
    printf '%%YAML:1.0\n---\nimage_width: 64\nimage_height: 48\n'
    mat M1 3 3 "$2"; mat D1 1 5 "0, 0, 0, 0, 0"
    mat M2 3 3 "50, 0, 32, 0, 50, 24, 0, 0, 1"; mat D2 1 5 "0, 0, 0, 0, 0"
    mat R 3 3 "$3"; mat T 3 1 "$4"
    mat E 3 3 "0, 0, 0, 0, 0, 0, 0, 0, 0"; mat F 3 3 "0, 0, 0, 0, 0, 0, 0, 0, 0"
  } >"$1"
}
M_OK="50, 0, 32, 0, 50, 24, 0, 0, 1" R_OK="1, 0, 0, 0, 1, 0, 0, 0, 1" T_OK="-0.1, 0, 0"
# match_with <M1> <R> <T>: stereo_landmarks match of two grey images with that calibration.
match_with() {
  mkdir -p "$work/out"
  grey "$work/l.pgm" 64 48; grey "$work/r.pgm" 64 48
  calib "$work/c.yml" "$1" "$2" "$3"
  "$stereo" match --calib "$work/c.yml" --left "$work/l.pgm" --right "$work/r.pgm" --out "$work/out"
}

# scene <file> <camera width> <height> <supersampling> [extra object]: a small sim scene.
scene() {
  cat >"$1" <<JSON
{
  "render": {"supersampling": $4},
  "cameras": [
    {"name": "left", "eye": "left", "width": $2, "height": $3, "fx": 130},
    {"name": "right", "eye": "right", "width": 160, "height": 120, "fx": 130}
  ],
  "objects": [{"type": "box", "center": [3, 0.8, 0.3], "size": [0.5, 0.5, 0.6]}${5:+, $5}],
  "trajectory": {"fps": 10, "keyframes": [{"t": 0, "position": [0, 0, 1.5]}, {"t": 1, "position": [1, 0, 1.5]}]}
}
JSON
}

stereo="$build/examples/stereo/stereo_landmarks"
binocular="$build/examples/binocular/binocular_view"
sim="$build/examples/sim/sim_render"
slam="$build/examples/slam/slam_run"

case "$case_" in
  square_inf)
    expect '^stereo_landmarks: error: .*square_size must be finite, > 0 and <= 1e6 \(inf\)$' \
      "$stereo" calibrate --pairs "$work" --square inf --out "$work/out/c.yml" ;;
  square_inf_chessboard)  # on real chessboard pairs: used to abort in cv::calibrateCamera
    [ -d "$cache/stereo/chessboard" ] || { echo "bad_input $case_: skipped, no $cache/stereo/chessboard (scripts/fetch-data.sh)"; exit 77; }
    expect '^stereo_landmarks: error: .*square_size must be finite, > 0 and <= 1e6 \(inf\)$' \
      "$stereo" calibrate --pairs "$cache/stereo/chessboard" --square inf --out "$work/out/c.yml" ;;
  square_huge)
    expect '^stereo_landmarks: error: .*square_size must be finite, > 0 and <= 1e6 \(1e\+300\)$' \
      "$stereo" calibrate --pairs "$work" --square 1e300 --out "$work/out/c.yml" ;;
  calib_zero_baseline)
    expect '^stereo_landmarks: error: read_calibration: the file is malformed: read_calibration: the baseline \|T\| must be non-zero' \
      match_with "$M_OK" "$R_OK" "0, 0, 0" ;;
  calib_not_rotation)
    expect '^stereo_landmarks: error: read_calibration: .*R must be a rotation' \
      match_with "$M_OK" "2, 0, 0, 0, 2, 0, 0, 0, 2" "$T_OK" ;;
  calib_reflection)
    expect '^stereo_landmarks: error: read_calibration: .*R must be a rotation .*det -1' \
      match_with "$M_OK" "-1, 0, 0, 0, 1, 0, 0, 0, 1" "$T_OK" ;;
  calib_focal)
    expect '^stereo_landmarks: error: read_calibration: .*focal lengths fx, fy of M1 must be > 0' \
      match_with "-50, 0, 32, 0, 50, 24, 0, 0, 1" "$R_OK" "$T_OK" ;;
  calib_ok_control)  # the same files with a good calibration run through (no crash in the helpers)
    match_with "$M_OK" "$R_OK" "$T_OK" >"$work/log" 2>&1 || { cat "$work/log"; fail "the good calibration failed"; }
    ls "$work/out" | grep -q _matches.csv || fail "no matches file" ;;
  sgbm_negative)
    grey "$work/l.pgm" 64 48; grey "$work/r.pgm" 64 48
    expect '^binocular_view: error: binocular_view: num_disparities must be a positive multiple of 16, at most 4096 \(-16\)$' \
      "$binocular" --left "$work/l.pgm" --right "$work/r.pgm" --focal 50 --baseline 0.1 --num-disparities -16 --out "$work/out/v" ;;
  sgbm_not_multiple)
    grey "$work/l.pgm" 64 48; grey "$work/r.pgm" 64 48
    expect '^binocular_view: error: .*num_disparities must be a positive multiple of 16, at most 4096 \(24\)$' \
      "$binocular" --left "$work/l.pgm" --right "$work/r.pgm" --focal 50 --baseline 0.1 --num-disparities 24 --out "$work/out/v" ;;
  grid_bins_huge)  # used to write cortical.png, then die in std::bad_alloc
    grey "$work/l.pgm" 64 48; grey "$work/d.pgm" 64 48
    expect '^binocular_view: error: .*grid_bins must be in \[1, 512\].*\(2000\)$' \
      "$binocular" --left "$work/l.pgm" --disparity "$work/d.pgm" --focal 50 --baseline 0.1 --grid-bins 2000 --out "$work/out/v" ;;
  off_huge_count)  # used to die in std::bad_alloc
    printf 'OFF\n1000000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$work/huge.off"
    scene "$work/s.json" 160 120 1 "{\"type\": \"mesh\", \"path\": \"$work/huge.off\"}"
    expect '^sim_render: error: .*off: the header counts are more than the file can hold .*\(1000000000000 vertices, 1 faces in [0-9]+ bytes\) \[file: .*huge.off\]$' \
      "$sim" --scene "$work/s.json" --out "$work/out/seq" --quiet ;;
  scene_pixel_budget)  # 16384 x 16384 at supersampling 4 used to pass and die allocating
    scene "$work/s.json" 16384 16384 4
    expect '^sim_render: error: .*cameras\[0\]\.width.*budget of 2\^26 rendered pixels' \
      "$sim" --scene "$work/s.json" --out "$work/out/seq" --quiet ;;
  scene_ok_control)  # the same scene at a normal size renders
    scene "$work/s.json" 160 120 1
    "$sim" --scene "$work/s.json" --out "$work/seq" --quiet --frames 1 || fail "the good scene failed" ;;
  image_png_huge)  # a 20000 x 20000 PNG header: refused before decoding (1.2 GB of BGR)
    grey "$work/r.pgm" 64 48
    calib "$work/c.yml" "$M_OK" "$R_OK" "$T_OK"
    printf '\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x00\x4e\x20\x00\x00\x4e\x20\x08\x00\x00\x00\x00\xc6\x1b\x19\xe5' >"$work/big.png"
    expect '^stereo_landmarks: error: read_grey: the image is larger than the budget of 2\^26 pixels \(8192 x 8192\) \(20000x20000\) \[file: .*big.png\]$' \
      "$stereo" match --calib "$work/c.yml" --left "$work/big.png" --right "$work/r.pgm" --out "$work/out" ;;
  image_pgm_huge)  # the same budget from a PNM header, in binocular_view's disparity map
    grey "$work/l.pgm" 64 48
    printf 'P5\n# big\n9000 9000\n255\n' >"$work/d.pgm"
    expect '^binocular_view: error: binocular_view: the image is larger than the budget .*\(9000x9000\) \[file: .*d.pgm\]$' \
      "$binocular" --left "$work/l.pgm" --disparity "$work/d.pgm" --focal 50 --baseline 0.1 --out "$work/out/v" ;;
  landmark_cascade_missing)  # slam_run --landmarks: the cascade is loaded before the sequence is read
    scene "$work/s.json" 160 120 1
    "$sim" --scene "$work/s.json" --out "$work/seq" --quiet --frames 3 || fail "the scene failed"
    expect '^slam_run: error: recognition::resolve_cascade: no cascade file of that name .*horopter_no_such_cascade' \
      "$slam" --sequence "$work/seq" --out "$work/out/run" --landmarks horopter_no_such_cascade ;;
  landmark_cascade_malformed)
    scene "$work/s.json" 160 120 1
    "$sim" --scene "$work/s.json" --out "$work/seq" --quiet --frames 3 || fail "the scene failed"
    printf '<?xml version="1.0"?>\n<opencv_storage><cascade><stageType>BOOST' >"$work/bad.xml"
    expect '^slam_run: error: .*bad\.xml' "$slam" --sequence "$work/seq" --out "$work/out/run" --landmarks "$work/bad.xml" ;;
  *) fail "unknown case" ;;
esac
echo "bad_input $case_: passed"
