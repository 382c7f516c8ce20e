#!/usr/bin/env bash
# output_schemas.sh SWARMNAV ROOT: a short run of each command that writes output files; every file
# carries its schema and has exactly the fields README.md "Output files" declares (`swarmnav schemas
# --check`). A file with a field removed or added is reported (exit 1, naming the field).
set -uo pipefail
sn=$1; root=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
cd "$d" || exit 1
fail() { echo "FAILED: $*"; exit 1; }
# A crowded 5 m map with 10 walkers: RVO collides in some trials, so per_trial[].collisions[] is checked too.
"$sn" eval --method rvo --robots 10 --map 5 --obstacles 10 --trials 3 --seed 3 --json e.json --trace t.csv >/dev/null 2>&1 \
  || fail "eval"
grep -q '"hit"' e.json || fail "eval: no collision recorded, collisions[] unchecked"
"$sn" table2 --rows 5x5/0 --trials 1 --methods orca --out t2 >/dev/null 2>&1 || fail "table2"
"$sn" table3 --methods orca --robots 40 --map 20 --trials 1 --out t3 >/dev/null 2>&1 || fail "table3"
files=(e.json t.csv t2/table2.json t2/table2.csv t3/table3.json)
if "$sn" train --help >/dev/null 2>&1; then
  printf 'stages:\n  - epochs: 2\n    robots: 2\n' > tiny.yaml
  "$sn" train --config tiny.yaml --out tr --seed 1 --threads 1 --quiet >/dev/null 2>&1 || fail "train"
  files+=(tr/train.csv)
fi
if [ -e "$root/models/scenes/real_circle_pedestrians.xml" ] && "$sn" rollout --help >/dev/null 2>&1; then
  "$sn" rollout "$root/models/scenes/real_circle_pedestrians.xml" --planner orca --seconds 3 --out ro >/dev/null 2>&1 \
    || fail "rollout"
  "$sn" rollout-table --scenes "$root/models/scenes/real_random.xml" --planner orca --seconds 2 --seeds 1 --out rt \
    >/dev/null 2>&1 || fail "rollout-table"
  "$sn" gap --scenes "$root/models/scenes/real_circle_pedestrians.xml" --planner orca --seeds 1 --seconds 2 --out gap \
    >/dev/null 2>&1 || fail "gap"
  files+=(ro/metrics.json ro/trajectories.csv ro/events.csv rt/realworld.csv gap/gap.json)
fi
out=$("$sn" schemas --check "${files[@]}" 2>&1) || fail "schemas --check: $out"
[ "$(grep -c ': ok$' <<<"$out")" -eq ${#files[@]} ] || fail "not every file checked: $out"
# Tampered copies: a missing member, an undeclared member, a CSV column renamed.
sed 's/"avg_speed"/"avg_sped"/' e.json > bad.json
out=$("$sn" schemas --check bad.json 2>&1); rc=$?
[ $rc -eq 1 ] && grep -q "missing avg_speed" <<<"$out" && grep -q "undeclared avg_sped" <<<"$out" || fail "bad.json: rc $rc: $out"
[ -e ro/trajectories.csv ] && sed '2s/,safety$/,safe/' ro/trajectories.csv > bad.csv || sed '2s/,radius$/,r/' t.csv > bad.csv
out=$("$sn" schemas --check bad.csv 2>&1); rc=$?
[ $rc -eq 1 ] && grep -q "header is" <<<"$out" || fail "bad.csv: rc $rc: $out"
echo '{"a": 1}' > none.json
out=$("$sn" schemas --check none.json 2>&1); rc=$?
[ $rc -eq 2 ] && grep -q 'none.json: no "schema" member' <<<"$out" || fail "none.json: rc $rc: $out"
echo "ok: ${#files[@]} files match their schemas"
