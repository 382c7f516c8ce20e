#!/usr/bin/env bash
# hostile_mjcf.sh SWARMNAV ROOT: variants of a shipped scene with numbers MuJoCo compiles but nobody can
# simulate, or swarmnav/ keys that are wrong. `check` and `rollout` each exit 2 within 10 s, naming the
# element or key, and rollout writes no output folder. A scene whose contact buffer overflows is exit 1
# for both, the reason in rollout's summary line.
set -uo pipefail
sn=$1; root=$2
src=$root/models/scenes/real_random.xml
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
n=0
case_() {  # case_ NAME SED-EXPRESSION EXPECTED-MESSAGE
  local name=$1 expr=$2 message=$3
  sed "$expr" "$src" > "$d/$name.xml"
  cmp -s "$src" "$d/$name.xml" && fail "$name: the edit did not change the scene"
  for cmd in check rollout; do
    args=("$d/$name.xml")
    [ $cmd = rollout ] && args+=(--planner orca --seconds 2 --out "$d/out_$name")
    out=$(timeout 10 "$sn" $cmd "${args[@]}" 2>&1); rc=$?
    [ "$rc" -eq 2 ] || fail "$name: $cmd exited $rc (expected 2): $out"
    grep -qF -- "$message" <<<"$out" || fail "$name: $cmd: missing '$message' in: $out"
  done
  [ -e "$d/out_$name" ] && fail "$name: rollout wrote its output folder"
  n=$((n + 1))
}
case_ timestep_zero 's/timestep="0.004"/timestep="0"/' '<option timestep>: must be a finite number in [1e-5, 0.1] s'
case_ timestep_negative 's/timestep="0.004"/timestep="-0.01"/' '<option timestep>: must be a finite number'
case_ timestep_tiny 's/timestep="0.004"/timestep="1e-9"/' '<option timestep>: must be a finite number in [1e-5, 0.1] s'
case_ timestep_nan 's/timestep="0.004"/timestep="nan"/' '<option timestep>: must be a finite number'
case_ position_inf '0,/<body name="car0_chassis" pos="[^"]*"/s//<body name="car0_chassis" pos="inf 0 0"/' '<body name="car0_chassis">: pos must be finite'
case_ mass_huge '0,/mass="1.5"/s//mass="1e300"/' '<body name="car0_chassis">: mass must be a finite number in [0, 1e6] kg'
case_ map_negative 's|"swarmnav/map_size" data="5"|"swarmnav/map_size" data="-5"|' 'swarmnav/map_size" must be in (0, 10000] m'
case_ map_nan 's|"swarmnav/map_size" data="5"|"swarmnav/map_size" data="nan"|' 'swarmnav/map_size" must be finite'
case_ time_limit_zero 's|"swarmnav/time_limit" data="[^"]*"|"swarmnav/time_limit" data="0"|' 'swarmnav/time_limit" must be in (0, 1e6] s, got 0'
case_ duplicate_agent 's|data="car0 car1 car2 car3"|data="car0 car0 car2 car3"|' "lists 'car0' twice"
case_ goal_outside 's|"swarmnav/goal/car0" data="[^"]*"|"swarmnav/goal/car0" data="100 100"|' 'swarmnav/goal/car0" lies outside the arena'
case_ rays_below_sensors 's|"swarmnav/lidar/rays" data="72"|"swarmnav/lidar/rays" data="5"|' "has more LiDAR ray sites (car0_lidar_05 exists)"
case_ key_typo 's|"swarmnav/goal_radius"|"swarmnav/goal_raduis"|' '<custom> key "swarmnav/goal_raduis": unknown key (known: agents,'
# The engine plugin's <config>: an attribute it does not declare (MuJoCo's compiler refuses it), a bad
# value, a car the model lacks, a missing policy file.
case_ plugin_unknown_attribute 's|<instance name="swarmnav"/>|<instance name="swarmnav"><config key="lidar/rayz" value="8"/></instance>|' 'lidar/rayz'
case_ plugin_bad_value 's|<instance name="swarmnav"/>|<instance name="swarmnav"><config key="lidar/rays" value="0"/></instance>|' 'lidar/rays'
case_ plugin_missing_car 's|<instance name="swarmnav"/>|<instance name="swarmnav"><config key="agents" value="car0 car1 car2 car3 car9"/></instance>|' 'car9'
# A missing policy file is refused where the scene's own planner needs it (check, a rollout of the
# scene's planner); `rollout --planner orca` does not load it.
sed 's|<instance name="swarmnav"/>|<instance name="swarmnav"><config key="policy" value="/nonexistent/p.pt"/></instance>|' "$src" > "$d/no_policy.xml"
for args in "check $d/no_policy.xml" "rollout $d/no_policy.xml --seconds 1 --out $d/out_no_policy"; do
  out=$(timeout 10 "$sn" $args 2>&1); rc=$?
  [ "$rc" -eq 2 ] && grep -qF "/nonexistent/p.pt" <<<"$out" || fail "no_policy: $args: rc $rc: $out"
