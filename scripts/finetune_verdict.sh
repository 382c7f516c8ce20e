#!/usr/bin/env bash
# The verdict on fine-tuning in MuJoCo (issue #16): the four real-world scenes on held-out test seeds
# (201-220 by default, never used to choose a policy or a setting) with swarmnav.pt, swarmnav_statics.pt
# and swarmnav_mujoco.pt, each with the hand-written onboard layers on and off, through
# `swarmnav rollout-table`, and `swarmnav gap` (seeds 201-210) for each policy with the layers on and
# off. Writes media/finetune/: one table per policy and setting (.md + .csv, each naming its command),
# the gap studies, and verdict.md assembled from the CSVs.
# Usage: scripts/finetune_verdict.sh [FIRST_SEED]   (needs a built tree: scripts/build.sh)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sn="${SWARMNAV_BUILD_DIR:-$root/build}/bin/swarmnav"
first=${1:-201}
out=media/finetune
off="safety/enabled=0;keep_right/enabled=0;escape/enabled=0;approach/enabled=0"
cd "$root"
export OPENBLAS_NUM_THREADS=1
mkdir -p "$out"
policies=(swarmnav swarmnav_statics swarmnav_mujoco)
for p in "${policies[@]}"; do
  "$sn" rollout-table --planner swarmnav --policy "models/policies/$p.pt" --seeds 20 --first-seed "$first" \
    --out "$out" --name "${p}_layers_on" >/dev/null
  "$sn" rollout-table --planner swarmnav --policy "models/policies/$p.pt" --seeds 20 --first-seed "$first" \
    --set "$off" --out "$out" --name "${p}_layers_off" >/dev/null
done
for p in "${policies[@]}"; do
  "$sn" gap --planner swarmnav --policy "models/policies/$p.pt" --seeds 10 --first-seed "$first" \
    --out "$out/gap_${p}_layers_on" >/dev/null
  "$sn" gap --planner swarmnav --policy "models/policies/$p.pt" --seeds 10 --first-seed "$first" --layers-off \
    --out "$out/gap_${p}_layers_off" >/dev/null
done

# verdict.md: per scene and policy, success and collisions with the layers on and off, and the safety
# filter's interventions per run (layers on), from the CSVs above.
{
  echo "# Fine-tuning in MuJoCo: the verdict"
  echo
  echo "Made by \`scripts/finetune_verdict.sh $first\`: the four real-world scenes, test seeds $first–$((first + 19))"
  echo "(never used to choose a policy or a setting), each scene's time limit, LiDAR perception with the scenes'"
  echo "noise and start jitter. \"Layers off\": \`--set \"$off\"\`."
  echo "Per-run tables: \`${out}/<policy>_layers_{on,off}.md\`; the gap studies (2-D vs MuJoCo, seeds"
  echo "$first–$((first + 9))): \`${out}/gap_<policy>_layers_{on,off}/gap.md\`. What the numbers say: plugin/README.md,"
  echo "\"Fine-tuned in MuJoCo: how much of the gap it closes\"; how the policy was trained: src/policy/README.md."
  echo
  echo "| Scene | Policy | Success, layers on | Runs with a collision, on | Safety-filter interventions per run, on | Success, layers off | Runs with a collision, off |"
  echo "|---|---|---|---|---|---|---|"
  for s in real_random real_corridor real_circle_static real_circle_pedestrians; do
    for p in "${policies[@]}"; do
      awk -F, -v s="$s" -v p="$p" '
        FNR == 1 || FNR == 2 { next }  # schema line, header
        $1 != s { next }
        FILENAME ~ /_layers_on\.csv$/ { n_on++; ok_on += $3; col_on += ($4 > 0); iv += $10 }
        FILENAME ~ /_layers_off\.csv$/ { n_off++; ok_off += $3; col_off += ($4 > 0) }
        END { printf "| %s | %s | %d/%d | %d | %.1f | %d/%d | %d |\n", s, p, ok_on, n_on, col_on, iv / n_on, ok_off, n_off, col_off }
      ' "$out/${p}_layers_on.csv" "$out/${p}_layers_off.csv"
    done
  done
  echo
  echo "Totals over the four scenes (80 runs each):"
  echo
  echo "| Policy | Success, layers on | Runs with a collision, on | Interventions per run, on | Success, layers off | Runs with a collision, off |"
  echo "|---|---|---|---|---|---|"
  for p in "${policies[@]}"; do
    awk -F, -v p="$p" '
      FNR == 1 || FNR == 2 { next }
      FILENAME ~ /_layers_on\.csv$/ { n_on++; ok_on += $3; col_on += ($4 > 0); iv += $10 }
      FILENAME ~ /_layers_off\.csv$/ { n_off++; ok_off += $3; col_off += ($4 > 0) }
      END { printf "| %s | %d/%d | %d | %.1f | %d/%d | %d |\n", p, ok_on, n_on, col_on, iv / n_on, ok_off, n_off, col_off }
    ' "$out/${p}_layers_on.csv" "$out/${p}_layers_off.csv"
  done
  echo
  echo "Gap studies, success in the 2-D world → in MuJoCo (seeds $first–$((first + 9)); \`gap_<policy>_layers_{on,off}/gap.md\`):"
  echo
  echo "| Scene | Policy | Layers on | Layers off |"
  echo "|---|---|---|---|"
  gap_success() {  # scene, gap.md: "2-D → MuJoCo" from its Success rate row
    awk -v s="$1" '/^## /{cur=$2} /^\| Success rate/ && cur == s {print $5 " → " $7; exit}' "$2"
  }
  for s in real_random real_corridor real_circle_static real_circle_pedestrians; do
    for p in "${policies[@]}"; do
      echo "| $s | $p | $(gap_success "$s" "$out/gap_${p}_layers_on/gap.md") | $(gap_success "$s" "$out/gap_${p}_layers_off/gap.md") |"
    done
  done
} > "$out/verdict.md.tmp"
mv "$out/verdict.md.tmp" "$out/verdict.md"
cat "$out/verdict.md"
