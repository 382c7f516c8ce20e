#!/usr/bin/env bash
# The main job: installs what is missing, builds, then runs the default scene (circle with two
# pedestrians, paper Fig. 5d) headless in MuJoCo with the scenes' SwarmNav policy in the plugin, and
# writes trajectories, events, metrics.json and an mp4 to out/run/ (or $1).
#   scripts/run.sh [OUT_DIR] [extra rollout options, e.g. --seed 3 --camera track:car0]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/out/run}
shift || true
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
export OPENBLAS_NUM_THREADS=1
sn="${SWARMNAV_BUILD_DIR:-$root/build}/bin/swarmnav"
cd "$root"
# The learned planner loads the policy the scene names (swarmnav/policy: models/policies/swarmnav_statics.pt);
# --policy FILE overrides it.
"$sn" rollout models/scenes/real_circle_pedestrians.xml --planner swarmnav --seed 0 \
  --video "$out/rollout.mp4" --size 640x480 --fps 30 --out "$out" "$@"
echo "video:   $out/rollout.mp4"
echo "metrics: $out/metrics.json"
