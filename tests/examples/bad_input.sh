#!/usr/bin/env bash
# Bad input to a program (the horopter program's subcommands, the examples): the run ends with exit status 1 and ONE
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
# shellcheck source=tests/examples/test_files.sh
source "$(dirname "${BASH_SOURCE[0]}")/test_files.sh"
calib() { calib_yaml "$@"; }
# match_with <M1> <R> <T>: horopter stereo match of two grey images with that calibration.
# Further arguments go to the program.
match_with() {
  mkdir -p "$work/out"
  grey "$work/l.pgm" 64 48; grey "$work/r.pgm" 64 48
  calib "$work/c.yml" "$1" "$2" "$3"
  h_stereo match --calib "$work/c.yml" --left "$work/l.pgm" --right "$work/r.pgm" --out "$work/out" "${@:4}"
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

hor="$build/apps/horopter/horopter"
h_stereo() { "$hor" stereo "$@"; }
h_visual_space() { "$hor" visual-space "$@"; }
h_sim() { "$hor" sim "$@"; }
h_slam() { "$hor" slam "$@"; }
pursuit="$build/examples/sim/sim_pursuit"
fov="$build/examples/foveation/foveation_loop"

case "$case_" in
  square_inf)
    expect '^horopter stereo: error: .*square_size must be finite, > 0 and <= 1e6 \(inf\)$' \
      h_stereo calibrate --pairs "$work" --square inf --out "$work/out/c.yml" ;;
  square_inf_chessboard)  # on real chessboard pairs: used to abort in cv::calibrateCamera
    [ -d "$cache/stereo/chessboard" ] || { echo "bad_input $case_: skipped, no $cache/stereo/chessboard (scripts/fetch-data.sh)"; exit 77; }
    expect '^horopter stereo: error: .*square_size must be finite, > 0 and <= 1e6 \(inf\)$' \
      h_stereo calibrate --pairs "$cache/stereo/chessboard" --square inf --out "$work/out/c.yml" ;;
  square_huge)
    expect '^horopter stereo: error: .*square_size must be finite, > 0 and <= 1e6 \(1e\+300\)$' \
      h_stereo calibrate --pairs "$work" --square 1e300 --out "$work/out/c.yml" ;;
  calib_zero_baseline)
    expect '^horopter stereo: error: read_calibration: the file is malformed: read_calibration: the baseline \|T\| must be non-zero' \
      match_with "$M_OK" "$R_OK" "0, 0, 0" ;;
  calib_not_rotation)
    expect '^horopter stereo: error: read_calibration: .*R must be a rotation' \
      match_with "$M_OK" "2, 0, 0, 0, 2, 0, 0, 0, 2" "$T_OK" ;;
  calib_reflection)
    expect '^horopter stereo: error: read_calibration: .*R must be a rotation .*det -1' \
      match_with "$M_OK" "-1, 0, 0, 0, 1, 0, 0, 0, 1" "$T_OK" ;;
  calib_focal)
    expect '^horopter stereo: error: read_calibration: .*focal lengths fx, fy of M1 must be > 0' \
      match_with "-50, 0, 32, 0, 50, 24, 0, 0, 1" "$R_OK" "$T_OK" ;;
  calib_ok_control)  # the same files with a good calibration run through (no crash in the helpers)
    match_with "$M_OK" "$R_OK" "$T_OK" >"$work/log" 2>&1 || { cat "$work/log"; fail "the good calibration failed"; }
    ls "$work/out" | grep -q _matches.csv || fail "no matches file" ;;
  sgbm_negative)
    grey "$work/l.pgm" 64 48; grey "$work/r.pgm" 64 48
    expect '^horopter visual-space: error: num_disparities must be a positive multiple of 16, at most 4096 \(-16\)$' \
      h_visual_space --left "$work/l.pgm" --right "$work/r.pgm" --focal 50 --baseline 0.1 --num-disparities -16 --out "$work/out/v" ;;
  sgbm_not_multiple)
    grey "$work/l.pgm" 64 48; grey "$work/r.pgm" 64 48
    expect '^horopter visual-space: error: .*num_disparities must be a positive multiple of 16, at most 4096 \(24\)$' \
      h_visual_space --left "$work/l.pgm" --right "$work/r.pgm" --focal 50 --baseline 0.1 --num-disparities 24 --out "$work/out/v" ;;
  grid_bins_huge)  # used to write cortical.png, then die in std::bad_alloc
    grey "$work/l.pgm" 64 48; grey "$work/d.pgm" 64 48
    expect '^horopter visual-space: error: .*grid_bins must be in \[1, 512\].*\(2000\)$' \
      h_visual_space --left "$work/l.pgm" --disparity "$work/d.pgm" --focal 50 --baseline 0.1 --grid-bins 2000 --out "$work/out/v" ;;
  off_huge_count)  # used to die in std::bad_alloc
    printf 'OFF\n1000000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$work/huge.off"
    scene "$work/s.json" 160 120 1 "{\"type\": \"mesh\", \"path\": \"$work/huge.off\"}"
    expect '^horopter sim: error: .*off: the header counts are more than the file can hold .*\(1000000000000 vertices, 1 faces in [0-9]+ bytes\) \[file: .*huge.off\]$' \
      h_sim --scene "$work/s.json" --out "$work/out/seq" --quiet ;;
  scene_pixel_budget)  # 16384 x 16384 at supersampling 4 used to pass and die allocating
    scene "$work/s.json" 16384 16384 4
    expect '^horopter sim: error: .*cameras\[0\]\.width.*budget of 2\^26 rendered pixels' \
      h_sim --scene "$work/s.json" --out "$work/out/seq" --quiet ;;
  scene_ok_control)  # the same scene at a normal size renders
    scene "$work/s.json" 160 120 1
    h_sim --scene "$work/s.json" --out "$work/seq" --quiet --frames 1 || fail "the good scene failed" ;;
  image_png_huge)  # a 20000 x 20000 PNG header: refused before decoding (1.2 GB of BGR)
    grey "$work/r.pgm" 64 48
    calib "$work/c.yml" "$M_OK" "$R_OK" "$T_OK"
    printf '\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x00\x4e\x20\x00\x00\x4e\x20\x08\x00\x00\x00\x00\xc6\x1b\x19\xe5' >"$work/big.png"
    expect '^horopter stereo: error: read_grey: the image is larger than the budget of 2\^26 pixels \(8192 x 8192\) \(20000x20000\) \[file: .*big.png\]$' \
      h_stereo match --calib "$work/c.yml" --left "$work/big.png" --right "$work/r.pgm" --out "$work/out" ;;
  image_pgm_huge)  # the same budget from a PNM header, in horopter visual-space's disparity map
    grey "$work/l.pgm" 64 48
    printf 'P5\n# big\n9000 9000\n255\n' >"$work/d.pgm"
    expect '^horopter visual-space: error: the image is larger than the budget .*\(9000x9000\) \[file: .*d.pgm\]$' \
      h_visual_space --left "$work/l.pgm" --disparity "$work/d.pgm" --focal 50 --baseline 0.1 --out "$work/out/v" ;;
  share_zero)  # used to fail only after the CSV, PLY and PNG were written
    expect '^horopter stereo: error: share must be in \(0, 1\] \(0\.0+\)$' \
      match_with "$M_OK" "$R_OK" "$T_OK" --share 0 ;;
  dmax_clamped_control)  # --dmax beyond the image width: clamped with a note, the run goes on
    match_with "$M_OK" "$R_OK" "$T_OK" --dmax 100000 >"$work/log" 2>&1 || { cat "$work/log"; fail "the run failed"; }
    grep -q "^note: dmax 100000 is beyond the image width; using 63$" "$work/log" || { cat "$work/log"; fail "no note"; } ;;
  calib_mispaired)  # each right image is the next pair's: used to write RMS 50 px, baseline 5.8 m, exit 0
    chessboard_pairs "$work/pairs" 1
    # Either check may see it first: the calibration that OpenCV converges on
    # is not a lens pair (distortion folding the image), or its RMS is too large.
    expect '^horopter stereo: error: (calibrate_chessboard: the calibration is not a camera pair \(stereo RMS [0-9.]+ px, left alone [0-9.]+, right alone [0-9.]+; are the left and right images paired\?\): validate: .*|horopter stereo: the stereo RMS reprojection error is above max_rms 5 px \(left alone [0-9.]+ px, right alone [0-9.]+ px\); are the left and right images paired by name\? Nothing written \([0-9.]+\) \[file: .*pairs\])$' \
      h_stereo calibrate --pairs "$work/pairs" --left-names '*_left' --right-names '*_right' --out "$work/out/c.yml" ;;
  calib_mrpt_names_control)  # the same pairs, paired right: calibrated under 2 px RMS, no warning
    chessboard_pairs "$work/pairs" 0
    h_stereo calibrate --pairs "$work/pairs" --left-names '*_left' --right-names '*_right' --out "$work/c.yml" \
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
    expect '^horopter stereo: error: calibrate_chessboard: fewer than 3 usable chessboard pairs of 3; right03\.png: .+ \(2\)$' \
      h_stereo calibrate --pairs "$work/pairs" --out "$work/out/c.yml" ;;
  sim_frames_zero)  # used to write an empty sequence
    scene "$work/s.json" 160 120 1
    expect '^horopter sim: error: frames must be >= 1 \(or -1: all\) \(0\)$' \
      h_sim --scene "$work/s.json" --out "$work/out/seq" --frames 0 --quiet ;;
  sim_frames_negative)
    scene "$work/s.json" 160 120 1
    expect '^horopter sim: error: frames must be >= 1 \(or -1: all\) \(-5\)$' \
      h_sim --scene "$work/s.json" --out "$work/out/seq" --frames -5 --quiet ;;
  sim_first_past_end)  # the scene has 11 frames (1 s at 10 fps)
    scene "$work/s.json" 160 120 1
    expect '^horopter sim: error: first is past the last frame of the scene \(11 frames\) \(11\)$' \
      h_sim --scene "$work/s.json" --out "$work/out/seq" --first 11 --quiet ;;
  sim_out_not_empty)  # used to leave stale frames beside the new ground truth
    scene "$work/s.json" 160 120 1
    mkdir -p "$work/seq"; echo keep >"$work/seq/notes.txt"
    expect '^horopter sim: error: the output folder is not empty \(--overwrite replaces an earlier sequence in it\) \[file: .*seq\]$' \
      h_sim --scene "$work/s.json" --out "$work/seq" --quiet
    [ "$(ls "$work/seq")" = notes.txt ] || fail "the folder was changed" ;;
  sim_overwrite_not_sequence)  # --overwrite removes only an earlier sequence's parts
    scene "$work/s.json" 160 120 1
    mkdir -p "$work/seq"; echo keep >"$work/seq/notes.txt"
    expect '^horopter sim: error: --overwrite: the folder does not hold a horopter sim sequence' \
      h_sim --scene "$work/s.json" --out "$work/seq" --overwrite --quiet
    [ "$(ls "$work/seq")" = notes.txt ] || fail "the folder was changed" ;;
  sim_overwrite_control)  # 4 frames, then 2 with --overwrite: 2 images and 2 ground-truth rows, other files kept
    scene "$work/s.json" 160 120 1
    h_sim --scene "$work/s.json" --out "$work/seq" --frames 4 --quiet || fail "the first render failed"
    echo keep >"$work/seq/notes.txt"
    h_sim --scene "$work/s.json" --out "$work/seq" --frames 2 --overwrite --quiet || fail "the second render failed"
    [ "$(ls "$work/seq/left" | wc -l)" -eq 2 ] || fail "left/ holds $(ls "$work/seq/left" | wc -l) images, expected 2"
    [ "$(grep -vc '^#' "$work/seq/groundtruth.txt")" -eq 2 ] || fail "groundtruth.txt does not hold 2 rows"
    [ -f "$work/seq/notes.txt" ] || fail "a file the sequence does not own was removed" ;;
  pursuit_camera)  # --camera out of range used to end in std::out_of_range
    scene "$work/s.json" 160 120 1
    expect '^sim_pursuit: error: --camera is not a camera of the scene \(2 cameras\) \(5\) \[file: .*s.json\]$' \
      "$pursuit" --scene "$work/s.json" --camera 5 ;;
  pursuit_out_not_empty)  # used to write its frames beside whatever the folder held
    scene "$work/s.json" 160 120 1
    mkdir -p "$work/p"; echo keep >"$work/p/notes.txt"
    expect '^sim_pursuit: error: --out must be a new or empty folder \[file: .*p\]$' \
      "$pursuit" --scene "$work/s.json" --out "$work/p" --frames 2
    [ "$(ls "$work/p")" = notes.txt ] || fail "the folder was changed" ;;
  foveation_frames_zero)  # used to run the scene's whole length
    expect '^foveation_loop: error: --frames must be >= 1 \(or -1: the scene.s\) \(0\)$' \
      "$fov" --frames 0 --out "$work/out/f" ;;
  binocular_focal_inf)  # used to report "0 points" and exit 0
    grey "$work/l.pgm" 64 48; grey "$work/r.pgm" 64 48
    expect '^horopter visual-space: error: focal must be finite \(inf\)$' \
      h_visual_space --left "$work/l.pgm" --right "$work/r.pgm" --focal inf --baseline 0.1 --out "$work/out/v" ;;
  binocular_cx_nan)
    grey "$work/l.pgm" 64 48; grey "$work/r.pgm" 64 48
    expect '^horopter visual-space: error: cx must be finite \(-?nan\)$' \
      h_visual_space --left "$work/l.pgm" --right "$work/r.pgm" --focal 50 --cx nan --baseline 0.1 --out "$work/out/v" ;;
  landmark_cascade_missing)  # horopter slam --landmarks: the cascade is loaded before the sequence is read
    scene "$work/s.json" 160 120 1
    h_sim --scene "$work/s.json" --out "$work/seq" --quiet --frames 3 || fail "the scene failed"
    expect '^horopter slam: error: recognition::resolve_cascade: no cascade file of that name .*horopter_no_such_cascade' \
      h_slam --sequence "$work/seq" --out "$work/out/run" --landmarks horopter_no_such_cascade ;;
  landmark_cascade_malformed)
    scene "$work/s.json" 160 120 1
    h_sim --scene "$work/s.json" --out "$work/seq" --quiet --frames 3 || fail "the scene failed"
    printf '<?xml version="1.0"?>\n<opencv_storage><cascade><stageType>BOOST' >"$work/bad.xml"
    expect '^horopter slam: error: .*bad\.xml' h_slam --sequence "$work/seq" --out "$work/out/run" --landmarks "$work/bad.xml" ;;
  slam_frames_zero)  # used to run no frame and write empty outputs with exit 0
    expect '^horopter slam: error: --frames must be >= 1 \(or -1: all\) \(0\)$' \
      h_slam --sequence "$work" --out "$work/out/s" --frames 0 ;;
  slam_max_features_zero)  # used to run without a map (dead reckoning) without a word
    expect '^horopter slam: error: FilterOptions: max_features must be >= 1 \(0\)$' \
      h_slam --sequence "$work" --out "$work/out/s" --max-features 0 ;;
  scene_cx_huge)  # a principal point of 1e300 rendered blank images with exit 0
    scene "$work/s.json" 160 120 1
    sed -i '0,/"fx": 130}/s//"fx": 130, "cx": 1e300}/' "$work/s.json"
    expect '^horopter sim: error: .*cameras\[0\]\.cx.*must be in \[-width, 2 width\]' \
      h_sim --scene "$work/s.json" --out "$work/out/seq" --quiet ;;
  scene_fx_tiny)
    scene "$work/s.json" 160 120 1
    sed -i '0,/"fx": 130}/s//"fx": 1e-300}/' "$work/s.json"
    expect '^horopter sim: error: .*cameras\[0\]\.fx.*must be in \[1, 1e6\] pixels' \
      h_sim --scene "$work/s.json" --out "$work/out/seq" --quiet ;;
  scene_depth_range)  # near 1e-300, far 1e300: the depth test cannot order surfaces
    scene "$work/s.json" 160 120 1
    sed -i 's/"render": {"supersampling": 1}/"render": {"supersampling": 1, "near": 1e-300, "far": 10}/' "$work/s.json"
    expect '^horopter sim: error: .*render\.near.*must be at least 1e-6 m' \
      h_sim --scene "$work/s.json" --out "$work/out/seq" --quiet ;;
  retina_missing_image)
    expect '^horopter retina: error: the image file does not exist \[file: .*none\.png\]$' \
      "$hor" retina --image "$work/none.png" --out "$work/out/r" ;;
  retina_not_an_image)  # the folder's second image cannot be decoded: nothing written for the first either
    mkdir -p "$work/imgs"; grey "$work/imgs/a.pgm" 64 48; printf 'not an image' >"$work/imgs/b.png"
    expect '^horopter retina: error: the image file cannot be decoded \[file: .*b\.png\]$' \
      "$hor" retina --images "$work/imgs" --out "$work/out/r" ;;
  retina_size_huge)  # checked before any image is read
    grey "$work/l.pgm" 64 48
    expect '^horopter retina: error: --width and --height must be in \[1, 8192\] \(100000x320\)$' \
      "$hor" retina --image "$work/l.pgm" --width 100000 --out "$work/out/r" ;;
  retina_empty_folder)
    mkdir -p "$work/imgs"; printf 'text' >"$work/imgs/notes.txt"
    expect '^horopter retina: error: the folder holds no image .*\[file: .*imgs\]$' \
      "$hor" retina --images "$work/imgs" --out "$work/out/r" ;;
  retina_same_stem)  # a.png and a.pgm would both write a_cortical.png
    mkdir -p "$work/imgs"; grey "$work/imgs/a.pgm" 64 48; cp "$work/imgs/a.pgm" "$work/imgs/a.bmp"
    expect '^horopter retina: error: two images have the same name without the extension' \
      "$hor" retina --images "$work/imgs" --out "$work/out/r" ;;
  retina_fovea_outside)  # checked per image, before anything is written
    grey "$work/l.pgm" 64 48
    expect '^horopter retina: error: --fovea is outside the image \(64x48\) \(64\.0+,10\.0+\) \[file: .*l\.pgm\]$' \
      "$hor" retina --image "$work/l.pgm" --fovea 64,10 --out "$work/out/r" ;;
  retina_alpha_zero)
    grey "$work/l.pgm" 64 48
    expect '^horopter retina: error: --wedge-alphas must be in \(0, 1\] \(0\.0+\)$' \
      "$hor" retina --image "$work/l.pgm" --wedge-alphas 0,0.35,0.3 --out "$work/out/r" ;;
  recognize_missing_model)
    mkdir -p "$work/data/a"; grey "$work/data/a/0.pgm" 64 48
    expect '^horopter recognize: error: .*none\.yml' \
      "$hor" recognize test --model "$work/none.yml" --data "$work/data" --predictions "$work/out/p.csv" ;;
  landmarks_scale_factor)
    grey "$work/l.pgm" 64 48
    expect '^horopter landmarks: error: --scale-factor must be > 1 \(1\.0+\)$' \
      "$hor" landmarks detect --cascade "$src/data/cascades/poster_long_tour.xml" --image "$work/l.pgm" \
      --scale-factor 1 --out "$work/out/d.png" ;;
  locate_missing_calib)
    mkdir -p "$work/l" "$work/r"; grey "$work/l/0.png" 64 48; grey "$work/r/0.png" 64 48
    expect '^horopter landmarks: error: .*none\.yml' \
      "$hor" landmarks locate --calib "$work/none.yml" --left-dir "$work/l" --right-dir "$work/r" --out "$work/out/lm.csv" ;;
  locate_pose_rows)  # a rendered sequence's 2-row pose files for 1 pair
    scene "$work/s.json" 160 120 1
    h_sim --scene "$work/s.json" --out "$work/seq" --quiet --frames 2 --depth none || fail "the scene failed"
    mkdir -p "$work/l" "$work/r"; cp "$work/seq/left/000000.png" "$work/l/"; cp "$work/seq/right/000000.png" "$work/r/"
    expect '^horopter landmarks: error: horopter landmarks locate: the pose files need one row per pair \(2, 2 for 1\)$' \
      "$hor" landmarks locate --calib "$work/seq/calib.yml" --left-dir "$work/l" --right-dir "$work/r" \
      --head-left "$work/seq/head_T_left.txt" --head-right "$work/seq/head_T_right.txt" \
      --cascade "$src/data/cascades/poster_long_tour.xml" --label poster --out "$work/out/lm.csv" ;;
  horopter_unknown_subcommand)  # the top level: exit 2 (a usage error), one line
    "$hor" simulate --scene x >"$work/stdout" 2>"$work/stderr"; rc=$?
    echo "bad_input $case_: exit $rc, stderr: $(cat "$work/stderr")"
    [ "$rc" -eq 2 ] || fail "exit status $rc, expected 2"
    [ "$(cat "$work/stderr")" = "horopter: unknown subcommand 'simulate' (horopter --help lists them)" ] || fail "wrong message"
    [ ! -s "$work/stdout" ] || fail "stdout is not empty" ;;
  horopter_no_subcommand)  # the help on stderr, exit 2
    "$hor" >"$work/stdout" 2>"$work/stderr"; rc=$?
    [ "$rc" -eq 2 ] || fail "exit status $rc, expected 2"
    grep -q '^Subcommands:' "$work/stderr" || { cat "$work/stderr"; fail "no subcommand list on stderr"; } ;;
  *) fail "unknown case" ;;
esac
echo "bad_input $case_: passed"
