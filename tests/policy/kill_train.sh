#!/usr/bin/env bash
# kill_train.sh SWARMNAV ROOT: SIGKILL `swarmnav train` at random instants (checkpoint writes included,
# one after every epoch), then --resume, until the run ends. After every kill a whole checkpoint is
# there (last.pt, or last.pt.prev when the kill cut a write off) and loads; the finished run is the
# uninterrupted one: the same train.csv rows (timings aside) and the same final weights (mid-stage
# checkpoints carry the worlds, last.pt.env, so nothing restarts).
set -uo pipefail
sn=$1; root=$2
cfg=$root/tests/policy/kill_train.yaml
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
export OPENBLAS_NUM_THREADS=1
fail() { echo "FAILED: $*"; exit 1; }
loads() { "$sn" eval --method swarmnav --policy "$1" --robots 2 --map 4 --trials 1 >/dev/null 2>&1; }
RANDOM=7
kills=0
args=(train --config "$cfg" --out "$d/run" --seed 3 --threads 1)
"$sn" train --config "$cfg" --out "$d/clean" --seed 3 --threads 1 >/dev/null 2>&1 || fail "the uninterrupted run failed"
untimed() { tail -n +3 "$1" | cut -d, -f1-5,7-18; }   # every epoch row without wall_s, rollout_s, update_s
weights() { grep -o '"pt_sha256": *"[0-9a-f]*"' "$1.json"; }
same_as_clean() {
  [ "$(untimed "$d/run/train.csv")" = "$(untimed "$d/clean/train.csv")" ] || fail "$1: train.csv differs from the uninterrupted run's"
  [ "$(weights "$d/run/final.pt")" = "$(weights "$d/clean/final.pt")" ] || fail "$1: final.pt differs from the uninterrupted run's"
}
for round in $(seq 12); do
  "$sn" "${args[@]}" $([ -e "$d/run/last.pt" ] && echo --resume) >/dev/null 2>"$d/err" &
  pid=$!
  # Once it trains (its first epoch line: torch start-up takes a variable time), a random 0-0.5 s more.
  for _ in $(seq 200); do [ -s "$d/err" ] && break; kill -0 "$pid" 2>/dev/null || break; sleep 0.05; done
  sleep "0.$((RANDOM % 5))$((RANDOM % 10))"
  if kill -9 "$pid" 2>/dev/null; then
    wait "$pid" 2>/dev/null
    kills=$((kills + 1))
    [ -e "$d/run/last.pt" ] || continue   # killed before the first checkpoint: starts over
    loads "$d/run/last.pt" || loads "$d/run/last.pt.prev" || fail "no whole checkpoint after kill $kills"
  else
    wait "$pid" || fail "train exited with an error: $(tail -3 "$d/err")"
    break
  fi
done
if [ ! -e "$d/run/final.pt" ]; then
  "$sn" "${args[@]}" $([ -e "$d/run/last.pt" ] && echo --resume) >/dev/null 2>"$d/err" || fail "the last run failed: $(tail -3 "$d/err")"
fi
[ "$kills" -ge 3 ] || fail "only $kills kills landed (the run is too short for the test)"
loads "$d/run/final.pt" || fail "final.pt does not load"
rows=$(($(wc -l < "$d/run/train.csv") - 2))  # schema line, header
[ "$rows" -eq 120 ] || fail "train.csv has $rows epoch rows, expected 120"
awk -F, 'NR > 2 && $4 != NR - 2 { bad = 1 } END { exit bad }' "$d/run/train.csv" || fail "train.csv epochs out of order"
same_as_clean "after $kills random kills"
# Then at every instant of a checkpoint write (core/crash_point.h), deterministically, each in a process
# resumed from the run before: between the hard links that keep last.pt.prev, after them, after the
# .opt, .env and .pt renames, after the sidecar. After each kill a whole checkpoint loads and --resume
# goes on; the run that ends is the uninterrupted run again.
rm -rf "$d/run"
{ SWARMNAV_CRASH_AT=checkpoint.sidecar:2 "$sn" "${args[@]}" >/dev/null 2>&1; } 2>/dev/null
[ $? -eq 137 ] || fail "crash point checkpoint.sidecar:2 was not reached"
for point in checkpoint.prev_link:1 checkpoint.prev_link:2 checkpoint.prev_link:3 checkpoint.prev \
             checkpoint.opt checkpoint.env checkpoint.pt checkpoint.sidecar; do
  { SWARMNAV_CRASH_AT=$point "$sn" "${args[@]}" --resume >/dev/null 2>"$d/err"; } 2>/dev/null
  rc=$?
  [ "$rc" -eq 137 ] || fail "crash point $point was not reached (exit $rc: $(tail -2 "$d/err"))"
  kills=$((kills + 1))
  loads "$d/run/last.pt" || loads "$d/run/last.pt.prev" || fail "$point: no whole checkpoint"
done
"$sn" "${args[@]}" --resume >/dev/null 2>"$d/err" || fail "resume after the crash points: $(tail -3 "$d/err")"
rows=$(($(wc -l < "$d/run/train.csv") - 2))  # schema line, header
[ "$rows" -eq 120 ] || fail "after the crash points train.csv has $rows epoch rows, expected 120"
awk -F, 'NR > 2 && $4 != NR - 2 { bad = 1 } END { exit bad }' "$d/run/train.csv" || fail "train.csv epochs out of order after the crash points"
same_as_clean "after the crash points"
echo "ok: $kills kills"
exit 0
