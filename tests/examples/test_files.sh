# Small input files of the program tests (sourced by program_runs.sh and
# bad_input.sh).

# calib_yaml <file> <M1 data> <R data> <T data>: a 64 x 48 stereo calibration
# (OpenCV YAML, cv::stereoCalibrate's names) without R1 R2 P1 P2 Q; M2 is
# 50 px focal at the image centre, both cameras without distortion.
calib_yaml() {
  mat() { printf '%s: !!opencv-matrix\n   rows: %d\n   cols: %d\n   dt: d\n   data: [ %s ]\n' "$1" "$2" "$3" "$4"; }
  {
    printf '%%YAML:1.0\n---\nimage_width: 64\nimage_height: 48\n'
    mat M1 3 3 "$2"; mat D1 1 5 "0, 0, 0, 0, 0"
    mat M2 3 3 "50, 0, 32, 0, 50, 24, 0, 0, 1"; mat D2 1 5 "0, 0, 0, 0, 0"
    mat R 3 3 "$3"; mat T 3 1 "$4"
    mat E 3 3 "0, 0, 0, 0, 0, 0, 0, 0, 0"; mat F 3 3 "0, 0, 0, 0, 0, 0, 0, 0, 0"
  } >"$1"
}
# The good calibration's matrices: M1 as M2, no rotation, 0.1 baseline.
M_OK="50, 0, 32, 0, 50, 24, 0, 0, 1" R_OK="1, 0, 0, 0, 1, 0, 0, 0, 1" T_OK="-0.1, 0, 0"
