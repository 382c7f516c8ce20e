#!/usr/bin/env bash
# video_same_run.sh SWARMNAV ROOT: recording a run does not change it. For a user's generated 6-car scene
# and a shipped scene, two seeds each, `rollout` with --video and with --frames writes the same
# trajectories.csv and events.csv, byte for byte, as the same rollout without them.
set -uo pipefail
sn=$1; root=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
"$sn" scene --layout random --cars 6 --map 6 --seed 2 -o "$d/six.xml" >/dev/null || fail "scene"
for scene in "$d/six.xml" "$root/models/scenes/real_circle_pedestrians.xml"; do
  for seed in 0 1; do
    run() { "$sn" rollout "$scene" --seed "$seed" --seconds 4 "$@" >/dev/null 2>&1; }
    run --out "$d/plain" || fail "$scene seed $seed: plain rollout"
    run --out "$d/video" --video "$d/v.mp4" --size 160x120 || fail "$scene seed $seed: --video"
    run --out "$d/frames" --frames "$d/frames_png" --size 160x120 || fail "$scene seed $seed: --frames"
    [ -s "$d/v.mp4" ] && [ -n "$(ls "$d/frames_png")" ] || fail "$scene seed $seed: nothing recorded"
    for f in trajectories.csv events.csv; do
      cmp -s "$d/plain/$f" "$d/video/$f" || fail "$scene seed $seed: --video changed $f"
      cmp -s "$d/plain/$f" "$d/frames/$f" || fail "$scene seed $seed: --frames changed $f"
    done
    rm -rf "$d/plain" "$d/video" "$d/frames" "$d/frames_png" "$d/v.mp4"
  done
done
exit 0