done
[ -e "$d/out_no_policy" ] && fail "no_policy: rollout wrote its output folder"
timeout 10 "$sn" rollout "$d/no_policy.xml" --planner orca --seconds 1 --out "$d/out_no_policy_orca" >/dev/null 2>&1 ||
  fail "no_policy: rollout --planner orca needs no policy"
case_ layout_unknown 's|"swarmnav/layout" data="random"|"swarmnav/layout" data="room"|' 'swarmnav/layout" must be circle, random, corridor or custom, not '"'room'"
# Plugin options through --set: a number given as text, a path-check step that would never finish,
# unknown keys at the top level and in a group, a planner that does not exist.
for opt in "safety/range=nan|option \"safety/range\" (--set or the host's options) must be a number, got 'nan'" \
           "safety/sample_time=1e-12|option \"safety/sample_time\" (--set or the host's options) must be in [0.001, 1] s, got 1e-12" \
           "lidar/noise=abc|option \"lidar/noise\" (--set or the host's options) must be a number, got 'abc'" \
           "seed=abc|--set seed=...: the run seed is given by --seed" \
           "plannr=orca|option \"plannr\" (--set or the host's options): unknown key (known: agents," \
           "lidar/nois=0.1|option \"lidar/nois\" (--set or the host's options): unknown key (known under swarmnav/lidar/: rays, range, noise, height)" \
           "perception/gate=abc|option \"perception/gate\" (--set or the host's options) must be a number, got 'abc'" \
           "planner=foo|option \"planner\" (--set or the host's options) must be orca, rvo, pca, swarmnav, rl-rvo or rl-rvo-ours, not 'foo'"; do
  set_=${opt%%|*}; message=${opt#*|}
  out=$(timeout 10 "$sn" rollout "$src" --planner orca --seconds 2 --set "$set_" --out "$d/out_set" 2>&1); rc=$?
  [ "$rc" -eq 2 ] && grep -qF -- "$message" <<<"$out" || fail "--set $set_: rc $rc: $out"
  [ -e "$d/out_set" ] && fail "--set $set_: rollout wrote its output folder"
  n=$((n + 1))
done
# A contact buffer too small for the scene: the run is unhealthy; check and rollout exit 1 and say why.
# MuJoCo 3: contacts and constraints live in the arena; 40 KB holds the model but not its constraints.
sed 's|<size nconmax="80" njmax="360"/>|<size memory="40K"/>|' "$src" > "$d/ncon.xml"
out=$(timeout 20 "$sn" rollout "$d/ncon.xml" --planner orca --seconds 2 --out "$d/out_ncon" 2>&1); rc=$?
[ "$rc" -eq 1 ] && grep -qF "UNHEALTHY simulation: constraint buffer full" <<<"$out" || fail "ncon: rollout rc $rc: $out"
out=$(timeout 20 "$sn" check "$d/ncon.xml" --seconds 2 2>&1); rc=$?
[ "$rc" -eq 1 ] && grep -qF "PROBLEMS" <<<"$out" || fail "ncon: check rc $rc: $out"
echo "ok: $n cases"
exit 0
