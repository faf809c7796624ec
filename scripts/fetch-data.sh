#!/usr/bin/env bash
# Unpacks the real test data that the tests need from Debian packages into
# .cache/data/ (apt-get download + dpkg -x; nothing is installed).
# Modules add their files to the list below. Idempotent: files already there
# are kept.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
CACHE="${HOROPTER_DATA_CACHE:-$ROOT/.cache/data}"
mkdir -p "$CACHE"

# package|path inside the package|name in the cache
FILES=(
  # --- stereo ---
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left01.jpg|stereo/chessboard/left01.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right01.jpg|stereo/chessboard/right01.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left02.jpg|stereo/chessboard/left02.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right02.jpg|stereo/chessboard/right02.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left03.jpg|stereo/chessboard/left03.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right03.jpg|stereo/chessboard/right03.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left04.jpg|stereo/chessboard/left04.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right04.jpg|stereo/chessboard/right04.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left05.jpg|stereo/chessboard/left05.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right05.jpg|stereo/chessboard/right05.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left06.jpg|stereo/chessboard/left06.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right06.jpg|stereo/chessboard/right06.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left07.jpg|stereo/chessboard/left07.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right07.jpg|stereo/chessboard/right07.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left08.jpg|stereo/chessboard/left08.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right08.jpg|stereo/chessboard/right08.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left09.jpg|stereo/chessboard/left09.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right09.jpg|stereo/chessboard/right09.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left11.jpg|stereo/chessboard/left11.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right11.jpg|stereo/chessboard/right11.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left12.jpg|stereo/chessboard/left12.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right12.jpg|stereo/chessboard/right12.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left13.jpg|stereo/chessboard/left13.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right13.jpg|stereo/chessboard/right13.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left14.jpg|stereo/chessboard/left14.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right14.jpg|stereo/chessboard/right14.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/aloeL.jpg|stereo/aloe/aloeL.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/aloeR.jpg|stereo/aloe/aloeR.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/aloeGT.png|stereo/aloe/aloeGT.png"
  "python3-skimage|usr/lib/python3/dist-packages/skimage/data/motorcycle_left.png|stereo/motorcycle/motorcycle_left.png"
  "python3-skimage|usr/lib/python3/dist-packages/skimage/data/motorcycle_right.png|stereo/motorcycle/motorcycle_right.png"
  "python3-skimage|usr/lib/python3/dist-packages/skimage/data/motorcycle_disp.npz|stereo/motorcycle/motorcycle_disp.npz"
  # --- end stereo ---
  # --- sim ---
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/graf1.png|sim/textures/graf1.png"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/box.png|sim/textures/box.png"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/messi5.jpg|sim/textures/messi5.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/building.jpg|sim/textures/building.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/starry_night.jpg|sim/textures/starry_night.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/viz/data/bunny.ply|sim/meshes/bunny.ply"
  "opencv-doc|usr/share/doc/opencv-doc/examples/surface_matching/data/parasaurolophus_6700.ply|sim/meshes/parasaurolophus_6700.ply"
  "python3-skimage|usr/lib/python3/dist-packages/skimage/data/brick.png|sim/textures/brick.png"
  "python3-skimage|usr/lib/python3/dist-packages/skimage/data/grass.png|sim/textures/grass.png"
  "python3-skimage|usr/lib/python3/dist-packages/skimage/data/gravel.png|sim/textures/gravel.png"
  # CGAL demo meshes (CC0-1.0, see docs/sim.md) sit in a tarball inside the package: path:member
  "libcgal-demo|usr/share/doc/libcgal-dev/data.tar.gz:data/meshes/elephant.off|sim/meshes/elephant.off"
  "libcgal-demo|usr/share/doc/libcgal-dev/data.tar.gz:data/meshes/triceratops.off|sim/meshes/triceratops.off"
  "libcgal-demo|usr/share/doc/libcgal-dev/data.tar.gz:data/meshes/bull.off|sim/meshes/bull.off"
  "libcgal-demo|usr/share/doc/libcgal-dev/data.tar.gz:data/meshes/mushroom.off|sim/meshes/mushroom.off"
  "libcgal-demo|usr/share/doc/libcgal-dev/data.tar.gz:data/meshes/cow.off|sim/meshes/cow.off"
  # --- end sim ---
  # --- slam ---
  # --- end slam ---
  # --- binocular ---
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/fruits.jpg|binocular/fruits.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/aloeL.jpg|binocular/aloe/aloeL.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/aloeGT.png|binocular/aloe/aloeGT.png"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left01.jpg|binocular/chessboard/left01.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right01.jpg|binocular/chessboard/right01.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left02.jpg|binocular/chessboard/left02.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right02.jpg|binocular/chessboard/right02.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left03.jpg|binocular/chessboard/left03.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right03.jpg|binocular/chessboard/right03.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left04.jpg|binocular/chessboard/left04.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right04.jpg|binocular/chessboard/right04.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left05.jpg|binocular/chessboard/left05.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right05.jpg|binocular/chessboard/right05.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/left06.jpg|binocular/chessboard/left06.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/right06.jpg|binocular/chessboard/right06.jpg"
  # --- end binocular ---
  # --- recognition ---
  # OpenCV's stock cascades (the cascade reader/evaluator is checked against them)
  "opencv-data|usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml|recognition/haarcascade_frontalface_default.xml"
  "opencv-data|usr/share/opencv4/lbpcascades/lbpcascade_frontalface_improved.xml|recognition/lbpcascade_frontalface_improved.xml"
  # scikit-image's LFW subset: 200 x 25 x 25 float64 in [0, 1], 100 faces then 100 non-faces
  "python3-skimage|usr/lib/python3/dist-packages/skimage/data/lfw_subset.npy|recognition/lfw_subset.npy"
  # backgrounds for negative bootstrapping and sample synthesis
  "python3-skimage|usr/lib/python3/dist-packages/skimage/data/brick.png|recognition/backgrounds/brick.png"
  "python3-skimage|usr/lib/python3/dist-packages/skimage/data/grass.png|recognition/backgrounds/grass.png"
  "python3-skimage|usr/lib/python3/dist-packages/skimage/data/gravel.png|recognition/backgrounds/gravel.png"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/building.jpg|recognition/backgrounds/building.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/starry_night.jpg|recognition/backgrounds/starry_night.jpg"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/graf1.png|recognition/backgrounds/graf1.png"
  "opencv-doc|usr/share/doc/opencv-doc/examples/data/box.png|recognition/landmarks/box.png"
  # The Solvay 1927 photograph and its face boxes (GPL-2: fetched, never copied
  # into the repository). The boxes are the output of OpenCV's stock
  # frontal-face cascade, not human annotation (docs/recognition.md).
  "visp-images-data|usr/share/visp-images-data/ViSP-images/faces/1280px-Solvay_conference_1927.png|recognition/solvay/1280px-Solvay_conference_1927.png"
  "visp-images-data|usr/share/visp-images-data/ViSP-images/faces/ground_truth_detection.txt|recognition/solvay/ground_truth_detection.txt"
  # --- end recognition ---
)

