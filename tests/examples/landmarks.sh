#!/usr/bin/env bash
# `horopter landmarks` end to end on small data (create-samples -> train ->
# evaluate -> detect, the XML loaded by cv::CascadeClassifier inside the
# program), then its error paths: each must exit non-zero with one line
# "horopter landmarks: error: ..." that names the problem.
# usage: landmarks.sh <horopter> <data cache>; exit 77 (skip) without the data (1 under CI=true).
set -u
HOROPTER="$1"
tool() { "$HOROPTER" landmarks "$@"; }
CACHE="$2/recognition"
if ! [ -e "$CACHE/backgrounds/brick.png" ] || ! [ -e "$CACHE/landmarks/box.png" ]; then
  echo "missing test data in $CACHE (run scripts/fetch-data.sh)"
  [ "${CI:-}" = "true" ] && exit 1  # CI fetched it: missing data is a failure there, never a skip
  exit 77
fi
W="$(mktemp -d)"
trap 'rm -rf "$W"' EXIT
fail=0
ok() { echo "ok: $1"; }
bad() { echo "FAILED: $1"; fail=1; }

# --- the happy path ---
mkdir -p "$W/pos" "$W/bg"
cp "$CACHE/backgrounds/brick.png" "$CACHE/backgrounds/grass.png" "$CACHE/backgrounds/gravel.png" "$W/bg/"
if tool create-samples --landmark "$CACHE/landmarks/box.png" --backgrounds "$W/bg" --count 40 --width 16 --height 16 --out "$W/pos" >"$W/log" 2>&1 \
   && [ "$(ls "$W/pos" | wc -l)" = 40 ]; then ok "create-samples wrote 40 samples"; else bad "create-samples"; cat "$W/log"; fi
if tool train --positives "$W/pos" --backgrounds "$W/bg" --width 16 --height 16 --stages 2 --max-weak-count 8 \
     --negatives-per-stage 80 --max-features 3000 --out "$W/c.xml" >"$W/log" 2>&1 \
   && grep -q "^    1 " "$W/log" && grep -q "wrote .*c.xml: 2 stages" "$W/log" \
   && grep -q "^horopter landmarks train: 2 stages in .* stages/s)$" "$W/log"; then ok "train: 2 stages with per-stage figures and progress"; else bad "train"; cat "$W/log"; fi
if tool evaluate --cascade "$W/c.xml" --positives "$W/pos" --negatives "$W/pos" >"$W/log" 2>&1 \
   && grep -q "agreement: 80 / 80 windows" "$W/log"; then ok "evaluate: Horopter and OpenCV agree"; else bad "evaluate"; cat "$W/log"; fi
if tool detect --cascade "$W/c.xml" --image "$CACHE/landmarks/box.png" --min-size 24 --out "$W/det.png" >"$W/log" 2>&1 \
   && grep -q "detections" "$W/log" && [ -s "$W/det.png" ]; then ok "detect"; else bad "detect"; cat "$W/log"; fi

# --- error paths: non-zero exit, one line, the expected words ---
expect_error() {  # name, expected substring, command...
  local name="$1" want="$2"; shift 2
  "$@" >"$W/out" 2>"$W/err"
  local rc=$?
  if [ $rc -ne 0 ] && [ "$(wc -l <"$W/err")" -eq 1 ] && grep -q "^horopter landmarks: error: .*$want" "$W/err"; then ok "$name (exit $rc)"
  else bad "$name: exit $rc, stderr: $(cat "$W/err")"; fi
}
mkdir -p "$W/empty" "$W/odd"
cp "$CACHE/backgrounds/brick.png" "$W/odd/"
printf 'not an image' >"$W/odd/zzz.png"
printf '<opencv_storage><cascade>' >"$W/broken.xml"
expect_error "missing positives folder" "folder does not exist" tool train --positives "$W/nope" --backgrounds "$W/bg" --out "$W/x.xml"
expect_error "empty training set" "holds no image" tool train --positives "$W/empty" --backgrounds "$W/bg" --out "$W/x.xml"
expect_error "window does not fit the samples" "does not have the window size 24x24" tool train --positives "$W/pos" --backgrounds "$W/bg" --out "$W/x.xml"
expect_error "undecodable image" "cannot be decoded" tool train --positives "$W/pos" --backgrounds "$W/odd" --width 16 --height 16 --out "$W/x.xml"
expect_error "no negatives source" "needs --backgrounds" tool train --positives "$W/pos" --width 16 --height 16 --out "$W/x.xml"
expect_error "missing cascade" "does not exist" tool detect --cascade "$W/none.xml" --image "$CACHE/backgrounds/brick.png"
expect_error "malformed cascade" "read_cascade_xml" tool evaluate --cascade "$W/broken.xml" --positives "$W/pos" --negatives "$W/pos"
expect_error "missing image" "does not exist" tool detect --cascade "$W/c.xml" --image "$W/none.png"
expect_error "missing landmark" "does not exist" tool create-samples --landmark "$W/none.png" --backgrounds "$W/bg" --count 3 --out "$W/pos"
expect_error "missing output folder" "output folder does not exist" tool create-samples --landmark "$CACHE/landmarks/box.png" --backgrounds "$W/bg" --count 3 --out "$W/nope"
expect_error "evaluate windows of another size" "does not have the window size 16x16" tool evaluate --cascade "$W/c.xml" --positives "$W/odd" --negatives "$W/pos"
tool train --bogus >/dev/null 2>&1 && bad "unknown option accepted" || ok "unknown option refused"
exit $fail
