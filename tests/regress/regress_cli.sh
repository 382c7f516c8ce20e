#!/usr/bin/env bash
# regress_cli.sh SWARMNAV ROOT CASE: `swarmnav regress` end to end on a copy of the circle scene with two
# pedestrians (ORCA, seeds 8-9: both successful with the scene's noise and start jitter,
# media/realworld_orca.csv), one ctest per CASE:
#   record_check  record then check passes, JUnit with one testcase per run; recording twice is identical
#   collision     a setting that makes cars collide fails with exit 1 naming scene, seed and metric
#   drift         a drift within its tolerance passes, one beyond fails, a tolerance file widens it
#   scene_edited  an edited scene is exit 2 "changed since recording"; --update re-records, then it holds
#   update_keeps_paths  --update from another directory keeps a scene's data-path checkpoint as stored
#   bad_input     exit 2 naming the file and field, no file written
set -uo pipefail
sn=$1; root=$2; case=$3
xsd=$root/tests/regress/junit.xsd
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
cd "$d" || exit 1
cp "$root/models/scenes/real_circle_pedestrians.xml" scene.xml
fail() { echo "FAILED: $*"; exit 1; }
expect() {  # expect CODE PATTERN ARGS...: exit code and a fixed string of the output
  local code=$1 pattern=$2; shift 2
  out=$("$sn" "$@" 2>&1); rc=$?
  [ "$rc" -eq "$code" ] || fail "expected exit $code, got $rc: $sn $* -> $out"
  [ -z "$pattern" ] || grep -qF -- "$pattern" <<<"$out" || fail "missing '$pattern' in: $out"
}

expect 0 "recorded 2 runs (2 successful) of 1 scene(s) -> g/golden.json" \
  regress record --scenes scene.xml --seeds 2 --first-seed 8 --planner orca -o g/golden.json
grep -q '"path": "../scene.xml"' g/golden.json || fail "scene path not stored relative to the golden file"

