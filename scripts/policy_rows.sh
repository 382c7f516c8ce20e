#!/usr/bin/env bash
# A learned policy on every row of Table II and Table III (both map sizes), N trials per row from one base
# seed, obstacle-free circles jittered 5 cm (the exact circle is a single scenario per cell). Writes
# OUT.md (a table naming this command) and OUT.csv (row, trials, success, robot collision rate, failures).
# Usage: scripts/policy_rows.sh POLICY SEED TRIALS OUT   (needs a built tree: scripts/build.sh)
# Example: scripts/policy_rows.sh models/policies/swarmnav.pt 8128 500 media/policy/swarmnav_seed8128
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sn="${SWARMNAV_BUILD_DIR:-$root/build}/bin/swarmnav"
[ $# -eq 4 ] || { echo "usage: scripts/policy_rows.sh POLICY SEED TRIALS OUT" >&2; exit 2; }
policy=$1 seed=$2 trials=$3 out=$4
method=swarmnav
case "$(basename "$policy")" in rl_rvo_authors*) method=rl-rvo ;; rl_rvo*) method=rl-rvo-ours ;; esac
cd "$root"
export OPENBLAS_NUM_THREADS=1
mkdir -p "$(dirname "$out")"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# map robots obstacles (Table II's rows, then Table III's 40 and 60 robots in the 20 m and 30 m maps)
rows=("5 5 0" "5 10 0" "5 10 2" "10 10 0" "10 10 5" "10 10 10" "10 20 5" "20 20 0" "20 20 5" "20 20 10"
      "20 20 20" "20 30 10" "20 40 0" "20 60 0" "30 40 0" "30 60 0")
echo "row,map,robots,obstacles,start_jitter,trials,success_rate,robot_collision_rate,fail_robot,fail_dynamic_obstacle,fail_timeout" >"$tmp/rows.csv"
k=0
for row in "${rows[@]}"; do
  set -- $row
  jitter=0; [ "$3" = 0 ] && jitter=0.05
  k=$((k + 1))
  echo "[$k/${#rows[@]}] $1 x $1 m, $2 robots / $3 obstacles" >&2
  "$sn" eval --method "$method" --policy "$policy" --map "$1" --robots "$2" --obstacles "$3" --start-jitter "$jitter" \
    --trials "$trials" --seed "$seed" --threads "${THREADS:-2}" --json "$tmp/row.json" >/dev/null
  python3 - "$tmp/row.json" "$1" "$2" "$3" "$jitter" >>"$tmp/rows.csv" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
f = d["failures"]
print(f"{sys.argv[2]}x{sys.argv[2]} {sys.argv[3]}/{sys.argv[4]},{sys.argv[2]},{sys.argv[3]},{sys.argv[4]},{sys.argv[5]},"
      f"{d['trials']},{d['success_rate']:.3f},{d['robot_collision_rate']:.4f},{f['robot']},{f['dynamic_obstacle']},{f['timeout']}")
PY
done
{
  echo "# \`$(basename "$policy")\` on every Table II / III row, base seed $seed"
  echo
  echo "Made by \`scripts/policy_rows.sh $policy $seed $trials $out\`: $trials trials per row, circle layout,"
  echo "obstacle-free rows with a 5 cm start jitter, the actor's mean action. Failures: trials that ended in a"
  echo "robot-robot collision / a robot-obstacle collision / a timeout."
  echo
  echo "| Map (m) | Robots / obstacles | Success | Robot collision rate | Failures r / o / t |"
  echo "|---|---|---|---|---|"
  tail -n +2 "$tmp/rows.csv" | awk -F, '{ printf "| %s | %s / %s | %s | %s | %s / %s / %s |\n", $2, $3, $4, $7, $8, $9, $10, $11 }'
} >"$tmp/out.md"
mv "$tmp/rows.csv" "$out.csv"
mv "$tmp/out.md" "$out.md"
cat "$out.md"
