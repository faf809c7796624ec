#!/usr/bin/env bash
# cascade_tool end to end on small data (create-samples -> train -> evaluate
# -> detect, the XML loaded by cv::CascadeClassifier inside the tool), then
# its error paths: each must exit non-zero with one line "cascade_tool: error: ..." that
# names the problem.
# usage: cascade_tool.sh <cascade_tool> <data cache>; exit 77 (skip) without the data (1 under CI=true).
set -u
TOOL="$1"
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
if "$TOOL" create-samples --landmark "$CACHE/landmarks/box.png" --backgrounds "$W/bg" --count 40 --width 16 --height 16 --out "$W/pos" >"$W/log" 2>&1 \
   && [ "$(ls "$W/pos" | wc -l)" = 40 ]; then ok "create-samples wrote 40 samples"; else bad "create-samples"; cat "$W/log"; fi
if "$TOOL" train --positives "$W/pos" --backgrounds "$W/bg" --width 16 --height 16 --stages 2 --max-weak-count 8 \
     --negatives-per-stage 80 --max-features 3000 --out "$W/c.xml" >"$W/log" 2>&1 \
   && grep -q "^    1 " "$W/log" && grep -q "wrote .*c.xml: 2 stages" "$W/log"; then ok "train: 2 stages with per-stage figures"; else bad "train"; cat "$W/log"; fi
if "$TOOL" evaluate --cascade "$W/c.xml" --positives "$W/pos" --negatives "$W/pos" >"$W/log" 2>&1 \
   && grep -q "agreement: 80 / 80 windows" "$W/log"; then ok "evaluate: Horopter and OpenCV agree"; else bad "evaluate"; cat "$W/log"; fi
if "$TOOL" detect --cascade "$W/c.xml" --image "$CACHE/landmarks/box.png" --min-size 24 --out "$W/det.png" >"$W/log" 2>&1 \
   && grep -q "detections" "$W/log" && [ -s "$W/det.png" ]; then ok "detect"; else bad "detect"; cat "$W/log"; fi

# --- error paths: non-zero exit, one line, the expected words ---
expect_error() {  # name, expected substring, command...
  local name="$1" want="$2"; shift 2
  "$@" >"$W/out" 2>"$W/err"
  local rc=$?
  if [ $rc -ne 0 ] && [ "$(wc -l <"$W/err")" -eq 1 ] && grep -q "^cascade_tool: error: .*$want" "$W/err"; then ok "$name (exit $rc)"
  else bad "$name: exit $rc, stderr: $(cat "$W/err")"; fi
}
mkdir -p "$W/empty" "$W/odd"
cp "$CACHE/backgrounds/brick.png" "$W/odd/"
printf 'not an image' >"$W/odd/zzz.png"
printf '<opencv_storage><cascade>' >"$W/broken.xml"
expect_error "missing positives folder" "folder does not exist" "$TOOL" train --positives "$W/nope" --backgrounds "$W/bg" --out "$W/x.xml"
expect_error "empty training set" "holds no image" "$TOOL" train --positives "$W/empty" --backgrounds "$W/bg" --out "$W/x.xml"
expect_error "window does not fit the samples" "does not have the window size 24x24" "$TOOL" train --positives "$W/pos" --backgrounds "$W/bg" --out "$W/x.xml"
expect_error "undecodable image" "cannot be decoded" "$TOOL" train --positives "$W/pos" --backgrounds "$W/odd" --width 16 --height 16 --out "$W/x.xml"
expect_error "no negatives source" "needs --backgrounds" "$TOOL" train --positives "$W/pos" --width 16 --height 16 --out "$W/x.xml"
expect_error "missing cascade" "does not exist" "$TOOL" detect --cascade "$W/none.xml" --image "$CACHE/backgrounds/brick.png"
expect_error "malformed cascade" "read_cascade_xml" "$TOOL" evaluate --cascade "$W/broken.xml" --positives "$W/pos" --negatives "$W/pos"
expect_error "missing image" "does not exist" "$TOOL" detect --cascade "$W/c.xml" --image "$W/none.png"
expect_error "missing landmark" "does not exist" "$TOOL" create-samples --landmark "$W/none.png" --backgrounds "$W/bg" --count 3 --out "$W/pos"
expect_error "missing output folder" "output folder does not exist" "$TOOL" create-samples --landmark "$CACHE/landmarks/box.png" --backgrounds "$W/bg" --count 3 --out "$W/nope"
expect_error "evaluate windows of another size" "does not have the window size 16x16" "$TOOL" evaluate --cascade "$W/c.xml" --positives "$W/odd" --negatives "$W/pos"
"$TOOL" train --bogus >/dev/null 2>&1 && bad "unknown option accepted" || ok "unknown option refused"
exit $fail
