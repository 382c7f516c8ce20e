#!/usr/bin/env bash
# mpi_test.sh SWARMNAV ROOT CASE: the OpenMPI scale-out under `mpirun -np 2` (one ctest per CASE):
#   eval          sharded eval equals the single-process JSON exactly (timing fields aside)
#   table2        a two-rank table2 writes the same tables as one process (timing aside)
#   rollout_table a two-rank rollout-table writes the same CSV as one process (timing aside)
#   regress       a two-rank regress record writes the same golden file; a two-rank check holds
#   train         two-rank PPO: parameters bit-identical on both ranks (checked by the trainer at every
#                 checkpoint and at the end), world_size in the sidecar, a stage-boundary --resume equals
#                 the uninterrupted two-rank run, --resume with another world size is exit 2
#   disagree      ranks that see different config contents or command lines are refused (exit 2), as is
#                 a command that does not split its work (it would race on its files)
#   rank_dies     a rank killed mid-run fails the job (non-zero exit) and leaves no result file
#   module        only mpirun loads MPI: swarmnav and libswarmnav_mujoco.so do not link libmpi, a plain run
#                 never maps it, a two-rank run does (the module libswarmnav_dist_mpi.so); a missing module
#                 under mpirun is exit 2 naming it
set -uo pipefail
sn=$1; root=$2; case=$3
mpi=(mpirun --allow-run-as-root --oversubscribe -np 2)
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
cd "$d" || exit 1
export OPENBLAS_NUM_THREADS=1
fail() { echo "FAILED: $*"; exit 1; }
timing='avg_compute_ms|compute_us_per_robot|compute_ms_mean|wall_s'

case $case in
eval)
  args=(eval --method orca --map 10 --robots 10 --obstacles 5 --trials 12 --seed 3 --threads 1)
  "$sn" "${args[@]}" --json one.json >/dev/null 2>&1 || fail "one process"
  "${mpi[@]}" "$sn" "${args[@]}" --json two.json > two.out 2>two.err || fail "two ranks: $(cat two.err)"
  diff <(grep -vE "$timing" one.json) <(grep -vE "$timing" two.json) || fail "sharded eval differs"
  [ "$(grep -c '^method=orca' two.out)" -eq 1 ] || fail "the summary is not printed once: $(cat two.out)"
  grep -q "rank 0's share of 2 ranks" two.err || fail "no progress from rank 0"
  ;;
table2)
  args=(table2 --methods orca,swarmnav --rows 5x5/0,10x10/5 --trials 6 --threads 1 --out out)
  mkdir a b
  (cd a && "$sn" "${args[@]}" >/dev/null 2>&1) || fail "one process"
  (cd b && "${mpi[@]}" "$sn" "${args[@]}" >/dev/null 2>err) || fail "two ranks: $(cat b/err)"
  diff <(sed '/Computation Time/,$d' a/out/table2.md) <(sed '/Computation Time/,$d' b/out/table2.md) || fail "table2.md differs"
  diff <(grep -v avg_compute_ms a/out/table2.csv) <(grep -v avg_compute_ms b/out/table2.csv) || fail "table2.csv differs"
  diff <(grep -vE "$timing" a/out/table2.json) <(grep -vE "$timing" b/out/table2.json) || fail "table2.json differs"
  ;;
rollout_table)
  args=(rollout-table --planner orca --scenes models/scenes/real_random.xml,models/scenes/real_corridor.xml --seeds 2 --threads 1 --out out --name t)
  "$sn" "${args[@]}" >/dev/null 2>&1 || fail "one process"
  mv out one
  "${mpi[@]}" "$sn" "${args[@]}" >/dev/null 2>err || fail "two ranks: $(cat err)"
  diff <(cut -d, -f1-8 one/t.csv) <(cut -d, -f1-8 out/t.csv) || fail "rollout-table CSV differs"
  ;;
regress)
  args=(regress record --scenes models/scenes/real_random.xml,models/scenes/real_circle_static.xml --seeds 2 --planner orca --threads 1)
  "$sn" "${args[@]}" -o one.json >/dev/null 2>&1 || fail "one process"
  "${mpi[@]}" "$sn" "${args[@]}" -o two.json >/dev/null 2>err || fail "two ranks: $(cat err)"
  diff <(grep -v '"command"' one.json) <(grep -v '"command"' two.json) || fail "two-rank golden file differs"
  "${mpi[@]}" "$sn" regress check one.json --threads 1 --junit j.xml >out 2>err || fail "two-rank check: $(cat out err)"
  grep -q "4 runs, 4 hold" out || fail "check summary: $(cat out)"
  [ "$(grep -c '<testcase ' j.xml)" -eq 4 ] || fail "JUnit from the two-rank check"
  ;;
