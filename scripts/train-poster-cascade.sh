#!/usr/bin/env bash
# Trains the poster cascade of the long tour, data/cascades/poster_long_tour.xml
# (docs/results.md, "Poster cascade"), from the posters' textures alone:
#  1. poster_textures writes the six distinct poster textures of
#     examples/sim/scenes/long_tour.json (L1..L5, T1 = T2) as images;
#  2. horopter landmarks create-samples synthesises the positives from each texture
#     over background images that contain no poster: four Debian photos
#     (scikit-image's brick, grass, gravel and OpenCV's building.jpg; not
#     graf1.png or starry_night.jpg, which are poster textures) and left
#     images of the long tour rendered with every poster removed (frames
#     0, 40, 80, ...; the evaluation uses frames 20, 60, 100, ..., which keep
#     their posters);
#  3. round 1: horopter landmarks train bootstraps the negatives from the same
#     backgrounds ($WORK/round1.xml; it stops after 9 stages, when random
#     background windows no longer give enough false alarms);
#  4. hard negatives: every raw box (--min-neighbors 0) round 1 finds in both
#     cameras' images of the poster-free tour at frames 10, 30, 50, ... (none
#     of them an evaluation frame), 20 000 of them drawn at random (seed 1);
#  5. round 2: the same training with those windows as --negatives (tried
#     before the random background windows at every stage) writes OUT.
# Usage: scripts/train-poster-cascade.sh [BUILD_DIR] [WORK_DIR] [OUT_XML]
# Needs the build targets poster_textures and horopter (its landmarks and sim subcommands) and the
# data of scripts/fetch-data.sh. Deterministic (fixed seeds).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build}"
WORK="${2:-/tmp/horopter-poster-cascade}"
OUT="${3:-$ROOT/data/cascades/poster_long_tour.xml}"
DATA="${HOROPTER_DATA_CACHE:-$ROOT/.cache/data}"
SCENE="$ROOT/examples/sim/scenes/long_tour.json"
HOROPTER="$BUILD/apps/horopter/horopter"
SAMPLES_PER_TEXTURE="${SAMPLES_PER_TEXTURE:-300}"

rm -rf "$WORK"; mkdir -p "$WORK/textures" "$WORK/bg" "$WORK/pos" "$WORK/render"
"$BUILD/examples/recognition/poster_textures" --scene "$SCENE" --out "$WORK/textures" --data-cache "$DATA"

for f in brick.png grass.png gravel.png building.jpg; do cp "$DATA/recognition/backgrounds/$f" "$WORK/bg/"; done
python3 - "$SCENE" "$WORK/no_posters.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["objects"] = [o for o in s["objects"] if o.get("type") != "poster"]
json.dump(s, open(sys.argv[2], "w"), indent=1)
PY
# Relative paths in the scene are resolved against its folder: keep it next to the original.
cp "$WORK/no_posters.json" "$ROOT/examples/sim/scenes/.no_posters.tmp.json"
trap 'rm -f "$ROOT/examples/sim/scenes/.no_posters.tmp.json"' EXIT
"$HOROPTER" sim --scene "$ROOT/examples/sim/scenes/.no_posters.tmp.json" --out "$WORK/render" \
  --first 0 --step 40 --depth none --data-cache "$DATA" --quiet
for f in "$WORK"/render/left/*.png; do cp "$f" "$WORK/bg/tour_$(basename "$f")"; done

seed=0
for t in "$WORK"/textures/*.png; do
  seed=$((seed + 1))
  n=$(basename "$t" .png)
  mkdir -p "$WORK/pos_$n"
  "$HOROPTER" landmarks create-samples --landmark "$t" --backgrounds "$WORK/bg" --count "$SAMPLES_PER_TEXTURE" --out "$WORK/pos_$n" \
    --width 24 --height 24 --fill 0.8 --max-tilt 40 --max-roll 6 --scale-jitter 0.1 --max-shift 0.05 \
    --gain-min 0.6 --gain-max 1.3 --max-offset 30 --noise 3 --seed "$seed"
  for s in "$WORK/pos_$n"/*.png; do mv "$s" "$WORK/pos/${n}_$(basename "$s")"; done
done

train() {  # train OUT [more options]
  local out="$1"; shift
  time "$HOROPTER" landmarks train --positives "$WORK/pos" --backgrounds "$WORK/bg" --out "$out" \
    --feature haar --mode basic --width 24 --height 24 --stages "${STAGES:-14}" \
    --min-hit-rate 0.998 --max-false-alarm 0.4 --max-weak-count 100 --max-features "${MAX_FEATURES:-15000}" \
    --negatives-per-stage "${NEGATIVES:-2000}" --seed 1 --threads 0 "$@"
}
train "$WORK/round1.xml"

mkdir -p "$WORK/render_mine" "$WORK/hard_all" "$WORK/hard"
"$HOROPTER" sim --scene "$ROOT/examples/sim/scenes/.no_posters.tmp.json" --out "$WORK/render_mine" \
  --first 10 --step 20 --depth none --data-cache "$DATA" --quiet
for cam in left right; do
  for f in "$WORK/render_mine/$cam"/*.png; do
    cp "$f" "$WORK/render_mine/${cam}_$(basename "$f")"
    "$HOROPTER" landmarks detect --cascade "$WORK/round1.xml" --image "$WORK/render_mine/${cam}_$(basename "$f")" \
      --min-neighbors 0 --min-size 32 --windows-out "$WORK/hard_all" > /dev/null
  done
done
python3 - "$WORK/hard_all" "$WORK/hard" <<'PY'
import os, random, sys
names = sorted(os.listdir(sys.argv[1]))
random.seed(1)
random.shuffle(names)
for i, n in enumerate(names[:20000]):
    os.link(os.path.join(sys.argv[1], n), os.path.join(sys.argv[2], "%06d_%s" % (i, n)))
PY
train "$OUT" --negatives "$WORK/hard"
