#!/usr/bin/env bash
# Each program (the horopter program's subcommands, the examples) once on a
# small real input: exit status 0 and the outputs it promises. The same
# cases run in the normal suite, under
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
# shellcheck source=tests/examples/test_files.sh
source "$(dirname "${BASH_SOURCE[0]}")/test_files.sh"
calib() { calib_yaml "$1" "$M_OK" "$R_OK" "$T_OK"; }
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
hor="$build/apps/horopter/horopter"
# png <file> <w> <h> <class>: an 8-bit grey PNG grating (pure-Python encoder),
# orientation and period by class (0, 1, ...), phase by the file name.
png() {
  /usr/bin/python3 - "$@" <<'PY'
import math, struct, sys, zlib
path, w, h, c = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
ph = (sum(map(ord, path)) % 17) / 17 * 2 * math.pi
th, period = c * math.pi / 3, 6 + 3 * c
rows = b"".join(b"\x00" + bytes(int(128 + 60 * math.cos(2 * math.pi / period * (math.cos(th) * x + math.sin(th) * y) + ph))
                                for x in range(w)) for y in range(h))
def chunk(t, d): return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
open(path, "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
                       + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))
PY
}
# png_size <file>: "W H" from a PNG's header.
png_size() { /usr/bin/python3 -c 'import struct, sys; print(*struct.unpack(">II", open(sys.argv[1], "rb").read()[16:24]))' "$1"; }
case "$case_" in
  cga_demo)
    run "$ex/cga/cga_demo" --out "$work"
    have "$work/demo_summary.txt"; have "$work/motor_path.csv"
    grep -q "all results agree" "$work/demo_summary.txt" || fail "the demo's checks disagree" ;;
  horopter_help)  # the subcommands that were built, each with its own --help; --version
    run "$hor" --help
    subs=$(sed -n '/^Subcommands:/,$p' "$work/log" | awk 'NR > 1 && /^  [a-z]/ {print $1}')
    [ -n "$subs" ] || fail "no subcommand listed"
    for s in $subs; do
      run "$hor" "$s" --help
      grep -q "^Usage: horopter $s " "$work/log" || fail "horopter $s --help has no usage line"
    done
    run "$hor" --version
    grep -Eq '^horopter [0-9]+\.[0-9]+\.[0-9]+$' "$work/log" || fail "no version" ;;
  horopter_sim)  # without --quiet: the progress and its final line on stderr
    scene "$work/s.json"
    run "$hor" sim --scene "$work/s.json" --out "$work/seq" --frames 2
    have "$work/seq/groundtruth.txt"; have "$work/seq/left/000000.png"; have "$work/seq/info.json"
    grep -q "^horopter sim: 2 frames in .* frames/s); render .* ms per frame; written to " "$work/log" || fail "no final progress line"
    run "$hor" sim --scene "$work/s.json" --out "$work/seq2" --frames 2 --quiet
    ! grep -qv '^==[0-9]*==' "$work/log" || fail "--quiet printed: $(cat "$work/log")" ;;  # valgrind's own lines aside
  horopter_slam)
    scene "$work/s.json"
    "$hor" sim --scene "$work/s.json" --out "$work/seq" --frames 5 --depth none --quiet || fail "render failed"
    run "$hor" slam --sequence "$work/seq" --out "$work/slam" --frames 5
    have "$work/slam/trajectory.tum"; have "$work/slam/map.bin"; have "$work/slam/map.ply"; have "$work/slam/evaluation.json"
    have "$work/slam/trajectory.png"
    [ "$(grep -vc '^#' "$work/slam/trajectory.tum")" -eq 5 ] || fail "trajectory.tum does not hold 5 poses"
    grep -q "^horopter slam: 5 frames in " "$work/log" || fail "no final progress line" ;;
  horopter_stereo)
    grey "$work/l.pgm" 64 48; grey "$work/r.pgm" 64 48; calib "$work/c.yml"; mkdir -p "$work/out"
    run "$hor" stereo match --calib "$work/c.yml" --left "$work/l.pgm" --right "$work/r.pgm" --out "$work/out"
    have "$work/out/l_matches.csv"; have "$work/out/l_cloud.ply"; have "$work/out/l_disparity.png" ;;
  horopter_visual_space)
    grey "$work/l.pgm" 64 48; grey "$work/r.pgm" 64 48
    run "$hor" visual-space --left "$work/l.pgm" --right "$work/r.pgm" --focal 50 --baseline 0.1 --out "$work/v"
    have "$work/v/cyclopean.png"; have "$work/v/voxels.json"
    [ "$(png_size "$work/v/cyclopean.png")" = "900 700" ] || fail "cyclopean.png is not 900 x 700" ;;
  horopter_retina)  # one image (wedge-dipole), then a folder of two (log-polar, 200 x 100)
    grey "$work/l.pgm" 64 48
    run "$hor" retina --image "$work/l.pgm" --out "$work/one"
    have "$work/one/l_cortical.png"; have "$work/one/retina.json"
    [ "$(png_size "$work/one/l_cortical.png")" = "640 320" ] || fail "l_cortical.png is not 640 x 320"
    mkdir -p "$work/imgs"; grey "$work/imgs/a.pgm" 64 48; png "$work/imgs/b.png" 80 60 1
    run "$hor" retina --images "$work/imgs" --map log-polar --width 200 --height 100 --out "$work/many"
    have "$work/many/a_cortical.png"; have "$work/many/b_cortical.png"
    [ "$(png_size "$work/many/b_cortical.png")" = "200 100" ] || fail "b_cortical.png is not 200 x 100"
    /usr/bin/python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); assert j["map"] == "log-polar" and [i["size"] for i in j["images"]] == [[64, 48], [80, 60]], j' \
      "$work/many/retina.json" || fail "retina.json does not describe the two images"
    # --fovea: a 64 x 48 image black left of x = 32, white from it; log-polar about (48, 24), inside the
    # white half, gives white near the fovea (the first columns, radius ~1-2 px, every angle), about the
    # default centre (31.5, 23.5), on the edge, half black there.
    /usr/bin/python3 -c 'import sys; open(sys.argv[1], "wb").write(b"P5\n64 48\n255\n" + bytes(0 if x < 32 else 255 for y in range(48) for x in range(64)))' "$work/edge.pgm"
    run "$hor" retina --image "$work/edge.pgm" --map log-polar --width 200 --height 100 --out "$work/centre"
    run "$hor" retina --image "$work/edge.pgm" --map log-polar --width 200 --height 100 --fovea 48,24 --out "$work/moved"
    /usr/bin/python3 -c '
