#!/usr/bin/env bash
# kill_table2.sh SWARMNAV: SIGKILL `swarmnav table2` at random instants while it alternates between two
# runs that differ (3 and 4 trials per cell). table2.md, .csv and .json are one unit (WriteFilesAtomic):
# after every kill, once the next table2 has started (it completes an interrupted set first), the three
# files are all of one run: the trials in table2.md's "Made by" line and in table2.json agree.
set -uo pipefail
sn=$(realpath "$1")
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
cd "$d" || exit 1
fail() { echo "FAILED: $*"; exit 1; }
args=(table2 --methods orca,pca --rows 5x5/0,10x10/5 --threads 1 --out out)
consistent() {
  [ -e out/table2.md ] || return 0
  md=$(grep -o -- '--trials [0-9]*' out/table2.md | head -1 | tr -dc '0-9')
  js=$(grep -m1 '"trials"' out/table2.json | tr -dc '0-9')
  csv=$(grep -c 'success' out/table2.csv)
  [ "$md" = "$js" ] && [ "$csv" -gt 0 ] || fail "mixed table: md says $md trials, json $js"
}
RANDOM=11
kills=0
for round in $(seq 16); do
  trials=$((3 + round % 2))
  "$sn" "${args[@]}" --trials "$trials" >/dev/null 2>&1 &
  pid=$!
  sleep "0.$((RANDOM % 10))$((RANDOM % 10))"
  kill -9 "$pid" 2>/dev/null && kills=$((kills + 1))
  wait "$pid" 2>/dev/null
  if ls out/.swarmnav-commit-* >/dev/null 2>&1; then  # a kill inside the renames: the next start completes it
    "$sn" "${args[@]}" --trials 0 >/dev/null 2>&1
    ls out/.swarmnav-commit-* >/dev/null 2>&1 && fail "the journal was not completed"
  fi
  consistent
done
# Then at every instant of the commit itself (core/crash_point.h), deterministically: after the
# temporaries are written, after the journal, after each of the three renames. Each kill leaves the old
# set or a journal that the next start completes into the new one, never a mix.
"$sn" "${args[@]}" --trials 3 >/dev/null 2>&1 || fail "a full run before the crash points"
for point in commit.temporaries commit.journal commit.rename:1 commit.rename:2 commit.rename:3; do
  trials=$([ "$(grep -m1 '"trials"' out/table2.json | tr -dc '0-9')" = 3 ] && echo 4 || echo 3)
  { SWARMNAV_CRASH_AT=$point "$sn" "${args[@]}" --trials "$trials" >/dev/null 2>&1; } 2>/dev/null
  rc=$?
  [ "$rc" -eq 137 ] || fail "crash point $point was not reached (exit $rc)"
  kills=$((kills + 1))
  journal=$(ls out/.swarmnav-commit-* 2>/dev/null | wc -l)
  case $point in
    commit.temporaries) [ "$journal" -eq 0 ] || fail "$point: a journal before the commit" ;;
    *) [ "$journal" -eq 1 ] || fail "$point: no journal left to complete" ;;
  esac
  "$sn" "${args[@]}" --trials 0 >/dev/null 2>&1   # refused (exit 2), but it completes the interrupted set first
  ls out/.swarmnav-commit-* >/dev/null 2>&1 && fail "$point: the journal was not completed"
  consistent
  now=$(grep -m1 '"trials"' out/table2.json | tr -dc '0-9')
  if [ "$point" = commit.temporaries ]; then
    [ "$now" != "$trials" ] || fail "$point: the uncommitted run replaced the table"
  else
    [ "$now" = "$trials" ] || fail "$point: the committed run ($trials trials) was not completed (table says $now)"
  fi
done
out=$("$sn" "${args[@]}" --trials 3 2>&1) || fail "a last full run: $out"
consistent
ls out/*.tmp >/dev/null 2>&1 && fail "temporary files left behind"
[ "$kills" -ge 4 ] || fail "only $kills kills landed"
echo "ok: $kills kills"