train)
  cfg=$root/tests/mpi/tiny_train.yaml
  sed '/- name: second/,$d' "$cfg" > first.yaml
  "${mpi[@]}" "$sn" train --config "$cfg" --out run --seed 5 --threads 1 >out 2>err || fail "two-rank train: $(tail -5 err)"
  grep -q "parameters bit-identical on 2 ranks" err || fail "no agreement line: $(tail -3 err)"
  grep -q '"world_size": 2' run/last.pt.json || fail "world_size not in the sidecar"
  [ "$(grep -c '"rank_rng_states"' run/last.pt.json)" -eq 1 ] || fail "rank RNG states not in last.pt.json"
  [ "$(wc -l < run/train.csv)" -eq 10 ] || fail "train.csv: expected the schema line, a header and 8 epochs (rank 0 only)"
  "${mpi[@]}" "$sn" train --config first.yaml --out grown --seed 5 --threads 1 >/dev/null 2>&1 || fail "first stage"
  "${mpi[@]}" "$sn" train --config "$cfg" --out grown --seed 5 --threads 1 --resume >/dev/null 2>err || fail "resume: $(tail -3 err)"
  cmp -s run/final.pt grown/final.pt || fail "stage-boundary resume differs from the uninterrupted two-rank run"
  out=$("$sn" train --config "$cfg" --out run --seed 5 --threads 1 --resume 2>&1); rc=$?
  [ "$rc" -eq 2 ] && grep -qF "trained on 2 rank(s); resume it with the same number (now 1)" <<<"$out" || fail "world size: rc $rc $out"
  ;;
disagree)
  mkdir r0 r1
  sed 's/epochs: 4/epochs: 3/' "$root/tests/mpi/tiny_train.yaml" > r0/c.yaml
  cp "$root/tests/mpi/tiny_train.yaml" r1/c.yaml
  out=$(mpirun --allow-run-as-root --oversubscribe -np 1 -wdir "$d/r0" "$sn" train --config c.yaml --out run --seed 1 : \
        -np 1 -wdir "$d/r1" "$sn" train --config c.yaml --out run --seed 1 2>&1); rc=$?
  [ "$rc" -eq 2 ] || fail "expected exit 2, got $rc: $out"
  grep -qF "the config file c.yaml differs" <<<"$out" || fail "no message naming the config: $out"
  [ -e r0/run ] && fail "rank 0 wrote its run"
  out=$(mpirun --allow-run-as-root --oversubscribe -np 1 "$sn" eval --trials 2 --seed 1 : -np 1 "$sn" eval --trials 2 --seed 2 2>&1); rc=$?
  [ "$rc" -eq 2 ] && grep -qF "the command line differs from rank 0's" <<<"$out" || fail "command lines: rc $rc $out"
  out=$("${mpi[@]}" "$sn" scene --cars 2 -o s.xml 2>&1); rc=$?
  [ "$rc" -eq 2 ] && grep -qF "'scene' does not run under mpirun" <<<"$out" || fail "unsharded command: rc $rc $out"
  [ -e s.xml ] && fail "an unsharded command wrote its output under mpirun"
  ;;
module)
  lib=$(dirname "$sn")/../lib
  ldd "$sn" | grep -q libmpi && fail "swarmnav links libmpi"
  [ ! -e "$lib/libswarmnav_mujoco.so" ] || ! ldd "$lib/libswarmnav_mujoco.so" | grep -q libmpi || fail "the plugin links libmpi"
  # Which shared objects a run loads, from the dynamic loader itself (LD_DEBUG=files), at its end: no timing.
  loads() { LD_DEBUG=files "$@" 2>&1 >/dev/null | grep -c 'file=libmpi' ; }
  [ "$(loads "$sn" eval --method orca --trials 4 --seed 1 --threads 1 --json plain.json)" -eq 0 ] || fail "a plain run loaded libmpi"
  [ "$("${mpi[@]}" -x LD_DEBUG=files "$sn" eval --method orca --trials 4 --seed 1 --threads 1 --json two.json 2>&1 >/dev/null | grep -c 'file=libmpi')" -gt 0 ] || fail "a two-rank run did not load libmpi"
  "${mpi[@]}" "$sn" eval --method orca --trials 4 --seed 1 --threads 1 --json two.json >/dev/null 2>err || fail "two ranks: $(cat err)"
  out=$(SWARMNAV_DIST_MPI=/nonexistent/libswarmnav_dist_mpi.so "${mpi[@]}" -x SWARMNAV_DIST_MPI "$sn" eval --trials 2 --json x.json 2>&1); rc=$?
  [ "$rc" -eq 2 ] && grep -qF "the MPI module libswarmnav_dist_mpi.so is not there" <<<"$out" || fail "missing module: rc $rc $out"
  [ -e x.json ] && fail "a run without its MPI module wrote its output"
  ;;
rank_dies)
  # Rank 1 kills itself (SIGKILL) after its third trial: an event, not a time, so the job cannot end
  # before the kill however fast the machine. Rank 0 then waits for rank 1's share, which never comes.
  args=(eval --method orca --map 20 --robots 60 --trials 400 --threads 1 --json out.json)
  mpirun --allow-run-as-root --oversubscribe -np 1 "$sn" "${args[@]}" : \
    -np 1 env SWARMNAV_CRASH_AT=eval.trial:3 "$sn" "${args[@]}" >out 2>err; rc=$?
  [ "$rc" -ne 0 ] || fail "the job succeeded without rank 1"
  [ -e out.json ] && fail "a result file after a rank died"
  ls ./*.tmp ./.*.tmp 2>/dev/null && fail "temporary file left behind"
  ;;
*) fail "unknown case $case" ;;
esac
exit 0
