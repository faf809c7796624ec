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
# Further arguments go to the program.
match_with() {
  mkdir -p "$work/out"
  grey "$work/l.pgm" 64 48; grey "$work/r.pgm" 64 48
  calib "$work/c.yml" "$1" "$2" "$3"
  "$stereo" match --calib "$work/c.yml" --left "$work/l.pgm" --right "$work/r.pgm" --out "$work/out" "${@:4}"
}
# chessboard_pairs <dir> <shift>: the real chessboard pairs with MRPT-style
# names (<k>_left.jpg, <k>_right.jpg); right image k is pair (k + shift)'s.
chessboard_pairs() {
  [ -d "$cache/stereo/chessboard" ] || { echo "bad_input $case_: skipped, no $cache/stereo/chessboard (scripts/fetch-data.sh)"; exit 77; }
  mkdir -p "$1"
  local L=("$cache"/stereo/chessboard/left*.jpg) R=("$cache"/stereo/chessboard/right*.jpg) n k
  n=${#L[@]}
  for ((k = 0; k < n; k++)); do
    ln -s "${L[k]}" "$1/$(printf %02d $k)_left.jpg"
    ln -s "${R[(k + $2) % n]}" "$1/$(printf %02d $k)_right.jpg"
  done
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
pursuit="$build/examples/sim/sim_pursuit"
fov="$build/examples/foveation/foveation_loop"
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
  share_zero)  # used to fail only after the CSV, PLY and PNG were written
    expect '^stereo_landmarks: error: stereo_landmarks: share must be in \(0, 1\] \(0\.0+\)$' \
      match_with "$M_OK" "$R_OK" "$T_OK" --share 0 ;;
  dmax_clamped_control)  # --dmax beyond the image width: clamped with a note, the run goes on
    match_with "$M_OK" "$R_OK" "$T_OK" --dmax 100000 >"$work/log" 2>&1 || { cat "$work/log"; fail "the run failed"; }
    grep -q "^note: dmax 100000 is beyond the image width; using 63$" "$work/log" || { cat "$work/log"; fail "no note"; } ;;
  calib_mispaired)  # each right image is the next pair's: used to write RMS 50 px, baseline 5.8 m, exit 0
    chessboard_pairs "$work/pairs" 1
    # Either check may see it first: the calibration that OpenCV converges on
    # is not a lens pair (distortion folding the image), or its RMS is too large.
    expect '^stereo_landmarks: error: (calibrate_chessboard: the calibration is not a camera pair \(stereo RMS [0-9.]+ px, left alone [0-9.]+, right alone [0-9.]+; are the left and right images paired\?\): validate: .*|stereo_landmarks: the stereo RMS reprojection error is above max_rms 5 px \(left alone [0-9.]+ px, right alone [0-9.]+ px\); are the left and right images paired by name\? Nothing written \([0-9.]+\) \[file: .*pairs\])$' \
      "$stereo" calibrate --pairs "$work/pairs" --left-names '*_left' --right-names '*_right' --out "$work/out/c.yml" ;;
  calib_mrpt_names_control)  # the same pairs, paired right: calibrated under 2 px RMS, no warning
    chessboard_pairs "$work/pairs" 0
    "$stereo" calibrate --pairs "$work/pairs" --left-names '*_left' --right-names '*_right' --out "$work/c.yml" \
      >"$work/log" 2>"$work/err" || { cat "$work/log" "$work/err"; fail "the calibration failed"; }
    [ ! -s "$work/err" ] || { cat "$work/err"; fail "stderr is not empty"; }
    grep -Eq '^calibrated from 13 pairs: RMS 0\.[0-9]+ px' "$work/log" || { cat "$work/log"; fail "not 13 pairs under 1 px"; }
    [ -s "$work/c.yml" ] || fail "no calibration written" ;;
  calib_too_few_pairs)  # the reasons are in the one line (they used to be printed only on success)
    [ -d "$cache/stereo/chessboard" ] || { echo "bad_input $case_: skipped, no data"; exit 77; }
    mkdir -p "$work/pairs"
    for k in 01 02; do ln -s "$cache/stereo/chessboard/left$k.jpg" "$work/pairs/left$k.jpg"
      ln -s "$cache/stereo/chessboard/right$k.jpg" "$work/pairs/right$k.jpg"; done
    ln -s "$cache/stereo/chessboard/left03.jpg" "$work/pairs/left03.jpg"
    printf 'not an image' >"$work/pairs/right03.png"
    expect '^stereo_landmarks: error: calibrate_chessboard: fewer than 3 usable chessboard pairs of 3; right03\.png: .+ \(2\)$' \
      "$stereo" calibrate --pairs "$work/pairs" --out "$work/out/c.yml" ;;
  sim_frames_zero)  # used to write an empty sequence
    scene "$work/s.json" 160 120 1
    expect '^sim_render: error: sim_render: frames must be >= 1 \(or -1: all\) \(0\)$' \
      "$sim" --scene "$work/s.json" --out "$work/out/seq" --frames 0 --quiet ;;
  sim_frames_negative)
    scene "$work/s.json" 160 120 1
    expect '^sim_render: error: sim_render: frames must be >= 1 \(or -1: all\) \(-5\)$' \
      "$sim" --scene "$work/s.json" --out "$work/out/seq" --frames -5 --quiet ;;
  sim_first_past_end)  # the scene has 11 frames (1 s at 10 fps)
    scene "$work/s.json" 160 120 1
    expect '^sim_render: error: sim_render: first is past the last frame of the scene \(11 frames\) \(11\)$' \
      "$sim" --scene "$work/s.json" --out "$work/out/seq" --first 11 --quiet ;;
  sim_out_not_empty)  # used to leave stale frames beside the new ground truth
    scene "$work/s.json" 160 120 1
    mkdir -p "$work/seq"; echo keep >"$work/seq/notes.txt"
    expect '^sim_render: error: sim_render: the output folder is not empty \(--overwrite replaces an earlier sequence in it\) \[file: .*seq\]$' \
      "$sim" --scene "$work/s.json" --out "$work/seq" --quiet
    [ "$(ls "$work/seq")" = notes.txt ] || fail "the folder was changed" ;;
  sim_overwrite_not_sequence)  # --overwrite removes only an earlier sequence's parts
    scene "$work/s.json" 160 120 1
    mkdir -p "$work/seq"; echo keep >"$work/seq/notes.txt"
    expect '^sim_render: error: sim_render: --overwrite: the folder does not hold a sim_render sequence' \
      "$sim" --scene "$work/s.json" --out "$work/seq" --overwrite --quiet
    [ "$(ls "$work/seq")" = notes.txt ] || fail "the folder was changed" ;;
  sim_overwrite_control)  # 4 frames, then 2 with --overwrite: 2 images and 2 ground-truth rows, other files kept
    scene "$work/s.json" 160 120 1
    "$sim" --scene "$work/s.json" --out "$work/seq" --frames 4 --quiet || fail "the first render failed"
    echo keep >"$work/seq/notes.txt"
    "$sim" --scene "$work/s.json" --out "$work/seq" --frames 2 --overwrite --quiet || fail "the second render failed"
    [ "$(ls "$work/seq/left" | wc -l)" -eq 2 ] || fail "left/ holds $(ls "$work/seq/left" | wc -l) images, expected 2"
    [ "$(grep -vc '^#' "$work/seq/groundtruth.txt")" -eq 2 ] || fail "groundtruth.txt does not hold 2 rows"
    [ -f "$work/seq/notes.txt" ] || fail "a file the sequence does not own was removed" ;;
  pursuit_camera)  # --camera out of range used to end in std::out_of_range
    scene "$work/s.json" 160 120 1
    expect '^sim_pursuit: error: sim_pursuit: --camera is not a camera of the scene \(2 cameras\) \(5\) \[file: .*s.json\]$' \
      "$pursuit" --scene "$work/s.json" --camera 5 ;;
  foveation_frames_zero)  # used to run the scene's whole length
    expect '^foveation_loop: error: foveation_loop: --frames must be >= 1 \(or -1: the scene.s\) \(0\)$' \
      "$fov" --frames 0 --out "$work/out/f" ;;
  binocular_focal_inf)  # used to report "0 points" and exit 0
    grey "$work/l.pgm" 64 48; grey "$work/r.pgm" 64 48
    expect '^binocular_view: error: binocular_view: focal must be finite \(inf\)$' \
      "$binocular" --left "$work/l.pgm" --right "$work/r.pgm" --focal inf --baseline 0.1 --out "$work/out/v" ;;
  binocular_cx_nan)
    grey "$work/l.pgm" 64 48; grey "$work/r.pgm" 64 48
    expect '^binocular_view: error: binocular_view: cx must be finite \(-?nan\)$' \
      "$binocular" --left "$work/l.pgm" --right "$work/r.pgm" --focal 50 --cx nan --baseline 0.1 --out "$work/out/v" ;;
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
  slam_frames_zero)  # used to run no frame and write empty outputs with exit 0
    expect '^slam_run: error: slam_run: --frames must be >= 1 \(or -1: all\) \(0\)$' \
      "$slam" --sequence "$work" --out "$work/out/s" --frames 0 ;;
  slam_max_features_zero)  # used to run without a map (dead reckoning) without a word
    expect '^slam_run: error: FilterOptions: max_features must be >= 1 \(0\)$' \
      "$slam" --sequence "$work" --out "$work/out/s" --max-features 0 ;;
  scene_cx_huge)  # a principal point of 1e300 rendered blank images with exit 0
    scene "$work/s.json" 160 120 1
    sed -i '0,/"fx": 130}/s//"fx": 130, "cx": 1e300}/' "$work/s.json"
    expect '^sim_render: error: .*cameras\[0\]\.cx.*must be in \[-width, 2 width\]' \
      "$sim" --scene "$work/s.json" --out "$work/out/seq" --quiet ;;
  scene_fx_tiny)
    scene "$work/s.json" 160 120 1
    sed -i '0,/"fx": 130}/s//"fx": 1e-300}/' "$work/s.json"
    expect '^sim_render: error: .*cameras\[0\]\.fx.*must be in \[1, 1e6\] pixels' \
      "$sim" --scene "$work/s.json" --out "$work/out/seq" --quiet ;;
  scene_depth_range)  # near 1e-300, far 1e300: the depth test cannot order surfaces
    scene "$work/s.json" 160 120 1
    sed -i 's/"render": {"supersampling": 1}/"render": {"supersampling": 1, "near": 1e-300, "far": 10}/' "$work/s.json"
    expect '^sim_render: error: .*render\.near.*must be at least 1e-6 m' \
      "$sim" --scene "$work/s.json" --out "$work/out/seq" --quiet ;;
  *) fail "unknown case" ;;
esac
echo "bad_input $case_: passed"
