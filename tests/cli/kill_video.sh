#!/usr/bin/env bash
# kill_video.sh SWARMNAV ROOT: a `rollout --video` killed mid-run leaves its <video>.partial-<pid> (and
# log) but never the video; the next rollout to that video removes them, says so, and writes the video.
set -uo pipefail
sn=$1; root=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
scene=$root/models/scenes/real_random.xml
# The run kills itself (SIGKILL) after its 20th frame (core/crash_point.h): an event, not a time.
SWARMNAV_CRASH_AT=video.frame:20 "$sn" rollout "$scene" --planner orca --seconds 20 --video "$d/v.mp4" --out "$d/a" >/dev/null 2>&1 &
pid=$!
wait "$pid" 2>/dev/null
ls "$d"/v.mp4.partial-* >/dev/null 2>&1 || fail "no partial file to clean (the run ended before the kill?)"
[ -e "$d/v.mp4" ] && fail "a video from a killed run"
out=$("$sn" rollout "$scene" --planner orca --seconds 1 --video "$d/v.mp4" --out "$d/b" 2>&1) || fail "second run: $out"
grep -qF "left by an interrupted run (pid $pid)" <<<"$out" || fail "no message about the stale partial file: $out"
ls "$d"/v.mp4.partial-* >/dev/null 2>&1 && fail "partial files left after the next start"
[ -s "$d/v.mp4" ] || fail "no video from the second run"
exit 0