case $case in
record_check)
expect 0 "2 runs, 2 hold, 0 failed" regress check g/golden.json --junit ok.xml
xmllint --noout --schema "$xsd" ok.xml || fail "ok.xml does not validate"
[ "$(grep -c '<testcase ' ok.xml)" -eq 2 ] || fail "expected 2 testcases in ok.xml"
grep -q '<failure' ok.xml && fail "a failure in ok.xml"
# Recording again gives the same file (deterministic per seed).
"$sn" regress record --scenes scene.xml --seeds 2 --first-seed 8 --planner orca -o g/again.json >/dev/null 2>&1
diff <(grep -v '"command"' g/golden.json) <(grep -v '"command"' g/again.json) || fail "two recordings differ"
;;
collision)
expect 1 "collisions: 0 -> " regress check g/golden.json --set "safety/range=0;sensing/radius=0.01" --junit bad.xml
grep -qF "FAIL scene seed 9" <<<"$out" || fail "scene and seed not named: $out"
grep -qF "(1 regression" <<<"$out" || grep -qF "(2 regression" <<<"$out" || fail "no regression counted: $out"
xmllint --noout --schema "$xsd" bad.xml || fail "bad.xml does not validate"
grep -q '<failure type="regression" message="success: true -&gt; false' bad.xml || fail "no regression failure in bad.xml"
[ "$(grep -c '<testcase ' bad.xml)" -eq 2 ] || fail "expected 2 testcases in bad.xml"
;;
drift)
# car0's recorded arrival of seed 9 moved by 2 % holds (tolerance max(0.5 s, 5 %)), by 50 % fails.
scale() {
  perl -pe 'if (!$done && /"seed":9\b/) { s/"arrival_time_s":\[([0-9.]+)/sprintf("\"arrival_time_s\":[%.4f", $1*'"$1"')/e; $done = 1 }' \
    g/golden.json > g/scaled.json
}
scale 1.02
expect 0 "2 runs, 2 hold" regress check g/scaled.json
scale 1.5
expect 1 "drift      arrival_time[car0]" regress check g/scaled.json
grep -qF "(0 regression, 1 drift only)" <<<"$out" || fail "expected one drift: $out"
printf 'arrival_time: {relative: 0.6}\n' > loose.yaml
expect 0 "2 runs, 2 hold" regress check g/scaled.json --tolerance-file loose.yaml
printf 'arrival_time: {relative: 0.1}\narrival_time: {relative: 0.6}\n' > twice.yaml
expect 2 "twice.yaml: line 2: key 'arrival_time' appears twice (first on line 1)" regress check g/scaled.json --tolerance-file twice.yaml
printf 'arrival_tme: {relative: 0.6}\n' > typo.yaml
expect 2 "typo.yaml: arrival_tme: unknown metric" regress check g/scaled.json --tolerance-file typo.yaml
;;
scene_edited)
cp scene.xml scene.orig
sed -i 's|<numeric name="swarmnav/goal_radius" data="[^"]*"/>|<numeric name="swarmnav/goal_radius" data="0.3"/>|' scene.xml
cmp -s scene.xml scene.orig && fail "the scene edit did not change the file"
expect 2 "scene scene (" regress check g/golden.json
grep -qF "changed since recording" <<<"$out" || fail "no hash message: $out"
cp g/golden.json g/before.json
# The explicit way to ask what the edit does to the goldens: the runs against the edited scene, named on
# stderr; the golden file stays as it was. A larger goal radius makes the cars arrive earlier: a finding.
out=$("$sn" regress check g/golden.json --allow-changed 2>&1); rc=$?
[ "$rc" -eq 0 ] || [ "$rc" -eq 1 ] || fail "--allow-changed: exit $rc: $out"
grep -qF "changed since recording: its runs are compared as it is now" <<<"$out" || fail "--allow-changed: no note: $out"
grep -qF "2 runs," <<<"$out" || fail "--allow-changed: no summary: $out"
cmp -s g/golden.json g/before.json || fail "--allow-changed rewrote the golden file"
expect 2 "excludes" regress check g/golden.json --allow-changed --update
expect 0 "updated g/golden.json: 2 runs re-recorded" regress check g/golden.json --update
cmp -s g/golden.json g/before.json && fail "--update did not rewrite the golden file"
expect 0 "2 runs, 2 hold, 0 failed" regress check g/golden.json
;;
update_keeps_paths)
# real_random names its checkpoint by a data path (models/policies/...). Re-recorded from the repository
# root, where that path also exists relative to the working directory, it must stay a data path.
cp "$root/models/scenes/real_random.xml" random.xml
expect 0 "recorded 1 runs" regress record --scenes random.xml --seeds 1 --first-seed 1 -o g/pol.json
grep -qF '"policy": "models/policies/swarmnav_statics.pt"' g/pol.json || fail "recorded policy path: $(grep '"policy"' g/pol.json)"
echo "<!-- edited -->" >> random.xml
out=$(cd "$root" && "$sn" regress check "$d/g/pol.json" --update 2>&1) || fail "--update from the root: $out"
grep -qF '"policy": "models/policies/swarmnav_statics.pt"' g/pol.json || fail "--update rewrote the checkpoint path: $(grep '"policy"' g/pol.json)"
;;
bad_input)
mv scene.xml scene.gone
expect 2 "not found" regress check g/golden.json --junit none.xml
[ -e none.xml ] && fail "JUnit written for bad input"
mv scene.gone scene.xml
echo '{' > g/broken.json
expect 2 "g/broken.json: not valid JSON" regress check g/broken.json
sed 's/"schema_version": 1/"schema_version": 7/' g/golden.json > g/v7.json
expect 2 "g/v7.json: schema_version: 7 is not supported" regress check g/v7.json
expect 2 "nosuch.json: golden file not found" regress check nosuch.json
expect 2 "--scenes: nosuch.xml: scene not found" regress record --scenes nosuch.xml -o g/x.json
[ -e g/x.json ] && fail "golden written for a missing scene"
expect 2 "--seeds: must be in [1, 100000]" regress record --scenes scene.xml --seeds 0 -o g/x.json
expect 2 "must be a non-negative integer" regress record --scenes scene.xml --first-seed -1 -o g/x.json
expect 2 "option \"lidar/rays\" (--set or the host's options) must be in [1, 1000], got 0" regress record --scenes scene.xml --set "lidar/rays=0" -o g/x.json
[ -e g/x.json ] && fail "golden written for bad input"
ls g/*.tmp 2>/dev/null && fail "temporary file left behind"
;;
*) fail "unknown case $case" ;;
esac
exit 0