need=()
for entry in "${FILES[@]}"; do
  IFS='|' read -r pkg path name <<<"$entry"
  [ -e "$CACHE/$name" ] || need+=("$entry")
done

# scikit-image's LFW subset (.npy, float64 in [0, 1]) as 8-bit PGM files,
# split in halves: recognition/lfw/train/{faces,nonfaces}/000.pgm ... 049.pgm
# (images 0-49 of each class) and recognition/lfw/test/{faces,nonfaces}/050.pgm
# ... 099.pgm (grey = round(255 v); needs Debian's python3-numpy).
convert_lfw() {
  local npy="$CACHE/recognition/lfw_subset.npy" out="$CACHE/recognition/lfw"
  [ -e "$npy" ] && [ ! -e "$out/test/nonfaces/099.pgm" ] || return 0
  /usr/bin/python3 - "$npy" "$out" <<'PY' || echo "horopter: python3-numpy is missing: the LFW windows were not converted" >&2
import os, sys
import numpy as np
a = np.load(sys.argv[1])
assert a.shape == (200, 25, 25), a.shape
for i, img in enumerate(a):
    k = i % 100
    d = os.path.join(sys.argv[2], "train" if k < 50 else "test", "faces" if i < 100 else "nonfaces")
    os.makedirs(d, exist_ok=True)
    g = np.clip(np.rint(img * 255.0), 0, 255).astype(np.uint8)
    tmp = os.path.join(d, ".%03d.pgm" % k)
    with open(tmp, "wb") as f:
        f.write(b"P5\n25 25\n255\n" + g.tobytes())
    os.replace(tmp, os.path.join(d, "%03d.pgm" % k))
PY
}
((${#need[@]})) || { convert_lfw; exit 0; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
declare -A fetched=()
for entry in "${need[@]}"; do
  IFS='|' read -r pkg path name <<<"$entry"
  if [ -z "${fetched[$pkg]:-}" ]; then
    (cd "$work" && apt-get download -qq "$pkg" >/dev/null 2>&1 || { apt-get update -qq && apt-get download -qq "$pkg"; })
    mkdir -p "$work/$pkg"
    dpkg -x "$work/${pkg}"_*.deb "$work/$pkg"
    fetched[$pkg]=1
  fi
  mkdir -p "$(dirname "$CACHE/$name")"
  if [[ "$path" == *:* ]]; then
    # a member of a tarball inside the package
    tar -xzOf "$work/$pkg/${path%%:*}" "${path#*:}" >"$CACHE/$name.tmp" && mv "$CACHE/$name.tmp" "$CACHE/$name"
  else
    cp "$work/$pkg/$path" "$CACHE/$name.tmp" && mv "$CACHE/$name.tmp" "$CACHE/$name"
  fi
done
convert_lfw
echo "horopter: test data in $CACHE"
