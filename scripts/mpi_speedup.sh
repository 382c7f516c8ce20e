#!/usr/bin/env bash
# OpenMPI speed-up on this machine, 1 vs 2 ranks (one thread each), written to media/mpi_speedup.md:
#   eval: SwarmNav, 1000 circle trials of 60 robots in the 20 m map, starts jittered 5 cm (Table III jitter), seed 4242;
#   train: robot-steps/s of 8 PPO epochs of scripts/mpi_train_throughput.yaml (collection + update).
# Usage: scripts/mpi_speedup.sh [OUT.md]   (build first; takes about 6 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-media/mpi_speedup.md}
sn=build/bin/swarmnav
mpi=(mpirun --allow-run-as-root --oversubscribe -np 2)
export OPENBLAS_NUM_THREADS=1
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }
eval_args=(eval --method swarmnav --map 20 --robots 60 --start-jitter 0.05 --trials 1000 --seed 4242 --threads 1)
echo "[mpi_speedup] eval, 1 rank" >&2
a=$(now); "$sn" "${eval_args[@]}" --json "$t/e1.json" > /dev/null; e1=$(since "$a")
echo "[mpi_speedup] eval, 2 ranks" >&2
a=$(now); "${mpi[@]}" "$sn" "${eval_args[@]}" --json "$t/e2.json" > /dev/null; e2=$(since "$a")
same=$(diff <(grep -vE 'avg_compute_ms|compute_us_per_robot' "$t/e1.json") <(grep -vE 'avg_compute_ms|compute_us_per_robot' "$t/e2.json") >/dev/null && echo identical || echo DIFFERENT)
success=$(grep -m1 '"success_rate"' "$t/e1.json" | tr -dc '0-9.')
train_args=(train --config scripts/mpi_train_throughput.yaml --seed 1 --threads 1)
echo "[mpi_speedup] train, 1 rank" >&2
"$sn" "${train_args[@]}" --out "$t/r1" > /dev/null 2>&1
echo "[mpi_speedup] train, 2 ranks" >&2
"${mpi[@]}" "$sn" "${train_args[@]}" --out "$t/r2" > /dev/null 2> "$t/r2.err"
rate() {  # robot-steps/s over the run, and the rollout and update seconds summed (train.csv)
  awk -F, '/^#/ { next } !header { header = 1; next } { steps = $5; wall = $6; roll += $19; upd += $20 } END { printf "%.0f %.1f %.1f %.1f %d", steps / wall, wall, roll, upd, steps }' "$1"
}
read -r r1 w1 ro1 up1 s1 <<<"$(rate "$t/r1/train.csv")"
read -r r2 w2 ro2 up2 s2 <<<"$(rate "$t/r2/train.csv")"
bytes=$(grep -o 'a [0-9]*-byte gradient' "$t/r2.err" | tr -dc '0-9')
params=$(grep -o '[0-9]* parameters' "$t/r2.err" | tr -dc '0-9')
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')
{
  echo "# OpenMPI speed-up, 1 vs 2 ranks"
  echo
  echo "Made by \`scripts/mpi_speedup.sh\` on $(nproc) cores ($cpu), OpenMPI $(mpirun --version | head -1 | awk '{print $NF}'), one thread per rank, $(date -u +%Y-%m-%d)."
  echo
  echo "| Job | 1 rank | 2 ranks | Speed-up |"
  echo "|---|---|---|---|"
  printf '| eval: SwarmNav, 1000 circle trials, 60 robots, 20 m map, 5 cm start jitter (wall s) | %.1f | %.1f | %s× |\n' "$e1" "$e2" "$(ratio "$e1" "$e2")"
  printf '| train: 8 PPO epochs, 15–30 robots (robot-steps/s) | %s | %s | %s× |\n' "$r1" "$r2" "$(ratio "$r2" "$r1")"
  echo
  echo "- eval: the two-rank JSON is $same to the one-rank JSON apart from the timing fields (success rate $success)."
  echo "- train: 1 rank collected $s1 robot-steps in $w1 s (rollouts ${ro1} s, updates ${up1} s); 2 ranks $s2 in $w2 s (rank 0: rollouts ${ro2} s, updates ${up2} s)."
  echo "  Each minibatch sums a $bytes-byte gradient ($params float parameters) on rank 0 and broadcasts it: $((2 * bytes)) bytes per minibatch and rank."
  echo "  With K ranks an update sees K times the robot-steps (the batch grows with K; the learning rate is unchanged)."
} > "$t/out.md"
mkdir -p "$(dirname "$out")"
mv "$t/out.md" "$out"
cat "$out"