import json, sys
from PIL import Image
def near(path):  # mean of the first 5 columns (the smallest radii)
    im = Image.open(path); w, h = im.size; px = im.load()
    return sum(px[u, v] for u in range(5) for v in range(h)) / (5 * h)
c, m = near(sys.argv[1] + "/centre/edge_cortical.png"), near(sys.argv[1] + "/moved/edge_cortical.png")
f = json.load(open(sys.argv[1] + "/moved/retina.json"))["images"][0]["fovea"]
print("retina --fovea: near-fovea mean", c, "(centre)", m, "(48, 24); fovea", f)
assert 60 <= c <= 200 and m >= 250 and f == [48.0, 24.0], (c, m, f)
' "$work" || fail "--fovea does not move the fovea" ;;
  foveation_loop)
    run "$ex/foveation/foveation_loop" --laws pd --frames 4 --window-every 0 --out "$work/f"
    have "$work/f/errors.csv"; have "$work/f/commands.csv" ;;
  sim_pursuit)
    run "$ex/sim/sim_pursuit" --scene "$src/examples/sim/scenes/foveation_moving_object.json" --frames 3 --out "$work/p"
    have "$work/p/groundtruth.txt"
    [ "$(grep -c ' offset ' "$work/log")" -eq 3 ] || fail "not 3 frames" ;;
  horopter_landmarks)  # detect (the other subcommands: HoropterLandmarks.EndToEndAndErrors)
    [ -f "$cache/recognition/backgrounds/brick.png" ] || { echo "skipped: no $cache/recognition (scripts/fetch-data.sh)"; exit 77; }
    run "$hor" landmarks detect --cascade "$src/data/cascades/poster_long_tour.xml" \
      --image "$cache/recognition/backgrounds/brick.png" --out "$work/det.png"
    have "$work/det.png" ;;
  horopter_landmarks_locate)
    scene "$work/s.json"
    "$hor" sim --scene "$work/s.json" --out "$work/seq" --frames 2 --depth none --quiet || fail "render failed"
    run "$hor" landmarks locate --calib "$work/seq/calib.yml" --left-dir "$work/seq/left" \
      --right-dir "$work/seq/right" --cascade "$src/data/cascades/poster_long_tour.xml" --label poster --out "$work/lm.csv"
    have "$work/lm.csv"
    head -n 1 "$work/lm.csv" | grep -q '^frame,left_image,label,' || fail "lm.csv has no header"
    [ "$(grep -c ' landmarks$' "$work/log")" -eq 2 ] || fail "not 2 pairs reported" ;;
  horopter_recognize)  # two classes of gratings: train (nearest neighbour), test with predictions
    for c in 0 1; do
      mkdir -p "$work/train/c$c" "$work/test/c$c"
      for i in 1 2 3 4; do png "$work/train/c$c/$i.png" 80 60 "$c"; done
      for i in 5 6; do png "$work/test/c$c/$i.png" 80 60 "$c"; done
    done
    run "$hor" recognize train --data "$work/train" --model "$work/m.yml.gz" --classifier nnc --width 80 --height 60
    have "$work/m.yml.gz"
    run "$hor" recognize test --model "$work/m.yml.gz" --data "$work/test" --predictions "$work/p.csv"
    have "$work/p.csv"
    [ "$(wc -l <"$work/p.csv")" -eq 5 ] || fail "p.csv does not hold 4 predictions"
    grep -q '^accuracy: ' "$work/log" || fail "no accuracy" ;;
  poster_textures)
    mkdir -p "$work/t"
    run "$ex/recognition/poster_textures" --scene "$src/examples/sim/scenes/long_tour.json" --out "$work/t" --data-cache "$cache"
    [ "$(ls "$work/t" | wc -l)" -ge 5 ] || fail "fewer than 5 textures" ;;
  *) fail "unknown case" ;;
esac
echo "program_runs $case_: passed"
