#!/usr/bin/env bash
# `horopter recognize` end to end on synthetic object windows (three classes of
# gratings, PNG written by a pure-Python encoder): train (SVM with blocked
# cross-validation, NNC), test, the reloaded model's predictions; then the
# error paths: each must exit non-zero with one last line "horopter recognize: error: ..."
# and write nothing.
# usage: recognize.sh <horopter>
set -u
HOROPTER="$1"
tool() { "$HOROPTER" recognize "$@"; }
W="$(mktemp -d)"
trap 'rm -rf "$W"' EXIT
fail=0
ok() { echo "ok: $1"; }
bad() { echo "FAILED: $1"; fail=1; }

python3 - "$W" <<'PY'
import math, os, random, struct, sys, zlib
def png(path, rows):
    h, w = len(rows), len(rows[0])
    raw = b"".join(b"\x00" + bytes(r) for r in rows)
    def chunk(t, d): return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
rng = random.Random(3)
root = sys.argv[1]
for split, n in (("train", 12), ("test", 8)):
    for c, name in enumerate(("bars", "slant", "wide")):
        d = os.path.join(root, split, name); os.makedirs(d)
        for i in range(n):
            th = c * math.pi / 6 + rng.uniform(-0.1, 0.1); period = 6 + 2 * c
            ph = rng.uniform(0, 2 * math.pi); amp = rng.uniform(30, 60)
            rows = [[max(0, min(255, int(128 + amp * math.cos(2 * math.pi / period * (math.cos(th) * x + math.sin(th) * y) + ph)
                                         + rng.gauss(0, 15)))) for x in range(80)] for y in range(60)]
            png(os.path.join(d, "%03d.png" % i), rows)
PY
mkdir -p "$W/bad/one" && cp "$W/train/bars/000.png" "$W/bad/one/"
printf 'not a png' > "$W/train_broken.png"

# --- the happy path ---
if tool train --data "$W/train" --model "$W/svm.yml.gz" --width 80 --height 60 --cross-validate --folds 3 --test "$W/test" >"$W/log" 2>"$W/err" \
   && grep -q "^chosen: rho" "$W/log" && grep -q "^accuracy: " "$W/log" && grep -q "training features: 36 / 36" "$W/err"; then
  ok "train --cross-validate --test: $(grep '^accuracy' "$W/log")"
else bad "train svm"; cat "$W/log" "$W/err"; fi
acc_train=$(grep '^accuracy' "$W/log" | awk '{print $2}')
if tool test --model "$W/svm.yml.gz" --data "$W/test" --predictions "$W/p.csv" >"$W/log" 2>&1 \
   && [ "$(grep '^accuracy' "$W/log" | awk '{print $2}')" = "$acc_train" ] && [ "$(wc -l <"$W/p.csv")" = 25 ]; then
  ok "test with the reloaded model: the same accuracy ($acc_train %)"
else bad "test svm"; cat "$W/log"; fi
awk -v a="$acc_train" 'BEGIN { exit !(a >= 90) }' && ok "svm accuracy >= 90 %" || bad "svm accuracy $acc_train < 90 %"
if tool train --data "$W/train" --model "$W/nnc.yml" --classifier nnc --width 80 --height 60 --test "$W/test" >"$W/log" 2>&1 \
   && grep -q "^accuracy: " "$W/log"; then ok "train nnc: $(grep '^accuracy' "$W/log")"; else bad "train nnc"; cat "$W/log"; fi

# --- error paths: non-zero exit, one line, the expected words, no output ---
expect_error() {  # name, expected substring, command...
  local name="$1" want="$2"; shift 2
  "$@" >"$W/out" 2>"$W/err"
  local rc=$?
  # progress lines may come first; the error is the one last line
  if [ $rc -ne 0 ] && [ "$(grep -c '^horopter recognize: error:' "$W/err")" -eq 1 ] && tail -n 1 "$W/err" | grep -q "^horopter recognize: error: .*$want"; then ok "$name (exit $rc)"
  else bad "$name: exit $rc, stderr: $(cat "$W/err")"; fi
}
expect_error "missing data folder" "not a folder" tool train --data "$W/nope" --model "$W/m1.yml"
expect_error "one class only" "at least two class" tool train --data "$W/bad" --model "$W/m2.yml"
expect_error "output folder missing" "folder does not exist" tool train --data "$W/train" --model "$W/no/m3.yml" --width 80 --height 60
expect_error "missing model" "no such file" tool test --model "$W/none.yml" --data "$W/test"
expect_error "malformed model" "load" tool test --model "$W/train_broken.png" --data "$W/test"
mkdir -p "$W/test2/zebra" && cp "$W/train/bars/000.png" "$W/test2/zebra/"
expect_error "unknown class" "does not know" tool test --model "$W/svm.yml.gz" --data "$W/test2"
cp -r "$W/train" "$W/train3" && printf 'broken' > "$W/train3/bars/999.png"
expect_error "unreadable image" "cannot read the image" tool train --data "$W/train3" --model "$W/m4.yml" --width 80 --height 60
expect_error "bad layout" "jet_layout" tool train --data "$W/train" --model "$W/m5.yml" --width 8 --height 8
for m in m1 m2 m3 m4 m5; do [ -e "$W/$m.yml" ] && bad "$m.yml was written"; done
ls -a "$W" | grep -q '\.tmp' && bad "a temporary file was left"
exit $fail
