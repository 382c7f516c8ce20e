#!/usr/bin/env bash
# generalisation.sh SWARMNAV ROOT: `swarmnav generalisation` on a two-row list: the three files, their
# schemas, one row per (row, method) in the CSV, the rows' world settings recorded in each result, the
# same files for the same seed, and no files at all for a refused rows file.
set -uo pipefail
sn=$1; root=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
run() { "$sn" generalisation --rows "$root/tests/cli/data/gen_rows.yaml" --methods orca,pca --trials 3 --seed 5 --out "$1" >/dev/null 2>&1; }
run "$d/a" || fail "run a"
run "$d/b" || fail "run b"
for f in generalisation.md generalisation.csv generalisation.json; do
  if [ $f = generalisation.json ]; then  # equal but for the wall-clock timings
    python3 - "$d/a/$f" "$d/b/$f" <<'PY' || fail "$f differs between two runs with the same seed"
import json, sys
def strip(x):
    if isinstance(x, dict): return {k: strip(v) for k, v in x.items() if "compute" not in k and "plan_" not in k}
    if isinstance(x, list): return [strip(v) for v in x]
    return x
a, b = (strip(json.load(open(p))) for p in sys.argv[1:3])
assert a == b
PY
    continue
  fi
  [ -s "$d/a/$f" ] || fail "no $f"
  # The Markdown names its --out; everything else is the same.
  cmp -s <(sed "s|$d/a|OUT|g" "$d/a/$f") <(sed "s|$d/b|OUT|g" "$d/b/$f") || fail "$f differs between two runs with the same seed"
done
out=$("$sn" schemas --check "$d/a/generalisation.json" "$d/a/generalisation.csv" 2>&1) || fail "schemas: $out"
# 2 rows x 2 methods = 4 data lines after the schema line and the header.
[ "$(tail -n +3 "$d/a/generalisation.csv" | wc -l)" -eq 4 ] || fail "csv rows: $(cat "$d/a/generalisation.csv")"
grep -q '^corridor 10x10 4,orca,' "$d/a/generalisation.csv" || fail "no corridor orca row"
python3 - "$d/a/generalisation.json" <<'PY' || fail "json content"
import json, sys
r = json.load(open(sys.argv[1]))["results"]
assert [x["row"] for x in r] == ["corridor 10x10 4"] * 2 + ["circle 8x8 6/2 fast noisy"] * 2, [x["row"] for x in r]
assert [x["method"] for x in r] == ["orca", "pca"] * 2
assert all(x["layout"] == "corridor" for x in r[:2]) and all(x["layout"] == "circle" for x in r[2:])
w = r[2]["config"]["world"]
assert w["obstacle_speed_min"] == 0.5 and w["obstacle_speed_max"] == 1.0 and w["sensing_noise"] == 0.05, w
assert "sensing_noise" not in r[0]["config"]["world"] and r[0]["config"]["world"]["obstacle_speed_max"] == 0.3
PY
# Refused rows files: exit 2, the file and field named, nothing written.
for bad in "gen_bad_speed.yaml:rows[0].obstacle_speed: must be 0 <= min <= max" "gen_bad_key.yaml:rows[0].obstacle: unknown key"; do
  file=${bad%%:*}; msg=${bad#*:}
  out=$("$sn" generalisation --rows "$root/tests/cli/data/$file" --methods orca --trials 1 --out "$d/bad" 2>&1); rc=$?
  [ $rc -eq 2 ] || fail "$file: exit $rc: $out"
  grep -qF "$file: $msg" <<<"$out" || fail "$file: message: $out"
  [ ! -e "$d/bad" ] || fail "$file: left $d/bad behind"
done
out=$("$sn" generalisation --methods orca --policy x.pt --trials 1 --out "$d/bad" 2>&1); rc=$?
[ $rc -eq 2 ] && grep -q -- "--policy: is the swarmnav method's checkpoint" <<<"$out" || fail "--policy without swarmnav: $rc $out"
echo "ok"
