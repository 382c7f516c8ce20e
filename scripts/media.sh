#!/usr/bin/env bash
# Regenerates the MuJoCo and policy media in media/: videos, trajectory and velocity plots of the four
# real-world scenes (paper Fig. 5) with the scenes' SwarmNav policy (live recording, seed SEED) and with
# ORCA (replayed, seed 1), the 2-D circle trajectory plots (paper Fig. 4) of the shipped policy, and the
# 20-seed real-world tables (realworld_*.md/.csv). Table II/III and bench.md have their own commands
# (media/README.md). Usage: scripts/media.sh [SEED]   (needs a built tree: scripts/build.sh)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sn="${SWARMNAV_BUILD_DIR:-$root/build}/bin/swarmnav"
seed=${1:-0}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$root"
export OPENBLAS_NUM_THREADS=1
for s in real_random real_corridor real_circle_static real_circle_pedestrians; do
  "$sn" rollout "models/scenes/$s.xml" --planner swarmnav --seed "$seed" \
    --video "media/${s}_swarmnav.mp4" --size 640x480 --fps 30 --out "$tmp/$s"
  "$sn" plot trajectories "$tmp/$s/trajectories.csv" --scene "models/scenes/$s.xml" \
    -o "media/${s}_swarmnav_trajectories.png" --title "$s (SwarmNav policy, seed $seed)"
done
"$sn" plot velocities "$tmp/real_circle_pedestrians/trajectories.csv" \
  -o media/real_circle_pedestrians_swarmnav_velocities.png --title "circle with 2 pedestrians (SwarmNav, seed $seed)"
for row in "10 10 5" "10 10 10" "10 20 5" "20 20 10"; do
  set -- $row
  "$sn" eval --method swarmnav --map "$1" --robots "$2" --obstacles "$3" --trials 1 --seed "$seed" --threads 1 \
    --plot "media/circle_${1}x${1}_r${2}_o${3}_swarmnav_trajectories.png"
done
# ORCA in the same scenes, seed 1: rollout, plot, then a replay of the car poses as video.
for s in real_random real_corridor real_circle_static real_circle_pedestrians; do
  "$sn" rollout "models/scenes/$s.xml" --planner orca --seed 1 --out "$tmp/orca_$s"
  "$sn" plot trajectories "$tmp/orca_$s/trajectories.csv" --scene "models/scenes/$s.xml" \
    -o "media/${s}_orca_trajectories.png" --title "$s (ORCA, seed 1)"
  "$sn" render "models/scenes/$s.xml" --replay "$tmp/orca_$s/trajectories.csv" --video "media/${s}_orca.mp4" \
    --size 640x480 --fps 30
done
"$sn" plot velocities "$tmp/orca_real_circle_pedestrians/trajectories.csv" \
  -o media/real_circle_pedestrians_orca_velocities.png --title "circle with 2 pedestrians (ORCA, seed 1)"
# The 20-seed tables: the scenes' policy, ORCA, and swarmnav_stage6.pt (stage 6) without the static-obstacle
# fine-tune; LiDAR-only perception with the scenes' own noise and start jitter (models/scenes/README.md).
"$sn" rollout-table --planner swarmnav --seeds 20 --out media --name realworld_swarmnav
"$sn" rollout-table --planner orca --seeds 20 --out media --name realworld_orca
"$sn" rollout-table --planner swarmnav --policy models/policies/swarmnav_stage6.pt --seeds 20 \
  --out media --name realworld_swarmnav_stage6
