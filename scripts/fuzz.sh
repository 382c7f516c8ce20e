#!/usr/bin/env bash
# Builds the libFuzzer targets with clang + ASan into build-fuzz/ (no torch, MuJoCo or renderer needed)
# and runs each for SECONDS (default 60) from its seed corpus tests/fuzz/corpus/<name>/; the inputs it
# finds go to build-fuzz/corpus/<name>/ (copy the interesting ones into tests/fuzz/corpus/). Exit 1 on any finding (crash, sanitizer
# report, an exception other than InputError); its reproducer is left in build-fuzz/. Not run in CI.
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
dir=${SWARMNAV_FUZZ_DIR:-$root/build-fuzz}
"$root/scripts/setup.sh" --fuzz  # clang + libFuzzer, and the rest
flags="-fsanitize=address,fuzzer-no-link -g -O1"
CC=clang CXX=clang++ cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DSWARMNAV_BUILD_FUZZ=ON -DSWARMNAV_BUILD_TESTS=OFF \
  -DSWARMNAV_WITH_TORCH=OFF -DSWARMNAV_WITH_MUJOCO=OFF -DSWARMNAV_WITH_RENDER=OFF -DSWARMNAV_WITH_MPI=OFF >/dev/null
cmake --build "$dir" -j "$(nproc)" --target fuzz_config fuzz_sidecar fuzz_torch_archive fuzz_custom_keys fuzz_golden
status=0
for name in config sidecar torch_archive custom_keys golden; do
  max_len=8192
  [ "$name" = torch_archive ] && max_len=65536  # a small checkpoint is ~40 kB
  corpus=$root/tests/fuzz/corpus/$name
  found=$dir/corpus/$name
  mkdir -p "$found"
  echo "[fuzz] $name: ${seconds} s from $(ls "$corpus" | wc -l) seed inputs" >&2
  (cd "$dir" && ASAN_OPTIONS=detect_leaks=0 bin/fuzz_$name -max_total_time="$seconds" -max_len="$max_len" -print_final_stats=1 \
     "$found" "$corpus" 2> "$dir/fuzz_$name.log") || { status=1; echo "[fuzz] $name: FINDING, see $dir/fuzz_$name.log" >&2; }
  grep -E "stat::number_of_executed_units|Done [0-9]+ runs" "$dir/fuzz_$name.log" | tail -1 >&2 || true
done
exit $status
