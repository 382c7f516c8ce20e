#!/usr/bin/env bash
# When did a robot that hit a dynamic obstacle first have it among its m observed neighbours? Runs trial 0
# of base seeds 1..N (one trial each, so each failing run has a trace), and for every trial that ends on a
# dynamic obstacle prints how long before the hit the obstacle had been among the robot's m nearest
# within r_max (centre distance, the observation's selection), its rank among everything just before that,
# the surface gap and the robot's speed when it entered. Output: one CSV row per failed trial on stdout.
# Usage: scripts/first_seen.sh POLICY MAP ROBOTS OBSTACLES N   (needs a built tree: scripts/build.sh)
# Example: scripts/first_seen.sh models/policies/swarmnav_stage16.pt 10 20 5 400
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sn="${SWARMNAV_BUILD_DIR:-$root/build}/bin/swarmnav"
[ $# -eq 5 ] || { echo "usage: scripts/first_seen.sh POLICY MAP ROBOTS OBSTACLES N" >&2; exit 2; }
policy=$1 map=$2 robots=$3 obstacles=$4 n=$5
export OPENBLAS_NUM_THREADS=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "seed,hit,seen_for_s,rank_before,gap_m,speed_mps"
for s in $(seq 1 "$n"); do
  [ $((s % 50)) -eq 0 ] && echo "[first_seen] $s/$n" >&2
  "$sn" eval --method swarmnav --policy "$policy" --map "$map" --robots "$robots" --obstacles "$obstacles" \
    --trials 1 --seed "$s" --threads 1 --json "$tmp/t.json" --trace "$tmp/t.csv" >/dev/null 2>&1
  python3 - "$tmp/t.json" "$tmp/t.csv" "$s" <<'PY'
import collections, csv, json, math, sys
d = json.load(open(sys.argv[1]))
trial = d["per_trial"][0]
if not trial["collisions"]:
    sys.exit(0)
c = trial["collisions"][0]
if c["hit"] != "dynamic_obstacle":
    print(f"{sys.argv[3]},{c['hit']},,,,")
    sys.exit(0)
m, r_max = d["config"]["table_i"]["m"], d["config"]["table_i"]["r_max"]
gap0 = d["config"]["world"]["robot_radius"] + d["config"]["world"]["obstacle_radius"]
me, other = f"robot{c['robot']}", f"obstacle{c['other']}"
by = collections.defaultdict(dict)
for r in csv.reader(open(sys.argv[2])):
    if r and not r[0].startswith("#") and r[0] != "time":
        by[round(float(r[0]), 6)][r[1]] = r
num = lambda x: float(x) if x else 0.0
times = sorted(by)
entered, info = None, None
for t in reversed(times[:-1]):  # back from the step before the hit
    a = by[t][me]
    x, y = num(a[3]), num(a[4])
    ranked = [n for _, n in sorted((math.hypot(num(b[3]) - x, num(b[4]) - y), n) for n, b in by[t].items() if n != me)]
    o = by[t][other]
    dist = math.hypot(num(o[3]) - x, num(o[4]) - y)
    if other in ranked[:m] and dist <= r_max:
        entered = t
        info = (dist - gap0, math.hypot(num(a[5]), num(a[6])))
        continue
    if entered is None:
        print(f"{sys.argv[3]},dynamic_obstacle,0,{ranked.index(other)},,")
    else:
        print(f"{sys.argv[3]},dynamic_obstacle,{times[-1] - entered:.1f},{ranked.index(other)},{info[0]:.2f},{info[1]:.2f}")
    break
else:
    print(f"{sys.argv[3]},dynamic_obstacle,{times[-1] - times[0]:.1f},always,,")
PY
done
